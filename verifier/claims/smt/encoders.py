"""Every registry entry as z3 formulas over an :class:`~verifier.claims.smt.encoding.Encoding`.

``ENCODERS[claim_id](enc)`` returns ``(hypothesis, conclusion)`` for a universal claim and one
witness formula for an existential claim.  Each encoder follows the Python predicate of the
same entry in ``specs/configuration_claims.py`` (the reference) step by step; where the
Python reading uses the literal MED list (``meds``) the encoding uses ``enc.med`` and where it
uses ``VM`` the encoding uses ``enc.mm``.

Choices made in the encoding (each one argued where it is made):

* the MER is anchored at the origin (every claim is translation invariant);
* only automorphisms that map some anchored rectangle onto itself are candidates, and a
  reflection's translation must make it an involution (:meth:`Encoding.candidate_automorphisms`);
* "M in MED" with its boundaries: the centre is ``enc.med(c)`` (literal MEDs) and the
  boundaries are those of the diamond (c, k) with k the radius, which is the size of every MED;
* Lemmas 12-13 read "component" through a spanning tree of each component (a component has a
  cycle iff some edge is no tree edge) and a 4-cycle of the grid as a unit square;
* the central node of a disconnected step-graph (remark i4-shape) through the path being
  monotone in x (no two of its nodes share a column);
* implied constraints that only restate facts about the encoded objects: some frame carries the
  largest string; two key frames have equal strings bit by bit; and, for the views of
  Observation 6 only (so that Observation 5 stays a real check), equal key strings give an
  automorphism.
"""

from __future__ import annotations

from typing import Callable

import z3

from ...paper.definitions import ADJACENT_PAIRS, BOUNDARY_NAMES
from ...paper.grid import diagonals, manhattan, rotated
from .encoding import Encoding, at_most, count, exactly

TRUE = z3.BoolVal(True)


def _all(xs):
    xs = list(xs)
    return z3.And(xs) if xs else TRUE


def _any(xs):
    xs = list(xs)
    return z3.Or(xs) if xs else z3.BoolVal(False)


# ---------------------------------------------------------------------------------------
# Section 2
# ---------------------------------------------------------------------------------------
def observation5(e: Encoding):
    return z3.Not(e.symmetric()), e.unique_key_frame()


def _reflections(e: Encoding, axes=None):
    return e.auts_where(lambda p: p.kind == "reflection" and (axes is None or p.axis in axes))


def _maps_rect_onto_itself(phi, W, H) -> bool:
    corners = {(0, 0), (W, 0), (0, H), (W, H)}
    return {phi(c) for c in corners} == corners


def observation6(e: Encoding):
    hyp = _any(e.single_reflection(phi) for phi, _ in _reflections(e))
    opts = []
    for phi, _ in _reflections(e):
        for W in range(e.B):
            for H in range(e.B):
                if not _maps_rect_onto_itself(phi, W, H):
                    continue
                e.equal_key_strings_give_automorphism(W, H)
                axis = [(x, y) for x in range(W + 1) for y in range(H + 1) if phi((x, y)) == (x, y)]
                opts.append(z3.And(e.single_reflection(phi), e.mer_is(W, H), e.views_distinct(W, H, axis)))
    return hyp, _any(opts)


# ---------------------------------------------------------------------------------------
# Section 3: existential observations
# ---------------------------------------------------------------------------------------
def observation1(e: Encoding):
    return e.n_minmax() >= 2


_DIRS = ((1, 0), (0, 1), (-1, 0), (0, -1))


