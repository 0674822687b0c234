"""The paper's claims about configurations (Sections 2-4), each with its formal reading.

Every entry is a :class:`verifier.claims.registry.Claim`.  The predicates below are written with
the plain definitions of :mod:`verifier.paper.definitions` / :mod:`verifier.paper.symmetry`; they are the
reference against which every checker (enumeration, SMT) is judged, and every counterexample
is re-checked with them before it is reported.

Conventions of the readings
---------------------------
* A configuration is a set of robot positions on distinct nodes (the paper's initial
  configurations); lambda is then 0/1 only.
* "M in MED(R)" ranges over the minimal enclosing diamonds, computed literally
  (:func:`minimal_enclosing_diamonds`), and V_M over the min-max nodes by the definition
  (:func:`minmax_nodes_bruteforce`) -- so that the claims that relate the two (Lemmas 1, 2)
  compare two independent computations.
* "ungatherable" / "must be partitive" (Lemmas 16-24, Corollaries 2-4) is read as "admits a
  partitive automorphism" (Definition 14): that is what every proof in Section 3.2 shows,
  and Theorem 2 turns it into impossibility.  Ungatherability for another reason cannot be
  decided on one configuration, so a counterexample here says: the paper's argument does
  not apply, not that the configuration is gatherable.
* the ``/c`` readings of Lemmas 16 and 17 read "ungatherable" as "admits a min-max
  certificate" instead (:mod:`verifier.paper.impossibility`: a non-identity automorphism that
  fixes no robot and no min-max node; it rules out gathering on a min-max node, the argument is
  in ``specs/impossibility.md``); ``remark u-complete`` asks whether U contains every
  configuration with a certificate of either kind.
* "single line of symmetry" (Lemma 16, Observation 6, I3) means |Aut(C)| = 2 with the
  non-trivial automorphism a reflection; the /b readings allow other symmetries too.
"""

from __future__ import annotations

from dataclasses import replace

from verifier.paper.configuration import Configuration
from verifier.paper.classes import (
    algorithm_class,
    corollary2_applies,
    corollary3_applies,
    corollary4_applies,
    diagonal_axis_relation,
    reflections,
    rotations,
)
from verifier.paper.definitions import (
    ADJACENT_PAIRS,
    BOUNDARY_NAMES,
    OPPOSITE,
    Diamond,
    conditions,
    gm_class,
    graph_kind,
    induced_grid_subgraph,
    intersection_of_meds_nodes,
    intersection_rectangle,
    is_disconnected_step_graph,
    is_four_cycle,
    is_step_graph,
    minimal_enclosing_diamonds,
    minmax_nodes_bruteforce,
    occupied_boundaries,
    radius,
    weber_nodes,
)
from verifier.paper.grid import Node, diagonals, manhattan, neighbours, rotated
from verifier.claims.registry import Claim
from verifier.paper.symmetry import admits_partitive_automorphism, automorphisms, key_frames, view
from verifier.paper.impossibility import admits_certificate, admits_minmax_certificate
from verifier.paper.classes import in_U_literal

import networkx as nx

# ---------------------------------------------------------------------------------------
# small helpers over one configuration
# ---------------------------------------------------------------------------------------
_QUAD = {"UR": (1, 1), "UL": (-1, 1), "DL": (-1, -1), "DR": (1, -1)}
_CORNER_OF_PAIR = {
    frozenset(("UL", "UR")): (0, 1),
    frozenset(("UR", "DR")): (1, 0),
    frozenset(("DL", "DR")): (0, -1),
    frozenset(("DL", "UL")): (-1, 0),
}


def VM(R: Configuration) -> set[Node]:
    return set(minmax_nodes_bruteforce(R))


def GM(R: Configuration) -> nx.Graph:
    return induced_grid_subgraph(VM(R))


def meds(R: Configuration) -> list[Diamond]:
    return minimal_enclosing_diamonds(R)


def med_at(R: Configuration, v: Node) -> Diamond:
    return Diamond(v, radius(R))


def nearest_neighbours_to_boundary(c: Node, name: str) -> set[Node]:
    """The two neighbours of c nearest to boundary B_name (they point into its quadrant)."""
    sx, sy = _QUAD[name]
    return {(c[0] + sx, c[1]), (c[0], c[1] + sy)}


def nearest_neighbour_to_corner(c: Node, pair) -> Node:
    dx, dy = _CORNER_OF_PAIR[frozenset(pair)]
    return (c[0] + dx, c[1] + dy)


def vm_neighbours(R: Configuration, v: Node) -> set[Node]:
    vm = VM(R)
    return {w for w in neighbours(v) if w in vm}


def the_single_reflection(R: Configuration):
    """The reflection if Aut(C) = {id, reflection}, else None."""
    auts = automorphisms(R)
    if len(auts) == 1 and auts[0].kind == "reflection":
        return auts[0]
    return None


def on_axis(phi, v: Node) -> bool:
    return phi(v) == v


def partitive(R: Configuration) -> bool:
    return admits_partitive_automorphism(R)


def has_hv_reflection(R: Configuration) -> bool:
    return any(a.axis in ("vertical", "horizontal") for a in reflections(R))


def has_node_rotation(R: Configuration) -> bool:
    return any(a.center_kind == "node" for a in rotations(R))


# ---------------------------------------------------------------------------------------
# Section 2
# ---------------------------------------------------------------------------------------
def _obs6_conclusion(R):
    phi = the_single_reflection(R)
    from verifier.paper.definitions import mer

    rect = mer(R)
    axis_nodes = [v for v in rect.nodes() if on_axis(phi, v)]
    views = [view(R, v)[0] for v in axis_nodes]
    return len(set(views)) == len(views)


# ---------------------------------------------------------------------------------------
# Section 3: observations with witnesses
# ---------------------------------------------------------------------------------------
def _steps_towards(R: Configuration, m: Node):
    """Every (robot, destination) where a robot not on m takes one step that shortens its
    distance to m ("moves towards m")."""
    for r in R.nodes:
        if r == m:
            continue
        for d in neighbours(r):
            if manhattan(d, m) < manhattan(r, m):
                yield r, d


def _obs2_witness(R: Configuration):
    for m in sorted(VM(R)):
        for r, d in _steps_towards(R, m):
            R2 = R.move(r, d)
            if m not in VM(R2):
                return {"minmax_node": list(m), "robot": list(r), "to": list(d),
                        "after": [list(v) for v in R2.robots()],
                        "minmax_after": [list(v) for v in sorted(VM(R2))]}
    return None


