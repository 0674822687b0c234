"""The definitions of Sections 2-4 of the paper, one function each.

Notation: ``R`` is a :class:`~verifier.paper.configuration.Configuration` (the robot positions, a
multiset); only the set of occupied nodes matters for distances, so multiplicities never
change a min-max node, a diamond or the intersection rectangle.  ``k`` is the size parameter
of a diamond (its side is k*sqrt(2)).

Every function cites the definition or lemma it makes precise.  Where the text admits more
than one reading, the docstring says which one is implemented and what the alternatives are.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Iterable

import networkx as nx

from .configuration import Configuration
from .grid import (
    Node,
    bounding_box,
    box_nodes,
    diagonals,
    line_h,
    line_v,
    manhattan,
    neighbours,
    rotated,
    unrotated,
)

BOUNDARY_NAMES = ("UR", "UL", "DL", "DR")
"""The four boundaries of a diamond, in the paper's notation B_UR, B_UL, B_DL, B_DR."""

OPPOSITE = {"UR": "DL", "DL": "UR", "UL": "DR", "DR": "UL"}
ADJACENT_PAIRS = (("UL", "UR"), ("UR", "DR"), ("DL", "DR"), ("DL", "UL"))
"""The pairs of Lemma 6 (adjacent boundaries: they share a corner)."""

_QUADRANT = {"UR": (1, 1), "UL": (-1, 1), "DL": (-1, -1), "DR": (1, -1)}


# ---------------------------------------------------------------------------------------
# Section 2: the minimum enclosing rectangle
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Rect:
    """An axis-parallel rectangle of the grid, [xmin, xmax] x [ymin, ymax]."""

    xmin: int
    ymin: int
    xmax: int
    ymax: int

    @property
    def width(self) -> int:
        """Number of grid edges on a horizontal side."""
        return self.xmax - self.xmin

    @property
    def height(self) -> int:
        return self.ymax - self.ymin

    def contains(self, v: Node) -> bool:
        return self.xmin <= v[0] <= self.xmax and self.ymin <= v[1] <= self.ymax

    def nodes(self) -> list[Node]:
        return list(box_nodes(self.xmin, self.ymin, self.xmax, self.ymax))


def minimum_enclosing_rectangle(R: Configuration) -> Rect:
    """MER of Section 2: the smallest grid-aligned rectangle holding every robot."""
    return Rect(*bounding_box(R.nodes))


mer = minimum_enclosing_rectangle


# ---------------------------------------------------------------------------------------
# Definition 4-5: diamonds, their perimeter and boundaries
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True, order=True)
class Diamond:
    """A diamond of Definition 4: centre C(M) (a grid node) and size k*sqrt(2), k >= 0.

    Its corners are the grid nodes centre +- (k, 0) and centre +- (0, k).  Size 0 (a single
    node) is admitted so that a configuration with all robots on one node has a diamond.
    """

    center: Node
    k: int

    def contains(self, v: Node) -> bool:
        """On the perimeter or strictly inside (the closed diamond)."""
        return manhattan(v, self.center) <= self.k

    def strictly_inside(self, v: Node) -> bool:
        return manhattan(v, self.center) < self.k


def perimeter(M: Diamond) -> set[Node]:
    """P(M) of Definition 5: the grid nodes at Manhattan distance exactly k from C(M)."""
    cx, cy = M.center
    k = M.k
    out = set()
    for a in range(-k, k + 1):
        b = k - abs(a)
        out.add((cx + a, cy + b))
        out.add((cx + a, cy - b))
    return out


def diamond_corners(M: Diamond) -> dict[str, Node]:
    """The corners v_c1 (right), v_c2 (top), v_c3 (left), v_c4 (bottom) of Definition 5."""
    cx, cy = M.center
    k = M.k
    return {"c1": (cx + k, cy), "c2": (cx, cy + k), "c3": (cx - k, cy), "c4": (cx, cy - k)}