def one_step_towards(e: Encoding):
    """A min-max node m, a robot r not on m and a step of r that shortens d(r, m), as a second
    configuration over the same box (the step stays in the bounding box of r and m).

    A step changes one coordinate by 1, so it shortens d(r, m) iff m lies strictly beyond r in
    that direction (a step +x from v shortens iff m_x > v_x); with m chosen by one-hot
    Booleans that is one "some m in the columns beyond" test per cell and direction.

    Returns (formula, sel_m, enc2): sel_m[v] says m = v; enc2 encodes R' (one robot moved)."""
    sel_m = {v: e.fresh_bool(f"m_{v[0]}_{v[1]}") for v in e.nodes}
    src = {v: e.fresh_bool(f"src_{v[0]}_{v[1]}") for v in e.nodes}
    dirs = [e.fresh_bool(f"dir{j}") for j in range(4)]
    parts = [exactly(sel_m.values(), 1), exactly(src.values(), 1), exactly(dirs, 1)]
    # beyond[(axis, sign)][a]: m's coordinate on axis is > a (sign +1) or < a (sign -1)
    beyond = {}
    for axis in (0, 1):
        line = [_any(sel_m[v] for v in e.nodes if v[axis] == a) for a in range(e.B)]
        for sign in (1, -1):
            beyond[(axis, sign)] = [_any(line[b] for b in range(e.B) if (b - a) * sign > 0) for a in range(e.B)]
    for v in e.nodes:
        parts.append(z3.Implies(sel_m[v], e.mm(v)))
        parts.append(z3.Implies(src[v], z3.And(e.r[v], z3.Not(sel_m[v]))))
        for j, (dx, dy) in enumerate(_DIRS):
            d = (v[0] + dx, v[1] + dy)
            axis, sign = (0, dx) if dx else (1, dy)
            ok = beyond[(axis, sign)][v[axis]] if e.in_box(d) else z3.BoolVal(False)
            parts.append(z3.Implies(z3.And(src[v], dirs[j]), ok))
    dst = {v: [] for v in e.nodes}
    for v in e.nodes:
        for j, (dx, dy) in enumerate(_DIRS):
            d = (v[0] + dx, v[1] + dy)
            if e.in_box(d):
                dst[d].append(z3.And(src[v], dirs[j]))
    cells2 = {v: z3.Or(z3.And(e.r[v], z3.Not(src[v])), _any(dst[v])) for v in e.nodes}
    e2 = e.sub(cells2, e.prefix + "2")
    return z3.And(parts), sel_m, e2


def observation2(e: Encoding):
    move, sel_m, e2 = one_step_towards(e)
    return z3.And(move, _any(z3.And(sel_m[v], z3.Not(e2.mm(v))) for v in e.nodes))


def observation3(e: Encoding):
    move, _, e2 = one_step_towards(e)
    return z3.And(move, _any(z3.And(e2.mm(v), z3.Not(e.mm(v))) for v in e.nodes))


# ---------------------------------------------------------------------------------------
# Section 3.1
# ---------------------------------------------------------------------------------------
def definition10(e: Encoding):
    """The nodes lying in every MED (literal MEDs) form the node set of a box in (u, w)."""
    P = e.B
    region = [(x, y) for x in range(-P, e.B + P) for y in range(-P, e.B + P)]
    inter = {v: e.define_bool(f"inter_{v[0]}_{v[1]}", e.in_every_med(v)) for v in region}
    ulo, uhi = e.extreme(inter, "u", "lo", "Iulo"), e.extreme(inter, "u", "hi", "Iuhi")
    wlo, whi = e.extreme(inter, "w", "lo", "Iwlo"), e.extreme(inter, "w", "hi", "Iwhi")
    nonempty = _any(inter.values())
    within = {v: z3.And(e.reaches("Iulo", rotated(v)[0]), e.reaches("Iuhi", rotated(v)[0]),
                        e.reaches("Iwlo", rotated(v)[1]), e.reaches("Iwhi", rotated(v)[1])) for v in region}
    full = _all(z3.Implies(within[v], inter[v]) for v in region)
    return TRUE, z3.And(nonempty, full)


def _obs4_inside(e: Encoding):
    return _all(z3.Implies(e.r[v], e.in_ir(v)) for v in e.nodes)


def _obs4_sides(e: Encoding):
    out = []
    for name in ("u_lo", "u_hi", "w_lo", "w_hi"):
        i = 0 if name[0] == "u" else 1
        out.append(_any(z3.And(e.r[v], e.ir_bound(name) == rotated(v)[i]) for v in e.nodes))
    return z3.And(out)


def observation4(e):
    return TRUE, z3.And(_obs4_inside(e), _obs4_sides(e))