def _obs3_witness(R: Configuration):
    before = VM(R)
    for m in sorted(before):
        for r, d in _steps_towards(R, m):
            R2 = R.move(r, d)
            new = VM(R2) - before
            if new:
                return {"minmax_node": list(m), "robot": list(r), "to": list(d),
                        "after": [list(v) for v in R2.robots()],
                        "new_minmax": [list(v) for v in sorted(new)]}
    return None


# ---------------------------------------------------------------------------------------
# Section 3.1: characterisation
# ---------------------------------------------------------------------------------------
def _def10_conclusion(R):
    nodes = intersection_of_meds_nodes(R)
    if not nodes:
        return False
    us = [rotated(v)[0] for v in nodes]
    ws = [rotated(v)[1] for v in nodes]
    from verifier.paper.definitions import RotatedBox

    box = RotatedBox(min(us), max(us), min(ws), max(ws))
    return set(box.nodes()) == nodes


def _obs4_inside(R):
    ir = intersection_rectangle(R)
    return all(ir.contains(v) for v in R.nodes)


def _obs4_sides(R):
    ir = intersection_rectangle(R)
    for name in ("u_lo", "u_hi", "w_lo", "w_hi"):
        idx = 0 if name[0] == "u" else 1
        if not any(rotated(v)[idx] == getattr(ir, name) for v in R.nodes):
            return False
    return True


def _lemma1(R):
    vm = VM(R)
    return all(M.center in vm for M in meds(R))


def _lemma2(R):
    centers = {M.center for M in meds(R)}
    return VM(R) <= centers


def _lines_with_more_than_two(R):
    vm = VM(R)
    from collections import Counter

    hs = Counter(v[1] for v in vm)
    vs = Counter(v[0] for v in vm)
    return max(list(hs.values()) + list(vs.values()) + [0]) > 2


def _lemma4(R):
    vm = sorted(VM(R))
    for i, a in enumerate(vm):
        for b in vm[i + 1:]:
            if (a[0] == b[0] or a[1] == b[1]) and manhattan(a, b) != 1:
                return False
    return True


def _meds_with_one_boundary(R):
    return [M for M in meds(R) if len(occupied_boundaries(R, M)) == 1]


def _lemma5(R):
    vm = VM(R)
    for M in _meds_with_one_boundary(R):
        (B,) = occupied_boundaries(R, M)
        if not nearest_neighbours_to_boundary(M.center, B) <= vm:
            return False
    return True


def _lemma5b(R):
    vm = VM(R)
    for M in _meds_with_one_boundary(R):
        (B,) = occupied_boundaries(R, M)
        if {w for w in neighbours(M.center) if w in vm} != nearest_neighbours_to_boundary(M.center, B):
            return False
    return True


def _meds_with_adjacent_pair(R):
    out = []
    for M in meds(R):
        occ = occupied_boundaries(R, M)
        if len(occ) == 2 and frozenset(occ) in {frozenset(p) for p in ADJACENT_PAIRS}:
            out.append((M, tuple(sorted(occ))))
    return out


def _lemma6(R):
    vm = VM(R)
    for M, pair in _meds_with_adjacent_pair(R):
        if {w for w in neighbours(M.center) if w in vm} != {nearest_neighbour_to_corner(M.center, pair)}:
            return False
    return True


def _has_opposite_pair(R, M):
    occ = occupied_boundaries(R, M)
    return any(b in occ and OPPOSITE[b] in occ for b in occ)


def _lemma7(R):
    for v in VM(R):
        no_nb = not vm_neighbours(R, v)
        if no_nb != _has_opposite_pair(R, med_at(R, v)):
            return False
    return True


def _lemma8_hyp(R):
    c = conditions(R)
    return c["C1"] or c["C2"] or c["C3"]


def _lemma9_hyp(R):
    return any(len(vm_neighbours(R, v)) == 1 for v in VM(R))


def _lemma9(R):
    for v in VM(R):
        nb = vm_neighbours(R, v)
        if len(nb) != 1:
            continue
        occ = occupied_boundaries(R, med_at(R, v))
        if len(occ) != 2 or frozenset(occ) not in {frozenset(p) for p in ADJACENT_PAIRS}:
            return False
        if nb != {nearest_neighbour_to_corner(v, tuple(occ))}:
            return False
    return True


def _lemma10_hyp(R):
    return any(len(vm_neighbours(R, v)) == 2 for v in VM(R))


def _lemma10(R):
    for v in VM(R):
        nb = vm_neighbours(R, v)
        if len(nb) != 2:
            continue
        occ = occupied_boundaries(R, med_at(R, v))
        if len(occ) != 1:
            return False
        (B,) = occ
        if nb != nearest_neighbours_to_boundary(v, B):
            return False
    return True


def _isolated_vm(R):
    vm = VM(R)
    if len(vm) <= 1:
        return []
    return [v for v in vm if not vm_neighbours(R, v)]


def _lemma11(R):
    vm = VM(R)
    for v in _isolated_vm(R):
        cands = [w for w in diagonals(v) if w in vm]
        if not any(not vm_neighbours(R, w) for w in cands):
            return False
    return True


def _lemma11b(R):
    vm = VM(R)
    for v in _isolated_vm(R):
        cands = [w for w in diagonals(v) if w in vm]
        if not cands or any(vm_neighbours(R, w) for w in cands):
            return False
    return True


def _components(R):
    G = GM(R)
    return [G.subgraph(c).copy() for c in nx.connected_components(G)]


def _lemma12(R):
    return all(is_step_graph(C) for C in _components(R) if nx.is_tree(C))


def _lemma13(R):
    return all(is_four_cycle(C) for C in _components(R) if not nx.is_forest(C))


def _cor1(R):
    G = GM(R)
    return is_step_graph(G) or is_four_cycle(G)


def _lemma14(R):
    G = GM(R)
    c = nx.number_connected_components(G)
    return c == 1 or c == G.number_of_nodes()


def _thm1(R):
    G = GM(R)
    return is_step_graph(G) or is_disconnected_step_graph(G) or is_four_cycle(G)


# ---------------------------------------------------------------------------------------
# Section 3.2: impossibility
# ---------------------------------------------------------------------------------------
def _lemma16_hyp(R):
    phi = the_single_reflection(R)
    if phi is None:
        return False
    pts = set(R.nodes) | VM(R)
    return not any(on_axis(phi, v) for v in pts)


def _lemma16b_hyp(R):
    pts = set(R.nodes) | VM(R)
    return any(not any(on_axis(a, v) for v in pts) for a in reflections(R))


def _lemma17_hyp(R):
    pts = set(R.nodes) | VM(R)
    for a in rotations(R):
        cx, cy = a.center
        if not (cx.denominator == 1 and cy.denominator == 1 and (int(cx), int(cy)) in pts):
            return True
    return False


