"""The enumeration of configurations up to symmetry (verifier.paper.enumeration) against two
independent counts: a naive one (every subset of the box, deduplicated by a canonical form
computed here from scratch) and Burnside's lemma."""

from __future__ import annotations

import random
from itertools import combinations

import pytest

from verifier.paper import enumeration as en
from verifier.paper.configuration import Configuration
from verifier.paper.grid import SYMMETRIES
from verifier.paper.symmetry import canonical_form

# the 8 point symmetries as plain matrices, written out here (not taken from the library)
_MATRICES = [(1, 0, 0, 1), (0, -1, 1, 0), (-1, 0, 0, -1), (0, 1, -1, 0),
             (-1, 0, 0, 1), (1, 0, 0, -1), (0, 1, 1, 0), (0, -1, -1, 0)]


def naive_key(cells) -> tuple:
    """Least sorted tuple over the 8 images, each translated to touch x = 0 and y = 0."""
    best = None
    for a, b, c, d in _MATRICES:
        img = [(a * x + b * y, c * x + d * y) for x, y in cells]
        mx = min(p[0] for p in img)
        my = min(p[1] for p in img)
        key = tuple(sorted((x - mx, y - my) for x, y in img))
        if best is None or key < best:
            best = key
    return best


def naive_counts(box: int) -> dict[int, int]:
    """Classes of every non-empty subset of the box, by a bitmask canonical form: the least
    of the 8 images (as integers, bit y * box + x), each shifted to touch x = 0 and y = 0.
    Images of a mask are built from per-row lookup tables."""
    B = box
    cells = [(x, y) for y in range(B) for x in range(B)]
    tables = []
    for a, b, c, d in _MATRICES:
        img = {(x, y): (a * x + b * y, c * x + d * y) for x, y in cells}
        mx = min(p[0] for p in img.values())
        my = min(p[1] for p in img.values())
        bit = {v: 1 << ((p[1] - my) * B + (p[0] - mx)) for v, p in img.items()}
        tables.append([[sum(bit[(x, y)] for x in range(B) if nib >> x & 1) for nib in range(1 << B)]
                       for y in range(B)])
    left = sum(1 << (y * B) for y in range(B))
    bottom = (1 << B) - 1
    row = (1 << B) - 1
    seen: dict[int, set] = {}
    for mask in range(1, 1 << (B * B)):
        nibs = [(mask >> (y * B)) & row for y in range(B)]
        best = None
        for t in tables:
            m = 0
            for y in range(B):
                m |= t[y][nibs[y]]
            while not m & left:
                m >>= 1
            while not m & bottom:
                m >>= B
            if best is None or m < best:
                best = m
        seen.setdefault(bin(mask).count("1"), set()).add(best)
    return {n: len(s) for n, s in seen.items()}


def test_box_2_by_hand():
    # 1 robot; 2 robots adjacent or diagonal; 3 robots an L; 4 robots the square
    assert en.count_classes(2) == {1: 1, 2: 2, 3: 1, 4: 1}
    assert en.burnside_counts(2) == {1: 1, 2: 2, 3: 1, 4: 1}


@pytest.mark.parametrize("box", [2, 3, 4])
def test_generator_matches_naive_and_burnside(box):
    gen = en.count_classes(box)
    assert gen == naive_counts(box)
    assert gen == en.burnside_counts(box)


def test_box_5_small_counts_match_burnside():
    gen = en.count_classes(5, 1, 5)
    b = en.burnside_counts(5)
    assert gen == {n: b[n] for n in range(1, 6)}
    # by hand: the full box; the full box minus one cell, one of the 6 orbits of cells of the
    # 5x5 square (corner, edge next to a corner, edge middle, (1,1), (2,1), centre)
    assert b[25] == 1 and b[24] == 6


def test_each_class_once_inside_the_box_in_order():
    seen = set()
    last = (0, 0)
    for n, s, R in en.configurations(4):
        assert R.n == n == len(R) and not R.has_multiplicity()
        xs = [v[0] for v in R.nodes]
        ys = [v[1] for v in R.nodes]
        assert min(xs) == 0 and min(ys) == 0
        assert max(xs) + 1 == s >= max(ys) + 1  # width = longer side
        key = naive_key(R.nodes)
        assert key not in seen
        seen.add(key)
        assert (n, s) >= last  # fewest robots first, then the smallest box
        last = (n, s)


def test_every_subset_is_represented_and_invariance():
    reps = {canonical_form(R) for _, _, R in en.configurations(4, 1, 7)}
    rng = random.Random(5)
    cells = [(x, y) for x in range(4) for y in range(4)]
    for _ in range(200):
        R = Configuration(rng.sample(cells, rng.randint(1, 7)))
        g = rng.choice(SYMMETRIES)
        img = R.map(g, (rng.randint(-9, 9), rng.randint(-9, 9)))
        assert canonical_form(img) in reps


def test_deterministic_and_cached_same_order():
    en._CACHE.clear()
    first = [R for _, _, R in en.configurations(3)]
    second = [R for _, _, R in en.configurations(3)]  # served from the cache
    assert first == second and len(first) == 85


def test_canonical_sets_are_least_images():
    w, h = 3, 2
    perms = en.cell_permutations(w, h)
    assert len(perms) == 3  # Klein group minus the identity
    for combo in en.canonical_sets(w, h, 3):
        for p in perms:
            assert tuple(sorted(p[i] for i in combo)) >= combo


def test_robot_counts_and_scan_totals():
    assert en.robot_counts(3) == (1, 9)
    assert en.robot_counts(3, (2, 20), min_robots=4) == (4, 9)
    assert en.robot_counts(2, None, min_robots=9) == (9, 4)  # empty range
    # every subset of each exact shape, summed: 2^1 + 2^2 + 2^4 - 3 empties for box 2
    assert en.total_to_scan(2, 1, 4) == sum(len(list(combinations(range(w * h), n)))
                                            for w, h in [(1, 1), (2, 1), (2, 2)] for n in range(1, 5))