def boundary(M: Diamond, name: str) -> set[Node]:
    """The boundary B_name of M (after Definition 5), name in UR, UL, DL, DR.

    B_UR is the upper-right part of the perimeter together with the corners v_c1 (right)
    and v_c2 (top); B_UL adds v_c3 (left) and v_c2; B_DL adds v_c3 and v_c4 (bottom);
    B_DR adds v_c1 and v_c4.  So each corner lies on exactly two boundaries: these are the
    nodes of P(M) in the closed quadrant of the name.
    """
    sx, sy = _QUADRANT[name]
    cx, cy = M.center
    return {(cx + sx * a, cy + sy * (M.k - a)) for a in range(M.k + 1)}


def boundaries(M: Diamond) -> dict[str, set[Node]]:
    return {name: boundary(M, name) for name in BOUNDARY_NAMES}


def boundary_names_of(M: Diamond, v: Node) -> list[str]:
    """The boundaries of M on which node v lies (two for a corner, one otherwise)."""
    dx, dy = v[0] - M.center[0], v[1] - M.center[1]
    if abs(dx) + abs(dy) != M.k:
        return []
    return [n for n in BOUNDARY_NAMES if dx * _QUADRANT[n][0] >= 0 and dy * _QUADRANT[n][1] >= 0]


def occupied_boundaries(R: Configuration, M: Diamond) -> set[str]:
    """The names of the boundaries of M that contain a robot position."""
    out: set[str] = set()
    for v in R.nodes:
        out.update(boundary_names_of(M, v))
    return out


# ---------------------------------------------------------------------------------------
# Definitions 6-9: enclosing diamonds, MED, min-max nodes
# ---------------------------------------------------------------------------------------
def is_enclosing_diamond(R: Configuration, M: Diamond) -> bool:
    """Definition 6: every robot is on the boundary of M or strictly inside it."""
    return all(M.contains(v) for v in R.nodes)


def eccentricity(R: Configuration, v: Node) -> int:
    """max over robots u of d_M(u, v): the largest distance a robot must travel to v."""
    return max(manhattan(u, v) for u in R.nodes)


def candidate_window(R: Configuration) -> Rect:
    """A window of nodes that contains every min-max node, MED centre and Weber node.

    Claim: it is enough to look inside the MER.  Proof: let v lie outside the MER, say
    x_v > xmax.  Then v' = (xmax, y_v) is strictly closer to every robot (each robot has
    x <= xmax < x_v), so every robot distance drops by x_v - xmax > 0; the eccentricity and
    the centrality of v' are strictly smaller than those of v, and a diamond of size k
    centred at v that encloses R yields one of size k - (x_v - xmax) centred at v'.  The
    other three sides are symmetric.  Hence a node minimising either quantity, and the
    centre of any enclosing diamond of minimum size, lies inside the MER.
    """
    return mer(R)


def minimal_enclosing_diamonds(R: Configuration) -> list[Diamond]:
    """MED(R) of Definition 8, computed literally.

    Enumerates diamonds (centre in the window of :func:`candidate_window`, every size from 0
    to the MER's half-perimeter, which always encloses), keeps the enclosing ones
    (Definition 6) and returns those of minimum size.  No lemma of the paper is used.
    """
    window = candidate_window(R)
    best: list[Diamond] = []
    best_k = None
    kmax = window.width + window.height
    for c in window.nodes():
        for k in range(0, kmax + 1):
            if best_k is not None and k > best_k:
                break
            M = Diamond(c, k)
            if is_enclosing_diamond(R, M):
                if best_k is None or k < best_k:
                    best, best_k = [M], k
                elif k == best_k:
                    best.append(M)
                break  # larger diamonds around the same centre are not minimal
    return sorted(best)


def minmax_nodes_bruteforce(R: Configuration) -> list[Node]:
    """V_M(R) of Definition 9, straight from the definition.

    v is a min-max node iff its eccentricity is at most that of every other node; by
    :func:`candidate_window` it suffices to compare the nodes of the MER.
    """
    window = candidate_window(R).nodes()
    ecc = {v: eccentricity(R, v) for v in window}
    best = min(ecc.values())
    return sorted(v for v, e in ecc.items() if e == best)