def _kind(R):
    return gm_class(R)


def _is_step_2plus(R):
    return _kind(R) == "step"


def _lemma23_hyp(reading):
    def hyp(R):
        if not _is_step_2plus(R):
            return False
        return any(reading in diagonal_axis_relation(R, a) for a in reflections(R))

    return hyp


# ---------------------------------------------------------------------------------------
# Section 4 remarks about configurations
# ---------------------------------------------------------------------------------------
def _i4_hyp(R):
    return len(VM(R)) >= 2 and bool(rotations(R)) and not partitive(R)


def _i4_shape(R):
    vm = VM(R)
    if _kind(R) != "disconnected-step" or len(vm) % 2 == 0:
        return False
    from verifier.paper.definitions import central_nodes

    (c,) = central_nodes(GM(R))
    return all(a.center_kind == "node" and (int(a.center[0]), int(a.center[1])) == c for a in rotations(R))


def _node_rotation_center(R):
    for a in rotations(R):
        if a.center_kind == "node":
            return (int(a.center[0]), int(a.center[1]))
    return None


def _i3_fourcycle_hyp(R):
    phi = the_single_reflection(R)
    return phi is not None and phi.axis in ("diagonal", "anti-diagonal") and _kind(R) == "four-cycle"


def _i3_fourcycle(R):
    phi = the_single_reflection(R)
    return sum(1 for v in VM(R) if on_axis(phi, v)) == 2


def _i1_hv_hyp(R):
    return len(VM(R)) == 1 and the_single_reflection(R) is not None and the_single_reflection(R).axis in (
        "vertical",
        "horizontal",
    )


def _all_four_boundaries(R):
    (m,) = VM(R)
    return occupied_boundaries(R, med_at(R, m)) == set(BOUNDARY_NAMES)


def _i1_rot_hyp(R):
    return len(VM(R)) == 1 and bool(rotations(R))


# ---------------------------------------------------------------------------------------
# Which part of a conclusion fails (Claim.fails): called on a confirmed counterexample,
# computed with the same plain definitions as the conclusion itself
# ---------------------------------------------------------------------------------------
def _part(part: str, text: str, **data) -> dict:
    return {"part": part, "text": text, **data}


def _pts(vs) -> list:
    return [list(v) for v in sorted(vs)]


_IR_SIDES = {"u_lo": ("x + y", "down-left"), "u_hi": ("x + y", "up-right"),
             "w_lo": ("x - y", "up-left"), "w_hi": ("x - y", "down-right")}


def _obs4_parts(inside: bool, sides: bool):
    """Observation 4: robots outside IR, and the sides of IR holding no robot."""

    def fails(R):
        ir = intersection_rectangle(R)
        parts = []
        if inside:
            out = [v for v in R.nodes if not ir.contains(v)]
            if out:
                parts.append(_part("every robot is on or inside IR", f"robots outside IR: {sorted(out)}",
                                   robots_outside_ir=_pts(out)))
        if sides:
            empty = []
            for name, (expr, faces) in _IR_SIDES.items():
                idx = 0 if name[0] == "u" else 1
                if not any(rotated(v)[idx] == getattr(ir, name) for v in R.nodes):
                    empty.append({"side": name, "line": f"{expr} = {getattr(ir, name)}", "faces": faces})
            if empty:
                parts.append(_part(
                    "each side of IR holds a robot",
                    "no robot on the side(s) " + ", ".join(f"{e['side']} ({e['line']}, facing {e['faces']})" for e in empty)
                    + f" of IR = [{ir.u_lo}, {ir.u_hi}] x [{ir.w_lo}, {ir.w_hi}] in (u, w) = (x + y, x - y)",
                    empty_sides=empty, ir={"u": [ir.u_lo, ir.u_hi], "w": [ir.w_lo, ir.w_hi]}))
        return parts

    return fails


def _partitive_fails(R):
    """'C admits a partitive automorphism': every automorphism fixes a grid node (named)."""
    auts = automorphisms(R)
    if not auts:
        return [_part("C admits a partitive automorphism", "C has no automorphism but the identity", automorphisms=[])]
    data = [{"automorphism": a.sentence(), "fixed_node": list(a.fixed_node(R))} for a in auts]
    return [_part("C admits a partitive automorphism (Definition 14)",
                  "no automorphism is partitive: " + "; ".join(f"the {d['automorphism']} fixes the node "
                                                               f"{tuple(d['fixed_node'])}" for d in data),
                  automorphisms=data)]


def _obs5_fails(R):
    fr = key_frames(R)
    corners = sorted({f.corner() for f in fr})
    return [_part("exactly one frame attains the largest string",
                  f"{len(fr)} frames attain it, from the corner(s) {corners}", key_frames=len(fr), key_corners=_pts(corners))]


def _obs6_fails(R):
    from verifier.paper.definitions import mer

    phi = the_single_reflection(R)
    by_view: dict = {}
    for v in mer(R).nodes():
        if on_axis(phi, v):
            by_view.setdefault(view(R, v)[0], []).append(v)
    same = [sorted(vs) for vs in by_view.values() if len(vs) > 1]
    return [_part("the nodes of l have pairwise different views",
                  f"nodes of l with the same view: {same}", same_view=[_pts(vs) for vs in same])]


def _def10_fails(R):
    nodes = intersection_of_meds_nodes(R)
    if not nodes:
        return [_part("the nodes in every MED form a box", "no node lies in every MED")]
    from verifier.paper.definitions import RotatedBox

    box = RotatedBox(min(rotated(v)[0] for v in nodes), max(rotated(v)[0] for v in nodes),
                     min(rotated(v)[1] for v in nodes), max(rotated(v)[1] for v in nodes))
    missing = sorted(set(box.nodes()) - nodes)
    return [_part("the nodes in every MED form a box in (u, w)",
                  f"the smallest box around them also holds {missing}, which are not in every MED", missing=_pts(missing))]


def _lemma1_fails(R):
    bad = sorted({M.center for M in meds(R)} - VM(R))
    return [_part("every MED centre is a min-max node", f"MED centres that are not min-max nodes: {bad}", centres=_pts(bad))]


def _lemma2_fails(R):
    bad = sorted(VM(R) - {M.center for M in meds(R)})
    return [_part("every min-max node is a MED centre", f"min-max nodes that centre no MED: {bad}", nodes=_pts(bad))]


def _lemma3_fails(R):
    from collections import Counter

    vm = VM(R)
    lines = [f"y = {y}" for y, c in Counter(v[1] for v in vm).items() if c > 2]
    lines += [f"x = {x}" for x, c in Counter(v[0] for v in vm).items() if c > 2]
    return [_part("no grid line holds more than two min-max nodes", f"grid lines with three or more: {sorted(lines)}",
                  lines=sorted(lines))]


