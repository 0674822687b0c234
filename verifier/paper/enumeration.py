"""Every configuration inside a B x B box, each once up to the grid's automorphisms.

A configuration here is a set of robots on distinct nodes (the paper's initial
configurations).  Two sets are the same configuration when a grid automorphism (one of the 8
point symmetries of :data:`verifier.paper.grid.SYMMETRIES` followed by a translation) maps one onto
the other.  "Inside a B x B box" means: its minimum enclosing rectangle (MER) has at most B
columns and at most B rows.

Orderly generation (no global table of seen sets)
-------------------------------------------------
Every class has representatives whose MER is exactly ``w x h`` with ``w >= h`` (rotate by 90
degrees if needed), placed at the origin: cells ``(x, y)`` with ``0 <= x < w``, ``0 <= y < h``,
touching all four sides.  Two such placed sets are equivalent exactly when a symmetry of the
``w x h`` rectangle maps one onto the other: the Klein group {id, rot180, flip_x, flip_y}
when ``w > h``, all 8 symmetries when ``w == h`` (any automorphism between two sets with the
same MER maps the MER onto the MER).  Cells are numbered row by row (``i = y * w + x``); a
placed set is a sorted tuple of cell numbers, and it is *canonical* when it is the
lexicographically least among its images under that group.  Generating the n-subsets in
lexicographic order and keeping the canonical ones that touch all four sides yields every
class exactly once.

Order (deterministic): by number of robots n, then by the MER's longer side s, then by the
shorter side h, then lexicographically.  The first configuration of this order that has a
property is therefore one with the fewest robots and, among those, the smallest box.

Independent check: :func:`burnside_counts` counts the same classes by Burnside's lemma
(orbits = average number of fixed sets), with inclusion-exclusion over the sides that a set
avoids; tests compare both with a naive count (every subset of the box, deduplicated by
:func:`verifier.paper.symmetry.canonical_form`).
"""

from __future__ import annotations

from functools import lru_cache
from itertools import combinations
from math import comb
from typing import Callable, Iterator

from .configuration import Configuration
from .grid import SYMMETRIES, Linear

KLEIN = ("id", "rot180", "flip_x", "flip_y")
"""The symmetries of a non-square rectangle (they keep the orientation of its sides)."""


def rectangle_group(w: int, h: int) -> list[Linear]:
    """The point symmetries mapping a ``w x h`` rectangle onto itself (after translation)."""
    if w == h:
        return list(SYMMETRIES)
    return [g for g in SYMMETRIES if g.name in KLEIN]


@lru_cache(maxsize=None)
def cell_permutations(w: int, h: int) -> tuple[tuple[int, ...], ...]:
    """For each non-identity symmetry of the ``w x h`` rectangle, the permutation of cell
    numbers (``i = y * w + x``) it induces once its image is translated back into place."""
    perms = []
    cells = [(x, y) for y in range(h) for x in range(w)]
    for g in rectangle_group(w, h):
        if g.name == "id":
            continue
        img = [g(c) for c in cells]
        mx = min(p[0] for p in img)
        my = min(p[1] for p in img)
        perm = []
        for px, py in img:
            x, y = px - mx, py - my
            assert 0 <= x < w and 0 <= y < h
            perm.append(y * w + x)
        perms.append(tuple(perm))
    return tuple(perms)


def _side_masks(w: int, h: int) -> tuple[int, int, int, int]:
    left = right = bottom = top = 0
    for y in range(h):
        left |= 1 << (y * w)
        right |= 1 << (y * w + w - 1)
    for x in range(w):
        bottom |= 1 << x
        top |= 1 << ((h - 1) * w + x)
    return left, right, bottom, top


def sets_to_scan(w: int, h: int, n: int) -> int:
    """How many n-subsets of the ``w x h`` rectangle the generator looks at."""
    return comb(w * h, n)


def canonical_sets(w: int, h: int, n: int, tick: Callable[[int], None] | None = None) -> Iterator[tuple[int, ...]]:
    """The canonical n-subsets (sorted cell numbers) with MER exactly ``w x h`` (``w >= h``),
    in lexicographic order.  ``tick(k)`` is called now and then with the number of subsets
    looked at since the last call (for a progress bar)."""
    assert w >= h >= 1
    if n < 1 or n > w * h:
        return
    left, right, bottom, top = _side_masks(w, h)
    perms = cell_permutations(w, h)
    bits = [1 << i for i in range(w * h)]
    pending = 0
    for combo in combinations(range(w * h), n):
        pending += 1
        if pending >= 4096 and tick is not None:
            tick(pending)
            pending = 0
        # bottom row: the smallest cell is in row 0; top row: the largest in row h - 1
        if combo[0] >= w or combo[-1] < (h - 1) * w:
            continue
        mask = 0
        for i in combo:
            mask |= bits[i]
        if not (mask & left and mask & right):
            continue
        canonical = True
        for p in perms:
            img = sorted([p[i] for i in combo])
            if tuple(img) < combo:
                canonical = False
                break
        if canonical:
            yield combo
    if tick is not None and pending:
        tick(pending)