@dataclass(frozen=True)
class RotatedBox:
    """A closed box [u_lo, u_hi] x [w_lo, w_hi] in rotated coordinates (u, w) = (x+y, x-y).

    Its grid nodes are the pairs of equal parity inside it.  A diamond with centre c and
    size k is the box [u_c - k, u_c + k] x [w_c - k, w_c + k].
    """

    u_lo: int
    u_hi: int
    w_lo: int
    w_hi: int

    def contains(self, v: Node) -> bool:
        u, w = rotated(v)
        return self.u_lo <= u <= self.u_hi and self.w_lo <= w <= self.w_hi

    def on_boundary(self, v: Node) -> bool:
        u, w = rotated(v)
        return self.contains(v) and (u in (self.u_lo, self.u_hi) or w in (self.w_lo, self.w_hi))

    def strictly_inside(self, v: Node) -> bool:
        return self.contains(v) and not self.on_boundary(v)

    def count(self) -> int:
        """The number of grid nodes in the box, without listing them: pairs (u, w) of equal
        parity, i.e. (even u) x (even w) plus (odd u) x (odd w)."""
        if self.u_lo > self.u_hi or self.w_lo > self.w_hi:
            return 0
        eu, ew = _evens(self.u_lo, self.u_hi), _evens(self.w_lo, self.w_hi)
        nu, nw = self.u_hi - self.u_lo + 1, self.w_hi - self.w_lo + 1
        return eu * ew + (nu - eu) * (nw - ew)

    def is_empty(self) -> bool:
        return self.count() == 0

    def tight(self) -> "RotatedBox":
        """The smallest box holding the same grid nodes (the extreme u and w of its nodes),
        without listing them; raises ValueError when the box holds no node.

        When the box spans two or more values of w, every u of its range has a node (one of
        the w values has u's parity); when it spans a single w, only the u of that parity do.
        """
        if self.is_empty():
            raise ValueError("the box holds no grid node")

        def ends(lo: int, hi: int, olo: int, ohi: int) -> tuple[int, int]:
            if ohi > olo:
                return lo, hi
            return lo + (lo - olo) % 2, hi - (hi - olo) % 2

        u_lo, u_hi = ends(self.u_lo, self.u_hi, self.w_lo, self.w_hi)
        w_lo, w_hi = ends(self.w_lo, self.w_hi, self.u_lo, self.u_hi)
        return RotatedBox(u_lo, u_hi, w_lo, w_hi)

    def nodes(self) -> list[Node]:
        out = []
        for u in range(self.u_lo, self.u_hi + 1):
            for w in range(self.w_lo, self.w_hi + 1):
                if (u - w) % 2 == 0:
                    out.append(unrotated(u, w))
        return sorted(out)

    def side(self, name: str) -> list[Node]:
        """The grid nodes on one side: ``u_lo``, ``u_hi``, ``w_lo`` or ``w_hi``.

        u = x + y constant is a line of slope -1 (side facing down-left for ``u_lo``,
        up-right for ``u_hi``); w = x - y constant is a line of slope +1 (``w_lo`` faces
        up-left, ``w_hi`` faces down-right).
        """
        return [v for v in self.nodes() if rotated(v)[0 if name[0] == "u" else 1] == getattr(self, name)]


def _evens(lo: int, hi: int) -> int:
    """The number of even integers in [lo, hi]."""
    return hi // 2 - (lo - 1) // 2 if lo <= hi else 0


def _rotated_ranges(R: Configuration) -> tuple[int, int, int, int]:
    us = [rotated(v)[0] for v in R.nodes]
    ws = [rotated(v)[1] for v in R.nodes]
    return min(us), max(us), min(ws), max(ws)


