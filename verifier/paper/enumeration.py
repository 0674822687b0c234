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
def cycles(perm) -> list[list]:
    """The cycles of a permutation given as a tuple (of 0..n-1) or a dict, each from its first
    element in the order of the keys."""
    keys = range(len(perm)) if isinstance(perm, tuple) else list(perm)
    seen: set = set()
    out = []
    for i in keys:
        if i in seen:
            continue
        cyc = [i]
        seen.add(i)
        j = perm[i]
        while j != i:
            cyc.append(j)
            seen.add(j)
            j = perm[j]
        out.append(cyc)
    return out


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
        orbits = cycles(mapping)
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


# ---------------------------------------------------------------------------------------
# The symmetric configurations alone
# ---------------------------------------------------------------------------------------
def _bit_permuters(w: int, h: int) -> tuple[tuple[tuple[list[int], ...], ...], ...]:
    """For each permutation of :func:`cell_permutations`, byte tables mapping a cell bitmask
    to the bitmask of its image: ``img = OR_j table[j][(mask >> 8 j) & 255]``."""
    n = w * h
    chunks = (n + 7) // 8
    out = []
    for perm in cell_permutations(w, h):
        tables = []
        for j in range(chunks):
            table = [0] * 256
            for byte in range(256):
                m = 0
                for b in range(8):
                    i = 8 * j + b
                    if byte >> b & 1 and i < n:
                        m |= 1 << perm[i]
                table[byte] = m
            tables.append(table)
        out.append(tuple(tables))
    return tuple(out)




