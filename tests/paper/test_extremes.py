"""The quantities computed from the rotated extremes and the medians (verifier.paper.extremes
and the counting methods of RotatedBox) against the literal definitions, which stay the
reference: random configurations, the 8 grid symmetries and translations, hand examples at
coordinates far beyond any box that could be scanned (issue 18, item 4)."""

from __future__ import annotations

from itertools import product

import pytest
from hypothesis import given, settings

from strategies import configurations, d1, grid_symmetries, some_configurations, translations
from verifier.paper.configuration import Configuration
from verifier.paper.definitions import (
    BOUNDARY_NAMES,
    Diamond,
    RotatedBox,
    boundary,
    box_graph_kind,
    centers_box,
    conditions,
    distance_to_boundary,
    gm_class,
    graph_kind,
    induced_grid_subgraph,
    intersection_of_meds_nodes,
    intersection_rectangle,
    minmax_nodes,
    num_minmax,
    radius,
    weber_minmax_nodes,
    weber_nodes,
)
from verifier.paper.extremes import (
    Centrality,
    TooLarge,
    condition_candidates,
    conditions_fast,
    median_interval,
    weber_minmax_nodes_fast,
    weber_minmax_segments,
    weber_nodes_fast,
    weber_rectangle,
)
from verifier.paper.grid import manhattan, rotated
from verifier.paper.symmetry import frame_strings, key_frames


def image(R: Configuration, g, t) -> Configuration:
    return R.map(g, t)


# ------------------------------------------------------------------------------------------
# RotatedBox: counting and tightening without listing
# ------------------------------------------------------------------------------------------
def test_box_count_tight_and_kind_on_every_small_box():
    for u_lo, w_lo in product(range(-2, 2), repeat=2):
        for du, dw in product(range(-1, 6), repeat=2):
            box = RotatedBox(u_lo, u_lo + du, w_lo, w_lo + dw)
            nodes = box.nodes()
            assert box.count() == len(nodes) and box.is_empty() == (not nodes)
            if not nodes:
                with pytest.raises(ValueError):
                    box.tight()
                continue
            t = box.tight()
            us, ws = [rotated(v)[0] for v in nodes], [rotated(v)[1] for v in nodes]
            assert (t.u_lo, t.u_hi, t.w_lo, t.w_hi) == (min(us), max(us), min(ws), max(ws))
            assert sorted(t.nodes()) == sorted(nodes)
            assert box_graph_kind(box) == graph_kind(induced_grid_subgraph(nodes)), box


def test_distance_to_boundary_against_its_nodes():
    for c, k in product([(0, 0), (2, -1)], range(0, 5)):
        M = Diamond(c, k)
        for v in product(range(-8, 9), repeat=2):
            for name in BOUNDARY_NAMES:
                assert distance_to_boundary(v, M, name) == min(manhattan(v, b) for b in boundary(M, name))


# ------------------------------------------------------------------------------------------
# fast against literal, on random configurations (multiplicities included)
# ------------------------------------------------------------------------------------------
@settings(max_examples=300)
@given(some_configurations)
def test_fast_quantities_equal_the_definitions(R):
    assert num_minmax(R) == len(minmax_nodes(R))
    assert set(intersection_rectangle(R).nodes()) == intersection_of_meds_nodes(R)
    assert gm_class(R) == graph_kind(induced_grid_subgraph(minmax_nodes(R)))
    for weak in (True, False):
        assert weber_nodes_fast(R, weak) == weber_nodes(R, weak)
        assert weber_minmax_nodes_fast(R, weak) == weber_minmax_nodes(R, weak=weak)
        c = Centrality(R, weak)
        for v in minmax_nodes(R)[:5]:
            assert c(v) == sum(d1(u, v) * (1 if weak else m) for u, m in R.items())
    assert conditions_fast(R) == conditions(R)


@settings(max_examples=150)
@given(configurations(max_mult=1, max_nodes=12, span=8))
def test_conditions_need_only_the_candidate_meds(R):
    """Every MED on which C1, C2 or C3 holds is among condition_candidates (not only the
    any() over them): the argument of its docstring, checked MED by MED."""
    from verifier.paper.definitions import condition_c1, condition_c2, condition_c3

    k = radius(R)
    cands = set(condition_candidates(R))
    assert cands <= {Diamond(v, k) for v in minmax_nodes(R)}
    for v in minmax_nodes(R):
        M = Diamond(v, k)
        if condition_c1(R, M) or condition_c2(R, M) or condition_c3(R, M):
            assert M in cands


