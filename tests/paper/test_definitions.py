"""Tests of verifier.paper.definitions against independent brute-force readings of the paper's text
(Definitions 4-17, the centrality of Section 3 and the conditions of Lemma 8).

Every ``bf_*`` function below is written from the definition, on plain sets of pairs, and
does not call the function it checks."""

from __future__ import annotations

import random
from itertools import combinations, product

import networkx as nx
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from strategies import (
    bf_eccentricity,
    bf_minmax_nodes,
    bf_radius,
    configurations,
    d1,
    random_configuration,
    some_configurations,
    window,
)
from verifier.paper.configuration import Configuration
from verifier.paper.definitions import (
    ADJACENT_PAIRS,
    BOUNDARY_NAMES,
    OPPOSITE,
    Diamond,
    boundary,
    boundary_names_of,
    boundary_robots,
    boundary_robots_ir,
    central_nodes,
    centrality,
    co_boundary,
    co_boundary_side,
    condition_c1,
    condition_c2,
    condition_c3,
    conditions,
    diamond_corners,
    eccentricity,
    gm_class,
    graph_kind,
    induced_grid_subgraph,
    interior_robots,
    interior_robots_ir,
    intersection_of_meds_nodes,
    intersection_rectangle,
    is_disconnected_step_graph,
    is_enclosing_diamond,
    is_four_cycle,
    is_step_graph,
    med_of,
    mer,
    minimal_enclosing_diamonds,
    minmax_graph,
    minmax_nodes,
    minmax_nodes_bruteforce,
    occupied_boundaries,
    path_order,
    perimeter,
    radius,
    weber_minmax_nodes,
    weber_nodes,
    within_distance_one_of,
)

C = Configuration

# ------------------------------------------------------------------------------------------
# Brute-force readings
# ------------------------------------------------------------------------------------------


def bf_perimeter(c, k):
    """Definition 5: nodes at Manhattan distance exactly k from the centre (searched in a box)."""
    return {
        (x, y)
        for x in range(c[0] - k - 1, c[0] + k + 2)
        for y in range(c[1] - k - 1, c[1] + k + 2)
        if d1((x, y), c) == k
    }


def bf_boundaries(c, k):
    """The text after Definition 5: P_UR, P_UL, P_DL, P_DR are the non-corner perimeter nodes
    strictly upper-right etc. of the centre; v_c1 right, v_c2 top, v_c3 left, v_c4 bottom;
    B_UR = P_UR + {c1, c2}, B_UL = P_UL + {c3, c2}, B_DL = P_DL + {c3, c4},
    B_DR = P_DR + {c1, c4}."""
    cx, cy = c
    per = bf_perimeter(c, k)
    c1, c2, c3, c4 = (cx + k, cy), (cx, cy + k), (cx - k, cy), (cx, cy - k)
    corners = {c1, c2, c3, c4}
    P = {
        "UR": {v for v in per - corners if v[0] > cx and v[1] > cy},
        "UL": {v for v in per - corners if v[0] < cx and v[1] > cy},
        "DL": {v for v in per - corners if v[0] < cx and v[1] < cy},
        "DR": {v for v in per - corners if v[0] > cx and v[1] < cy},
    }
    return {
        "UR": P["UR"] | {c1, c2},
        "UL": P["UL"] | {c3, c2},
        "DL": P["DL"] | {c3, c4},
        "DR": P["DR"] | {c1, c4},
    }, P, (c1, c2, c3, c4)


def bf_meds(R: Configuration, pad: int = 2):
    """Definitions 6-8 literally: every diamond (centre in a window, every size up to one that
    certainly encloses) that encloses all robots; keep those of the least size."""
    W = window(R, pad)
    kmax = max(d1(u, v) for u in R.nodes for v in R.nodes) + 2 * pad + 2
    enclosing = [
        (c, k) for c in W for k in range(kmax + 1) if all(d1(u, c) <= k for u in R.nodes)
    ]
    kmin = min(k for _, k in enclosing)
    return sorted((c, k) for c, k in enclosing if k == kmin)


