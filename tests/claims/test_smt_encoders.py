"""check_smt on claims with known answers, its failure paths, and every registry entry against
a plain Python brute force over all configurations of a 3 x 3 box."""

from __future__ import annotations

from itertools import combinations

import pytest
import z3

from verifier.paper.configuration import Configuration
from verifier.paper.definitions import minmax_nodes_bruteforce, radius
from verifier.claims.registry import Claim
from verifier.report.catalogue import all_claims
from verifier.claims.smt import encoders as smt_claims
from verifier.claims.smt.solve import check_smt, confirm, decode
from verifier.claims.verdict import EncodingBug

# -- test-only claims with known answers ----------------------------------------------------------
UNIQUE_MINMAX = Claim(
    id="test unique-minmax",
    section="test",
    statement="(false) every configuration has exactly one min-max node",
    reading="true => |V_M| = 1",
    hypothesis=lambda R: True,
    conclusion=lambda R: len(minmax_nodes_bruteforce(R)) == 1,
)

RADIUS_ZERO = Claim(
    id="test radius-zero",
    section="test",
    statement="(vacuous) two or more robots on distinct nodes with radius 0 have ...",
    reading="n >= 2 and k = 0 => false",
    hypothesis=lambda R: R.n >= 2 and radius(R) == 0,
    conclusion=lambda R: False,
)

THREE_MINMAX = Claim(
    id="test three-minmax",
    section="test",
    statement="(existential) some configuration has at least three min-max nodes",
    reading="exists R with |V_M| >= 3",
    kind="existential",
    witness=lambda R: sorted(minmax_nodes_bruteforce(R)) if len(minmax_nodes_bruteforce(R)) >= 3 else None,
)


@pytest.fixture
def test_encoders(monkeypatch):
    monkeypatch.setitem(smt_claims.ENCODERS, UNIQUE_MINMAX.id, lambda e: (z3.BoolVal(True), e.n_minmax() == 1))
    monkeypatch.setitem(smt_claims.ENCODERS, RADIUS_ZERO.id,
                        lambda e: (z3.And(e.n_robots() >= 2, e.radius() == 0), z3.BoolVal(False)))
    monkeypatch.setitem(smt_claims.ENCODERS, THREE_MINMAX.id, lambda e: e.n_minmax() >= 3)


def test_false_claim_gives_a_rechecked_minimal_counterexample(test_encoders):
    v = check_smt(UNIQUE_MINMAX, 5, timeout=60)
    assert v.verdict == "counterexample"
    R = v.counterexample
    assert UNIQUE_MINMAX.is_counterexample(R)
    # two robots are needed (one robot has one min-max node); two neighbours, side 2
    assert R.n == 2 and len(R) == 2
    xs = [x for x, _ in R.nodes]
    ys = [y for _, y in R.nodes]
    assert max(max(xs) - min(xs), max(ys) - min(ys)) == 1
    # and check_smt says, as a structured field, that it shrank it and proved it smallest
    assert v.minimality == {"n": 2, "mer_side": 2, "proven": True}


def test_robot_range_is_honoured(test_encoders):
    v = check_smt(UNIQUE_MINMAX, 4, robots=(4, 5), timeout=60)
    assert v.verdict == "counterexample" and v.counterexample.n == 4 and v.robots == (4, 4 + 1)
    # one robot: the claim holds
    assert check_smt(UNIQUE_MINMAX, 4, robots=1, timeout=60).verdict == "holds"


def test_unsatisfiable_hypothesis_is_vacuous(test_encoders):
    assert check_smt(RADIUS_ZERO, 4, timeout=60).verdict == "vacuous"
    # and a robot count the box cannot hold
    assert check_smt(UNIQUE_MINMAX, 3, robots=(10, 12)).verdict == "vacuous"


def test_existential_witness_and_no_witness(test_encoders):
    v = check_smt(THREE_MINMAX, 4, timeout=60)
    assert v.verdict == "witness" and len(v.detail) >= 3
    assert THREE_MINMAX.witness(v.counterexample) is not None
    # a single robot is its own unique min-max node
    assert check_smt(THREE_MINMAX, 4, robots=1).verdict == "no-witness"


def test_tiny_timeout_is_unknown_never_holds():
    claim = all_claims()["lemma 16"]
    v = check_smt(claim, 9, timeout=0.001)
    assert v.verdict == "unknown"
    assert v.counterexample is None