@settings(max_examples=150)
@given(some_configurations, grid_symmetries, translations)
def test_fast_quantities_follow_the_grid_automorphisms(R, g, t):
    S = image(R, g, t)

    def img(v):
        x, y = g(v)
        return (x + t[0], y + t[1])

    assert radius(S) == radius(R) and num_minmax(S) == num_minmax(R) and gm_class(S) == gm_class(R)
    assert sorted(weber_rectangle(S).nodes()) == sorted(img(v) for v in weber_rectangle(R).nodes())
    assert weber_minmax_nodes_fast(S) == sorted(img(v) for v in weber_minmax_nodes_fast(R))
    assert conditions_fast(S) == conditions_fast(R)
    assert sorted(intersection_rectangle(S).nodes()) == sorted(img(v) for v in intersection_rectangle(R).nodes())


def test_median_interval_hand():
    assert median_interval([5]) == (5, 5)
    assert median_interval([0, 10]) == (0, 10)  # an even count: every t between the two
    assert median_interval([0, 10, 3]) == (3, 3)
    assert median_interval([0, 10], [3, 1]) == (0, 0)  # weights: 0 counts three times
    assert median_interval([0, 10], [2, 2]) == (0, 10)


# ------------------------------------------------------------------------------------------
# configuration view: sparse frames order as the dense strings
# ------------------------------------------------------------------------------------------
@settings(max_examples=200)
@given(some_configurations)
def test_frame_order_key_orders_as_the_strings(R):
    fs = frame_strings(R)
    by_key = sorted(range(len(fs)), key=lambda i: (fs[i].order_key(), i))
    by_string = sorted(range(len(fs)), key=lambda i: (fs[i].string, i))
    assert [fs[i].string for i in by_key] == [fs[i].string for i in by_string]
    best = max(f.string for f in fs)
    assert {f.g.name for f in key_frames(R)} == {f.g.name for f in fs if f.string == best}


# ------------------------------------------------------------------------------------------
# far-away robots: answers by hand, which no scan of the box could give
# ------------------------------------------------------------------------------------------
def test_two_robots_far_apart_on_a_line():
    N = 99_999_999_999  # odd: the middle falls between two nodes
    R = Configuration([(N, 0), (0, 0)])
    assert radius(R) == (N + 1) // 2
    assert minmax_nodes(R) == [((N - 1) // 2, 0), ((N + 1) // 2, 0)] and gm_class(R) == "step"
    r = weber_rectangle(R)  # every node of the segment between them
    assert (r.xmin, r.xmax, r.ymin, r.ymax) == (0, N, 0, 0)
    with pytest.raises(TooLarge):
        weber_nodes_fast(R)
    assert weber_minmax_nodes_fast(R) == minmax_nodes(R)
    assert conditions_fast(R) == {"C1": False, "C2": False, "C3": False}


def test_two_robots_far_apart_on_a_diagonal():
    N = 10**7
    R = Configuration([(0, 0), (N, N)])
    # V_M: the N + 1 nodes of the anti-diagonal x + y = N between the axes
    assert radius(R) == N and num_minmax(R) == N + 1
    assert centers_box(R).tight() == RotatedBox(N, N, -N, N)
    assert gm_class(R) == "disconnected-step"
    best, segs = weber_minmax_segments(R)
    # every node of that anti-diagonal is at total distance 2N from the two robots
    assert best == 2 * N and [s.to_json() for s in segs] == [
        {"from": [0, N], "to": [N, 0], "step": [1, -1], "count": N + 1}]
    assert intersection_rectangle(R) == RotatedBox(0, 2 * N, 0, 0)


def test_classes_count_instead_of_listing():
    from verifier.paper.classes import algorithm_class, in_U

    N = 10**7
    R = Configuration([(0, 0), (N, N)])
    # a half-turn about (N/2, N/2), the middle of an odd number of min-max nodes: I4
    assert algorithm_class(R) == "I4" and not in_U(R, "literal")
    # the same robots on a line: two min-max nodes and an edge-centred half-turn (partitive)
    R = Configuration([(0, 0), (99_999_999_999, 0)])
    assert algorithm_class(R) == "I4" and in_U(R, "partitive") and not in_U(R, "literal")