def bf_intersection(R: Configuration):
    meds = bf_meds(R)
    k = meds[0][1]
    W = window(R, k + 1)
    return {v for v in W if all(d1(v, c) <= k for c, _ in meds)}, meds


def bf_adjacency(S):
    S = set(S)
    return {v: [w for w in S if d1(v, w) == 1] for v in S}


def bf_connected(S) -> bool:
    S = set(S)
    if not S:
        return False
    adj = bf_adjacency(S)
    seen, stack = set(), [next(iter(S))]
    while stack:
        v = stack.pop()
        if v not in seen:
            seen.add(v)
            stack.extend(adj[v])
    return seen == S


def bf_is_step_graph(S) -> bool:
    """Definition 12: (1) a line graph, read as a path: connected, no cycle, degree <= 2;
    (2) any two edges v1-v2, v2-v3 have v1, v2, v3 on three corners of a unit square."""
    S = set(S)
    adj = bf_adjacency(S)
    edges = sum(len(a) for a in adj.values()) // 2
    if not bf_connected(S) or edges != len(S) - 1 or any(len(a) > 2 for a in adj.values()):
        return False
    for v2, nb in adj.items():
        for v1, v3 in combinations(nb, 2):
            square_corners = abs(v1[0] - v3[0]) == 1 and abs(v1[1] - v3[1]) == 1
            if not square_corners:
                return False
    return True


def bf_is_disconnected_step_graph(S) -> bool:
    """Definition 13: more than one node; no other node on L_H(v) or L_V(v); 1 or 2 nodes of
    the set among the diagonals D(v) of every v."""
    S = set(S)
    if len(S) <= 1:
        return False
    for v in S:
        if any(w != v and (w[0] == v[0] or w[1] == v[1]) for w in S):
            return False
        nd = sum(1 for w in S if abs(w[0] - v[0]) == 1 and abs(w[1] - v[1]) == 1)
        if not 1 <= nd <= 2:
            return False
    return True


def bf_is_four_cycle(S) -> bool:
    """A cycle of length four in the grid: the corners of a unit square."""
    S = set(S)
    if len(S) != 4:
        return False
    x, y = min(S)
    return S == {(x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1)}


def bf_kind(S) -> str:
    if len(S) == 1:
        return "single"
    if bf_is_step_graph(S):
        return "step"
    if bf_is_disconnected_step_graph(S):
        return "disconnected-step"
    if bf_is_four_cycle(S):
        return "four-cycle"
    return "other"


# ------------------------------------------------------------------------------------------
# MER, diamonds, perimeter, boundaries
# ------------------------------------------------------------------------------------------


def test_mer_hand():
    R = C([(3, -1), (0, 2), (1, 1)])
    M = mer(R)
    assert (M.xmin, M.ymin, M.xmax, M.ymax) == (0, -1, 3, 2)
    assert (M.width, M.height) == (3, 3)


@given(configurations())
def test_mer_is_smallest_box(R):
    M = mer(R)
    assert all(M.contains(v) for v in R.nodes)
    # each side touches a robot, so no smaller box contains them all
    assert any(v[0] == M.xmin for v in R.nodes) and any(v[0] == M.xmax for v in R.nodes)
    assert any(v[1] == M.ymin for v in R.nodes) and any(v[1] == M.ymax for v in R.nodes)