def _lemma4_fails(R):
    vm = sorted(VM(R))
    pairs = [[list(a), list(b)] for i, a in enumerate(vm) for b in vm[i + 1:]
             if (a[0] == b[0] or a[1] == b[1]) and manhattan(a, b) != 1]
    return [_part("two min-max nodes on a grid line are neighbours",
                  f"min-max nodes on a common grid line but not neighbours: {pairs}", pairs=pairs)]


def _lemma7_fails(R):
    bad = []
    for v in sorted(VM(R)):
        no_nb = not vm_neighbours(R, v)
        if no_nb != _has_opposite_pair(R, med_at(R, v)):
            occ = sorted(occupied_boundaries(R, med_at(R, v)))
            bad.append({"node": list(v), "min-max neighbours": _pts(vm_neighbours(R, v)), "occupied_boundaries": occ})
    return [_part("no min-max neighbour iff two opposite boundaries hold robots",
                  "; ".join(f"{tuple(b['node'])}: min-max neighbours {b['min-max neighbours']}, occupied boundaries "
                            f"{b['occupied_boundaries']}" for b in bad), nodes=bad)]


def _graph_fails(R):
    G = GM(R)
    kinds = [graph_kind(G.subgraph(c).copy()) for c in nx.connected_components(G)]
    return [_part("the shape of G_M", f"G_M has {len(kinds)} component(s) of kind {sorted(set(kinds))} "
                  f"({G.number_of_nodes()} nodes, {G.number_of_edges()} edges)", components=sorted(kinds))]


def _weber_fails(R):
    c = _node_rotation_center(R)
    w = weber_nodes(R)
    return [_part("the centre of rotation is the only Weber node",
                  f"the Weber nodes are {w}, not only the centre {c}", weber_nodes=_pts(w), centre=list(c))]


def _boundaries_fails(R):
    (m,) = VM(R)
    occ = occupied_boundaries(R, med_at(R, m))
    empty = [b for b in BOUNDARY_NAMES if b not in occ]
    return [_part("all four boundaries of the MED hold robots",
                  f"the MED centred at {m} (k = {radius(R)}) has no robot on its boundaries {', '.join(empty)}",
                  empty_boundaries=empty, centre=list(m))]


def _i4_shape_fails(R):
    from verifier.paper.definitions import central_nodes

    vm = VM(R)
    kind = _kind(R)
    parts = []
    if kind != "disconnected-step":
        parts.append(_part("G_M is a disconnected step-graph", f"G_M is {kind}", gm=kind))
    if len(vm) % 2 == 0:
        parts.append(_part("|V_M| is odd", f"|V_M| = {len(vm)}", num_minmax=len(vm)))
    if kind == "disconnected-step" and len(vm) % 2:
        (c,) = central_nodes(GM(R))
        off = [a.sentence() for a in rotations(R)
               if not (a.center_kind == "node" and (int(a.center[0]), int(a.center[1])) == c)]
        parts.append(_part("every rotation is centred at the central min-max node",
                           f"centred elsewhere than {c}: {off}", central=list(c), rotations=off))
    return parts


def _i3_fourcycle_fails(R):
    phi = the_single_reflection(R)
    on = sorted(v for v in VM(R) if on_axis(phi, v))
    return [_part("exactly two min-max nodes on l", f"{len(on)} min-max node(s) on l: {on}", on_axis=_pts(on))]


# ---------------------------------------------------------------------------------------
# The registry
# ---------------------------------------------------------------------------------------
_PARTITIVE_NOTE = (
    "'ungatherable' / 'must be partitive' is read as: admits a partitive automorphism "
    "(Definition 14), which is what the proof shows and Theorem 2 needs."
)

_MINMAX_NOTE = (
    "'ungatherable' is read as in issue 11: gathering on a min-max node of C(0) is impossible because "
    "C(0) has a min-max certificate, a non-identity automorphism fixing no robot and no min-max node "
    "(the argument, for ASYNC, SSYNC and FSYNC: specs/impossibility.md; "
    "verifier.paper.impossibility.minmax_certificates)."
)