def to_configuration(w: int, combo: tuple[int, ...]) -> Configuration:
    return Configuration([(i % w, i // w) for i in combo])


def shapes(side: int) -> list[tuple[int, int]]:
    """The MER shapes ``(w, h)`` with longer side exactly ``side``, shorter side increasing."""
    return [(side, h) for h in range(1, side + 1)]


def robot_counts(box: int, robots: tuple[int, int] | None = None, min_robots: int = 1) -> tuple[int, int]:
    """The inclusive range of robot counts to enumerate in a ``box x box`` box (may be empty:
    lo > hi)."""
    lo, hi = robots if robots is not None else (1, box * box)
    return max(lo, min_robots, 1), min(hi, box * box)


def total_to_scan(box: int, lo: int, hi: int) -> int:
    """How many subsets :func:`configurations` looks at for robot counts lo..hi."""
    return sum(sets_to_scan(w, h, n) for n in range(lo, hi + 1) for s in range(1, box + 1) for w, h in shapes(s))


_CACHE: dict[tuple[int, int, int], tuple[Configuration, ...]] = {}
_CACHE_LIMIT = 250_000  # configurations kept per shape (memory bound)


def configurations(
    box: int, lo: int = 1, hi: int | None = None, tick: Callable[[int], None] | None = None
) -> Iterator[tuple[int, int, Configuration]]:
    """Every configuration with lo..hi robots whose MER fits in a ``box x box`` box, once up
    to translations and the 8 grid symmetries, as ``(n, s, R)`` with n robots and longer MER
    side s, in the deterministic order of the module docstring.

    Each representative is placed with its MER's lower-left corner at (0, 0) and width >=
    height.  Results per shape are cached in memory (so running many claims at the same
    box enumerates once)."""
    if hi is None:
        hi = box * box
    for n in range(max(lo, 1), min(hi, box * box) + 1):
        for s in range(1, box + 1):
            for w, h in shapes(s):
                if n > w * h:
                    continue
                key = (w, h, n)
                cached = _CACHE.get(key)
                if cached is not None:
                    if tick is not None:
                        tick(sets_to_scan(w, h, n))
                    for R in cached:
                        yield n, s, R
                    continue
                keep = sets_to_scan(w, h, n) <= 8 * _CACHE_LIMIT
                found = []
                complete = False
                try:
                    for combo in canonical_sets(w, h, n, tick):
                        R = to_configuration(w, combo)
                        if keep:
                            found.append(R)
                        yield n, s, R
                    complete = True
                finally:
                    if keep and complete:
                        _CACHE[key] = tuple(found)


def count_classes(box: int, lo: int = 1, hi: int | None = None) -> dict[int, int]:
    """Number of classes per robot count, by the generator."""
    out: dict[int, int] = {}
    for n, _, _ in configurations(box, lo, hi):
        out[n] = out.get(n, 0) + 1
    return out


# ---------------------------------------------------------------------------------------
# Burnside: an independent count
# ---------------------------------------------------------------------------------------
def _poly_mul(a: list[int], b: list[int]) -> list[int]:
    out = [0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        if x:
            for j, y in enumerate(b):
                out[i + j] += x * y
    return out


def burnside_shape_counts(w: int, h: int) -> list[int]:
    """Classes of sets with MER exactly ``w x h`` (``w >= h``), by number of robots
    (index n of the list), by Burnside's lemma.

    For a symmetry g of the rectangle, a g-invariant set is a union of g-orbits of cells; it
    touches all four sides iff, by inclusion-exclusion over the set A of sides it avoids,
    sum_A (-1)^|A| prod over orbits meeting no side of A of (1 + t^|orbit|).  The number of
    classes is the average over the group."""
    group = rectangle_group(w, h)
    cells = [(x, y) for y in range(h) for x in range(w)]
    sides = [
        lambda c: c[0] == 0,
        lambda c: c[0] == w - 1,
        lambda c: c[1] == 0,
        lambda c: c[1] == h - 1,
    ]
    total = [0] * (w * h + 1)
    for g in group:
        img = [g(c) for c in cells]
        mx = min(p[0] for p in img)
        my = min(p[1] for p in img)
        mapping = {c: (p[0] - mx, p[1] - my) for c, p in zip(cells, img)}
        seen: set = set()
        orbits = []
        for c in cells:
            if c in seen:
                continue
            orb = [c]
            seen.add(c)
            d = mapping[c]
            while d != c:
                orb.append(d)
                seen.add(d)
                d = mapping[d]
            orbits.append(orb)
        for mask in range(16):
            avoided = [sides[i] for i in range(4) if mask >> i & 1]
            poly = [1]
            for orb in orbits:
                if any(f(c) for f in avoided for c in orb):
                    continue
                factor = [0] * (len(orb) + 1)
                factor[0] = factor[len(orb)] = 1
                poly = _poly_mul(poly, factor)
            sign = -1 if bin(mask).count("1") % 2 else 1
            for n, coeff in enumerate(poly):
                total[n] += sign * coeff
    assert all(t % len(group) == 0 for t in total)
    return [t // len(group) for t in total]


def burnside_counts(box: int) -> dict[int, int]:
    """Classes of sets fitting in a ``box x box`` box, by number of robots (Burnside)."""
    out: dict[int, int] = {}
    for s in range(1, box + 1):
        for w, h in shapes(s):
            for n, c in enumerate(burnside_shape_counts(w, h)):
                if c:
                    out[n] = out.get(n, 0) + c
    return out