@pytest.mark.parametrize("k", range(0, 7))
@pytest.mark.parametrize("c", [(0, 0), (3, -2)])
def test_perimeter_and_boundaries(c, k):
    M = Diamond(c, k)
    assert perimeter(M) == bf_perimeter(c, k)
    assert len(perimeter(M)) == (4 * k if k else 1)
    B, P, corners = bf_boundaries(c, k)
    for name in BOUNDARY_NAMES:
        assert boundary(M, name) == B[name], name
    assert tuple(diamond_corners(M)[n] for n in ("c1", "c2", "c3", "c4")) == corners
    if k >= 1:
        # the four P classes partition the perimeter minus its corners
        assert sum(len(p) for p in P.values()) == 4 * k - 4
        assert set().union(*P.values()) == bf_perimeter(c, k) - set(corners)
        # adjacent boundaries share exactly one corner; opposite ones are disjoint
        for a, b in ADJACENT_PAIRS:
            assert len(boundary(M, a) & boundary(M, b)) == 1
        for a, b in OPPOSITE.items():
            assert not boundary(M, a) & boundary(M, b)
    for v in bf_perimeter(c, k) | {(c[0] + k + 1, c[1])}:
        assert sorted(boundary_names_of(M, v)) == sorted(n for n in BOUNDARY_NAMES if v in B[n])


def test_corner_assignment_hand():
    # k = 3 about the origin: the right corner (3,0) is on B_UR and B_DR only, the top corner
    # (0,3) on B_UR and B_UL; (2,1) is on B_UR only.
    M = Diamond((0, 0), 3)
    assert sorted(boundary_names_of(M, (3, 0))) == ["DR", "UR"]
    assert sorted(boundary_names_of(M, (0, 3))) == ["UL", "UR"]
    assert sorted(boundary_names_of(M, (0, -3))) == ["DL", "DR"]
    assert boundary_names_of(M, (2, 1)) == ["UR"]
    assert boundary(M, "UR") == {(3, 0), (2, 1), (1, 2), (0, 3)}
    assert occupied_boundaries(C([(3, 0), (-1, -2)]), M) == {"UR", "DR", "DL"}


@given(configurations(max_nodes=6, span=5, shift=2), st.tuples(st.integers(-1, 6), st.integers(-1, 6)), st.integers(0, 6))
def test_occupied_boundaries_and_enclosing(R, c, k):
    M = Diamond(c, k)
    B, _, _ = bf_boundaries(c, k)
    assert occupied_boundaries(R, M) == {n for n in BOUNDARY_NAMES if B[n] & set(R.nodes)}
    assert is_enclosing_diamond(R, M) == all(d1(u, c) <= k for u in R.nodes)
    assert interior_robots(R, M) == [v for v in R.nodes if d1(v, c) < k]
    assert boundary_robots(R, M) == [v for v in R.nodes if d1(v, c) == k]


# ------------------------------------------------------------------------------------------
# MED, V_M, radius
# ------------------------------------------------------------------------------------------


@settings(max_examples=120)
@given(some_configurations)
def test_med_literal_against_bruteforce(R):
    meds = bf_meds(R)
    got = minimal_enclosing_diamonds(R)
    assert [(M.center, M.k) for M in got] == meds
    # Lemmas 1-2 (no shortcut here, just the definitions): MED centres are the min-max nodes
    assert [c for c, _ in meds] == bf_minmax_nodes(R)
    assert radius(R) == meds[0][1]


def test_minmax_fast_brute_and_bruteforce_agree_on_3000_random_configurations():
    rng = random.Random(20261213)
    multi = 0
    several = 0
    for _ in range(3000):
        R = random_configuration(rng)
        multi += R.has_multiplicity()
        expected = bf_minmax_nodes(R)
        assert minmax_nodes(R) == expected, R
        assert minmax_nodes_bruteforce(R) == expected, R
        assert radius(R) == bf_eccentricity(R, expected[0]), R
        several += len(expected) > 1
    # the sample exercises multiplicities and multi-node V_M
    assert multi > 500 and several > 300


@settings(max_examples=150)
@given(some_configurations)
def test_minmax_and_radius_hypothesis(R):
    expected = bf_minmax_nodes(R, pad=4)
    assert minmax_nodes(R) == expected
    assert minmax_nodes_bruteforce(R) == expected
    assert radius(R) == bf_radius(R)
    assert eccentricity(R, expected[0]) == radius(R)
    assert med_of(R, expected[0]) == Diamond(expected[0], radius(R))


