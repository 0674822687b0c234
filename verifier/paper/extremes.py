"""Quantities of one configuration computed from its extremes and medians, never by scanning
its box: what ``verify analyze`` prints, at any size of coordinates.

The literal definitions of :mod:`verifier.paper.definitions` look at every node of the
minimum enclosing rectangle (the Weber nodes) or every minimal enclosing diamond (the
conditions of Lemma 8).  With two robots 10^11 apart that is 10^11 nodes.  The functions
here give the same answers from

* the rotated extremes u = x + y, w = x - y of the robots: the radius and V_M (a box in
  rotated coordinates, :func:`verifier.paper.definitions.centers_box`, counted without being
  listed), IR, the kind of G_M, the few MEDs on which a condition of Lemma 8 can hold;
* the medians of x and of y: the Weber nodes (the centrality is a sum of a function of x and
  a function of y, each minimised on a median interval), and the Weber min-max nodes (along
  each diagonal line of V_M the centrality is convex).

Each function names the definition it computes; the tests compare every one with the
literal definition on random configurations, under the 8 grid symmetries and translations.
Where a set can be huge (V_M, the Weber nodes), it is described (a box, a rectangle, a few
segments) and listed only up to :data:`LIST_LIMIT` nodes.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from dataclasses import dataclass
from itertools import accumulate

from .configuration import Configuration
from .definitions import (
    Diamond,
    RotatedBox,
    Rect,
    _rotated_ranges,
    centers_box,
    condition_c1,
    condition_c2,
    condition_c3,
    radius,
)
from .grid import Node, unrotated

LIST_LIMIT = 10_000
"""Sets of nodes larger than this are described, not listed."""


class TooLarge(ValueError):
    """A quantity whose answer would have to list more nodes than allowed (one-line message)."""


# ---------------------------------------------------------------------------------------
# centrality (Section 3) from sorted coordinates
# ---------------------------------------------------------------------------------------
def median_interval(values: list[int], weights: list[int] | None = None) -> tuple[int, int]:
    """The integers t minimising sum_i c_i |t - a_i| (weights c_i >= 1, default 1).

    With W = sum c_i and a_(1) <= ... <= a_(W) the values repeated by weight, the minimisers
    are the integers of [a_(ceil(W/2)), a_(floor(W/2) + 1)] (one median when W is odd)."""
    pairs = sorted(zip(values, weights or [1] * len(values)))
    total = sum(c for _, c in pairs)
    cum = list(accumulate(c for _, c in pairs))
    lo = pairs[bisect_left(cum, (total + 1) // 2)][0]
    hi = pairs[bisect_left(cum, total // 2 + 1)][0]
    return lo, hi


class Centrality:
    """c(u) = sum over robot positions v of d_M(v, u) mu(v) (Section 3), evaluated in
    O(log n) per node from the sorted x and y coordinates and their prefix sums.

    ``weak=True`` counts every occupied node once (the paper's weak multiplicity detection,
    as :func:`verifier.paper.definitions.centrality`); ``weak=False`` counts every robot."""

    def __init__(self, R: Configuration, weak: bool = True):
        items = [(v, 1 if weak else c) for v, c in R.items()]
        self._axes = [self._axis([(v[i], c) for v, c in items]) for i in (0, 1)]

    @staticmethod
    def _axis(pairs):
        pairs.sort()
        vals = [a for a, _ in pairs]
        wts = list(accumulate(c for _, c in pairs))
        sums = list(accumulate(a * c for a, c in pairs))
        return vals, wts, sums

    @staticmethod
    def _one(axis, t: int) -> int:
        vals, wts, sums = axis
        i = bisect_right(vals, t)  # values <= t are vals[:i]
        wl, sl = (wts[i - 1], sums[i - 1]) if i else (0, 0)
        return t * wl - sl + (sums[-1] - sl) - t * (wts[-1] - wl)

    def __call__(self, v: Node) -> int:
        return self._one(self._axes[0], v[0]) + self._one(self._axes[1], v[1])


def weber_rectangle(R: Configuration, weak: bool = True) -> Rect:
    """The Weber nodes (Section 3: the nodes of least centrality) as a rectangle.

    The centrality is sum |x - x_v| + sum |y - y_v|: a function of x plus a function of y, so
    its minimisers are the nodes whose x is a median of the robots' x and whose y a median of
    their y (:func:`median_interval`; with ``weak`` every occupied node counts once)."""
    items = R.items()
    wts = None if weak else [c for _, c in items]
    x_lo, x_hi = median_interval([v[0] for v, _ in items], wts)
    y_lo, y_hi = median_interval([v[1] for v, _ in items], wts)
    return Rect(x_lo, y_lo, x_hi, y_hi)


def rect_count(r: Rect) -> int:
    return (r.width + 1) * (r.height + 1)


def weber_nodes_fast(R: Configuration, weak: bool = True) -> list[Node]:
    """:func:`verifier.paper.definitions.weber_nodes` from :func:`weber_rectangle` (raises
    :class:`TooLarge` beyond :data:`LIST_LIMIT` nodes)."""
    r = weber_rectangle(R, weak)
    if rect_count(r) > LIST_LIMIT:
        raise TooLarge(f"{rect_count(r)} Weber nodes")
    return sorted(r.nodes())


# ---------------------------------------------------------------------------------------
# Definition 15: the Weber min-max nodes
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Segment:
    """Nodes first, first + step, ..., last along a diagonal line (step (1, 1) or (1, -1))."""

    first: Node
    last: Node
    step: Node
    count: int

    def nodes(self) -> list[Node]:
        return [(self.first[0] + i * self.step[0], self.first[1] + i * self.step[1]) for i in range(self.count)]

    def to_json(self) -> dict:
        return {"from": list(self.first), "to": list(self.last), "step": list(self.step), "count": self.count}


LINE_LIMIT = 1000
"""Most diagonal lines :func:`_box_lines` cuts V_M into (Theorem 1: V_M spans at most three)."""


def _box_lines(box: RotatedBox) -> list[tuple[Node, Node, int]]:
    """The nodes of a rotated box as diagonal lines: (first node, step, number of nodes).

    The box is cut across its shorter span: for each u when it spans no more values of u
    than of w (each line a fixed u, consecutive nodes 2 apart in w: step (1, -1)), else for
    each w (step (1, 1)).  Raises :class:`TooLarge` beyond :data:`LINE_LIMIT` lines (no V_M
    of Theorem 1 has that shape)."""
    t = box.tight()
    nu, nw = t.u_hi - t.u_lo + 1, t.w_hi - t.w_lo + 1
    if min(nu, nw) > LINE_LIMIT:
        raise TooLarge(f"V_M spans {nu} x {nw} rotated values")
    lines = []
    if nu <= nw:
        for u in range(t.u_lo, t.u_hi + 1):
            lo = t.w_lo + (t.w_lo - u) % 2
            hi = t.w_hi - (t.w_hi - u) % 2
            if lo <= hi:
                lines.append((unrotated(u, lo), (1, -1), (hi - lo) // 2 + 1))
    else:
        for w in range(t.w_lo, t.w_hi + 1):
            lo = t.u_lo + (t.u_lo - w) % 2
            hi = t.u_hi - (t.u_hi - w) % 2
            if lo <= hi:
                lines.append((unrotated(lo, w), (1, 1), (hi - lo) // 2 + 1))
    return lines


def _convex_minimisers(f, n: int) -> tuple[int, int]:
    """The interval [a, b] of minimisers over 0..n-1 of a convex function f of an integer,
    by binary search on its differences (non-decreasing for a convex f)."""

    def first(pred):  # least i in [0, n-1) with pred(i), else n - 1
        lo, hi = 0, n - 1
        while lo < hi:
            mid = (lo + hi) // 2
            if pred(mid):
                hi = mid
            else:
                lo = mid + 1
        return lo

    a = first(lambda i: f(i + 1) - f(i) >= 0)
    b = first(lambda i: f(i + 1) - f(i) > 0)
    return a, max(a, b)


def weber_minmax_segments(R: Configuration, weak: bool = True) -> tuple[int, list[Segment]]:
    """Definition 15 (the min-max nodes of least centrality) without listing V_M.

    V_M is a box in rotated coordinates, cut into diagonal lines of nodes (:func:`_box_lines`;
    one to three lines for every shape of Theorem 1).  Along one line the centrality is a sum of convex functions of the position,
    so its minimisers on the line form an interval, found by binary search.  Returns the
    least centrality and the segments of min-max nodes that attain it."""
    c = Centrality(R, weak)
    best = None
    out: list[Segment] = []
    for first, step, n in _box_lines(centers_box(R)):
        def f(i, first=first, step=step):
            return c((first[0] + i * step[0], first[1] + i * step[1]))

        a, b = _convex_minimisers(f, n)
        val = f(a)
        if best is None or val < best:
            best, out = val, []
        if val == best:
            p = (first[0] + a * step[0], first[1] + a * step[1])
            q = (first[0] + b * step[0], first[1] + b * step[1])
            out.append(Segment(p, q, step, b - a + 1))
    return best, out


def weber_minmax_nodes_fast(R: Configuration, weak: bool = True) -> list[Node]:
    """:func:`verifier.paper.definitions.weber_minmax_nodes` (over all of V_M) from
    :func:`weber_minmax_segments`; raises :class:`TooLarge` beyond :data:`LIST_LIMIT` nodes."""
    _, segs = weber_minmax_segments(R, weak)
    total = sum(s.count for s in segs)
    if total > LIST_LIMIT:
        raise TooLarge(f"{total} Weber min-max nodes")
    return sorted(v for s in segs for v in s.nodes())


# ---------------------------------------------------------------------------------------
# Lemma 8: C1, C2, C3 on the few MEDs where they can hold
# ---------------------------------------------------------------------------------------
def condition_candidates(R: Configuration) -> list[Diamond]:
    """The MEDs of R on which one of C1, C2, C3 can hold: a few, whatever |V_M|.

    Every robot lies in M_c = Diamond(c, k), so B_UR of M_c holds a robot iff
    u_c = umax - k, B_DL iff u_c = umin + k, B_UL iff w_c = wmin + k, B_DR iff w_c = wmax - k;
    a robot within distance 1 of B_UR needs u_c <= umax - k + 1, and so on.  C1 and C2 occupy
    a boundary of each pair (UR/DL, UL/DR); C3 occupies one pair and asks for a robot within 1
    of each boundary of the other.  So in all three u_c is within 1 of umax - k or umin + k,
    and w_c within 1 of wmin + k or wmax - k: at most 36 centres, kept when they are nodes of
    V_M."""
    umin, umax, wmin, wmax = _rotated_ranges(R)
    k = radius(R)
    box = centers_box(R)
    us = {u for e in (umax - k, umin + k) for u in (e - 1, e, e + 1) if box.u_lo <= u <= box.u_hi}
    ws = {w for e in (wmin + k, wmax - k) for w in (e - 1, e, e + 1) if box.w_lo <= w <= box.w_hi}
    return [Diamond(unrotated(u, w), k) for u in sorted(us) for w in sorted(ws) if (u - w) % 2 == 0]


def conditions_fast(R: Configuration) -> dict[str, bool]:
    """:func:`verifier.paper.definitions.conditions` (C1-C3 of Lemma 8 for some MED) on the
    MEDs of :func:`condition_candidates` only."""
    meds = condition_candidates(R)
    return {
        "C1": any(condition_c1(R, M) for M in meds),
        "C2": any(condition_c2(R, M) for M in meds),
        "C3": any(condition_c3(R, M) for M in meds),
    }
