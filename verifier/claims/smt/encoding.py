"""The paper's definitions as z3 constraints over a B x B box (the literal encoding).

One Boolean ``r[v]`` per cell v = (x, y), 0 <= x, y < B, says that a robot stands on v
(configurations are sets, as the paper's initial configurations are).  Every derived notion is
either a z3 formula over these Booleans or an auxiliary variable pinned down by
*definitional* constraints (``enc.constraints``), which are asserted outside any negation and
determine the auxiliary variable uniquely from ``r`` (a min/max over a set, a component label);
so a derived quantity may be used under negation in a conclusion.

Everything is built lazily and memoised: a claim only pays for what it mentions.

Window argument (:func:`verifier.paper.definitions.candidate_window`): min-max nodes, MED centres and
Weber nodes lie in the MER, hence in the box; so quantifying over the box's nodes is exact, and a
node outside the box is never a min-max node.

Each function cites the definition it encodes; the plain Python definitions in
:mod:`verifier.paper.definitions`, :mod:`verifier.paper.symmetry` and :mod:`verifier.paper.classes` are the
reference (the tests compare the two on fixed configurations).
"""

from __future__ import annotations

import time
from functools import lru_cache
from itertools import combinations

import z3

from .. import interrupts
from .backends import CapReached
from ...paper.definitions import BOUNDARY_NAMES
from ...paper.grid import IDENTITY, SYMMETRIES, Node, diagonals, manhattan, neighbours, rotated
from ...paper.symmetry import Automorphism, is_partitive

_QUADRANT = {"UR": (1, 1), "UL": (-1, 1), "DL": (-1, -1), "DR": (1, -1)}
_CORNER_OF_PAIR = {
    frozenset(("UL", "UR")): (0, 1),
    frozenset(("UR", "DR")): (1, 0),
    frozenset(("DL", "DR")): (0, -1),
    frozenset(("DL", "UL")): (-1, 0),
}


def _memo(fn):
    """Cache a method's result per encoding instance and arguments.  Each new entry is also
    the place where a build that runs past its time cap stops (``deadline``) and where an
    interrupt swallowed earlier is raised again."""

    def wrapper(self, *args):
        key = (fn.__name__,) + args
        cache = self._cache
        if key not in cache:
            if self.deadline is not None and time.monotonic() > self.deadline:
                raise CapReached("time", "the time cap ran out while building the encoding")
            interrupts.checkpoint()
            cache[key] = fn(self, *args)
        return cache[key]

    wrapper.__name__ = fn.__name__
    wrapper.__doc__ = fn.__doc__
    return wrapper


def b2i(b):
    return z3.If(b, 1, 0)


def count(bs) -> z3.ArithRef:
    bs = list(bs)
    return z3.Sum([b2i(b) for b in bs]) if bs else z3.IntVal(0)


# Cardinality constraints: z3's pseudo-Boolean constraints (z3 propagates them much better than
# sums of 0/1 terms); backends.smtlib prints them as such sums for cvc5.
def at_most(bs, k: int):
    """At most k of the Booleans ``bs`` are true."""
    bs = list(bs)
    if k >= len(bs):
        return z3.BoolVal(True)
    if k < 0:
        return z3.BoolVal(False)
    if k == 0:
        return z3.And([z3.Not(b) for b in bs])
    return z3.PbLe([(b, 1) for b in bs], k)


def at_least(bs, k: int):
    """At least k of the Booleans ``bs`` are true."""
    bs = list(bs)
    if k <= 0:
        return z3.BoolVal(True)
    if k > len(bs):
        return z3.BoolVal(False)
    if k == 1:
        return z3.Or(bs)
    return z3.PbGe([(b, 1) for b in bs], k)


def exactly(bs, k: int):
    """Exactly k of the Booleans ``bs`` are true."""
    bs = list(bs)
    if k < 0 or k > len(bs):
        return z3.BoolVal(False)
    if k == 0:
        return z3.And([z3.Not(b) for b in bs]) if bs else z3.BoolVal(True)
    if k == len(bs):
        return z3.And(bs)
    return z3.PbEq([(b, 1) for b in bs], k)


@lru_cache(maxsize=None)
def _dist_to_boundary(dx: int, dy: int, k: int, name: str) -> int:
    """Distance from the node c + (dx, dy) to the set B_name of the diamond (c, k)."""
    sx, sy = _QUADRANT[name]
    return min(abs(dx - sx * a) + abs(dy - sy * (k - a)) for a in range(k + 1))