@given(configurations())
def test_multiplicities_do_not_change_geometry(R):
    S = C(R.nodes)  # same nodes, one robot each
    assert minmax_nodes(R) == minmax_nodes(S)
    assert radius(R) == radius(S)
    assert intersection_rectangle(R) == intersection_rectangle(S)


def test_observation_1_two_minmax_nodes():
    # robots 3 apart on a line: the two middle nodes both have eccentricity 2
    R = C([(0, 0), (3, 0)])
    assert minmax_nodes(R) == [(1, 0), (2, 0)]
    assert radius(R) == 2
    assert gm_class(R) == "step"


def test_observation_2_minmax_node_lost_after_a_move():
    R = C([(0, 0), (3, 0)])
    m1 = (1, 0)
    assert m1 in minmax_nodes(R)
    R2 = R.move((0, 0), (1, 0))  # the robot moves towards m1
    assert m1 not in minmax_nodes(R2) and minmax_nodes(R2) == [(2, 0)]


def test_observation_3_new_minmax_node_after_a_move():
    R = C([(0, 0), (2, 0)])
    assert minmax_nodes(R) == [(1, 0)]
    R2 = R.move((2, 0), (1, 0))
    assert minmax_nodes(R2) == [(0, 0), (1, 0)]


def test_single_node_configuration():
    R = C({(4, -2): 3})
    assert minmax_nodes(R) == [(4, -2)] and radius(R) == 0
    assert minimal_enclosing_diamonds(R) == [Diamond((4, -2), 0)]
    assert gm_class(R) == "single"


# ------------------------------------------------------------------------------------------
# Intersection rectangle, interior and boundary robots
# ------------------------------------------------------------------------------------------


@settings(max_examples=120)
@given(some_configurations)
def test_intersection_rectangle_against_bruteforce(R):
    nodes, meds = bf_intersection(R)
    assert set(intersection_rectangle(R).nodes()) == nodes
    assert intersection_of_meds_nodes(R) == nodes
    # interior of a finite intersection = intersection of interiors
    k = meds[0][1]
    interior = [v for v in R.nodes if all(d1(v, c) < k for c, _ in meds)]
    on_bd = [v for v in R.nodes if v in nodes and v not in interior]
    assert interior_robots_ir(R) == interior
    assert boundary_robots_ir(R) == on_bd


def test_intersection_rectangle_hand():
    # V_M = {(1,0), (2,0)}, k = 2: the two diamonds overlap in the nodes at distance <= 2
    # from both centres.
    R = C([(0, 0), (3, 0)])
    expected = {(1, 0), (2, 0), (0, 0), (3, 0), (1, 1), (2, 1), (1, -1), (2, -1)}
    assert set(intersection_rectangle(R).nodes()) == expected
    assert boundary_robots_ir(R) == [(0, 0), (3, 0)] and interior_robots_ir(R) == []


# ------------------------------------------------------------------------------------------
# G_M and its shapes (Definitions 11-13, Theorem 1)
# ------------------------------------------------------------------------------------------


def G(nodes):
    return induced_grid_subgraph(nodes)


def test_step_graph_hand_examples():
    assert is_step_graph(G([(0, 0)]))
    assert is_step_graph(G([(0, 0), (1, 0)]))
    assert is_step_graph(G([(0, 0), (1, 0), (1, 1)]))  # an L: three corners of a unit square
    assert is_step_graph(G([(0, 0), (1, 0), (1, 1), (2, 1), (2, 2)]))  # a staircase
    assert not is_step_graph(G([(0, 0), (1, 0), (2, 0)]))  # straight path of 3
    assert not is_step_graph(G([(0, 0), (1, 0), (1, 1), (1, 2)]))  # L then straight
    assert not is_step_graph(G([(0, 0), (1, 0), (0, 1), (1, 1)]))  # a cycle
    assert not is_step_graph(G([(0, 0), (1, 1)]))  # disconnected
    assert not is_step_graph(G([(0, 0), (1, 0), (2, 0), (1, 1)]))  # a T