_ENTRIES = [
    # -- Section 2 -------------------------------------------------------------------------
    Claim(
        id="observation 5",
        section="2",
        statement="An asymmetric configuration has a unique key corner (a unique largest string), so robots agree on axes.",
        reading="asymmetric(R) => exactly one (corner, string direction) frame attains the largest string",
        hypothesis=lambda R: not automorphisms(R),
        conclusion=lambda R: len(key_frames(R)) == 1,
        notes=(
            "Read through the claim of Section 2 (Configuration View) that an asymmetric "
            "configuration has a unique largest string; Observation 5 cites an outside result.",
            "Frames: for a non-square MER only directions parallel to the shorter side; for a "
            "square both directions at every corner.",
        ),
    ),
    Claim(
        id="observation 6",
        section="4",
        statement="With a single line of symmetry l, the nodes on l can be ordered uniquely.",
        reading="Aut(C) = {id, reflection in l} => the nodes of l inside the MER have pairwise different views",
        hypothesis=lambda R: the_single_reflection(R) is not None,
        conclusion=_obs6_conclusion,
        notes=("Views are defined for nodes of the MER (they index the key string).",),
    ),
    # -- Section 3 -------------------------------------------------------------------------
    Claim(
        id="observation 1",
        section="3",
        statement="A configuration can have more than one min-max node.",
        reading="exists R with |V_M(R)| >= 2",
        kind="existential",
        witness=lambda R: {"minmax_nodes": [list(v) for v in sorted(VM(R))]} if len(VM(R)) >= 2 else None,
    ),
    Claim(
        id="observation 2",
        section="3",
        statement="After a robot moves towards a min-max node m, m may no longer be a min-max node.",
        reading="exists R, m in V_M(R), a robot r and a step of r that shortens d(r, m), with m not in V_M(R')",
        kind="existential",
        witness=_obs2_witness,
        notes=("'moves towards m' is one step along a shortest path to m (the paper's Figure 3 moves two robots; one suffices here).",),
    ),
    Claim(
        id="observation 3",
        section="3",
        statement="After a robot moves towards a min-max node, new min-max nodes may appear.",
        reading="exists R, m in V_M(R) and a step of a robot towards m with V_M(R') not a subset of V_M(R)",
        kind="existential",
        witness=_obs3_witness,
    ),
    Claim(
        id="definition 10",
        section="3.1",
        statement="The intersection of all minimal enclosing diamonds is a rectangle.",
        reading="the nodes lying in every MED (computed literally) are exactly the nodes of an axis-parallel box in rotated coordinates (u, w) = (x+y, x-y)",
        hypothesis=lambda R: True,
        conclusion=_def10_conclusion,
        notes=("As a region the intersection of squares is trivially a rectangle; the node-set reading is the one that can fail.",),
    ),
    Claim(
        id="observation 4",
        section="3.1",
        statement="Every robot is on or inside IR(R), and each side of IR(R) holds a robot.",
        reading="all robots in the closed IR, and each of the four sides of IR holds a robot",
        hypothesis=lambda R: True,
        conclusion=lambda R: _obs4_inside(R) and _obs4_sides(R),
        alternatives=("observation 4/a", "observation 4/b"),
        notes=("IR is the intersection of the MEDs as a closed region; a side is the set of its points with u or w at the bound.",),
    ),
    Claim(
        id="observation 4/a",
        section="3.1",
        statement="Every robot is on or inside IR(R) (first half of Observation 4).",
        reading="all robots in the closed IR",
        hypothesis=lambda R: True,
        conclusion=_obs4_inside,
        alternatives=("observation 4",),
    ),
    Claim(
        id="observation 4/b",
        section="3.1",
        statement="Observation 4 where the paper uses it (Lemmas 18, 20, 22): with two or more min-max nodes.",
        reading="|V_M| >= 2 => all robots in the closed IR and each side of IR holds a robot",
        hypothesis=lambda R: len(VM(R)) >= 2,
        conclusion=lambda R: _obs4_inside(R) and _obs4_sides(R),
        alternatives=("observation 4", "observation 4/a"),
    ),
    Claim(
        id="lemma 1",
        section="3.1",
        statement="The centre of every minimal enclosing diamond is a min-max node.",
        reading="for every M in MED(R) (literal): C(M) in V_M(R) (by the definition)",
        hypothesis=lambda R: True,
        conclusion=_lemma1,
    ),
    Claim(
        id="lemma 2",
        section="3.1",
        statement="Every min-max node is the centre of some minimal enclosing diamond.",
        reading="for every v in V_M(R): some M in MED(R) has C(M) = v",
        hypothesis=lambda R: True,
        conclusion=_lemma2,
    ),
    Claim(
        id="lemma 3",
        section="3.1",
        statement="No horizontal or vertical grid line holds more than two min-max nodes.",
        reading="for every grid line L: |L intersect V_M(R)| <= 2",
        hypothesis=lambda R: True,
        conclusion=lambda R: not _lines_with_more_than_two(R),
    ),
    Claim(
        id="lemma 4",
        section="3.1",
        statement="Two min-max nodes on a common grid line are neighbours.",
        reading="for all distinct v, v' in V_M sharing a row or column: d(v, v') = 1",
        hypothesis=lambda R: True,
        conclusion=_lemma4,
    ),
    Claim(
        id="lemma 5",
        section="3.1",
        statement="If only one boundary B of a MED holds robots, the two neighbours of its centre nearest B are min-max nodes.",
        reading="for every M in MED with exactly one occupied boundary B: the two neighbours of C(M) towards B are in V_M",
        hypothesis=lambda R: bool(_meds_with_one_boundary(R)),
        conclusion=_lemma5,
        alternatives=("lemma 5/b",),
        notes=("'nearest to B': the two neighbours of C(M) in the closed quadrant of B.",),
    ),
    Claim(
        id="lemma 5/b",
        section="3.1",
        statement="Lemma 5 with 'furthermore' read as: these two are the only neighbours of C(M) in V_M.",
        reading="for every M in MED with exactly one occupied boundary B: N(C(M)) intersect V_M = the two neighbours towards B",
        hypothesis=lambda R: bool(_meds_with_one_boundary(R)),
        conclusion=_lemma5b,
        alternatives=("lemma 5",),
    ),
    Claim(
        id="lemma 6",
        section="3.1",
        statement="If exactly two adjacent boundaries of a MED hold robots, exactly one neighbour of its centre is min-max: the one towards their shared corner.",
        reading="for every M in MED whose occupied boundaries are exactly an adjacent pair B1, B2: N(C(M)) intersect V_M = {the neighbour towards B1 intersect B2}",
        hypothesis=lambda R: bool(_meds_with_adjacent_pair(R)),
        conclusion=_lemma6,
    ),
    Claim(
        id="lemma 7",
        section="3.1",
        statement="A min-max node has no min-max neighbour iff its MED has two opposite boundaries holding robots.",
        reading="for every v in V_M: (N(v) intersect V_M empty) <=> (M_v has an occupied opposite pair)",
        hypothesis=lambda R: True,
        conclusion=_lemma7,
    ),
    Claim(
        id="lemma 8",
        section="3.1",
        statement="Any of the conditions C1, C2, C3 implies a unique min-max node.",
        reading="(exists M in MED satisfying C1, C2 or C3) => |V_M| = 1",
        hypothesis=_lemma8_hyp,
        conclusion=lambda R: len(VM(R)) == 1,
        notes=(
            "'within distance 1 from the boundary': some node of the (empty) boundary at distance <= 1; "
            "robots lie in the closed diamond, so these are robots on the co-boundary side of B.",
            "C2 'only three boundaries' and C3 'only two opposite': exactly that many occupied.",
        ),
    ),
    Claim(
        id="lemma 9",
        section="3.1",
        statement="A min-max node with exactly one min-max neighbour has exactly two adjacent occupied boundaries, and the neighbour points to their corner.",
        reading="for v in V_M with |N(v) intersect V_M| = 1: M_v has exactly two occupied boundaries, adjacent, and the neighbour is the one towards their shared corner",
        hypothesis=_lemma9_hyp,
        conclusion=_lemma9,
    ),
    Claim(
        id="lemma 10",
        section="3.1",
        statement="A min-max node with exactly two min-max neighbours has exactly one occupied boundary, and the neighbours point to it.",
        reading="for v in V_M with |N(v) intersect V_M| = 2: M_v has exactly one occupied boundary B and those neighbours are the two towards B",
        hypothesis=_lemma10_hyp,
        conclusion=_lemma10,
    ),
    Claim(
        id="lemma 11",
        section="3.1",
        statement="If |V_M| > 1, a min-max node without min-max neighbours has a diagonal min-max node, itself without min-max neighbours.",
        reading="|V_M| > 1, v in V_M, N(v) intersect V_M empty => exists v0 in D(v) intersect V_M with N(v0) intersect V_M empty",
        hypothesis=lambda R: bool(_isolated_vm(R)),
        conclusion=_lemma11,
        alternatives=("lemma 11/b",),
    ),
    Claim(
        id="lemma 11/b",
        section="3.1",
        statement="Lemma 11 with 'furthermore' applying to every diagonal min-max node.",
        reading="as lemma 11, and every v0 in D(v) intersect V_M has no min-max neighbour",
        hypothesis=lambda R: bool(_isolated_vm(R)),
        conclusion=_lemma11b,
        alternatives=("lemma 11",),
    ),
    Claim(
        id="lemma 12",
        section="3.1",
        statement="A component of G_M that is a tree is a step-graph.",
        reading="every connected component of G_M(R) that is a tree satisfies Definition 12",
        hypothesis=lambda R: True,
        conclusion=_lemma12,
        notes=("Definition 12's 'line graph' is read as a path graph; a single node is a step-graph.",),
    ),
    Claim(
        id="lemma 13",
        section="3.1",
        statement="A component of G_M that contains a cycle is a cycle of length four.",
        reading="every component of G_M(R) with a cycle is a 4-cycle",
        hypothesis=lambda R: True,
        conclusion=_lemma13,
    ),
    Claim(
        id="corollary 1",
        section="3.1",
        statement="A connected G_M is a step-graph or a cycle of length four.",
        reading="G_M connected => step-graph (incl. a single node) or 4-cycle",
        hypothesis=lambda R: nx.is_connected(GM(R)),
        conclusion=_cor1,
    ),
    Claim(
        id="lemma 14",
        section="3.1",
        statement="With m > 1 min-max nodes, G_M is connected or has m components.",
        reading="|V_M| > 1 => G_M has 1 or |V_M| connected components",
        hypothesis=lambda R: len(VM(R)) > 1,
        conclusion=_lemma14,
    ),
    Claim(
        id="lemma 15",
        section="3.1",
        statement="A disconnected G_M is a disconnected step-graph.",
        reading="G_M disconnected => Definition 13 holds",
        hypothesis=lambda R: not nx.is_connected(GM(R)),
        conclusion=lambda R: is_disconnected_step_graph(GM(R)),
    ),
    Claim(
        id="theorem 1",
        section="3.1",
        statement="G_M is a step-graph, a disconnected step-graph or a cycle of length four.",
        reading="for every R: G_M(R) satisfies Definition 12, Definition 13 or is a 4-cycle",
        hypothesis=lambda R: True,
        conclusion=_thm1,
    ),
    # -- Section 3.2 -----------------------------------------------------------------------
    Claim(
        id="lemma 16",
        section="3.2",
        statement="A configuration with a single line of symmetry holding no robot and no min-max node is ungatherable.",
        reading="Aut(C) = {id, reflection in l} and l holds no robot and no min-max node => C admits a partitive automorphism",
        hypothesis=_lemma16_hyp,
        conclusion=partitive,
        alternatives=("lemma 16/b", "lemma 16/c"),
        notes=(_PARTITIVE_NOTE, "The proof argues that such an l must pass through edge midpoints."),
    ),
    Claim(
        id="lemma 16/b",
        section="3.2",
        statement="Lemma 16 for any reflection axis, whatever other symmetries the configuration has.",
        reading="some reflection axis l of C holds no robot and no min-max node => C admits a partitive automorphism",
        hypothesis=_lemma16b_hyp,
        conclusion=partitive,
        alternatives=("lemma 16", "lemma 16/c"),
        notes=(_PARTITIVE_NOTE,),
    ),
    Claim(
        id="lemma 16/c",
        section="3.2",
        statement="Lemma 16 with 'ungatherable' read as: no algorithm gathers the robots on a min-max node.",
        reading="Aut(C) = {id, reflection in l} and l holds no robot and no min-max node => C admits a min-max certificate (a non-identity automorphism fixing no robot and no min-max node)",
        hypothesis=_lemma16_hyp,
        conclusion=admits_minmax_certificate,
        alternatives=("lemma 16", "lemma 16/b"),
        notes=(
            _MINMAX_NOTE,
            "The reflection in l is itself a min-max certificate, so this reading holds by the definitions: "
            "the check confirms that the hypothesis, the certificate function and their z3 encodings agree. "
            "Under it the statement of Lemma 16 is right; what fails is its proof's step 'no robot and no "
            "min-max node on l, hence l crosses edge midpoints and C is partitive' (lemma 16), and U omits "
            "such configurations (remark u-complete).",
        ),
    ),
    Claim(
        id="lemma 17",
        section="3.2",
        statement="A rotationally symmetric configuration whose centre holds no robot and no min-max node is ungatherable.",
        reading="C has a rotation whose centre is not a robot position nor a min-max node (a non-node centre counts) => C admits a partitive automorphism",
        hypothesis=_lemma17_hyp,
        conclusion=partitive,
        alternatives=("lemma 17/c",),
        notes=(_PARTITIVE_NOTE,),
    ),
    Claim(
        id="lemma 17/c",
        section="3.2",
        statement="Lemma 17 with 'ungatherable' read as: no algorithm gathers the robots on a min-max node.",
        reading="C has a rotation whose centre is not a robot position nor a min-max node (a non-node centre counts) => C admits a min-max certificate",
        hypothesis=_lemma17_hyp,
        conclusion=admits_minmax_certificate,
        alternatives=("lemma 17",),
        notes=(
            _MINMAX_NOTE,
            "The rotation of the hypothesis fixes at most its centre, so it is itself a min-max certificate: "
            "this reading holds by the definitions, and the check confirms that the predicates and their "
            "z3 encodings agree.",
            "A rotation about a node always has that node as a min-max node (V_M is a box in rotated "
            "coordinates centred there), so the hypothesis only admits rotations about non-nodes, which are "
            "partitive: lemma 17 and this reading say the same (specs/impossibility.md).",
        ),
    ),
    Claim(
        id="lemma 18",
        section="3.2",
        statement="A vertical or horizontal axis of symmetry with G_M a four-cycle forces a partitive automorphism.",
        reading="C has a vertical/horizontal reflection and G_M is a 4-cycle => C admits a partitive automorphism",
        hypothesis=lambda R: has_hv_reflection(R) and _kind(R) == "four-cycle",
        conclusion=partitive,
    ),
    Claim(
        id="lemma 19",
        section="3.2",
        statement="A rotational symmetry with G_M a four-cycle forces a partitive automorphism.",
        reading="C has a rotation and G_M is a 4-cycle => C admits a partitive automorphism",
        hypothesis=lambda R: bool(rotations(R)) and _kind(R) == "four-cycle",
        conclusion=partitive,
    ),
    Claim(
        id="corollary 2",
        section="3.2",
        statement="With G_M a four-cycle, a vertical/horizontal axis or a rotation about a node makes gathering unsolvable.",
        reading="G_M a 4-cycle and (V/H reflection or rotation about a node) => C admits a partitive automorphism",
        hypothesis=corollary2_applies,
        conclusion=partitive,
        notes=(_PARTITIVE_NOTE,),
    ),
    Claim(
        id="corollary 2.1",
        section="3.2",
        statement="Item 1 of Corollary 2 (vertical/horizontal axis, four-cycle).",
        reading="G_M a 4-cycle and a V/H reflection => partitive automorphism",
        hypothesis=lambda R: _kind(R) == "four-cycle" and has_hv_reflection(R),
        conclusion=partitive,
    ),
    Claim(
        id="corollary 2.2",
        section="3.2",
        statement="Item 2 of Corollary 2 (rotation about a node, four-cycle).",
        reading="G_M a 4-cycle and a rotation about a grid node => partitive automorphism",
        hypothesis=lambda R: _kind(R) == "four-cycle" and has_node_rotation(R),
        conclusion=partitive,
        notes=("Lemma 19 shows the centre is never a node, so this item's hypothesis may be unsatisfiable.",),
    ),
    Claim(
        id="lemma 20",
        section="3.2",
        statement="A vertical or horizontal axis with G_M a disconnected step-graph forces a partitive automorphism.",
        reading="C has a V/H reflection and G_M is a disconnected step-graph => partitive automorphism",
        hypothesis=lambda R: has_hv_reflection(R) and _kind(R) == "disconnected-step",
        conclusion=partitive,
    ),
    Claim(
        id="lemma 21",
        section="3.2",
        statement="A rotation with G_M a disconnected step-graph of even order forces a partitive automorphism.",
        reading="C has a rotation, G_M is a disconnected step-graph and |V_M| is even => partitive automorphism",
        hypothesis=lambda R: bool(rotations(R)) and _kind(R) == "disconnected-step" and len(VM(R)) % 2 == 0,
        conclusion=partitive,
    ),
    Claim(
        id="corollary 3",
        section="3.2",
        statement="With G_M a disconnected step-graph, a V/H axis, or a rotation about a node with |V_M| even, makes gathering unsolvable.",
        reading="G_M disconnected step and (V/H reflection or (rotation about a node and |V_M| even)) => partitive automorphism",
        hypothesis=corollary3_applies,
        conclusion=partitive,
        notes=(_PARTITIVE_NOTE,),
    ),
    Claim(
        id="corollary 3.1",
        section="3.2",
        statement="Item 1 of Corollary 3 (V/H axis, disconnected step-graph).",
        reading="G_M disconnected step and a V/H reflection => partitive automorphism",
        hypothesis=lambda R: _kind(R) == "disconnected-step" and has_hv_reflection(R),
        conclusion=partitive,
    ),
    Claim(
        id="corollary 3.2",
        section="3.2",
        statement="Item 2 of Corollary 3 (rotation about a node, |V_M| even, disconnected step-graph).",
        reading="G_M disconnected step, |V_M| even and a rotation about a node => partitive automorphism",
        hypothesis=lambda R: _kind(R) == "disconnected-step" and len(VM(R)) % 2 == 0 and has_node_rotation(R),
        conclusion=partitive,
        notes=("Lemma 21 shows the centre is then not a node, so this hypothesis may be unsatisfiable.",),
    ),
    Claim(
        id="lemma 22",
        section="3.2",
        statement="A step-graph G_M with more than two nodes and a V/H axis forces a partitive automorphism.",
        reading="G_M a step-graph with >= 3 nodes and a V/H reflection => partitive automorphism",
        hypothesis=lambda R: _is_step_2plus(R) and len(VM(R)) > 2 and has_hv_reflection(R),
        conclusion=partitive,
        notes=("The proof speaks of an axis 'through the fixed line of the diamond'; the statement has no such restriction and is read without it.",),
    ),
    Claim(
        id="lemma 23",
        section="3.2",
        statement="A step-graph G_M (>= 2 nodes) with a diagonal axis passing through the fixed line of IR forces a partitive automorphism.",
        reading="G_M a step-graph with >= 2 nodes and a diagonal reflection whose axis crosses a fixed side of IR => partitive automorphism",
        hypothesis=_lemma23_hyp("crosses"),
        conclusion=partitive,
        alternatives=("lemma 23/b", "lemma 23/c"),
        notes=(
            "Fixed lines: the two sides of IR of length (k - 1/2) sqrt 2 that do not change with |V_M| (Lemma 23's proof); "
            "see verifier.paper.classes.ir_fixed_sides.",
            "Reading (a), default: 'passing through the fixed line' = the axis crosses a fixed side.",
        ),
    ),
    Claim(
        id="lemma 23/b",
        section="3.2",
        statement="Lemma 23 with the axis parallel to the fixed lines, between them.",
        reading="G_M a step-graph with >= 2 nodes and a diagonal reflection whose axis is parallel to the fixed sides and strictly between them => partitive automorphism",
        hypothesis=_lemma23_hyp("parallel"),
        conclusion=partitive,
        alternatives=("lemma 23", "lemma 23/c"),
    ),
    Claim(
        id="lemma 23/c",
        section="3.2",
        statement="Lemma 23 with the axis containing a fixed line.",
        reading="G_M a step-graph with >= 2 nodes and a diagonal reflection whose axis is the line of a fixed side => partitive automorphism",
        hypothesis=_lemma23_hyp("contains"),
        conclusion=partitive,
        alternatives=("lemma 23", "lemma 23/b"),
    ),
    Claim(
        id="lemma 24",
        section="3.2",
        statement="A step-graph G_M with at least two nodes and a rotational symmetry forces a partitive automorphism.",
        reading="G_M a step-graph with >= 2 nodes and a rotation => partitive automorphism",
        hypothesis=lambda R: _is_step_2plus(R) and bool(rotations(R)),
        conclusion=partitive,
    ),
    Claim(
        id="corollary 4",
        section="3.2",
        statement="With G_M a step-graph: a V/H axis (> 2 nodes), a diagonal axis through the fixed line, or a rotation about a node makes gathering unsolvable.",
        reading="G_M a step-graph (>= 2 nodes) and (V/H reflection with > 2 nodes, or diagonal axis crossing a fixed side of IR, or rotation about a node) => partitive automorphism",
        hypothesis=corollary4_applies,
        conclusion=partitive,
        alternatives=("corollary 4/b",),
        notes=(
            _PARTITIVE_NOTE,
            "A single min-max node is not counted as a step-graph here (else every rotationally symmetric I1 "
            "configuration would be in U, against the I1 rotational case of Section 4).",
        ),
    ),
    Claim(
        id="corollary 4/b",
        section="3.2",
        statement="Corollary 4 with the fixed-line item read as an axis parallel to the fixed lines.",
        reading="as corollary 4 with reading (b) of Lemma 23",
        hypothesis=lambda R: corollary4_applies(R, fixed_line_reading="parallel"),
        conclusion=partitive,
        alternatives=("corollary 4",),
    ),
    Claim(
        id="corollary 4.1",
        section="3.2",
        statement="Item 1 of Corollary 4 (V/H axis, step-graph with more than two nodes).",
        reading="G_M a step-graph with > 2 nodes and a V/H reflection => partitive automorphism",
        hypothesis=lambda R: _is_step_2plus(R) and len(VM(R)) > 2 and has_hv_reflection(R),
        conclusion=partitive,
    ),
    Claim(
        id="corollary 4.2",
        section="3.2",
        statement="Item 2 of Corollary 4 (diagonal axis through the fixed line).",
        reading="G_M a step-graph and a diagonal reflection crossing a fixed side of IR => partitive automorphism",
        hypothesis=_lemma23_hyp("crosses"),
        conclusion=partitive,
    ),
    Claim(
        id="corollary 4.3",
        section="3.2",
        statement="Item 3 of Corollary 4 (rotation about a node, step-graph).",
        reading="G_M a step-graph with >= 2 nodes and a rotation about a node => partitive automorphism",
        hypothesis=lambda R: _is_step_2plus(R) and has_node_rotation(R),
        conclusion=partitive,
    ),
    # -- Section 4 remarks -----------------------------------------------------------------
    Claim(
        id="remark i4-shape",
        section="4",
        statement="In I4 (not partitive), G_M is a disconnected step-graph with an odd number of nodes whose central node is the centre of rotation.",
        reading="|V_M| >= 2, a rotation, no partitive automorphism => G_M disconnected step, |V_M| odd, every rotation centred at the central min-max node",
        hypothesis=_i4_hyp,
        conclusion=_i4_shape,
        min_robots=9,
        notes=("Section 4, I4 introduction and target selection.",),
    ),
    Claim(
        id="remark rotation-weber",
        section="4",
        statement="The centre of a rotation about a node is the unique Weber node.",
        reading="C has a rotation about a node c => Weber nodes (weak centrality) = {c}",
        hypothesis=lambda R: _node_rotation_center(R) is not None,
        conclusion=lambda R: weber_nodes(R) == [_node_rotation_center(R)],
        min_robots=9,
        notes=("Section 4, I1 rotational case and I4; centrality counts occupied nodes (the paper's weak mu).",),
    ),
    Claim(
        id="remark i3-fourcycle",
        section="4",
        statement="A four-cycle G_M with a single diagonal line of symmetry has exactly two min-max nodes on that line.",
        reading="Aut = {id, diagonal reflection l}, G_M a 4-cycle => |l intersect V_M| = 2",
        hypothesis=_i3_fourcycle_hyp,
        conclusion=_i3_fourcycle,
        min_robots=9,
        notes=("Section 4, I3 target selection and Lemma 35's proof.",),
    ),
    Claim(
        id="remark i1-hv-boundaries",
        section="4",
        statement="A unique min-max node with a single horizontal or vertical axis has robots on all four boundaries of its MED.",
        reading="|V_M| = 1, Aut = {id, V/H reflection} => all four boundaries of the MED occupied",
        hypothesis=_i1_hv_hyp,
        conclusion=_all_four_boundaries,
        min_robots=9,
        notes=("Section 4, I1 symmetric case 1.",),
    ),
    Claim(
        id="remark i1-rotation-boundaries",
        section="4",
        statement="A unique min-max node with a rotational symmetry has robots on all four boundaries of its MED.",
        reading="|V_M| = 1 and a rotation => all four boundaries of the MED occupied",
        hypothesis=_i1_rot_hyp,
        conclusion=_all_four_boundaries,
        min_robots=9,
        notes=("Section 4, I1 rotational case: 'all boundary positions must include robot positions'.",),
    ),
    Claim(
        id="remark u-complete",
        section="4",
        statement="The set U of Corollaries 2-4 contains every configuration that admits a partitive automorphism or a min-max certificate.",
        reading="C admits a partitive automorphism (Theorem 2) or a non-identity automorphism fixing no robot and no min-max node => C is in U as Corollaries 2-4 state it",
        hypothesis=admits_certificate,
        conclusion=in_U_literal,
        notes=(
            "Section 4 calls U the set of ungatherable configurations listed in Corollaries 2-4 and lets "
            "Gathering() handle every initial configuration outside U (Theorem 3). A configuration with a "
            "certificate cannot be gathered on a min-max node by any algorithm (Theorem 2; "
            "specs/impossibility.md), so a counterexample is a configuration that U misses: Theorem 3 then "
            "quantifies over a configuration that no algorithm gathers.",
            "U is read literally (verifier.paper.classes.in_U_literal): rotations 'about a node', the diagonal "
            "axis 'crossing' a fixed line, a single min-max node not a step-graph.",
            "The missed configurations counted by kind, per box and number of robots: results/u-gaps.md "
            "(made by 'verify u-gaps').",
        ),
    ),
]