def observation4a(e):
    return TRUE, _obs4_inside(e)


def observation4b(e):
    return e.n_minmax() >= 2, z3.And(_obs4_inside(e), _obs4_sides(e))


def lemma1(e):
    return TRUE, _all(z3.Implies(e.med(c), e.mm(c)) for c in e.nodes)


def lemma2(e):
    return TRUE, _all(z3.Implies(e.mm(v), e.med(v)) for v in e.nodes)


def lemma3(e):
    B = e.B
    out = []
    for a in range(B):
        out.append(at_most([e.mm((a, y)) for y in range(B)], 2))
        out.append(at_most([e.mm((x, a)) for x in range(B)], 2))
    return TRUE, z3.And(out)


def lemma4(e):
    out = []
    for i, a in enumerate(e.nodes):
        for b in e.nodes[i + 1:]:
            if (a[0] == b[0] or a[1] == b[1]) and manhattan(a, b) != 1:
                out.append(z3.Not(z3.And(e.mm(a), e.mm(b))))
    return TRUE, _all(out)


def _one_boundary(e, c, name):
    return z3.And(e.med(c), e.occupied_exactly(c, {name}))


def lemma5(e):
    hyp = _any(_one_boundary(e, c, n) for c in e.nodes for n in BOUNDARY_NAMES)
    concl = _all(z3.Implies(_one_boundary(e, c, n), _all(e.mm(w) for w in e.nearest_neighbours_to_boundary(c, n)))
                 for c in e.nodes for n in BOUNDARY_NAMES)
    return hyp, concl


def lemma5b(e):
    hyp = _any(_one_boundary(e, c, n) for c in e.nodes for n in BOUNDARY_NAMES)
    concl = _all(z3.Implies(_one_boundary(e, c, n), e.vm_neighbours_exactly(c, e.nearest_neighbours_to_boundary(c, n)))
                 for c in e.nodes for n in BOUNDARY_NAMES)
    return hyp, concl


def lemma6(e):
    def adj(c, p):
        return z3.And(e.med(c), e.occupied_exactly(c, set(p)))

    hyp = _any(adj(c, p) for c in e.nodes for p in ADJACENT_PAIRS)
    concl = _all(z3.Implies(adj(c, p), e.vm_neighbours_exactly(c, {e.nearest_neighbour_to_corner(c, p)}))
                 for c in e.nodes for p in ADJACENT_PAIRS)
    return hyp, concl


def lemma7(e):
    return TRUE, _all(z3.Implies(e.mm(v), e.degree_is(v, 0) == e.has_opposite_pair(v)) for v in e.nodes)


def lemma8(e):
    return e.conditions_any(), e.n_minmax() == 1


def lemma9(e):
    hyp = _any(z3.And(e.mm(v), e.degree_is(v, 1)) for v in e.nodes)
    concl = _all(z3.Implies(z3.And(e.mm(v), e.degree_is(v, 1)),
                            _any(z3.And(e.occupied_exactly(v, set(p)),
                                        e.vm_neighbours_exactly(v, {e.nearest_neighbour_to_corner(v, p)}))
                                 for p in ADJACENT_PAIRS))
                 for v in e.nodes)
    return hyp, concl


def lemma10(e):
    hyp = _any(z3.And(e.mm(v), e.degree_is(v, 2)) for v in e.nodes)
    concl = _all(z3.Implies(z3.And(e.mm(v), e.degree_is(v, 2)),
                            _any(z3.And(e.occupied_exactly(v, {n}),
                                        e.vm_neighbours_exactly(v, e.nearest_neighbours_to_boundary(v, n)))
                                 for n in BOUNDARY_NAMES))
                 for v in e.nodes)
    return hyp, concl


def _isolated(e, v):
    return z3.And(e.n_minmax() > 1, e.mm(v), e.degree_is(v, 0))


def _diag_in_box(e, v):
    return [w for w in diagonals(v) if e.in_box(w)]