def symmetric_sets(w: int, h: int, lo: int = 1, hi: int | None = None,
                   tick: Callable[[int], None] | None = None) -> Iterator[tuple[int, ...]]:
    """The canonical sets of :func:`canonical_sets` (MER exactly ``w x h``, ``w >= h``, lo..hi
    cells) that a non-identity symmetry of the rectangle maps onto themselves.

    A set with an automorphism is invariant under that automorphism, which maps its MER onto
    itself: so it is a union of cycles of one of the permutations of
    :func:`cell_permutations`.  For each permutation p in turn, every union of p's cycles is
    looked at (2^cycles of them, in Gray-code order; far fewer than the 2^(w h) subsets
    :func:`canonical_sets` scans) and kept when it touches the four sides, is canonical (no
    image under the rectangle's group is lexicographically smaller) and no earlier
    permutation of the list maps it onto itself (so that a set with several symmetries is
    produced once).  Bitmasks: for two sets of equal size, the sorted tuples compare as the
    lowest cell of their symmetric difference says.  The order is deterministic but not
    lexicographic; nothing is kept in memory."""
    assert w >= h >= 1
    n_cells = w * h
    hi = n_cells if hi is None else min(hi, n_cells)
    left, right, bottom, top = _side_masks(w, h)
    perms = cell_permutations(w, h)
    permuters = _bit_permuters(w, h)
    chunks = range((n_cells + 7) // 8)
    for gi, perm in enumerate(perms):
        cyc = cycles(perm)
        cmask = [sum(1 << i for i in c) for c in cyc]
        csize = [len(c) for c in cyc]
        mask = size = 0
        total = 1 << len(cyc)
        for step in range(1, total):
            # Gray code: flip the cycle of the lowest set bit of step
            b = (step & -step).bit_length() - 1
            mask ^= cmask[b]
            size += csize[b] if mask & cmask[b] else -csize[b]
            if tick is not None and step % 65536 == 0:
                tick(65536)
            if not (lo <= size <= hi):
                continue
            if not (mask & left and mask & right and mask & bottom and mask & top):
                continue
            keep = True
            for j, tables in enumerate(permuters):
                if j == gi:
                    continue
                img = 0
                for c in chunks:
                    img |= tables[c][(mask >> (8 * c)) & 255]
                if img == mask:
                    if j < gi:
                        keep = False
                        break
                    continue
                d = img ^ mask
                if img & d & -d:  # the image is lexicographically smaller
                    keep = False
                    break
            if keep:
                yield tuple(i for i in range(n_cells) if mask >> i & 1)
        if tick is not None:
            tick((total - 1) % 65536)


def symmetric_configurations(
    box: int, lo: int = 1, hi: int | None = None, tick: Callable[[int], None] | None = None
) -> Iterator[tuple[int, int, Configuration]]:
    """Every configuration of :func:`configurations` (same bound, same representatives) that
    has a non-trivial automorphism, as ``(n, s, R)``; ordered by the longer MER side s, the
    shorter side, then as :func:`symmetric_sets` produces them (not by n first).  Configurations without
    automorphisms are skipped without being looked at, which makes boxes reachable where
    :func:`configurations` is not (box 6: about 10^7 unions of cycles against 6.9 10^10
    subsets).  ``tick`` receives numbers of unions looked at."""
    if hi is None:
        hi = box * box
    for s in range(1, box + 1):
        for w, h in shapes(s):
            for combo in symmetric_sets(w, h, max(lo, 1), hi, tick):
                yield len(combo), s, to_configuration(w, combo)


def symmetric_sets_to_scan(box: int) -> int:
    """How many unions of cycles :func:`symmetric_configurations` looks at in a box."""
    total = 0
    for s in range(1, box + 1):
        for w, h in shapes(s):
            for perm in cell_permutations(w, h):
                total += (1 << len(cycles(perm))) - 1
    return total


# ---------------------------------------------------------------------------------------
# The configurations of one class (I1-I4, U of Section 4)
# ---------------------------------------------------------------------------------------
GENERATORS = {
    "I4": ("rot180",),
    "I3": ("flip_x", "flip_y", "diag", "anti"),
    "U": ("rot90", "rot180", "rot270", "flip_x", "flip_y", "diag", "anti"),
}
"""For each class whose members all have a non-trivial automorphism, the symmetries of the
rectangle one of which fixes every member (placed at the origin as in
:func:`canonical_sets`).  An automorphism maps the MER onto itself, so it is one of the
rectangle's symmetries.  I4 (a rotation): a rotation by 90 or 270 degrees squares to the
half-turn, so every I4 configuration is fixed by ``rot180``.  I3 (a single line of
symmetry): fixed by one of the reflections.  U (Corollaries 2-4, literal reading): every
item asks for a reflection or a rotation.  I1 and I2 have asymmetric members: no generator,
they are filtered out of :func:`configurations`."""

CLASS_METHODS = ("auto", "orbits", "filter")


def rectangle_symmetry_names(w: int, h: int) -> tuple[str, ...]:
    """The names of the non-identity symmetries of the ``w x h`` rectangle, in the order of
    :func:`cell_permutations`."""
    return tuple(g.name for g in rectangle_group(w, h) if g.name != "id")


def _unions_of_size(sizes: list[int], n: int) -> Iterator[tuple[int, ...]]:
    """The sets of indices of ``sizes`` (cycle lengths) whose lengths add up to n, in
    lexicographic order of the index tuples."""
    m = len(sizes)
    suffix = [0] * (m + 1)
    for i in range(m - 1, -1, -1):
        suffix[i] = suffix[i + 1] + sizes[i]
    chosen: list[int] = []

    def rec(i: int, left: int):
        if left == 0:
            yield tuple(chosen)
            return
        if i == m or suffix[i] < left:
            return
        if sizes[i] <= left:
            chosen.append(i)
            yield from rec(i + 1, left - sizes[i])
            chosen.pop()
        yield from rec(i + 1, left)

    return rec(0, n)


def invariant_sets(w: int, h: int, n: int, generators: tuple[str, ...]) -> list[tuple[int, ...]]:
    """The canonical n-subsets of :func:`canonical_sets` (MER exactly ``w x h``, ``w >= h``)
    that one of the named symmetries of the rectangle maps onto itself, in lexicographic
    order (the order of :func:`canonical_sets`).

    Generated from the orbits: a set fixed by g is a union of g's cycles of cells, so for each
    generator g the unions of cycles with n cells in all are formed directly (far fewer than
    the C(w h, n) subsets :func:`canonical_sets` scans: for the half-turn of a 7 x 7 box and 9
    robots, 32,000 unions against 2.9 10^8 subsets) and kept when they touch the four sides
    and are lexicographically least among their images; a set fixed by several generators is
    produced by each of them and kept once."""
    assert w >= h >= 1
    names = rectangle_symmetry_names(w, h)
    perms = cell_permutations(w, h)
    left, right, bottom, top = _side_masks(w, h)
    found: set[tuple[int, ...]] = set()
    for gname in generators:
        if gname not in names:
            continue
        cyc = cycles(perms[names.index(gname)])
        sizes = [len(c) for c in cyc]
        for pick in _unions_of_size(sizes, n):
            combo = tuple(sorted(i for j in pick for i in cyc[j]))
            mask = 0
            for i in combo:
                mask |= 1 << i
            if not (mask & left and mask & right and mask & bottom and mask & top):
                continue
            if any(tuple(sorted(p[i] for i in combo)) < combo for p in perms):
                continue
            found.add(combo)
    return sorted(found)


def class_configurations(
    box: int, cls: str, lo: int = 1, hi: int | None = None, method: str = "auto",
    tick: Callable[[int], None] | None = None,
) -> Iterator[tuple[int, int, Configuration]]:
    """The configurations of :func:`configurations` (same bound, same representatives, same
    order: robots, longer MER side, shorter side, lexicographic) whose class
    (:func:`verifier.paper.classes.configuration_class`, U under the literal reading) is
    ``cls``, as ``(n, s, R)``.

    ``method``: ``orbits`` builds the candidates of a symmetric class (I3, I4, U) from the
    orbits of the symmetries of :data:`GENERATORS` (:func:`invariant_sets`) and classifies
    only those; ``filter`` classifies every configuration of :func:`configurations` (the
    independent method, and the only one for I1 and I2, which have asymmetric members);
    ``auto`` is ``orbits`` where it applies.  ``tick`` (filter only) as in
    :func:`configurations`."""
    from .classes import CLASSES, configuration_class

    if cls not in CLASSES:
        raise ValueError(f"unknown class {cls!r} (one of {', '.join(CLASSES)})")
    if method not in CLASS_METHODS:
        raise ValueError(f"unknown method {method!r} (one of {', '.join(CLASS_METHODS)})")
    if method == "orbits" and cls not in GENERATORS:
        raise ValueError(f"class {cls} has asymmetric configurations: only the filter method enumerates it")
    if hi is None:
        hi = box * box
    if method == "filter" or cls not in GENERATORS:
        for n, s, R in configurations(box, lo, hi, tick):
            if configuration_class(R) == cls:
                yield n, s, R
        return
    for n in range(max(lo, 1), min(hi, box * box) + 1):
        for s in range(1, box + 1):
            for w, h in shapes(s):
                if n > w * h:
                    continue
                for combo in invariant_sets(w, h, n, GENERATORS[cls]):
                    R = to_configuration(w, combo)
                    if configuration_class(R) == cls:
                        yield n, s, R
