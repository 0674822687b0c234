"""The z3 encodings of the definitions against the Python definitions, on fixed configurations.

Each test fixes the cell Booleans to a configuration, solves (the definitional constraints must
be satisfiable and pin every derived quantity), reads k, V_M, MEDs, boundaries, G_M's shape,
automorphisms, classes, ... from the model and compares them with verifier.paper.definitions /
verifier.paper.symmetry / verifier.paper.classes.  Both the literal and the fast encoding are checked.
"""

from __future__ import annotations

import random

import networkx as nx
import pytest
import z3

from verifier.paper.classes import algorithm_class, corollary2_applies, corollary3_applies, corollary4_applies
from verifier.paper.configuration import Configuration
from verifier.paper.definitions import (
    BOUNDARY_NAMES,
    Diamond,
    conditions,
    centrality,
    co_boundary_side,
    gm_class,
    intersection_rectangle,
    is_disconnected_step_graph,
    is_four_cycle,
    is_step_graph,
    mer,
    minimal_enclosing_diamonds,
    minmax_graph,
    minmax_nodes_bruteforce,
    occupied_boundaries,
    radius,
    within_distance_one_of,
)
from verifier.paper.grid import SYMMETRIES
from verifier.report.catalogue import all_claims
from verifier.claims.smt.rotated import make_encoding
from verifier.claims.smt.solve import check_smt
from verifier.paper.symmetry import admits_partitive_automorphism, automorphisms, key_frames

BOX = 5


def _anchored(nodes) -> Configuration:
    return Configuration(nodes).normalized()


def _symmetrise(nodes, g, B):
    """Close a node set under g about the centre of the box (kept inside the box)."""
    R = Configuration(nodes)
    t = {"rot90": (B - 1, 0), "rot180": (B - 1, B - 1), "rot270": (0, B - 1), "flip_x": (B - 1, 0),
         "flip_y": (0, B - 1), "diag": (0, 0), "anti": (B - 1, B - 1)}[g.name]
    out = set(R.nodes)
    frontier = set(out)
    while frontier:
        nxt = {(g(v)[0] + t[0], g(v)[1] + t[1]) for v in frontier} - out
        out |= nxt
        frontier = nxt
    return sorted(out)