def lemma11(e):
    hyp = _any(_isolated(e, v) for v in e.nodes)
    concl = _all(z3.Implies(_isolated(e, v), _any(z3.And(e.mm(w), e.degree_is(w, 0)) for w in _diag_in_box(e, v)))
                 for v in e.nodes)
    return hyp, concl


def lemma11b(e):
    hyp = _any(_isolated(e, v) for v in e.nodes)
    concl = _all(z3.Implies(_isolated(e, v), z3.And(
        _any(e.mm(w) for w in _diag_in_box(e, v)),
        _all(z3.Implies(e.mm(w), e.degree_is(w, 0)) for w in _diag_in_box(e, v))))
        for v in e.nodes)
    return hyp, concl


def lemma12(e):
    """A component without a cycle (a tree) is a step-graph: each of its nodes has degree <= 2
    (a tree of maximum degree 2 is a path) and the path turns there (Definition 12)."""
    return TRUE, _all(z3.Implies(z3.And(e.mm(v), z3.Not(e.component_has_cycle(v))),
                                 z3.And(e.degree_at_most(v, 2), e.turns_at(v))) for v in e.nodes)


def lemma13(e):
    """A component with a cycle is a 4-cycle: each of its nodes has degree 2 (the component is
    a cycle) and lies on a unit square of min-max nodes (then that square is the cycle)."""
    return TRUE, _all(z3.Implies(e.component_has_cycle(v), z3.And(e.degree_is(v, 2), e.square_at(v)))
                      for v in e.nodes)


def corollary1(e):
    return e.connected(), z3.Or(e.is_step_graph(), e.is_four_cycle())


def lemma14(e):
    c = e.n_components()
    return e.n_minmax() > 1, z3.Or(c == 1, c == e.n_minmax())


def lemma15(e):
    return z3.Not(e.connected()), e.is_disconnected_step_graph()


def theorem1(e):
    return TRUE, z3.Or(e.is_step_graph(), e.is_disconnected_step_graph(), e.is_four_cycle())


# ---------------------------------------------------------------------------------------
# Section 3.2
# ---------------------------------------------------------------------------------------
def _axis_free(e, phi):
    """No robot and no min-max node on the axis of the reflection phi."""
    return _all(z3.And(z3.Not(e.r[v]), z3.Not(e.mm(v))) for v in e.nodes if phi(v) == v)


def lemma16(e):
    hyp = _any(z3.And(e.single_reflection(phi), _axis_free(e, phi)) for phi, _ in _reflections(e))
    return hyp, e.partitive()


def lemma16b(e):
    hyp = _any(z3.And(a, _axis_free(e, phi)) for phi, a in _reflections(e))
    return hyp, e.partitive()


def lemma17(e):
    opts = []
    for phi, a in e.auts_where(lambda p: p.kind == "rotation"):
        if phi.center_kind == "node":
            c = (int(phi.center[0]), int(phi.center[1]))
            opts.append(z3.And(a, z3.Not(z3.Or(e.robot(c), e.mm(c)))))
        else:
            opts.append(a)
    return _any(opts), e.partitive()


def _partitive(hyp_fn: Callable) -> Callable:
    def enc(e):
        return hyp_fn(e), e.partitive()

    return enc


def _even(e):
    return e.n_minmax() % 2 == 0


def _step(e):
    return e.gm_class("step")


