"""The engine (verifier.claims.dispatch) on hand-made claims with known answers, against a naive
brute force over every subset of the box, and on every registry entry at box 3."""

from __future__ import annotations

from itertools import combinations

import pytest

from verifier.claims import dispatch
from verifier.paper import enumeration as en
from verifier.claims.dispatch import MethodDisagreement, check, check_enum, mer_side
from verifier.paper.configuration import Configuration
from verifier.paper.definitions import minmax_nodes_bruteforce
from verifier.paper.grid import manhattan
from verifier.claims.registry import Claim
from verifier.report.catalogue import all_claims
from verifier.paper.symmetry import canonical_form
from verifier.claims.verdict import EncodingBug, Verdict


def _row_of_three(R):
    from collections import Counter

    return max(Counter(y for _, y in R.nodes).values()) >= 3


ROW_CLAIM = Claim(
    id="test no-three-in-a-row", section="t", statement="no row holds three robots",
    reading="true => no horizontal line holds 3 robots",
    hypothesis=lambda R: True, conclusion=lambda R: not _row_of_three(R),
)

VACUOUS_CLAIM = Claim(
    id="test empty-minmax", section="t", statement="a configuration without min-max node is symmetric",
    reading="|V_M| = 0 => anything", hypothesis=lambda R: len(minmax_nodes_bruteforce(R)) == 0,
    conclusion=lambda R: False,
)


def _pairwise_two(R):
    nodes = R.nodes
    if len(nodes) < 3:
        return None
    ok = all(manhattan(a, b) == 2 for a, b in combinations(nodes, 2))
    return {"robots": len(nodes)} if ok else None


TRIANGLE_CLAIM = Claim(
    id="test triangle", section="t", statement="three robots can be pairwise at distance 2",
    reading="exists R, |R| >= 3, all pairwise distances 2", kind="existential", witness=_pairwise_two,
)


def test_known_smallest_counterexample():
    v = check_enum(ROW_CLAIM, 4)
    assert v.verdict == "counterexample"
    assert v.counterexample == Configuration([(0, 0), (1, 0), (2, 0)])
    assert v.detail["n"] == 3 and v.detail["mer_side"] == 3 and v.detail["minimal"]
    # the claim is true where three in a row do not fit
    assert check_enum(ROW_CLAIM, 2).verdict == "holds"


def test_unsatisfiable_hypothesis_is_vacuous():
    v = check_enum(VACUOUS_CLAIM, 3)
    assert v.verdict == "vacuous" and v.hypothesis_met == 0 and v.configurations == 85


def test_known_smallest_witness():
    v = check_enum(TRIANGLE_CLAIM, 4)
    assert v.verdict == "witness"
    assert canonical_form(v.counterexample) == canonical_form(Configuration([(0, 0), (1, 1), (2, 0)]))
    assert v.detail["witness"] == {"robots": 3}
    assert check_enum(TRIANGLE_CLAIM, 2).verdict == "no-witness"


def test_min_robots_and_robot_range_honoured():
    c = Claim(id="test at least four", section="t", statement="", reading="", hypothesis=lambda R: True,
              conclusion=lambda R: R.n >= 4, min_robots=4)
    assert check_enum(c, 3).verdict == "holds"
    v = check_enum(ROW_CLAIM, 4, robots=(4, 5))
    assert v.verdict == "counterexample" and v.counterexample.n == 4 and v.robots == (4, 5)
    assert check_enum(c, 1).verdict == "vacuous"  # a 1x1 box holds no 4 robots


def test_timeout_gives_unknown_never_holds():
    v = check_enum(ROW_CLAIM.__class__(**{**ROW_CLAIM.__dict__, "conclusion": lambda R: True}), 5,
                   robots=(1, 6), timeout=1e-9)
    assert v.verdict == "unknown" and "timeout" in v.detail["reason"] and v.configurations == 256


def test_ctrl_c_is_never_a_verdict():
    """An interrupt inside the enumeration goes up as KeyboardInterrupt (issue 18, item 2),
    for enum alone and for both methods (it must not leave one method's verdict standing)."""
    calls = []

    def hyp(R):
        calls.append(R)
        if len(calls) == 40:
            raise KeyboardInterrupt
        return True

    c = Claim(id="test interrupted", section="t", statement="", reading="", hypothesis=hyp, conclusion=lambda R: True)
    with pytest.raises(KeyboardInterrupt):
        check_enum(c, 4)
    assert len(calls) == 40
    calls.clear()
    with pytest.raises(KeyboardInterrupt):
        check(c, 4, method="enum")


# ---------------------------------------------------------------------------------------
# naive brute force: every subset of the 3x3 box, no symmetry reduction
# ---------------------------------------------------------------------------------------
def naive(claim, box):
    cells = [(x, y) for x in range(box) for y in range(box)]
    met = 0
    best = None
    for n in range(max(1, claim.min_robots), box * box + 1):
        for combo in combinations(cells, n):
            R = Configuration(combo)
            if claim.kind == "universal":
                if claim.hypothesis(R):
                    met += 1
                    if not claim.conclusion(R):
                        s = mer_side(R)
                        best = min(best, (n, s)) if best else (n, s)
            elif claim.witness(R) is not None:
                s = mer_side(R)
                best = min(best, (n, s)) if best else (n, s)
        if best:
            break
    if claim.kind == "universal":
        return ("counterexample" if best else "holds" if met else "vacuous"), best
    return ("witness" if best else "no-witness"), best