class Encoding:
    """The literal encoding of one configuration over the box ``[0, B-1]^2``.

    ``cells`` may be given (a dict node -> z3 Bool expression) to encode a second
    configuration built from the first (Observations 2-3); ``constraints`` is then shared.
    ``anchor=True`` asks for a robot in column 0 and one in row 0 (the MER's lower-left corner
    at the origin).  Every claim is invariant under translations, so this loses no
    configuration up to translation; the frame strings of Section 2 need it.
    """

    mode = "literal"
    deadline: float | None = None  # time.monotonic() past which building stops (CapReached)

    def __init__(self, box: int, cells: dict | None = None, prefix: str = "r", anchor: bool = True,
                 constraints: list | None = None):
        self.B = box
        self.prefix = prefix
        self.nodes: list[Node] = [(x, y) for y in range(box) for x in range(box)]
        self.index = {v: i for i, v in enumerate(self.nodes)}
        self.constraints: list = constraints if constraints is not None else []
        self._cache: dict = {}
        self._fresh = 0
        if cells is None:
            self.r = {v: z3.Bool(f"{prefix}_{v[0]}_{v[1]}") for v in self.nodes}
        else:
            self.r = dict(cells)
        self.anchored = anchor
        if anchor:
            self.constraints.append(z3.Or([self.r[(0, y)] for y in range(box)]))
            self.constraints.append(z3.Or([self.r[(x, 0)] for x in range(box)]))

    # -- plumbing ---------------------------------------------------------------------------
    def fresh_int(self, name: str) -> z3.ArithRef:
        self._fresh += 1
        return z3.Int(f"{self.prefix}_{name}_{self._fresh}")

    def fresh_bool(self, name: str) -> z3.BoolRef:
        self._fresh += 1
        return z3.Bool(f"{self.prefix}_{name}_{self._fresh}")

    def define_bool(self, name: str, formula) -> z3.BoolRef:
        """A named Boolean equal to ``formula`` (readable in a model)."""
        b = self.fresh_bool(name)
        self.constraints.append(b == formula)
        return b

    def in_box(self, v: Node) -> bool:
        return 0 <= v[0] < self.B and 0 <= v[1] < self.B

    def robot(self, v: Node):
        """lambda(v) > 0: a robot on v (False outside the box)."""
        return self.r[v] if self.in_box(v) else z3.BoolVal(False)

    def set_min(self, sel: dict, val, name: str) -> z3.ArithRef:
        """min of val[v] over the set {v : sel[v]}, as an Int uniquely defined when the set is
        non-empty (every use is guarded by non-emptiness)."""
        m = self.fresh_int(name)
        self.constraints.append(z3.And([z3.Implies(s, m <= val(v)) for v, s in sel.items()]))
        self.constraints.append(z3.Implies(z3.Or(list(sel.values())),
                                           z3.Or([z3.And(s, m == val(v)) for v, s in sel.items()])))
        return m

    def set_max(self, sel: dict, val, name: str) -> z3.ArithRef:
        m = self.fresh_int(name)
        self.constraints.append(z3.And([z3.Implies(s, m >= val(v)) for v, s in sel.items()]))
        self.constraints.append(z3.Implies(z3.Or(list(sel.values())),
                                           z3.Or([z3.And(s, m == val(v)) for v, s in sel.items()])))
        return m

    def extreme(self, sel: dict, coord: str, end: str, name: str) -> z3.ArithRef:
        """min (end 'lo') / max ('hi') of u = x + y (coord 'u') or w = x - y ('w') over the nodes v
        with sel[v] (defined when some node is selected)."""
        i = 0 if coord == "u" else 1
        f = self.set_min if end == "lo" else self.set_max
        e = f(sel, lambda v: rotated(v)[i], name)
        self._cache[("_extreme", name)] = (e, end)
        return e

    def reaches(self, name: str, t: int):
        """For the extreme ``name`` (made by :meth:`extreme`): min <= t ('lo') or max >= t ('hi')."""
        e, end = self._cache[("_extreme", name)]
        return e <= t if end == "lo" else e >= t

    # -- robot counts -------------------------------------------------------------------------
    @_memo
    def n_robots(self) -> z3.ArithRef:
        """The number of robots (= occupied nodes: robots stand on distinct nodes)."""
        return count(self.r.values())

    def robots_between(self, lo: int, hi: int | None):
        """lo <= n <= hi, as pseudo-Boolean constraints."""
        cells = list(self.r.values())
        out = [at_least(cells, lo)] if lo > 0 else []
        if hi is not None:
            out.append(at_most(cells, hi))
        return z3.And(out) if out else z3.BoolVal(True)

    # -- Section 2: MER ------------------------------------------------------------------------
    @_memo
    def col_occupied(self, x: int):
        return z3.Or([self.r[(x, y)] for y in range(self.B)])

    @_memo
    def row_occupied(self, y: int):
        return z3.Or([self.r[(x, y)] for x in range(self.B)])

    @_memo
    def in_mer(self, v: Node):
        """v lies in the MER (Section 2): some robot on each side of v, in x and in y."""
        if not self.in_box(v):
            return z3.BoolVal(False)
        x, y = v
        B = self.B
        return z3.And(
            z3.Or([self.col_occupied(a) for a in range(0, x + 1)]),
            z3.Or([self.col_occupied(a) for a in range(x, B)]),
            z3.Or([self.row_occupied(b) for b in range(0, y + 1)]),
            z3.Or([self.row_occupied(b) for b in range(y, B)]),
        )

    @_memo
    def mer_is(self, W: int, H: int):
        """With the anchor: the MER is [0, W] x [0, H]."""
        assert self.anchored
        B = self.B
        return z3.And(
            self.col_occupied(W), z3.Not(z3.Or([self.col_occupied(a) for a in range(W + 1, B)] or [False])),
            self.row_occupied(H), z3.Not(z3.Or([self.row_occupied(b) for b in range(H + 1, B)] or [False])),
        )

    # -- Definitions 6-9: eccentricity, radius, min-max nodes -----------------------------------
    def ecc_le(self, v: Node, k):
        """eccentricity(v) <= k: every robot within Manhattan distance k of v."""
        return z3.And([z3.Implies(self.r[u], k >= manhattan(u, v)) for u in self.nodes])

    def ecc_ge(self, v: Node, k):
        """eccentricity(v) >= k: some robot at distance >= k from v."""
        return z3.Or([z3.And(self.r[u], k <= manhattan(u, v)) for u in self.nodes])

    @_memo
    def radius(self) -> z3.ArithRef:
        """k: the least eccentricity over the nodes (Definition 9; = the size of a MED)."""
        self._define_radius_and_minmax()
        return self._cache["_k"]

    @_memo
    def mm(self, v: Node):
        """v in V_M(R) (Definition 9): the eccentricity of v is the least one.  False outside
        the box (window argument)."""
        if not self.in_box(v):
            return z3.BoolVal(False)
        self._define_radius_and_minmax()
        return self._cache["_mm"][v]

    def _define_radius_and_minmax(self):
        """Literal: k = min_v ecc(v) is pinned by "some node has ecc <= k" and "every node has
        ecc >= k"; then v is a min-max node iff ecc(v) <= k."""
        if "_k" in self._cache:
            return
        k = self.fresh_int("k")
        self.constraints.append(z3.And(k >= 0, k <= 2 * (self.B - 1)))
        mm = {v: self.define_bool(f"mm_{v[0]}_{v[1]}", self.ecc_le(v, k)) for v in self.nodes}
        self.constraints.append(z3.Or(list(mm.values())))
        self.constraints.append(z3.And([self.ecc_ge(v, k) for v in self.nodes]))
        self._cache["_k"] = k
        self._cache["_mm"] = mm

    def mm_set(self) -> dict:
        return {v: self.mm(v) for v in self.nodes}

    @_memo
    def n_minmax(self) -> z3.ArithRef:
        """|V_M(R)|."""
        return count(self.mm(v) for v in self.nodes)

    # -- Definition 8: MED, literally --------------------------------------------------------------
    def is_enclosing_diamond(self, c: Node, k):
        """Definition 6: every robot on or inside the diamond of size k centred at c."""
        return self.ecc_le(c, k)

    @_memo
    def med_size(self) -> z3.ArithRef:
        """The least size of an enclosing diamond (Definition 8), centres over the box."""
        s = self.fresh_int("medk")
        self.constraints.append(z3.Or([self.is_enclosing_diamond(c, s) for c in self.nodes]))
        self.constraints.append(
            z3.And([z3.Not(self.is_enclosing_diamond(c, s - 1)) for c in self.nodes])
        )
        return s

    @_memo
    def med(self, c: Node):
        """The diamond (c, k_med) is a minimal enclosing diamond (Definition 8)."""
        if not self.in_box(c):
            return z3.BoolVal(False)
        return self.define_bool(f"med_{c[0]}_{c[1]}", self.is_enclosing_diamond(c, self.med_size()))

    @_memo
    def in_every_med(self, v: Node):
        """v lies in every minimal enclosing diamond (Definition 10's intersection), node v of
        any position (also outside the box)."""
        s = self.med_size()
        return z3.And([z3.Implies(self.med(c), s >= manhattan(v, c)) for c in self.nodes])

    # -- Definition 5: perimeter and boundaries of the diamond M_v = (v, k) -------------------------
    @_memo
    def on_perimeter(self, c: Node, u: Node):
        """u in P(M_c): d(u, c) = k (Definition 5)."""
        return self.radius() == manhattan(u, c)

    @_memo
    def occupied_boundary(self, c: Node, name: str):
        """B_name of M_c = (c, k) holds a robot (boundaries after Definition 5: the perimeter
        nodes in the closed quadrant ``name``; each corner lies on two boundaries)."""
        sx, sy = _QUADRANT[name]
        terms = []
        for u in self.nodes:
            dx, dy = u[0] - c[0], u[1] - c[1]
            if dx * sx >= 0 and dy * sy >= 0:
                terms.append(z3.And(self.r[u], self.on_perimeter(c, u)))
        return self.define_bool(f"occ_{c[0]}_{c[1]}_{name}", z3.Or(terms) if terms else z3.BoolVal(False))

    @_memo
    def n_occupied_boundaries(self, c: Node):
        return count(self.occupied_boundary(c, n) for n in BOUNDARY_NAMES)

    def occupied_exactly(self, c: Node, names) -> z3.BoolRef:
        """The occupied boundaries of M_c are exactly ``names``."""
        names = set(names)
        return z3.And([self.occupied_boundary(c, n) if n in names else z3.Not(self.occupied_boundary(c, n))
                       for n in BOUNDARY_NAMES])

    def has_opposite_pair(self, c: Node):
        """M_c has two opposite occupied boundaries (Lemma 7)."""
        return z3.Or(z3.And(self.occupied_boundary(c, "UR"), self.occupied_boundary(c, "DL")),
                     z3.And(self.occupied_boundary(c, "UL"), self.occupied_boundary(c, "DR")))

    def interior_robot(self, c: Node, u: Node):
        """u is a robot strictly inside M_c (the interior robots of I1)."""
        return z3.And(self.r[u], self.radius() > manhattan(u, c))

    # -- Definitions 16-17 and Lemma 8 -----------------------------------------------------------
    def co_boundary(self, c: Node, u: Node):
        """u in CB(M_c) (Definition 16): d(u, c) = k - 1 (empty when k = 0)."""
        return z3.And(self.radius() >= 1, self.radius() - 1 == manhattan(u, c))

    def co_boundary_side(self, c: Node, name: str, u: Node):
        """u in S_CB(B_name) of M_c (Definition 17): in CB(M_c) and adjacent to a node of B_name."""
        kmax = 2 * (self.B - 1)
        ks = []
        for kv in range(1, kmax + 1):
            if manhattan(u, c) == kv - 1 and any(
                _dist_to_boundary(w[0] - c[0], w[1] - c[1], kv, name) == 0 and manhattan(w, c) == kv
                for w in neighbours(u)
            ):
                ks.append(kv)
        return z3.Or([self.radius() == kv for kv in ks]) if ks else z3.BoolVal(False)

    @_memo
    def robot_within_one(self, c: Node, name: str):
        """Some robot at distance <= 1 from the set B_name of M_c (Lemma 8, C2/C3;
        :func:`verifier.paper.definitions.within_distance_one_of`)."""
        kmax = 2 * (self.B - 1)
        terms = []
        for u in self.nodes:
            dx, dy = u[0] - c[0], u[1] - c[1]
            ks = [kv for kv in range(0, kmax + 1) if _dist_to_boundary(dx, dy, kv, name) <= 1]
            if ks:
                terms.append(z3.And(self.r[u], z3.Or([self.radius() == kv for kv in ks])))
        return z3.Or(terms) if terms else z3.BoolVal(False)

    def condition_c1(self, c: Node):
        """(C1) of Lemma 8 for M_c: all four boundaries occupied."""
        return z3.And([self.occupied_boundary(c, n) for n in BOUNDARY_NAMES])

    def condition_c2(self, c: Node):
        """(C2) of Lemma 8 for M_c: exactly three occupied, a robot within 1 of the fourth."""
        opts = []
        for empty in BOUNDARY_NAMES:
            opts.append(z3.And(self.occupied_exactly(c, set(BOUNDARY_NAMES) - {empty}),
                               self.robot_within_one(c, empty)))
        return z3.Or(opts)

    def condition_c3(self, c: Node):
        """(C3) of Lemma 8 for M_c: exactly two opposite occupied, a robot within 1 of each other."""
        opts = []
        for a, b in (("UR", "DL"), ("UL", "DR")):
            others = [n for n in BOUNDARY_NAMES if n not in (a, b)]
            opts.append(z3.And(self.occupied_exactly(c, {a, b}),
                               *[self.robot_within_one(c, e) for e in others]))
        return z3.Or(opts)

    @_memo
    def conditions_any(self):
        """Some M in MED satisfies C1, C2 or C3 (:func:`verifier.paper.definitions.conditions`)."""
        return z3.Or([z3.And(self.mm(c), z3.Or(self.condition_c1(c), self.condition_c2(c), self.condition_c3(c)))
                      for c in self.nodes])

    # -- rotated extents, centres box, IR (Definition 10) ------------------------------------------
    @_memo
    def robot_extent(self, coord: str, end: str) -> z3.ArithRef:
        """min/max of u = x + y (coord 'u') or w = x - y (coord 'w') over the robots."""
        return self.extreme({v: self.r[v] for v in self.nodes}, coord, end, f"R{coord}{end}")

    @_memo
    def vm_extent(self, coord: str, end: str) -> z3.ArithRef:
        """min/max of u or w over the min-max nodes."""
        return self.extreme({v: self.mm(v) for v in self.nodes}, coord, end, f"V{coord}{end}")

    def ir_bound(self, name: str) -> z3.ArithRef:
        """A bound of IR(R) (Definition 10): [max u_c - k, min u_c + k] x [max w_c - k, min w_c + k]
        over the min-max nodes c (each MED is a box in rotated coordinates)."""
        coord, end = name[0], name[2:]
        k = self.radius()
        if end == "lo":
            return self.vm_extent(coord, "hi") - k
        return self.vm_extent(coord, "lo") + k

    def in_ir(self, v: Node):
        u, w = rotated(v)
        return z3.And(self.ir_bound("u_lo") <= u, u <= self.ir_bound("u_hi"),
                      self.ir_bound("w_lo") <= w, w <= self.ir_bound("w_hi"))

    def centers_box_width(self, coord: str) -> z3.ArithRef:
        """Width in ``coord`` of :func:`verifier.paper.definitions.centers_box`: 2k - (robot extent)."""
        return 2 * self.radius() - (self.robot_extent(coord, "hi") - self.robot_extent(coord, "lo"))

    @_memo
    def ir_fixed(self, coord: str):
        """The sides of IR on which ``coord`` is constant are fixed lines
        (:func:`verifier.paper.classes.ir_fixed_sides`, given G_M a step-graph): the centres box is
        at least as long in ``coord`` as in the other coordinate."""
        other = "w" if coord == "u" else "u"
        return self.centers_box_width(coord) >= self.centers_box_width(other)

    @_memo
    def diagonal_axis_relation(self, g_name: str, c: int, relation: str):
        """Whether the axis of a diagonal reflection (x - y = c for ``diag``, x + y = c for
        ``anti``) has ``relation`` (crosses / parallel / contains) to a fixed side of IR
        (:func:`verifier.paper.classes.diagonal_axis_relation`; needs G_M a step-graph)."""
        axis = "w" if g_name == "diag" else "u"
        other = "u" if axis == "w" else "w"
        lo, hi = self.ir_bound(axis + "_lo"), self.ir_bound(axis + "_hi")
        if relation == "contains":
            return z3.And(self.ir_fixed(axis), z3.Or(c == lo, c == hi))
        if relation == "parallel":
            return z3.And(self.ir_fixed(axis), lo < c, c < hi)
        if relation == "crosses":
            return z3.And(self.ir_fixed(other), lo <= c, c <= hi)
        raise ValueError(relation)

    # -- Definition 11: G_M -------------------------------------------------------------------------
    def gm_neighbours(self, v: Node) -> list:
        return [self.mm(w) for w in neighbours(v) if self.in_box(w)]

    @_memo
    def degree(self, v: Node) -> z3.ArithRef:
        """The degree of v in G_M (number of min-max nodes in N(v))."""
        return count(self.gm_neighbours(v))

    def degree_is(self, v: Node, d: int):
        nb = self.gm_neighbours(v)
        if not nb:
            return z3.BoolVal(d == 0)
        return exactly(nb, d)

    def degree_at_most(self, v: Node, d: int):
        nb = self.gm_neighbours(v)
        if not nb:
            return z3.BoolVal(True)
        return at_most(nb, d)

    @_memo
    def n_edges(self) -> z3.ArithRef:
        """|E(G_M)|: grid edges with both ends min-max nodes."""
        es = []
        for v in self.nodes:
            for w in ((v[0] + 1, v[1]), (v[0], v[1] + 1)):
                if self.in_box(w):
                    es.append(z3.And(self.mm(v), self.mm(w)))
        return count(es)

    def diag_count(self, v: Node) -> list:
        return [self.mm(w) for w in diagonals(v) if self.in_box(w)]

    @_memo
    def turns_at(self, v: Node):
        """Definition 12 (2) at v: any two G_M-neighbours of v are diagonal to each other."""
        nb = [w for w in neighbours(v) if self.in_box(w)]
        bad = [z3.And(self.mm(a), self.mm(b)) for a, b in combinations(nb, 2) if b not in diagonals(a)]
        return z3.Not(z3.And(self.mm(v), z3.Or(bad))) if bad else z3.BoolVal(True)

    # -- components of G_M: labels --------------------------------------------------------------------
    def _define_components(self):
        """Each min-max node v gets label lab[v] = the least index of a node of its component.
        Constraints: labels agree along edges, lab[v] <= idx(v), and a node that is not its
        own label has a neighbour of smaller rank (so following ranks down reaches a node whose
        index is the label, in the same component).  These determine lab uniquely."""
        if "_lab" in self._cache:
            return
        N = len(self.nodes)
        lab = {v: self.fresh_int(f"lab_{v[0]}_{v[1]}") for v in self.nodes}
        rank = {v: self.fresh_int(f"rk_{v[0]}_{v[1]}") for v in self.nodes}
        root = {}
        for v in self.nodes:
            i = self.index[v]
            mv = self.mm(v)
            self.constraints.append(z3.Implies(mv, z3.And(lab[v] >= 0, lab[v] <= i, rank[v] >= 0, rank[v] < N)))
            for w in ((v[0] + 1, v[1]), (v[0], v[1] + 1)):
                if self.in_box(w):
                    self.constraints.append(z3.Implies(z3.And(mv, self.mm(w)), lab[v] == lab[w]))
            down = [z3.And(self.mm(w), rank[w] < rank[v]) for w in neighbours(v) if self.in_box(w)]
            self.constraints.append(z3.Implies(z3.And(mv, lab[v] != i), z3.Or(down) if down else z3.BoolVal(False)))
            root[v] = self.define_bool(f"root_{v[0]}_{v[1]}", z3.And(mv, lab[v] == i))
        self._cache["_lab"] = lab
        self._cache["_rank"] = rank
        self._cache["_root"] = root

    def label(self, v: Node):
        self._define_components()
        return self._cache["_lab"][v]

    def component_root(self, v: Node):
        """v is a min-max node and the least node of its component of G_M."""
        self._define_components()
        return self._cache["_root"][v]

    @_memo
    def n_components(self) -> z3.ArithRef:
        return count(self.component_root(v) for v in self.nodes)

    @_memo
    def connected(self):
        """G_M is connected (exactly one component; G_M is never empty)."""
        return self.n_components() == 1

    def _define_forest(self):
        """A spanning tree of every component of G_M, with the facts Lemmas 12-13 need.

        Every min-max node that is not its component's root (the node whose index is the
        label) picks exactly one parent: a min-max neighbour of smaller rank, so parent pointers
        form a spanning tree of each component.  An edge of G_M that is no tree edge closes a
        cycle, and a component has a cycle iff it has such an edge (|E| >= |V|).
        ``sub[v]``: the subtree of v holds an end of a non-tree edge (defined by recursion down
        the tree); ``cyc[v]``: v's component has a cycle (the root's ``sub``, passed down the
        tree).  Both are determined by R whichever spanning trees are picked."""
        if "_cyc" in self._cache:
            return
        self._define_components()
        rank = self._cache["_rank"]
        par = {}
        for v in self.nodes:
            for w in neighbours(v):
                if self.in_box(w):
                    p = self.fresh_bool(f"par_{v[0]}_{v[1]}_{w[0]}_{w[1]}")
                    self.constraints.append(z3.Implies(p, z3.And(self.mm(v), self.mm(w), rank[w] < rank[v])))
                    par[(v, w)] = p
        for v in self.nodes:
            ps = [par[(v, w)] for w in neighbours(v) if self.in_box(w)]
            root = self.component_root(v)
            self.constraints.append(z3.Implies(z3.And(self.mm(v), z3.Not(root)), exactly(ps, 1)))
            self.constraints.append(z3.Implies(z3.Or(z3.Not(self.mm(v)), root), z3.And([z3.Not(p) for p in ps])))
        sub = {v: self.fresh_bool(f"sub_{v[0]}_{v[1]}") for v in self.nodes}
        cyc = {v: self.fresh_bool(f"cyc_{v[0]}_{v[1]}") for v in self.nodes}
        for v in self.nodes:
            nb = [w for w in neighbours(v) if self.in_box(w)]
            non_tree = z3.Or([z3.And(self.mm(v), self.mm(w), z3.Not(par[(v, w)]), z3.Not(par[(w, v)])) for w in nb])
            self.constraints.append(sub[v] == z3.Or(non_tree, z3.Or([z3.And(par[(w, v)], sub[w]) for w in nb])))
            self.constraints.append(cyc[v] == z3.If(self.component_root(v), sub[v],
                                                     z3.Or([z3.And(par[(v, w)], cyc[w]) for w in nb])))
        self._cache["_cyc"] = cyc

    def component_has_cycle(self, v: Node):
        """v is a min-max node whose component of G_M contains a cycle."""
        self._define_forest()
        return z3.And(self.mm(v), self._cache["_cyc"][v])

    def square_at(self, v: Node):
        """v and two non-opposite G_M-neighbours w1, w2 of v, and the fourth corner w1 + w2 - v,
        are min-max nodes (a unit square, the only 4-cycle of the grid, through v)."""
        opts = []
        nb = [w for w in neighbours(v) if self.in_box(w)]
        for a, b in combinations(nb, 2):
            if b in diagonals(a):
                d = (a[0] + b[0] - v[0], a[1] + b[1] - v[1])
                opts.append(z3.And(self.mm(a), self.mm(b), self.mm(d)))
        return z3.Or(opts) if opts else z3.BoolVal(False)

    # -- Definitions 12-13 and Theorem 1's shapes of G_M ------------------------------------------------
    @_memo
    def is_step_graph(self):
        """Definition 12 (path graph, read literally as in :func:`is_step_graph`): connected,
        |E| = |V| - 1, maximum degree 2, and the path turns at every node."""
        return self.define_bool("step", z3.And(
            self.connected(), self.n_edges() == self.n_minmax() - 1,
            z3.And([z3.Implies(self.mm(v), self.degree_at_most(v, 2)) for v in self.nodes]),
            z3.And([self.turns_at(v) for v in self.nodes]),
        ))

    @_memo
    def is_disconnected_step_graph(self):
        """Definition 13: more than one node; no two nodes on a common grid line; every node has
        one or two min-max nodes among its diagonal neighbours."""
        B = self.B
        lines = []
        for a in range(B):
            lines.append(at_most([self.mm((a, y)) for y in range(B)], 1))
            lines.append(at_most([self.mm((x, a)) for x in range(B)], 1))
        diag = []
        for v in self.nodes:
            ds = self.diag_count(v)
            if ds:
                diag.append(z3.Implies(self.mm(v), z3.And(at_least(ds, 1), at_most(ds, 2))))
            else:
                diag.append(z3.Not(self.mm(v)))
        return self.define_bool("dstep", z3.And(self.n_minmax() >= 2, z3.And(lines), z3.And(diag)))

    @_memo
    def is_four_cycle(self):
        """G_M is a cycle of length four: 4 nodes, 4 edges, every degree 2."""
        return self.define_bool("fourc", z3.And(
            self.n_minmax() == 4, self.n_edges() == 4,
            z3.And([z3.Implies(self.mm(v), self.degree_is(v, 2)) for v in self.nodes])))

    @_memo
    def gm_class(self, kind: str):
        """:func:`verifier.paper.definitions.gm_class` == kind."""
        single = self.n_minmax() == 1
        step = z3.And(z3.Not(single), self.is_step_graph())
        dstep = z3.And(z3.Not(single), z3.Not(self.is_step_graph()), self.is_disconnected_step_graph())
        four = z3.And(z3.Not(single), z3.Not(self.is_step_graph()), z3.Not(self.is_disconnected_step_graph()),
                      self.is_four_cycle())
        table = {"single": single, "step": step, "disconnected-step": dstep, "four-cycle": four}
        if kind == "other":
            return z3.Not(z3.Or(list(table.values())))
        return table[kind]

    # -- symmetry (Section 2) and Definition 14 ---------------------------------------------------------
    @_memo
    def candidate_automorphisms(self) -> list[Automorphism]:
        """The grid automorphisms v -> g(v) + t that can preserve a non-empty configuration
        inside the box: g is not the identity (a non-trivial translation moves a finite set);
        the image of the box meets the box; for a reflection, phi^2 = translation by
        g(t) + t must vanish (else a power of phi is a non-trivial translation)."""
        B = self.B
        out = []
        for g in SYMMETRIES:
            if g is IDENTITY:
                continue
            xs = [g((x, y)) for x in (0, B - 1) for y in (0, B - 1)]
            gx0 = min(p[0] for p in xs)
            gy0 = min(p[1] for p in xs)
            for tx in range(-gx0 - (B - 1), -gx0 + B):
                for ty in range(-gy0 - (B - 1), -gy0 + B):
                    t = (tx, ty)
                    if not g.is_rotation:
                        gt = g(t)
                        if (gt[0] + tx, gt[1] + ty) != (0, 0):
                            continue
                    phi = Automorphism(g, t)
                    if self.anchored and not self._fixed_mers(phi):
                        continue
                    out.append(phi)
        return out

    @_memo
    def _fixed_mers(self, phi: Automorphism) -> tuple:
        """The anchored rectangles [0, W] x [0, H] that phi maps onto themselves.  An
        automorphism maps R, hence its MER, onto itself (grid automorphisms map grid lines to
        grid lines), so with the anchor phi can only be an automorphism if this is non-empty."""
        out = []
        for W in range(self.B):
            for H in range(self.B):
                corners = {(0, 0), (W, 0), (0, H), (W, H)}
                if {phi(c) for c in corners} == corners:
                    out.append((W, H))
        return tuple(out)

    @_memo
    def aut(self, phi: Automorphism):
        """phi is an automorphism of the configuration: lambda(phi(v)) = lambda(v) for every
        node v (only nodes of the box or mapped into it can hold robots)."""
        eqs = []
        for u in self.nodes:
            eqs.append(self.r[u] == self.robot(phi(u)))
        inv_g = phi.g.inverse()
        for u in self.nodes:  # nodes outside the box mapped into it
            pre = inv_g((u[0] - phi.t[0], u[1] - phi.t[1]))
            if not self.in_box(pre):
                eqs.append(z3.Not(self.r[u]))
        a = self.define_bool(f"aut_{phi.g.name}_{phi.t[0]}_{phi.t[1]}", z3.And(eqs))
        if self.anchored:  # implied (see _fixed_mers); helps propagation
            self.constraints.append(z3.Implies(a, z3.Or([self.mer_is(W, H) for W, H in self._fixed_mers(phi)])))
        return a

    def auts_where(self, pred) -> list:
        return [(phi, self.aut(phi)) for phi in self.candidate_automorphisms() if pred(phi)]

    @_memo
    def n_automorphisms(self) -> z3.ArithRef:
        return count(a for _, a in self.auts_where(lambda p: True))

    @_memo
    def symmetric(self):
        """|Aut(C)| > 1."""
        return z3.Or([a for _, a in self.auts_where(lambda p: True)])

    @_memo
    def has_rotation(self):
        return z3.Or([a for _, a in self.auts_where(lambda p: p.kind == "rotation")])

    @_memo
    def has_node_rotation(self):
        """A rotation about a grid node."""
        return z3.Or([a for _, a in self.auts_where(lambda p: p.kind == "rotation" and p.center_kind == "node")])

    @_memo
    def has_hv_reflection(self):
        return z3.Or([a for _, a in self.auts_where(lambda p: p.axis in ("vertical", "horizontal"))])

    @_memo
    def n_reflections(self):
        return count(a for _, a in self.auts_where(lambda p: p.kind == "reflection"))

    def single_reflection(self, phi: Automorphism):
        """Aut(C) = {id, phi} with phi a reflection (the paper's "single line of symmetry")."""
        return z3.And(self.aut(phi), self.n_automorphisms() == 1)

    @_memo
    def partitive(self):
        """Some automorphism is partitive (Definition 14; :func:`verifier.paper.symmetry.is_partitive`
        decides it from (g, t) alone: it fixes no grid node)."""
        return z3.Or([a for _, a in self.auts_where(is_partitive)])

    # -- Section 4: classes I1-I4 -----------------------------------------------------------------------
    def algorithm_class(self, cls: str):
        """:func:`verifier.paper.classes.algorithm_class` == cls."""
        one = self.n_minmax() == 1
        if cls == "I1":
            return one
        if cls == "I4":
            return z3.And(z3.Not(one), self.has_rotation())
        if cls == "I3":
            return z3.And(z3.Not(one), z3.Not(self.has_rotation()), self.n_reflections() == 1)
        if cls == "I2":
            return z3.And(z3.Not(one), z3.Not(self.symmetric()))
        raise ValueError(cls)

    def corollary2_applies(self):
        """:func:`verifier.paper.classes.corollary2_applies` (literal reading)."""
        return z3.And(self.gm_class("four-cycle"), z3.Or(self.has_hv_reflection(), self.has_node_rotation()))

    def corollary3_applies(self):
        even = self.n_minmax() % 2 == 0
        return z3.And(self.gm_class("disconnected-step"),
                      z3.Or(self.has_hv_reflection(), z3.And(even, self.has_node_rotation())))

    def diagonal_reflection_with(self, relation: str):
        """Some diagonal reflection whose axis has ``relation`` to a fixed side of IR."""
        opts = []
        for phi, a in self.auts_where(lambda p: p.axis in ("diagonal", "anti-diagonal")):
            opts.append(z3.And(a, self.diagonal_axis_relation(phi.g.name, phi.t[0], relation)))
        return z3.Or(opts) if opts else z3.BoolVal(False)

    def corollary4_applies(self, fixed_line_reading: str = "crosses"):
        """:func:`verifier.paper.classes.corollary4_applies` (single_is_step False, rotation about a node)."""
        return z3.And(self.gm_class("step"), z3.Or(
            z3.And(self.n_minmax() > 2, self.has_hv_reflection()),
            self.diagonal_reflection_with(fixed_line_reading),
            self.has_node_rotation()))

    # -- Section 3: centrality and Weber nodes -------------------------------------------------------------
    @_memo
    def centrality(self, v: Node) -> z3.ArithRef:
        """c(v) = sum of d(u, v) over robot positions u (weak multiplicity, Section 3)."""
        return z3.Sum([z3.If(self.r[u], manhattan(u, v), 0) for u in self.nodes])

    def unique_weber_node(self, c: Node):
        """{c} is the set of Weber nodes: among the MER's nodes, c alone has least centrality."""
        return z3.And(self.in_mer(c), z3.And([z3.Implies(self.in_mer(v), self.centrality(v) > self.centrality(c))
                                              for v in self.nodes if v != c]))

    # -- Section 2: frame strings, key frames, views (anchored) ---------------------------------------------
    def _frames(self, W: int, H: int):
        """The admissible frames of an MER [0, W] x [0, H]: (g, order) where order lists the
        MER's nodes by their index in the frame's string (see :class:`verifier.paper.symmetry.Frame`)."""
        out = []
        mer_nodes = [(x, y) for x in range(W + 1) for y in range(H + 1)]
        for g in SYMMETRIES:
            imgs = {v: g(v) for v in mer_nodes}
            gx0 = min(p[0] for p in imgs.values())
            gy0 = min(p[1] for p in imgs.values())
            gx1 = max(p[0] for p in imgs.values())
            gy1 = max(p[1] for p in imgs.values())
            w, h = gx1 - gx0, gy1 - gy0
            if h > w:
                continue
            idx = {v: (p[0] - gx0) * (h + 1) + (p[1] - gy0) for v, p in imgs.items()}
            order = sorted(mer_nodes, key=lambda v: idx[v])
            out.append((g, order, idx))
        return out

    @_memo
    def _frame_strings(self, W: int, H: int):
        frames = self._frames(W, H)
        strings = []
        for g, order, idx in frames:
            bits = [z3.If(self.r[v], z3.BitVecVal(1, 1), z3.BitVecVal(0, 1)) for v in order]
            s = bits[0] if len(bits) == 1 else z3.Concat(*bits)
            strings.append(s)
        self._cache[("_strings", W, H)] = (frames, strings)
        # implied: finitely many strings have a maximum, so some frame is a key frame (a
        # CDCL solver would otherwise have to refute cyclic orders through the comparators)
        self.constraints.append(z3.Or([self.key_frame(W, H, j) for j in range(len(frames))]))
        return frames, strings

    @_memo
    def key_frame(self, W: int, H: int, j: int):
        """Frame j (of :meth:`_frames`) carries the largest string (given MER = [0,W]x[0,H])."""
        frames, strings = self._cache.get(("_strings", W, H)) or self._frame_strings(W, H)
        key = self.define_bool(f"key_{W}_{H}_{j}", z3.And([z3.UGE(strings[j], s) for s in strings]))
        # implied: two key frames carry equal strings, bit by bit (antisymmetry of >=); stated
        # cell-wise so that the solver need not rediscover it through the comparators
        for i in range(j):
            other = self.key_frame(W, H, i)
            self.constraints.append(z3.Implies(z3.And(key, other), z3.And(
                [self.r[a] == self.r[b] for a, b in zip(frames[i][1], frames[j][1])])))
        return key

    @_memo
    def unique_key_frame(self):
        """Exactly one frame attains the largest string (Section 2, key corner):
        ``len(key_frames(R)) == 1``."""
        opts = []
        for W in range(self.B):
            for H in range(self.B):
                frames, _ = self._frame_strings(W, H)
                keys = [self.key_frame(W, H, j) for j in range(len(frames))]
                opts.append(z3.And(self.mer_is(W, H), exactly(keys, 1)))
        return z3.Or(opts)

    @_memo
    def equal_key_strings_give_automorphism(self, W: int, H: int):
        """Implied constraint for the views (Observation 6), not used by Observation 5.

        If frames i and j carry the same string, the MER's nodes are read in the same order of
        lambda values, so v -> frame_j^-1(frame_i(v)) (a grid automorphism mapping the MER onto
        itself) preserves lambda on the MER, and outside the MER there are no robots: it is an
        automorphism of R.  So two key frames i, j make aut(phi_ij) true."""
        frames, _ = self._cache.get(("_strings", W, H)) or self._frame_strings(W, H)
        cands = {(p.g.name, p.t): p for p in self.candidate_automorphisms()}
        for j in range(len(frames)):
            for i in range(j):
                gi, _, idx_i = frames[i]
                gj, order_j, _ = frames[j]
                # phi(v) = the node read by frame j at the position where frame i reads v
                phi_map = {v: order_j[idx_i[v]] for v in idx_i}
                g = gj.inverse().compose(gi)
                v0 = (0, 0)
                t = (phi_map[v0][0] - g(v0)[0], phi_map[v0][1] - g(v0)[1])
                phi = cands.get((g.name, t))
                if phi is None or any(phi(v) != w for v, w in phi_map.items()):
                    continue
                self.constraints.append(z3.Implies(
                    z3.And(self.mer_is(W, H), self.key_frame(W, H, i), self.key_frame(W, H, j)), self.aut(phi)))
        return True

    def view_index(self, W: int, H: int, v: Node) -> z3.ArithRef:
        """The view's first component of v (:func:`verifier.paper.symmetry.view`): the least index of
        v over the key frames (given MER = [0,W]x[0,H])."""
        frames, _ = self._frame_strings(W, H)
        sel = {j: self.key_frame(W, H, j) for j in range(len(frames))}
        m = self.fresh_int(f"view_{W}_{H}_{v[0]}_{v[1]}")
        self.constraints.append(z3.Implies(self.mer_is(W, H), z3.And(
            z3.And([z3.Implies(s, m <= frames[j][2][v]) for j, s in sel.items()]),
            z3.Or([z3.And(s, m == frames[j][2][v]) for j, s in sel.items()]))))
        return m

    def views_distinct(self, W: int, H: int, nodes) -> z3.BoolRef:
        """Given MER = [0,W]x[0,H]: the nodes have pairwise different views (first components)."""
        views = [self.view_index(W, H, v) for v in nodes]
        return z3.And([views[i] != views[j] for i in range(len(views)) for j in range(i + 1, len(views))] or [True])

    # -- helpers for claims ------------------------------------------------------------------------------
    def nearest_neighbours_to_boundary(self, c: Node, name: str) -> list[Node]:
        sx, sy = _QUADRANT[name]
        return [(c[0] + sx, c[1]), (c[0], c[1] + sy)]

    def nearest_neighbour_to_corner(self, c: Node, pair) -> Node:
        dx, dy = _CORNER_OF_PAIR[frozenset(pair)]
        return (c[0] + dx, c[1] + dy)

    def vm_neighbours_exactly(self, v: Node, expected) -> z3.BoolRef:
        """N(v) intersect V_M equals the set ``expected``."""
        expected = set(expected)
        return z3.And([self.mm(w) if w in expected else z3.Not(self.mm(w)) for w in neighbours(v)])

    def sub(self, cells: dict, prefix: str) -> "Encoding":
        """A second configuration over the same box (same encoding class, shared constraints)."""
        e = type(self)(self.B, cells=cells, prefix=prefix, anchor=False, constraints=self.constraints)
        e.deadline = self.deadline
        return e

    # -- decoding --------------------------------------------------------------------------------------
    def decode(self, model) -> list[Node]:
        """The robot positions of a model."""
        return [v for v in self.nodes if z3.is_true(model.eval(self.r[v], model_completion=True))]