ENC_L18 = _partitive(lambda e: z3.And(e.has_hv_reflection(), e.gm_class("four-cycle")))
ENC_L19 = _partitive(lambda e: z3.And(e.has_rotation(), e.gm_class("four-cycle")))
ENC_C2 = _partitive(lambda e: e.corollary2_applies())
ENC_C21 = _partitive(lambda e: z3.And(e.gm_class("four-cycle"), e.has_hv_reflection()))
ENC_C22 = _partitive(lambda e: z3.And(e.gm_class("four-cycle"), e.has_node_rotation()))
ENC_L20 = _partitive(lambda e: z3.And(e.has_hv_reflection(), e.gm_class("disconnected-step")))
ENC_L21 = _partitive(lambda e: z3.And(e.has_rotation(), e.gm_class("disconnected-step"), _even(e)))
ENC_C3 = _partitive(lambda e: e.corollary3_applies())
ENC_C31 = _partitive(lambda e: z3.And(e.gm_class("disconnected-step"), e.has_hv_reflection()))
ENC_C32 = _partitive(lambda e: z3.And(e.gm_class("disconnected-step"), _even(e), e.has_node_rotation()))
ENC_L22 = _partitive(lambda e: z3.And(_step(e), e.n_minmax() > 2, e.has_hv_reflection()))
ENC_L23 = _partitive(lambda e: z3.And(_step(e), e.diagonal_reflection_with("crosses")))
ENC_L23B = _partitive(lambda e: z3.And(_step(e), e.diagonal_reflection_with("parallel")))
ENC_L23C = _partitive(lambda e: z3.And(_step(e), e.diagonal_reflection_with("contains")))
ENC_L24 = _partitive(lambda e: z3.And(_step(e), e.has_rotation()))
ENC_C4 = _partitive(lambda e: e.corollary4_applies("crosses"))
ENC_C4B = _partitive(lambda e: e.corollary4_applies("parallel"))
ENC_C43 = _partitive(lambda e: z3.And(_step(e), e.has_node_rotation()))


# ---------------------------------------------------------------------------------------
# Section 4 remarks
# ---------------------------------------------------------------------------------------
def _central(e, c):
    """c is the central node of a disconnected step-graph with an odd number of nodes.

    In a disconnected step-graph no two nodes share a column and consecutive nodes of its
    diagonal path differ by 1 in x, so the path is monotone in x (path_order): the central
    node has as many min-max nodes to its left as to its right."""
    left = count(e.mm(v) for v in e.nodes if v[0] < c[0])
    right = count(e.mm(v) for v in e.nodes if v[0] > c[0])
    return z3.And(e.mm(c), left == right)


def remark_i4_shape(e):
    hyp = z3.And(e.n_minmax() >= 2, e.has_rotation(), z3.Not(e.partitive()))
    rot = []
    for phi, a in e.auts_where(lambda p: p.kind == "rotation"):
        if phi.center_kind == "node":
            c = (int(phi.center[0]), int(phi.center[1]))
            ok = _central(e, c) if e.in_box(c) else z3.BoolVal(False)
        else:
            ok = z3.BoolVal(False)
        rot.append(z3.Implies(a, ok))
    concl = z3.And(e.gm_class("disconnected-step"), e.n_minmax() % 2 == 1, _all(rot))
    return hyp, concl


def remark_rotation_weber(e):
    hyp = e.has_node_rotation()
    opts = []
    for phi, a in e.auts_where(lambda p: p.kind == "rotation" and p.center_kind == "node"):
        c = (int(phi.center[0]), int(phi.center[1]))
        opts.append(z3.And(a, e.unique_weber_node(c) if e.in_box(c) else z3.BoolVal(False)))
    return hyp, _any(opts)


def remark_i3_fourcycle(e):
    diag = _reflections(e, ("diagonal", "anti-diagonal"))
    hyp = z3.And(_any(e.single_reflection(phi) for phi, _ in diag), e.gm_class("four-cycle"))
    concl = _any(z3.And(e.single_reflection(phi),
                        exactly([e.mm(v) for v in e.nodes if phi(v) == v], 2))
                 for phi, _ in diag)
    return hyp, concl


def _all_four(e):
    return _any(z3.And(e.mm(v), e.condition_c1(v)) for v in e.nodes)


def remark_i1_hv(e):
    hv = _reflections(e, ("vertical", "horizontal"))
    hyp = z3.And(e.n_minmax() == 1, _any(e.single_reflection(phi) for phi, _ in hv))
    return hyp, _all_four(e)


def remark_i1_rot(e):
    return z3.And(e.n_minmax() == 1, e.has_rotation()), _all_four(e)