def test_wrong_decoding_raises_encoding_bug(test_encoders):
    # A decoder that keeps only the first robot of the model: one robot has exactly one
    # min-max node, so the result is never a counterexample of UNIQUE_MINMAX nor a witness of
    # THREE_MINMAX, whatever model z3 returns (dropping a single robot of a larger model
    # could still leave a genuine counterexample and make the test depend on z3's choice).
    def drop_one(enc, backend):
        R = decode(enc, backend)
        return Configuration(R.nodes[:1])

    with pytest.raises(EncodingBug):
        check_smt(UNIQUE_MINMAX, 4, timeout=60, decoder=drop_one)
    with pytest.raises(EncodingBug):
        check_smt(THREE_MINMAX, 4, timeout=60, decoder=drop_one)


def test_confirm_rejects_a_non_counterexample():
    with pytest.raises(EncodingBug):
        confirm(UNIQUE_MINMAX, Configuration([(0, 0)]))
    assert confirm(UNIQUE_MINMAX, Configuration([(0, 0), (1, 0)])) is None


# -- every registry entry at box 3 against a plain brute force -----------------------------------------
def _all_configurations(B: int) -> list[Configuration]:
    cells = [(x, y) for x in range(B) for y in range(B)]
    return [Configuration(S) for n in range(1, B * B + 1) for S in combinations(cells, n)]


def _brute_force(claim: Claim, configs) -> str:
    confs = [R for R in configs if R.n >= claim.min_robots]
    if claim.kind == "existential":
        return "witness" if any(claim.witness(R) is not None for R in confs) else "no-witness"
    hyp = [R for R in confs if claim.hypothesis(R)]
    if not hyp:
        return "vacuous"
    return "counterexample" if any(not claim.conclusion(R) for R in hyp) else "holds"


def test_every_registry_entry_agrees_with_brute_force_at_box_3():
    configs = _all_configurations(3)
    disagreements = []
    for cid, claim in all_claims().items():
        expected = _brute_force(claim, configs)
        got = check_smt(claim, 3, timeout=60, minimise=False)
        assert got.verdict != "unknown", cid
        if got.verdict != expected:
            disagreements.append((cid, expected, got.verdict))
    assert not disagreements


# -- the facts the rotated encoding's reductions rest on, checked on the Python predicates -------
def _answer(claim: Claim, R: Configuration):
    if claim.kind == "existential":
        return claim.witness(R) is not None
    h = bool(claim.hypothesis(R))
    return (h, bool(claim.conclusion(R)) if h else None)


def _samples(n: int, box: int, seed: int, symmetric_every: int = 3) -> list[Configuration]:
    """Random configurations of a box, every third one closed under a point symmetry about
    the box's centre (so that the symmetric claims have hypotheses to meet)."""
    import random

    from verifier.paper.grid import SYMMETRIES

    rng = random.Random(seed)
    cells = [(x, y) for x in range(box) for y in range(box)]
    out = []
    for i in range(n):
        S = set(rng.sample(cells, rng.randint(1, 6)))
        if i % symmetric_every == 0:
            g = SYMMETRIES[1 + i % 7]
            c = box - 1
            S |= {((g((2 * x - c, 2 * y - c))[0] + c) // 2, (g((2 * x - c, 2 * y - c))[1] + c) // 2) for x, y in S}
        out.append(Configuration(sorted(S)).normalized())
    return out


def test_every_claim_is_invariant_under_the_grid_symmetries():
    """Symmetry breaking (FastEncoding.lex_leader: keep the largest of the 8 images) is sound
    only if no claim can tell a configuration from its images: the registry's predicates give
    the same answers on R and on g(R) for the 8 point symmetries g."""
    from verifier.paper.grid import SYMMETRIES

    for R in _samples(14, 5, seed=21):
        for cid, claim in all_claims().items():
            if R.n < claim.min_robots:
                continue
            want = _answer(claim, R)
            for g in SYMMETRIES[1:]:
                assert _answer(claim, R.map(g).normalized()) == want, (cid, R, g.name)


def test_extents_only_claims_depend_only_on_the_rotated_extremes():
    """robots_needed (search at most max(lo, 4) robots) rests on EXTENTS_ONLY: those claims
    give the same answer on R and on any subset of R that keeps its four rotated extremes (one
    robot for each extreme, plus any others of R)."""
    import random

    from verifier.claims.smt.encoders import EXTENTS_ONLY
    from verifier.paper.grid import rotated

    rng = random.Random(4)
    for R in _samples(30, 6, seed=9, symmetric_every=4):
        ext = set()
        for i in (0, 1):
            for pick in (min, max):
                ext.add(pick(R.nodes, key=lambda v: (rotated(v)[i], v)))
        rest = [v for v in R.nodes if v not in ext]
        for sub in (sorted(ext), sorted(ext | set(rng.sample(rest, len(rest) // 2)))):
            S = Configuration(sub)
            for cid in EXTENTS_ONLY:
                claim = all_claims()[cid]
                assert _answer(claim, S) == _answer(claim, R), (cid, R, S)