def test_disconnected_step_and_four_cycle_hand_examples():
    assert is_disconnected_step_graph(G([(0, 0), (1, 1)]))
    assert is_disconnected_step_graph(G([(0, 0), (1, 1), (2, 2), (3, 3)]))
    assert is_disconnected_step_graph(G([(0, 0), (-1, 1), (-2, 2)]))
    assert not is_disconnected_step_graph(G([(0, 0)]))  # |V'| > 1 fails
    assert not is_disconnected_step_graph(G([(0, 0), (2, 2)]))  # no diagonal neighbour
    assert not is_disconnected_step_graph(G([(0, 0), (1, 1), (2, 0)]))  # (0,0), (2,0) share a line
    assert not is_disconnected_step_graph(G([(0, 0), (1, 0)]))  # neighbours share a line
    assert is_four_cycle(G([(0, 0), (1, 0), (0, 1), (1, 1)]))
    assert not is_four_cycle(G([(0, 0), (1, 0), (1, 1), (2, 1)]))
    block = G([(x, y) for x in range(3) for y in range(2)])  # 2 x 3 block
    assert graph_kind(block) == "other"
    assert graph_kind(G([(0, 0), (1, 0), (2, 0)])) == "other"
    assert graph_kind(G([(0, 0), (1, 0), (1, 1)])) == "step"
    assert graph_kind(G([(5, 5)])) == "single"


@pytest.mark.parametrize("shape", [(3, 3), (3, 4), (4, 3), (2, 5)])
def test_graph_predicates_exhaustive_on_small_windows(shape):
    cells = [(x, y) for x in range(shape[0]) for y in range(shape[1])]
    for mask in range(1, 1 << len(cells)):
        S = [c for i, c in enumerate(cells) if mask >> i & 1]
        g = G(S)
        assert {frozenset(e) for e in g.edges} == {frozenset((v, w)) for v, w in combinations(S, 2) if d1(v, w) == 1}
        assert is_step_graph(g) == bf_is_step_graph(S), S
        assert is_disconnected_step_graph(g) == bf_is_disconnected_step_graph(S), S
        assert is_four_cycle(g) == bf_is_four_cycle(S), S
        assert graph_kind(g) == bf_kind(S), S


def test_induced_subgraph_edges():
    S = [(0, 0), (1, 0), (1, 1), (3, 3), (2, 0)]
    g = G(S)
    assert {frozenset(e) for e in g.edges} == {
        frozenset((v, w)) for v, w in combinations(S, 2) if d1(v, w) == 1
    }
    assert set(g.nodes) == set(S)


def test_hand_made_gm_examples():
    # step-graph of three nodes
    R = C([(2, 0), (0, 0), (0, 1)])
    assert minmax_nodes(R) == [(0, 0), (1, 0), (1, 1)] and gm_class(R) == "step"
    # disconnected step-graph
    R = C([(2, 0), (-1, 1)])
    assert minmax_nodes(R) == [(0, 0), (1, 1)] and gm_class(R) == "disconnected-step"
    # four-cycle (a pinwheel of four robots)
    R = C([(2, 1), (-1, 0), (1, -1), (0, 2)])
    assert minmax_nodes(R) == [(0, 0), (0, 1), (1, 0), (1, 1)] and gm_class(R) == "four-cycle"
    assert radius(R) == 3


@settings(max_examples=150)
@given(some_configurations)
def test_gm_against_bruteforce(R):
    V = bf_minmax_nodes(R)
    g = minmax_graph(R)
    assert set(g.nodes) == set(V)
    assert {frozenset(e) for e in g.edges} == {frozenset((v, w)) for v, w in combinations(V, 2) if d1(v, w) == 1}
    assert gm_class(R) == bf_kind(V)