def sample_configurations(n: int = 14, B: int = BOX, seed: int = 5) -> list[Configuration]:
    rng = random.Random(seed)
    cells = [(x, y) for x in range(B) for y in range(B)]
    out = []
    for i in range(n):
        nodes = rng.sample(cells, rng.randint(1, 5))
        if i % 2:
            g = SYMMETRIES[1 + (i // 2) % 7]
            nodes = _symmetrise(nodes, g, B)
        out.append(_anchored(nodes))
    # hand-made shapes: two robots (two min-max nodes), a step-graph, a four-cycle
    out.append(_anchored([(0, 0), (1, 0)]))
    out.append(_anchored([(0, 0), (3, 0)]))
    out.append(_anchored([(0, 1), (2, 0), (2, 2), (4, 1)]))
    out.append(_anchored([(0, 0), (0, 1), (1, 0), (1, 1)]))  # V_M a unit square (4-cycle)
    out.append(_anchored([(0, 0), (0, 1), (3, 2), (3, 3)]))  # V_M a disconnected step-graph
    return [R for R in out if all(max(v) < B for v in R.nodes)]


class Fixed:
    """One solver over an encoding's definitional constraints; :meth:`model` fixes the cells
    to a configuration and returns an evaluator of expressions in the (unique) model."""

    def __init__(self, enc):
        self.enc = enc
        self.s = z3.Solver()
        self.s.add(*enc.constraints)

    def model(self, R: Configuration):
        self.s.push()
        self.s.add(*[self.enc.r[v] == (v in R) for v in self.enc.nodes])
        assert self.s.check() == z3.sat, "definitional constraints must be satisfiable"
        m = self.s.model()
        self.s.pop()
        return lambda e: m.eval(e, model_completion=True)


def _val(x):
    if z3.is_true(x):
        return True
    if z3.is_false(x):
        return False
    return x.as_long()


@pytest.mark.parametrize("mode", ["literal", "fast"])
def test_core_definitions_match_python(mode):
    """k, V_M, MED centres, occupied boundaries, G_M shapes, IR against the Python definitions."""
    enc = make_encoding(BOX, mode)
    exprs = {
        "k": enc.radius(),
        "mm": [enc.mm(v) for v in enc.nodes],
        "med": [enc.med(v) for v in enc.nodes],
        "occ": [[enc.occupied_boundary(v, b) for b in BOUNDARY_NAMES] for v in enc.nodes],
        "ncomp": enc.n_components(),
        "cyc": [enc.component_has_cycle(v) for v in enc.nodes],
        "step": enc.is_step_graph(),
        "dstep": enc.is_disconnected_step_graph(),
        "four": enc.is_four_cycle(),
        "ir": [enc.ir_bound(n) for n in ("u_lo", "u_hi", "w_lo", "w_hi")],
        "cond": enc.conditions_any(),
        "inmer": [enc.in_mer(v) for v in enc.nodes],
        "cent": [enc.centrality(v) for v in enc.nodes],
        "cbs": {(c, b, u): enc.co_boundary_side(c, b, u) for c in [(1, 1), (2, 2), (3, 1)]
                for b in BOUNDARY_NAMES for u in enc.nodes},
        "near": {(c, b): enc.robot_within_one(c, b) for c in enc.nodes for b in BOUNDARY_NAMES},
    }
    kinds = {kind: enc.gm_class(kind) for kind in ("single", "step", "disconnected-step", "four-cycle", "other")}
    fixed = Fixed(enc)
    for R in sample_configurations():
        ev = fixed.model(R)
        k = radius(R)
        assert _val(ev(exprs["k"])) == k, R
        vm = {v for v, e in zip(enc.nodes, exprs["mm"]) if _val(ev(e))}
        assert vm == set(minmax_nodes_bruteforce(R)), R
        meds = {v for v, e in zip(enc.nodes, exprs["med"]) if _val(ev(e))}
        assert meds == {M.center for M in minimal_enclosing_diamonds(R)}, R
        # the fast encoding reads boundaries of the enclosing diamonds (c, k), c in V_M, only
        # (false elsewhere): every claim speaks of boundaries of MEDs
        for v, occ in zip(enc.nodes, exprs["occ"]):
            got = {b for b, e in zip(BOUNDARY_NAMES, occ) if _val(ev(e))}
            want = occupied_boundaries(R, Diamond(v, k)) if mode == "literal" or v in vm else set()
            assert got == want, (R, v)
        G = minmax_graph(R)
        assert _val(ev(exprs["ncomp"])) == nx.number_connected_components(G), R
        cyclic = {v for C in nx.connected_components(G) if not nx.is_tree(G.subgraph(C)) for v in C}
        assert {v for v, e in zip(enc.nodes, exprs["cyc"]) if _val(ev(e))} == cyclic, R
        assert _val(ev(exprs["step"])) == is_step_graph(G), R
        assert _val(ev(exprs["dstep"])) == is_disconnected_step_graph(G), R
        assert _val(ev(exprs["four"])) == is_four_cycle(G), R
        assert [n for n, e in kinds.items() if _val(ev(e))] == [gm_class(R)], R
        ir = intersection_rectangle(R)
        assert [_val(ev(e)) for e in exprs["ir"]] == [ir.u_lo, ir.u_hi, ir.w_lo, ir.w_hi], R
        assert _val(ev(exprs["cond"])) == any(conditions(R).values()), R
        rect = mer(R)
        assert {v for v, e in zip(enc.nodes, exprs["inmer"]) if _val(ev(e))} == set(rect.nodes()), R
        assert [_val(ev(e)) for e in exprs["cent"]] == [centrality(R, v) for v in enc.nodes], R
        for c in [(1, 1), (2, 2), (3, 1)]:
            for b in BOUNDARY_NAMES:
                got = {u for u in enc.nodes if _val(ev(exprs["cbs"][(c, b, u)]))}
                assert got == co_boundary_side(Diamond(c, k), b) & set(enc.nodes), (R, c, b)
        for (c, b), e in exprs["near"].items():
            want = bool(within_distance_one_of(R, Diamond(c, k), b)) and (mode == "literal" or c in vm)
            assert _val(ev(e)) == want, (R, c, b)


def test_symmetry_and_classes_match_python():
    """aut[g, t], partitive, classes I1-I4, Corollaries 2-4 and the key-frame count."""
    enc = make_encoding(BOX, "fast")
    auts = {(phi.g.name, phi.t): enc.aut(phi) for phi in enc.candidate_automorphisms()}
    part = enc.partitive()
    cls = {c: enc.algorithm_class(c) for c in ("I1", "I2", "I3", "I4")}
    cors = (enc.corollary2_applies(), enc.corollary3_applies(), enc.corollary4_applies("crosses"),
            enc.corollary4_applies("parallel"))
    key = enc.unique_key_frame()
    fixed = Fixed(enc)
    for R in sample_configurations(seed=11):
        ev = fixed.model(R)
        got = {k for k, e in auts.items() if _val(ev(e))}
        assert got == {(a.g.name, a.t) for a in automorphisms(R)}, R
        assert _val(ev(part)) == admits_partitive_automorphism(R), R
        assert [c for c, e in cls.items() if _val(ev(e))] == [algorithm_class(R)], R
        assert [_val(ev(e)) for e in cors] == [corollary2_applies(R), corollary3_applies(R), corollary4_applies(R),
                                               corollary4_applies(R, fixed_line_reading="parallel")], R
        assert _val(ev(key)) == (len(key_frames(R)) == 1), R


def test_every_claim_encoding_evaluates_like_python_on_fixed_configurations():
    """For every universal entry: hypothesis and conclusion of the encoding, evaluated on fixed
    configurations, equal the registry's Python predicates (existential: the witness formula is
    satisfiable with R fixed iff the Python witness exists)."""
    from verifier.claims.smt.encoders import ENCODERS

    claims = all_claims()
    assert set(ENCODERS) == set(claims)
    configs = sample_configurations(n=8, B=4, seed=3)
    enc = make_encoding(4, "fast")  # one encoding shared by all entries (formulas are memoised)
    outs = {cid: ENCODERS[cid](enc) for cid in claims}
    s = z3.Solver()
    s.add(*enc.constraints)
    for R in configs:
        s.push()
        s.add(*[enc.r[v] == (v in R) for v in enc.nodes])
        assert s.check() == z3.sat
        m = s.model()
        for cid, claim in claims.items():
            if claim.kind == "existential":
                s.push()
                s.add(outs[cid])
                assert (s.check() == z3.sat) == (claim.witness(R) is not None), (cid, R)
                s.pop()
                continue
            hyp, concl = (z3.is_true(m.eval(f, model_completion=True)) for f in outs[cid])
            assert hyp == bool(claim.hypothesis(R)), (cid, R)
            if hyp:
                assert concl == bool(claim.conclusion(R)), (cid, R)
        s.pop()


@pytest.mark.parametrize("cid", ["lemma 13", "observation 4", "lemma 7", "theorem 1", "lemma 23/b", "observation 3"])
def test_fast_and_literal_encodings_are_equisatisfiable(cid):
    claim = all_claims()[cid]
    a = check_smt(claim, 4, encoding="literal", minimise=False)
    b = check_smt(claim, 4, encoding="fast", minimise=False)
    assert a.verdict == b.verdict
