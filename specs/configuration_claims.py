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
* "single line of symmetry" (Lemma 16, Observation 6, I3) means |Aut(C)| = 2 with the
  non-trivial automorphism a reflection; the /b readings allow other symmetries too.
"""

from __future__ import annotations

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
# The registry
# ---------------------------------------------------------------------------------------
_PARTITIVE_NOTE = (
    "'ungatherable' / 'must be partitive' is read as: admits a partitive automorphism "
    "(Definition 14), which is what the proof shows and Theorem 2 needs."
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
        alternatives=("lemma 16/b",),
        notes=(_PARTITIVE_NOTE, "The proof argues that such an l must pass through edge midpoints."),
    ),
    Claim(
        id="lemma 16/b",
        section="3.2",
        statement="Lemma 16 for any reflection axis, whatever other symmetries the configuration has.",
        reading="some reflection axis l of C holds no robot and no min-max node => C admits a partitive automorphism",
        hypothesis=_lemma16b_hyp,
        conclusion=partitive,
        alternatives=("lemma 16",),
        notes=(_PARTITIVE_NOTE,),
    ),
    Claim(
        id="lemma 17",
        section="3.2",
        statement="A rotationally symmetric configuration whose centre holds no robot and no min-max node is ungatherable.",
        reading="C has a rotation whose centre is not a robot position nor a min-max node (a non-node centre counts) => C admits a partitive automorphism",
        hypothesis=_lemma17_hyp,
        conclusion=partitive,
        notes=(_PARTITIVE_NOTE,),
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
]

CLAIMS: dict[str, Claim] = {c.id: c for c in _ENTRIES}
assert len(CLAIMS) == len(_ENTRIES), "duplicate claim id"