def test_engine_agrees_with_naive_brute_force_on_hand_made_claims():
    for c in (ROW_CLAIM, VACUOUS_CLAIM, TRIANGLE_CLAIM):
        v = check_enum(c, 3)
        word, best = naive(c, 3)
        assert v.verdict == word
        if best:
            assert (v.detail["n"], v.detail["mer_side"]) == best


@pytest.mark.parametrize("cid", list(all_claims()))
def test_registry_entry_box3_enum_matches_naive(cid):
    c = all_claims()[cid]
    v = check_enum(c, 3)
    word, best = naive(c, 3)
    assert v.verdict == word, cid
    if best:
        assert (v.detail["n"], v.detail["mer_side"]) == best


# ---------------------------------------------------------------------------------------
# the SMT side of the engine, with fake solvers (the real one is tested below if present)
# ---------------------------------------------------------------------------------------
def _fake_smt(answer):
    def check_smt(claim, box, robots=None, timeout=None, **kw):
        return answer(claim, box, robots)

    return lambda: check_smt


def test_unconfirmed_smt_model_is_an_encoding_bug(monkeypatch):
    bogus = Configuration([(0, 0), (1, 0)])  # no three in a row
    monkeypatch.setattr(dispatch, "_smt", _fake_smt(
        lambda c, b, r: Verdict(claim=c.id, box=b, method="smt", verdict="counterexample", seconds=0.0,
                                counterexample=bogus)))
    with pytest.raises(EncodingBug, match="not confirmed"):
        check(ROW_CLAIM, 3, method="smt")


def test_disagreement_is_loud_and_names_both(monkeypatch):
    monkeypatch.setattr(dispatch, "_smt", _fake_smt(
        lambda c, b, r: Verdict(claim=c.id, box=b, method="smt", verdict="holds", seconds=0.0)))
    with pytest.raises(MethodDisagreement, match="enum says 'counterexample', smt says 'holds'"):
        check(ROW_CLAIM, 3, method="both")


def _brute_smt(claim, box, robots):
    """A correct stand-in for check_smt: the LAST counterexample of the naive order, so that
    the engine has to shrink it."""
    lo, hi = robots
    cells = [(x, y) for x in range(box) for y in range(box)]
    found = None
    for n in range(lo, hi + 1):
        for combo in combinations(cells, n):
            R = Configuration(combo)
            if claim.is_counterexample(R):
                found = R
    word = "counterexample" if found else "holds"
    return Verdict(claim=claim.id, box=box, method="smt", verdict=word, seconds=0.0, counterexample=found)


def test_smt_counterexample_is_shrunk_and_both_agree(monkeypatch):
    monkeypatch.setattr(dispatch, "_smt", _fake_smt(_brute_smt))
    v = check(ROW_CLAIM, 3, method="smt")
    assert v.verdict == "counterexample" and v.detail["minimal"]
    assert (v.counterexample.n, mer_side(v.counterexample)) == (3, 3)
    both = check(ROW_CLAIM, 3, method="both")
    assert both.verdict == "counterexample" and both.method == "both"
    assert both.counterexample == Configuration([(0, 0), (1, 0), (2, 0)])


def test_unknown_smt_never_holds(monkeypatch):
    monkeypatch.setattr(dispatch, "_smt", _fake_smt(
        lambda c, b, r: Verdict(claim=c.id, box=b, method="smt", verdict="unknown", seconds=0.0,
                                detail={"reason": "timeout"})))
    assert check(VACUOUS_CLAIM, 2, method="smt").verdict == "unknown"
    v = check(VACUOUS_CLAIM, 2, method="both")
    assert v.verdict == "vacuous" and "smt answered unknown" in v.notes[0]


def test_bad_method_and_box():
    with pytest.raises(ValueError):
        check(ROW_CLAIM, 3, method="magic")
    with pytest.raises(ValueError):
        check(ROW_CLAIM, 0, method="enum")


@pytest.mark.skipif(not dispatch.smt_available(), reason="verifier.claims.smt not available")
@pytest.mark.parametrize("cid", list(all_claims()))
def test_registry_entry_box3_both_agree(cid):
    claim = all_claims()[cid]
    v = check(claim, 3, method="both", timeout=20)  # raises MethodDisagreement on disagreement
    e = check_enum(claim, 3)
    assert v.verdict == e.verdict
    assert v.detail["smt"]["verdict"] in (e.verdict, "unknown")


def test_progress_bar_path_runs(monkeypatch, capsys):
    # the rich bar is drawn only on a terminal; pretend stderr is one
    monkeypatch.setattr("sys.stderr.isatty", lambda: True, raising=False)
    v = check_enum(ROW_CLAIM.__class__(**{**ROW_CLAIM.__dict__, "conclusion": lambda R: True}), 5,
                   robots=(1, 4), progress=True)
    assert v.verdict == "holds" and v.configurations == sum(en.burnside_counts(5)[n] for n in range(1, 5))