def test_path_order_and_central_nodes():
    g = G([(1, 1), (0, 0), (1, 0), (2, 1)])
    assert path_order(g) == [(0, 0), (1, 0), (1, 1), (2, 1)]
    assert central_nodes(g) == [(1, 0), (1, 1)]
    g = G([(2, 2), (0, 0), (1, 1)])
    assert path_order(g) == [(0, 0), (1, 1), (2, 2)]
    assert central_nodes(g) == [(1, 1)]
    assert central_nodes(G([(4, 4)])) == [(4, 4)]
    with pytest.raises(ValueError):
        path_order(G([(0, 0), (1, 0), (2, 0)]))


# ------------------------------------------------------------------------------------------
# Centrality and Weber nodes (Section 3, Definition 15)
# ------------------------------------------------------------------------------------------


@settings(max_examples=150)
@given(some_configurations)
def test_centrality_and_weber_against_bruteforce(R):
    def c_weak(u):  # mu = 1 on every robot position (weak multiplicity), 0 elsewhere
        return sum(d1(v, u) for v in set(R.robots()))

    def c_true(u):
        return sum(d1(v, u) for v in R.robots())

    W = window(R, 3)
    for weak, c in ((True, c_weak), (False, c_true)):
        best = min(c(u) for u in W)
        assert weber_nodes(R, weak=weak) == sorted(u for u in W if c(u) == best)
        V = bf_minmax_nodes(R)
        bv = min(c(u) for u in V)
        assert weber_minmax_nodes(R, weak=weak) == sorted(u for u in V if c(u) == bv)
    for u in W[:10]:
        assert centrality(R, u) == c_weak(u) and centrality(R, u, weak=False) == c_true(u)


def test_weber_hand():
    # robots at 0, 1 (twice) and 4 on a line: weak centrality counts node (1,0) once
    R = C([(0, 0), (1, 0), (1, 0), (4, 0)])
    assert centrality(R, (1, 0)) == 1 + 0 + 3
    assert centrality(R, (1, 0), weak=False) == 1 + 0 + 0 + 3
    assert weber_nodes(R) == [(1, 0)]
    assert weber_nodes(R, weak=False) == [(1, 0)]
    assert weber_nodes(C([(0, 0), (4, 0)])) == [(x, 0) for x in range(5)]
    # among two min-max nodes, the one nearer the crowd
    R = C([(0, 0), (3, 0), (2, 1)])
    assert minmax_nodes(R) == [(1, 0), (2, 0)]
    assert (centrality(R, (1, 0)), centrality(R, (2, 0))) == (5, 4)
    assert weber_minmax_nodes(R) == [(2, 0)]
    assert weber_minmax_nodes(R, among=[(1, 0)]) == [(1, 0)]


# ------------------------------------------------------------------------------------------
# Co-boundary and its sides (Definitions 16-17)
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("k", range(0, 6))
def test_co_boundary_against_bruteforce(k):
    c = (2, -1)
    M = Diamond(c, k)
    cb = bf_perimeter(c, k - 1) if k >= 1 else set()
    assert co_boundary(M) == cb
    B, _, _ = bf_boundaries(c, k)
    for name in BOUNDARY_NAMES:
        side = {v for v in cb if any(d1(v, w) == 1 for w in B[name])}
        assert co_boundary_side(M, name) == side


def test_co_boundary_side_hand():
    M = Diamond((0, 0), 2)
    assert co_boundary(M) == {(1, 0), (0, 1), (-1, 0), (0, -1)}
    assert co_boundary_side(M, "UR") == {(1, 0), (0, 1)}
    assert co_boundary_side(M, "DL") == {(-1, 0), (0, -1)}
    M = Diamond((0, 0), 3)
    assert co_boundary_side(M, "UR") == {(2, 0), (1, 1), (0, 2)}


# ------------------------------------------------------------------------------------------
# Conditions C1, C2, C3 of Lemma 8
# ------------------------------------------------------------------------------------------