# Which part of the conclusion a counterexample breaks (Claim.fails), by claim id, and for
# every claim whose conclusion is "admits a partitive automorphism"; the others report their
# whole conclusion (Claim.failing_parts).
_FAILS = {
    "observation 5": _obs5_fails,
    "observation 6": _obs6_fails,
    "definition 10": _def10_fails,
    "observation 4": _obs4_parts(inside=True, sides=True),
    "observation 4/a": _obs4_parts(inside=True, sides=False),
    "observation 4/b": _obs4_parts(inside=True, sides=True),
    "lemma 1": _lemma1_fails,
    "lemma 2": _lemma2_fails,
    "lemma 3": _lemma3_fails,
    "lemma 4": _lemma4_fails,
    "lemma 7": _lemma7_fails,
    "lemma 12": _graph_fails,
    "lemma 13": _graph_fails,
    "corollary 1": _graph_fails,
    "lemma 14": _graph_fails,
    "lemma 15": _graph_fails,
    "theorem 1": _graph_fails,
    "remark i4-shape": _i4_shape_fails,
    "remark rotation-weber": _weber_fails,
    "remark i3-fourcycle": _i3_fourcycle_fails,
    "remark i1-hv-boundaries": _boundaries_fails,
    "remark i1-rotation-boundaries": _boundaries_fails,
}
_ENTRIES = [replace(c, fails=_FAILS.get(c.id) or (_partitive_fails if c.conclusion is partitive else None))
            for c in _ENTRIES]

CLAIMS: dict[str, Claim] = {c.id: c for c in _ENTRIES}
assert len(CLAIMS) == len(_ENTRIES), "duplicate claim id"