@lru_cache(maxsize=65536)
def radius(R: Configuration) -> int:
    """k: the size parameter shared by all minimal enclosing diamonds (= min eccentricity).

    Fast method in rotated coordinates: an enclosing diamond of size k centred at c exists
    iff the box [umax - k, umin + k] x [wmax - k, wmin + k] holds a node (same parity).
    """
    umin, umax, wmin, wmax = _rotated_ranges(R)
    k = max((umax - umin + 1) // 2, (wmax - wmin + 1) // 2)
    while RotatedBox(umax - k, umin + k, wmax - k, wmin + k).is_empty():  # at most once more
        k += 1
    return k


@lru_cache(maxsize=65536)
def centers_box(R: Configuration) -> RotatedBox:
    """The box of rotated coordinates whose grid nodes are exactly V_M(R) (fast method),
    memoised per configuration (the rules ask it many times of one configuration)."""
    umin, umax, wmin, wmax = _rotated_ranges(R)
    k = radius(R)
    return RotatedBox(umax - k, umin + k, wmax - k, wmin + k)


@lru_cache(maxsize=65536)
def _minmax_fast_cached(R: Configuration) -> tuple[Node, ...]:
    return tuple(centers_box(R).nodes())


def num_minmax(R: Configuration) -> int:
    """|V_M(R)|, counted in the box of :func:`centers_box` without listing it."""
    return centers_box(R).count()


def minmax_nodes(R: Configuration) -> list[Node]:
    """V_M(R) of Definition 9 by the fast method (rotated coordinates), sorted.

    A node c has eccentricity max(|u_c - u_i|, |w_c - w_i|) over robots i, so the nodes of
    eccentricity <= k form the box of :func:`centers_box`; the min-max nodes are the nodes
    in that box for the least k at which it holds one.  Tests compare this with
    :func:`minmax_nodes_bruteforce`.
    """
    return list(_minmax_fast_cached(R))


# ---------------------------------------------------------------------------------------
# Definition 10: the intersection rectangle
# ---------------------------------------------------------------------------------------
def intersection_rectangle(R: Configuration) -> RotatedBox:
    """IR(R) of Definition 10: the intersection of all minimal enclosing diamonds.

    Each MED is a box in rotated coordinates, so their intersection is the box
    [max u_c - k, min u_c + k] x [max w_c - k, min w_c + k] over the centres c in V_M(R);
    the extreme u_c and w_c are the sides of the tight box of :func:`centers_box`, so V_M is
    not listed.  Tests compare with :func:`intersection_of_meds_nodes`.
    """
    k = radius(R)
    c = centers_box(R).tight()
    return RotatedBox(c.u_hi - k, c.u_lo + k, c.w_hi - k, c.w_lo + k)


def intersection_of_meds_nodes(R: Configuration) -> set[Node]:
    """The grid nodes lying in every minimal enclosing diamond, computed literally."""
    meds = minimal_enclosing_diamonds(R)
    window = mer(R)
    pad = radius(R)
    cand = box_nodes(window.xmin - pad, window.ymin - pad, window.xmax + pad, window.ymax + pad)
    return {v for v in cand if all(M.contains(v) for M in meds)}


def interior_robots_ir(R: Configuration) -> list[Node]:
    """Robot positions strictly inside IR(R) (the "interior robots" of Section 4, I2/I3)."""
    ir = intersection_rectangle(R)
    return [v for v in R.nodes if ir.strictly_inside(v)]


def boundary_robots_ir(R: Configuration) -> list[Node]:
    """Robot positions on the boundary of IR(R)."""
    ir = intersection_rectangle(R)
    return [v for v in R.nodes if ir.on_boundary(v)]


def interior_robots(R: Configuration, M: Diamond) -> list[Node]:
    """Robot positions strictly inside the diamond M (the "interior robots" of I1)."""
    return [v for v in R.nodes if M.strictly_inside(v)]


def boundary_robots(R: Configuration, M: Diamond) -> list[Node]:
    """Robot positions on the perimeter P(M) of the diamond M."""
    return [v for v in R.nodes if manhattan(v, M.center) == M.k]


# ---------------------------------------------------------------------------------------
# Definitions 11-13: the graph of min-max nodes and its shapes
# ---------------------------------------------------------------------------------------
def induced_grid_subgraph(nodes: Iterable[Node]) -> nx.Graph:
    """The subgraph of the grid induced by ``nodes`` (edges join nodes at distance 1)."""
    vs = sorted(set(nodes))
    G = nx.Graph()
    G.add_nodes_from(vs)
    s = set(vs)
    for v in vs:
        for w in neighbours(v):
            if w in s and v < w:
                G.add_edge(v, w)
    return G


def minmax_graph(R: Configuration) -> nx.Graph:
    """G_M(R) of Definition 11: the subgraph of the grid induced by V_M(R)."""
    return induced_grid_subgraph(minmax_nodes(R))


def is_step_graph(G: nx.Graph) -> bool:
    """Definition 12, read literally.

    (1) G is a "line graph", read as a path graph (connected, acyclic, maximum degree 2):
    the proof of Lemma 12 and the examples treat it so; the graph-theoretic line graph L(H)
    is not meant.  A single node is a path (Lemma 12's proof says it is a step-graph).
    (2) For any v1 - v2 - v3 with both edges in G, the three nodes are three corners of a
    unit square, i.e. v1 and v3 are diagonal to each other (the path turns at every node).
    """
    if G.number_of_nodes() == 0 or not nx.is_connected(G):
        return False
    if G.number_of_edges() != G.number_of_nodes() - 1:
        return False
    if any(d > 2 for _, d in G.degree()):
        return False
    for v2 in G.nodes:
        nb = list(G.neighbors(v2))
        for i in range(len(nb)):
            for j in range(i + 1, len(nb)):
                v1, v3 = nb[i], nb[j]
                if v3 not in diagonals(v1):
                    return False
    return True


def is_disconnected_step_graph(G: nx.Graph) -> bool:
    """Definition 13, read literally.

    (1) more than one node; (2) no grid line L_H(v), L_V(v) through a node v holds another
    node of G; (3) every node has at least one and at most two nodes of G in D(v).
    (The definition does not itself require G to have no edges; (2) implies it.)
    """
    vs = set(G.nodes)
    if len(vs) <= 1:
        return False
    for v in vs:
        lh, lv = line_h(v), line_v(v)
        if any(w != v and (lh.contains(w) or lv.contains(w)) for w in vs):
            return False
        nd = sum(1 for w in diagonals(v) if w in vs)
        if not 1 <= nd <= 2:
            return False
    return True


def is_four_cycle(G: nx.Graph) -> bool:
    """A cycle of length four (Theorem 1, item 3): in the grid, the corners of a unit square."""
    return (
        G.number_of_nodes() == 4
        and G.number_of_edges() == 4
        and all(d == 2 for _, d in G.degree())
    )


GM_CLASSES = ("single", "step", "disconnected-step", "four-cycle", "other")


GRAPH_LIMIT = 4096
"""Above this many min-max nodes :func:`gm_class_graph` reads the kind of G_M off the shape of the
box of :func:`centers_box` (:func:`box_graph_kind`) instead of building the graph."""


def gm_class(R: Configuration) -> str:
    """The kind of G_M(R): ``single`` (one node), ``step`` (a step-graph with >= 2 nodes),
    ``disconnected-step``, ``four-cycle`` or ``other`` (Theorem 1 says never ``other``).

    Read off the shape of the box of :func:`centers_box` (:func:`box_graph_kind`), whose
    grid nodes are exactly V_M: the tests compare it with the graph of Definition 11
    (:func:`gm_class_graph`) on every small box and on every configuration of small boxes.
    Memoised per configuration (the model and the U test ask it several times)."""
    return _gm_class_cached(R)


@lru_cache(maxsize=65536)
def _gm_class_cached(R: Configuration) -> str:
    return box_graph_kind(centers_box(R))


def gm_class_graph(R: Configuration) -> str:
    """:func:`gm_class` as Definitions 11-13 read: the graph G_M is built (when |V_M| <=
    :data:`GRAPH_LIMIT`; a larger V_M is classified by :func:`box_graph_kind`) and tested for
    each shape.  The reference that :func:`gm_class` is tested against."""
    box = centers_box(R)
    if box.count() > GRAPH_LIMIT:
        return box_graph_kind(box)
    return graph_kind(minmax_graph(R))


def box_graph_kind(box: RotatedBox) -> str:
    """The kind of the grid subgraph induced by the nodes of a rotated box, from its shape.

    Two nodes are grid neighbours iff their u differ by 1 and their w differ by 1.  So when
    the box's nodes share one u (or one w) they lie 2 apart on one diagonal line, each the
    diagonal neighbour of the next and no two on a grid line: a disconnected step-graph
    (Definition 13).  When they take exactly two values of u (or of w), consecutive nodes
    alternate between the two lines and each is a neighbour of the next: a path turning at
    every node, a step-graph (Definition 12).  Four nodes around a unit square form the
    four-cycle; any wider box holds a node with three neighbours (``other``).
    """
    t = box.tight()
    n = box.count()
    if n == 1:
        return "single"
    du, dw = t.u_hi - t.u_lo, t.w_hi - t.w_lo
    if min(du, dw) == 0:
        return "disconnected-step"
    if min(du, dw) == 1:
        return "step"
    if du == dw == 2 and n == 4:
        return "four-cycle"
    return "other"


def graph_kind(G: nx.Graph) -> str:
    if G.number_of_nodes() == 1:
        return "single"
    if is_step_graph(G):
        return "step"
    if is_disconnected_step_graph(G):
        return "disconnected-step"
    if is_four_cycle(G):
        return "four-cycle"
    return "other"


def path_order(G: nx.Graph) -> list[Node]:
    """The nodes of a step-graph or disconnected step-graph in path order.

    For a step-graph this is the path itself; for a disconnected step-graph, the path whose
    consecutive nodes are diagonal neighbours.  The end with the smaller node comes first.
    Raises ValueError for other graphs.
    """
    vs = set(G.nodes)
    if is_step_graph(G):
        H = G
    elif is_disconnected_step_graph(G):
        H = nx.Graph()
        H.add_nodes_from(vs)
        for v in vs:
            for w in diagonals(v):
                if w in vs:
                    H.add_edge(v, w)
        if not (nx.is_connected(H) and H.number_of_edges() == len(vs) - 1):
            raise ValueError("disconnected step-graph whose diagonal graph is not a path")
    else:
        raise ValueError("not a step-graph or disconnected step-graph")
    if len(vs) == 1:
        return list(vs)
    ends = sorted(v for v in H.nodes if H.degree(v) == 1)
    path = [ends[0]]
    prev = None
    while len(path) < len(vs):
        nxt = [w for w in H.neighbors(path[-1]) if w != prev]
        prev = path[-1]
        path.append(nxt[0])
    return path


def central_nodes(G: nx.Graph) -> list[Node]:
    """The central node(s) of the path of min-max nodes (Section 4, I2 target selection):
    the middle node when the path has odd length, the two middle nodes when even."""
    p = path_order(G)
    n = len(p)
    if n % 2:
        return [p[n // 2]]
    return sorted([p[n // 2 - 1], p[n // 2]])


# ---------------------------------------------------------------------------------------
# Definition 15 (and the centrality definition of Section 3): Weber nodes
# ---------------------------------------------------------------------------------------
def centrality(R: Configuration, u: Node, weak: bool = True) -> int:
    """c_t(u) = sum over nodes v of d_M(v, u) mu_t(v) (Section 3).

    The paper sets mu_t(v) = 1 for every robot position and 0 otherwise "as the robots have
    weak multiplicity detection": with ``weak=True`` (the literal reading, the default) a
    multiplicity counts once.  ``weak=False`` uses the true number of robots instead.
    """
    if weak:
        return sum(manhattan(v, u) for v in R.nodes)
    return sum(manhattan(v, u) * c for v, c in R.items())


def weber_nodes(R: Configuration, weak: bool = True) -> list[Node]:
    """The nodes minimising the centrality (Section 3); the window is the MER."""
    window = candidate_window(R).nodes()
    c = {v: centrality(R, v, weak) for v in window}
    best = min(c.values())
    return sorted(v for v, x in c.items() if x == best)


def weber_minmax_nodes(R: Configuration, among: Iterable[Node] | None = None, weak: bool = True) -> list[Node]:
    """Definition 15: the min-max nodes of minimum centrality.

    ``among`` restricts the comparison to a subset of V_M(R) (Section 4 compares the two
    central nodes m1, m2 only); by default all of V_M(R).
    """
    cand = sorted(among) if among is not None else minmax_nodes(R)
    c = {v: centrality(R, v, weak) for v in cand}
    best = min(c.values())
    return sorted(v for v, x in c.items() if x == best)


# ---------------------------------------------------------------------------------------
# Definitions 16-17: the co-boundary and its sides
# ---------------------------------------------------------------------------------------
def co_boundary(M: Diamond) -> set[Node]:
    """CB(M) of Definition 16: the nodes at distance k - 1 from C(M) (empty when k = 0)."""
    if M.k == 0:
        return set()
    return perimeter(Diamond(M.center, M.k - 1))


def co_boundary_side(M: Diamond, name: str) -> set[Node]:
    """S_CB(B) of Definition 17: the nodes of CB(M) adjacent to a node of the boundary B_name."""
    B = boundary(M, name)
    return {v for v in co_boundary(M) if any(w in B for w in neighbours(v))}


def distance_to_boundary(v: Node, M: Diamond, name: str) -> int:
    """d_M(v, B_name): the distance from node v to the nearest node of the boundary B_name.

    In rotated coordinates (u, w) the distance is max(|du|, |dw|) and B_name is a side of the
    square M: one coordinate is fixed (u = u_c + k on B_UR, u_c - k on B_DL, w = w_c - k on
    B_UL, w_c + k on B_DR), the other runs over c - k, c - k + 2, ..., c + k.  So the
    distance is computed without listing the k + 1 nodes of B_name; tests compare it with
    the minimum over :func:`boundary`.
    """
    u, w = rotated(v)
    uc, wc = rotated(M.center)
    k = M.k
    fixed, other, lo = {"UR": (u - (uc + k), w, wc - k), "DL": (u - (uc - k), w, wc - k),
                        "UL": (w - (wc - k), u, uc - k), "DR": (w - (wc + k), u, uc - k)}[name]
    hi = lo + 2 * k
    along = lo - other if other < lo else other - hi if other > hi else (other - lo) % 2
    return max(abs(fixed), along)


def within_distance_one_of(R: Configuration, M: Diamond, name: str) -> list[Node]:
    """Robot positions at distance <= 1 from the boundary B_name (Lemma 8, C2 and C3).

    Reading: distance from a node to the set B_name, minimum over its nodes
    (:func:`distance_to_boundary`).  Robots lie in the closed diamond, so when B_name holds
    no robot these are the robots on S_CB(B_name).  Alternative reading (not used): robots at
    distance exactly 1 from every node of B_name.
    """
    return [v for v in R.nodes if distance_to_boundary(v, M, name) <= 1]


# ---------------------------------------------------------------------------------------
# Lemma 8: the conditions C1, C2, C3
# ---------------------------------------------------------------------------------------
def condition_c1(R: Configuration, M: Diamond) -> bool:
    """(C1) of Lemma 8 for the diamond M: all four boundaries of M hold robot positions."""
    return occupied_boundaries(R, M) == set(BOUNDARY_NAMES)


def condition_c2(R: Configuration, M: Diamond) -> bool:
    """(C2) of Lemma 8 for M: exactly three boundaries hold robots and some robot is within
    distance 1 of the fourth (empty) boundary."""
    occ = occupied_boundaries(R, M)
    if len(occ) != 3:
        return False
    (empty,) = set(BOUNDARY_NAMES) - occ
    return bool(within_distance_one_of(R, M, empty))


def condition_c3(R: Configuration, M: Diamond) -> bool:
    """(C3) of Lemma 8 for M: exactly two opposite boundaries hold robots, and each of the
    other two boundaries has a robot within distance 1 of it."""
    occ = occupied_boundaries(R, M)
    if len(occ) != 2:
        return False
    a, b = sorted(occ)
    if OPPOSITE[a] != b:
        return False
    return all(within_distance_one_of(R, M, e) for e in set(BOUNDARY_NAMES) - occ)


def conditions(R: Configuration) -> dict[str, bool]:
    """Which of C1, C2, C3 hold for some M in MED(R) (Lemma 8 quantifies over a diamond)."""
    k = radius(R)
    meds = [Diamond(c, k) for c in minmax_nodes(R)]
    return {
        "C1": any(condition_c1(R, M) for M in meds),
        "C2": any(condition_c2(R, M) for M in meds),
        "C3": any(condition_c3(R, M) for M in meds),
    }


def med_of(R: Configuration, v: Node) -> Diamond:
    """M_v: the diamond of size k centred at v (a MED when v is a min-max node, Lemma 2)."""
    return Diamond(v, radius(R))