def bf_conditions_for(R, c, k):
    B, _, _ = bf_boundaries(c, k)
    robots = set(R.nodes)
    occ = {n for n in BOUNDARY_NAMES if B[n] & robots}

    def near(name):  # some robot within distance 1 of the boundary (as a set of nodes)
        return any(min(d1(v, b) for b in B[name]) <= 1 for v in robots)

    empty = set(BOUNDARY_NAMES) - occ
    c1 = len(occ) == 4
    c2 = len(occ) == 3 and all(near(e) for e in empty)
    opposite = {frozenset(("UR", "DL")), frozenset(("UL", "DR"))}
    c3 = len(occ) == 2 and frozenset(occ) in opposite and all(near(e) for e in empty)
    return c1, c2, c3


def test_conditions_hand_examples():
    M = Diamond((0, 0), 3)
    four = C([(2, 1), (-2, 1), (-2, -1), (2, -1)])
    assert (condition_c1(four, M), condition_c2(four, M), condition_c3(four, M)) == (True, False, False)
    # corners count for both of their boundaries: right and left corners occupy all four
    corners = C([(3, 0), (-3, 0)])
    assert condition_c1(corners, M)
    # C2: B_DR empty, a robot at distance 1 from it
    three_near = C([(2, 1), (-2, 1), (-2, -1), (1, -1)])
    assert (condition_c1(three_near, M), condition_c2(three_near, M)) == (False, True)
    three_far = C([(2, 1), (-2, 1), (-2, -1), (0, 0)])
    assert not condition_c2(three_far, M)
    # C3: B_UR and B_DL occupied, robots near B_UL and near B_DR
    opp = C([(2, 1), (-2, -1), (-1, 1), (1, -1)])
    assert (condition_c1(opp, M), condition_c2(opp, M), condition_c3(opp, M)) == (False, False, True)
    assert not condition_c3(C([(2, 1), (-2, -1), (-1, 1)]), M)  # nothing near B_DR
    assert not condition_c3(C([(2, 1), (-2, 1), (-1, -1), (1, -1)]), M)  # adjacent, not opposite
    assert within_distance_one_of(opp, M, "UL") == [(-1, 1)]
    # k = 1: the corners (0,1) and (-1,0) occupy B_UR, B_UL and B_DL; B_DR = {(1,0), (0,-1)}
    # is empty and the robot on the centre is at distance 1 from it
    small = C([(0, 1), (-1, 0), (0, 0)])
    M1 = Diamond((0, 0), 1)
    assert occupied_boundaries(small, M1) == {"UR", "UL", "DL"}
    assert condition_c2(small, M1) and conditions(small)["C2"]
    assert within_distance_one_of(small, M1, "DR") == [(0, 0)]
    # conditions(R) quantifies over MED(R): here the diamond above is the only MED
    for R, want in ((four, "C1"), (three_near, "C2"), (opp, "C3")):
        assert minmax_nodes(R) == [(0, 0)] and radius(R) == 3
        assert [n for n, v in conditions(R).items() if v] == [want]


@settings(max_examples=150)
@given(some_configurations)
def test_conditions_against_bruteforce(R):
    V = bf_minmax_nodes(R)
    k = bf_radius(R)
    per_med = [bf_conditions_for(R, c, k) for c in V]
    got = conditions(R)
    assert got == {f"C{i + 1}": any(t[i] for t in per_med) for i in range(3)}
    for c, t in zip(V, per_med):
        M = Diamond(c, k)
        assert (condition_c1(R, M), condition_c2(R, M), condition_c3(R, M)) == t


def test_conditions_seeded_loop_small_configurations():
    rng = random.Random(8)
    seen = {"C1": 0, "C2": 0, "C3": 0}
    for _ in range(1500):
        R = random_configuration(rng, max_nodes=5, span=3, shift=3)
        V = bf_minmax_nodes(R)
        k = bf_radius(R)
        per_med = [bf_conditions_for(R, c, k) for c in V]
        want = {f"C{i + 1}": any(t[i] for t in per_med) for i in range(3)}
        assert conditions(R) == want, R
        for n, v in want.items():
            seen[n] += v
    assert min(seen.values()) >= 5  # every condition is exercised
