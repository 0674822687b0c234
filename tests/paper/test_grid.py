"""Tests of verifier.paper.grid: the grid graph P x P, its point symmetries, and Definitions 1-3."""

from __future__ import annotations

from collections import deque
from itertools import product

from hypothesis import given, settings
from hypothesis import strategies as st

from strategies import ORTHOGONAL_MATRICES
from verifier.paper.grid import (
    BY_NAME,
    IDENTITY,
    SYMMETRIES,
    bounding_box,
    box_nodes,
    diagonals,
    line_h,
    line_v,
    linear_from_matrix,
    manhattan,
    neighbours,
    rotated,
    unrotated,
)

small = st.integers(-6, 6)
nodes = st.tuples(small, small)


def grid_adjacent(p, q) -> bool:
    """Adjacency in P x P: equal in one coordinate, consecutive integers in the other."""
    return (p[0] == q[0] and abs(p[1] - q[1]) == 1) or (p[1] == q[1] and abs(p[0] - q[0]) == 1)


def bfs_distance(s, t, pad=2) -> int:
    """Shortest-path length in the grid graph, by breadth-first search in a box around s, t."""
    lo_x, hi_x = min(s[0], t[0]) - pad, max(s[0], t[0]) + pad
    lo_y, hi_y = min(s[1], t[1]) - pad, max(s[1], t[1]) + pad
    dist = {s: 0}
    q = deque([s])
    while q:
        v = q.popleft()
        if v == t:
            return dist[v]
        for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            w = (v[0] + dx, v[1] + dy)
            if lo_x <= w[0] <= hi_x and lo_y <= w[1] <= hi_y and w not in dist:
                dist[w] = dist[v] + 1
                q.append(w)
    raise AssertionError("unreachable")


@settings(max_examples=150)
@given(nodes, nodes)
def test_manhattan_is_shortest_path_length(u, v):
    assert manhattan(u, v) == bfs_distance(u, v)


def test_manhattan_hand_values():
    assert manhattan((0, 0), (3, -4)) == 7
    assert manhattan((-2, 5), (-2, 5)) == 0
    assert manhattan((1, 1), (0, 0)) == 2


@given(nodes)
def test_neighbours_definition_3(v):
    # N(v): every node at distance exactly 1, searched in a window.
    expected = {w for w in product(range(v[0] - 3, v[0] + 4), range(v[1] - 3, v[1] + 4)) if bfs_distance(v, w) == 1}
    got = neighbours(v)
    assert len(got) == 4 and set(got) == expected
    assert all(grid_adjacent(v, w) for w in got)


@given(nodes)
def test_diagonals_definition_2(v):
    # D(v): distance 2 and on neither grid line of v (L_H(v) != L_H(v'), L_V(v) != L_V(v')).
    expected = {
        w
        for w in product(range(v[0] - 3, v[0] + 4), range(v[1] - 3, v[1] + 4))
        if bfs_distance(v, w) == 2 and w[0] != v[0] and w[1] != v[1]
    }
    got = diagonals(v)
    assert len(got) == 4 and set(got) == expected
    # the distance-2 nodes that do share a line with v are excluded
    assert (v[0] + 2, v[1]) not in got and (v[0], v[1] - 2) not in got


@given(nodes, nodes)
def test_grid_lines_definition_1(v, w):
    assert line_h(v).contains(w) == (w[1] == v[1])
    assert line_v(v).contains(w) == (w[0] == v[0])
    assert line_h(v) == line_h((v[0] + 7, v[1]))
    assert line_v(v) != line_h(v)


def test_symmetries_are_the_dihedral_group():
    mats = {(g.a, g.b, g.c, g.d) for g in SYMMETRIES}
    assert mats == set(ORTHOGONAL_MATRICES)
    assert len(SYMMETRIES) == 8 and len({g.name for g in SYMMETRIES}) == 8
    # names as documented: counter-clockwise rotations, reflections in the named axes
    e1, e2 = (1, 0), (0, 1)
    assert BY_NAME["rot90"](e1) == (0, 1) and BY_NAME["rot90"](e2) == (-1, 0)
    assert BY_NAME["rot270"](e1) == (0, -1)
    assert BY_NAME["rot180"]((2, 3)) == (-2, -3)
    assert BY_NAME["flip_x"]((2, 3)) == (-2, 3)  # vertical axis
    assert BY_NAME["flip_y"]((2, 3)) == (2, -3)  # horizontal axis
    assert BY_NAME["diag"]((2, 3)) == (3, 2)  # axis y = x
    assert BY_NAME["anti"]((2, 3)) == (-3, -2)  # axis y = -x
    orders = {g.name: g.order for g in SYMMETRIES}
    assert orders == {"id": 1, "rot90": 4, "rot180": 2, "rot270": 4, "flip_x": 2, "flip_y": 2, "diag": 2, "anti": 2}
    assert {g.name for g in SYMMETRIES if g.is_rotation} == {"id", "rot90", "rot180", "rot270"}


@given(st.sampled_from(SYMMETRIES), st.sampled_from(SYMMETRIES), nodes)
def test_compose_and_inverse(g, h, v):
    assert g.compose(h)(v) == g(h(v))
    assert g.inverse()(g(v)) == v
    assert g.compose(g.inverse()) is IDENTITY
    assert linear_from_matrix(g.a, g.b, g.c, g.d) is g


def test_symmetries_preserve_adjacency_and_every_automorphism_is_one():
    box = list(product(range(-3, 4), repeat=2))
    for g in SYMMETRIES:
        for p in box:
            for q in neighbours(p):
                assert grid_adjacent(g(p), g(q))
    # An automorphism fixing the origin is determined by the images of e1 and e2, which must be
    # neighbours of the origin on perpendicular lines: exactly 8 choices, all in SYMMETRIES.
    choices = []
    for a1, a2 in product(neighbours((0, 0)), repeat=2):
        if a1[0] * a2[0] + a1[1] * a2[1] == 0:
            choices.append((a1[0], a2[0], a1[1], a2[1]))
    assert sorted(choices) == sorted((g.a, g.b, g.c, g.d) for g in SYMMETRIES)


@given(nodes, nodes)
def test_rotated_coordinates(p, q):
    u, w = rotated(p)
    assert (u - w) % 2 == 0
    assert unrotated(u, w) == p
    up, wp = rotated(q)
    assert manhattan(p, q) == max(abs(u - up), abs(w - wp))


def test_unrotated_rejects_mixed_parity():
    import pytest

    with pytest.raises(ValueError):
        unrotated(1, 0)


@given(st.lists(nodes, min_size=1, max_size=8))
def test_bounding_box_and_box_nodes(vs):
    xmin, ymin, xmax, ymax = bounding_box(vs)
    assert xmin == min(x for x, _ in vs) and ymax == max(y for _, y in vs)
    inside = list(box_nodes(xmin, ymin, xmax, ymax))
    assert len(inside) == (xmax - xmin + 1) * (ymax - ymin + 1) == len(set(inside))
    assert set(vs) <= set(inside)