# ---------------------------------------------------------------------------------------
# Entries that depend on R only through its rotated extremes
# ---------------------------------------------------------------------------------------
EXTENTS_ONLY = frozenset({
    "observation 1", "definition 10", "lemma 1", "lemma 2", "lemma 3", "lemma 4", "lemma 11", "lemma 11/b",
    "lemma 12", "lemma 13", "corollary 1", "lemma 14", "lemma 15", "theorem 1",
})
"""Entries whose hypothesis and conclusion (or witness) are functions of the four rotated
extremes of the robots, umin/umax of u = x + y and wmin/wmax of w = x - y: they speak only of
eccentricities, enclosing diamonds, V_M and G_M, and the eccentricity of a node v is
max(u_v - umin, umax - u_v, w_v - wmin, wmax - w_v) (Manhattan distance is the larger of the
differences in u and w).  tests/test_smt_claims.py checks the tag on sample configurations."""


SYMMETRY_BREAKING = frozenset({"observation 5", "observation 6"})
"""Entries whose search keeps only the lexicographically largest of the 8 images of a
configuration (:meth:`verifier.claims.smt.rotated.FastEncoding.lex_leader`; the rotated encoding only)."""


def robots_needed(claim_id: str, lo: int, hi: int) -> int | None:
    """The largest number of robots worth searching for an entry of :data:`EXTENTS_ONLY`
    (None for the others).

    A configuration R with n robots, lo <= n <= hi, has a subset R' with the same extremes and
    at most 4 robots (one attaining each extreme); adding back robots of R (they lie within the
    extremes) gives subsets with every count from |R'| to n, all with the same extremes.  So
    some subset with the same extremes has between lo and max(lo, 4) robots: searching lo ..
    min(hi, max(lo, 4)) robots meets every case of lo .. hi.  It is still inside the box."""
    if claim_id in EXTENTS_ONLY:
        return max(lo, 4)
    return None


ENCODERS: dict[str, Callable] = {
    "observation 5": observation5,
    "observation 6": observation6,
    "observation 1": observation1,
    "observation 2": observation2,
    "observation 3": observation3,
    "definition 10": definition10,
    "observation 4": observation4,
    "observation 4/a": observation4a,
    "observation 4/b": observation4b,
    "lemma 1": lemma1,
    "lemma 2": lemma2,
    "lemma 3": lemma3,
    "lemma 4": lemma4,
    "lemma 5": lemma5,
    "lemma 5/b": lemma5b,
    "lemma 6": lemma6,
    "lemma 7": lemma7,
    "lemma 8": lemma8,
    "lemma 9": lemma9,
    "lemma 10": lemma10,
    "lemma 11": lemma11,
    "lemma 11/b": lemma11b,
    "lemma 12": lemma12,
    "lemma 13": lemma13,
    "corollary 1": corollary1,
    "lemma 14": lemma14,
    "lemma 15": lemma15,
    "theorem 1": theorem1,
    "lemma 16": lemma16,
    "lemma 16/b": lemma16b,
    "lemma 17": lemma17,
    "lemma 18": ENC_L18,
    "lemma 19": ENC_L19,
    "corollary 2": ENC_C2,
    "corollary 2.1": ENC_C21,
    "corollary 2.2": ENC_C22,
    "lemma 20": ENC_L20,
    "lemma 21": ENC_L21,
    "corollary 3": ENC_C3,
    "corollary 3.1": ENC_C31,
    "corollary 3.2": ENC_C32,
    "lemma 22": ENC_L22,
    "lemma 23": ENC_L23,
    "lemma 23/b": ENC_L23B,
    "lemma 23/c": ENC_L23C,
    "lemma 24": ENC_L24,
    "corollary 4": ENC_C4,
    "corollary 4/b": ENC_C4B,
    "corollary 4.1": ENC_L22,
    "corollary 4.2": ENC_L23,
    "corollary 4.3": ENC_C43,
    "remark i4-shape": remark_i4_shape,
    "remark rotation-weber": remark_rotation_weber,
    "remark i3-fourcycle": remark_i3_fourcycle,
    "remark i1-hv-boundaries": remark_i1_hv,
    "remark i1-rotation-boundaries": remark_i1_rot,
}

# The claims about impossibility certificates and U (issue 11) live in their own module.
from .certificates import CERTIFICATE_ENCODERS  # noqa: E402

ENCODERS.update(CERTIFICATE_ENCODERS)
