"""The rotated-coordinate encoding ("fast"), beside the literal one of :mod:`.encoding`.

Everything here is an exact reformulation of a definition that the literal encoding states
cell by cell; tests/test_smt_encoding.py evaluates both on fixed configurations against the
Python definitions, and the claim queries of both agree with enumeration at small boxes.

Rotated extremes.  In rotated coordinates (u, w) = (x + y, x - y) the Manhattan distance is
max(|du|, |dw|), so the eccentricity of a node v is

    ecc(v) = max(u_v - umin, umax - u_v, w_v - wmin, wmax - w_v)

(umin ... the robots' extremes): every notion built on distances to robots needs only these
four numbers instead of one term per robot.

* radius and V_M: the nodes of eccentricity <= k form the box [umax - k, umin + k] x
  [wmax - k, wmin + k]; the radius is the least k for which that box holds a grid node (a pair
  of equal parity): k0 = max(ceil(du / 2), ceil(dw / 2)) with du = umax - umin, dw = wmax - wmin,
  and k = k0 + 1 if du = dw = 2 k0 and umax - wmax is odd (the box is then one point that is
  not a node), else k = k0 (:func:`verifier.paper.definitions.radius` / ``centers_box``);
* enclosing diamonds (Definition 6): the diamond (c, s) encloses R iff ecc(c) <= s;
* boundaries of a MED (after Definition 5): for a diamond M = (c, k) that encloses R, B_UR is
  the side u = u_c + k, so it holds a robot iff umax = u_c + k; likewise B_DL (umin = u_c - k),
  B_UL (wmin = w_c - k) and B_DR (wmax = w_c + k).  A robot lies within distance 1 of B_UR iff
  umax >= u_c + k - 1 (Lemma 8's C2 and C3).  These two are defined here for the enclosing
  diamonds only (false otherwise): every claim reads boundaries of MEDs, M_v with v in V_M;
* the intersection of the MEDs (Definition 10): v lies in every MED iff its distance to every
  MED centre is at most the size, i.e. iff v is within that size of the four rotated extremes
  of the set of MED centres (the same identity applied to the centres).

Weber nodes.  The centrality c(v) = sum over robots of |x_r - x_v| + |y_r - y_v| separates into
X(x_v) + Y(y_v), so the Weber nodes are (argmin X) x (argmin Y).  X(a + 1) - X(a) = 2 P(a) - n
with P(a) the number of robots in the columns <= a: X has the unique minimum a iff
2 P(a - 1) < n < 2 P(a) (a strict weighted median); the same for Y with rows.

Symmetries with the MER as a variable.  With the MER anchored at the origin and its width W and
height H as one-hot Booleans, each of the 7 non-trivial point symmetries g has exactly one
translation that maps the MER onto itself (e.g. flip_x: (x, y) -> (W - x, y)); R admits an
automorphism with linear part g iff the anchored image T_g of R under g equals R.  The images
need only three grids that depend on W or H (flip_x, flip_y and rot180 = flip_y of the flip_x
image, each one OR over B values per cell); the other four are their transposes.  So the
automorphism tests cost O(B^3) instead of O(B^4), and the literal candidate automorphisms
phi = (g, t) are kept: phi is an automorphism iff R is invariant under g's member and R's MER
is one of the rectangles that phi maps onto itself.

Frame strings (Section 2, Configuration View).  The string of a frame is its image T_g read
column by column; all the admissible frames of R have the same shape (the MER with its shorter
side vertical), so comparing the images padded to the B x B box (zeros outside) column-major
orders them as the strings.  A key frame is an admissible frame whose padded image is
lexicographically largest.
"""

from __future__ import annotations

import z3

from ...paper.grid import IDENTITY, SYMMETRIES, Node, rotated
from ...paper.symmetry import Automorphism
from .encoding import Encoding, _memo, count, exactly

# The anchored image of R under g is read from R (image[x, y] = R[source(x, y)]); for the four
# maps that swap the axes it is the transpose of another image.
_TRANSPOSE_OF = {"diag": "id", "anti": "rot180", "rot90": "flip_y", "rot270": "flip_x"}
_SWAPS_AXES = frozenset(_TRANSPOSE_OF)


class FastEncoding(Encoding):
    mode = "fast"

    # -- rotated extremes: eccentricity, radius, V_M ---------------------------------------------
    def _onehot_extreme(self, sel: dict, coord: str, end: str, name: str):
        """The extreme of u (or w) over the nodes v with ``sel[v]``, as one-hot Booleans over its
        possible values (diagonal lines): ``is_[a]`` iff a selected node lies on the line
        coord = a and none beyond it."""
        i = 0 if coord == "u" else 1
        vals = sorted({rotated(v)[i] for v in sel}, reverse=(end == "hi"))  # the far end first
        line = {a: [] for a in vals}
        for v, b in sel.items():
            line[rotated(v)[i]].append(b)
        is_, reach, beyond = {}, {}, z3.BoolVal(False)
        for a in vals:
            on = z3.Or(line[a])
            is_[a] = self.define_bool(f"{name}{a}", z3.And(on, z3.Not(beyond)))
            beyond = self.define_bool(f"{name}b{a}", z3.Or(beyond, on))
            reach[a] = beyond
        self._cache[("_reach", name)] = (reach, vals)
        return is_

    def reaches(self, name: str, t: int):
        """For the extreme ``name`` (made by :meth:`extreme`): min <= t (a 'lo' extreme) or
        max >= t ('hi'), as a Boolean: some selected node lies at t or beyond."""
        reach, vals = self._cache[("_reach", name)]
        if t in reach:
            return reach[t]
        lo_end = vals[0] < vals[-1]  # ascending: a 'lo' extreme
        beyond = [a for a in vals if (a <= t if lo_end else a >= t)]
        return reach[max(beyond) if lo_end else min(beyond)] if beyond else z3.BoolVal(False)

    def extreme(self, sel: dict, coord: str, end: str, name: str) -> z3.ArithRef:
        """min / max of u or w over the selected nodes (defined when some node is selected),
        through one-hot values: the solver reasons on Booleans, not on N inequalities."""
        is_ = self._onehot_extreme(sel, coord, end, name)
        self._cache[("_onehot", name)] = is_
        e = self.fresh_int(name)
        self.constraints.append(z3.And([z3.Implies(b, e == a) for a, b in is_.items()]))
        return e

    @_memo
    def robot_extent(self, coord: str, end: str) -> z3.ArithRef:
        """min/max of u = x + y or w = x - y over the robots (R is never empty)."""
        e = self.extreme(self.r, coord, end, f"R{coord}{end}")
        self.constraints.append(z3.Or(list(self._cache[("_onehot", f"R{coord}{end}")].values())))
        return e

    @_memo
    def extent_odd(self, coord: str, end: str):
        """The extreme is odd."""
        self.robot_extent(coord, end)
        return z3.Or([b for a, b in self._cache[("_onehot", f"R{coord}{end}")].items() if a % 2])

    def _ext(self):
        return (self.robot_extent("u", "lo"), self.robot_extent("u", "hi"),
                self.robot_extent("w", "lo"), self.robot_extent("w", "hi"))

    def ecc_le(self, v: Node, k):
        """ecc(v) <= k, from the four rotated extremes of the robots."""
        umin, umax, wmin, wmax = self._ext()
        u, w = rotated(v)
        return z3.And(umax - k <= u, u <= umin + k, wmax - k <= w, w <= wmin + k)

    def ecc_ge(self, v: Node, k):
        umin, umax, wmin, wmax = self._ext()
        u, w = rotated(v)
        return z3.Or(u - umin >= k, umax - u >= k, w - wmin >= k, wmax - w >= k)

    def _define_radius_and_minmax(self):
        if "_k" in self._cache:
            return
        umin, umax, wmin, wmax = self._ext()
        du, dw = umax - umin, wmax - wmin
        k0 = self.fresh_int("k0")
        # k0 = max(ceil(du/2), ceil(dw/2)): the least integer with 2 k0 >= du and 2 k0 >= dw
        self.constraints.append(z3.And(2 * k0 >= du, 2 * k0 >= dw, z3.Or(2 * k0 - 2 < du, 2 * k0 - 2 < dw)))
        fix = z3.And(du == 2 * k0, dw == 2 * k0, self.extent_odd("u", "hi") != self.extent_odd("w", "hi"))
        k = self.fresh_int("k")
        self.constraints.append(k == k0 + z3.If(fix, 1, 0))
        self._cache["_k"] = k
        self._cache["_mm"] = {v: self.define_bool(f"mm_{v[0]}_{v[1]}", self.ecc_le(v, k)) for v in self.nodes}

    # -- boundaries of a MED (defined for enclosing diamonds of size k) ---------------------------
    _SIDE = {"UR": ("u", "hi", 1), "DL": ("u", "lo", -1), "DR": ("w", "hi", 1), "UL": ("w", "lo", -1)}

    @_memo
    def occupied_boundary(self, c: Node, name: str):
        """B_name of M_c = (c, k) holds a robot, for M_c enclosing R (false otherwise): the
        robots' extreme in the side's direction lies on the side."""
        coord, end, sign = self._SIDE[name]
        ext = self.robot_extent(coord, end)
        cu = rotated(c)[0 if coord == "u" else 1]
        return self.define_bool(f"occ_{c[0]}_{c[1]}_{name}",
                                z3.And(self.ecc_le(c, self.radius()), ext == cu + sign * self.radius()))

    @_memo
    def robot_within_one(self, c: Node, name: str):
        """Some robot within distance 1 of B_name of M_c, for M_c enclosing R (false otherwise):
        the extreme reaches the side or the diagonal line next to it inside the diamond."""
        coord, end, sign = self._SIDE[name]
        ext = self.robot_extent(coord, end)
        cu = rotated(c)[0 if coord == "u" else 1]
        k = self.radius()
        near = ext >= cu + k - 1 if sign > 0 else ext <= cu - k + 1
        return z3.And(self.ecc_le(c, k), near)

    # -- Definition 10 ------------------------------------------------------------------------------
    @_memo
    def med_centre_extent(self, coord: str, end: str):
        """min/max of u or w over the centres of the MEDs."""
        return self.extreme({c: self.med(c) for c in self.nodes}, coord, end, f"M{coord}{end}")

    @_memo
    def in_every_med(self, v: Node):
        """v lies in every MED: within the MED size of the rotated extremes of the MED centres."""
        s = self.med_size()
        lo_u, hi_u = self.med_centre_extent("u", "lo"), self.med_centre_extent("u", "hi")
        lo_w, hi_w = self.med_centre_extent("w", "lo"), self.med_centre_extent("w", "hi")
        u, w = rotated(v)
        return z3.And(hi_u - s <= u, u <= lo_u + s, hi_w - s <= w, w <= lo_w + s)

    # -- Weber nodes ----------------------------------------------------------------------------------
    @_memo
    def _prefix_counts(self, axis: int):
        """P[a]: the number of robots with coordinate ``axis`` <= a, and n."""
        lines = [count(self.r[v] for v in self.nodes if v[axis] == a) for a in range(self.B)]
        P, acc = [], z3.IntVal(0)
        for a in range(self.B):
            p = self.fresh_int(f"P{'xy'[axis]}{a}")
            self.constraints.append(p == acc + lines[a])
            P.append(p)
            acc = p
        return P

    @_memo
    def unique_median(self, axis: int, a: int):
        """a is the unique minimiser of the sum of |coordinate - a| over the robots."""
        P = self._prefix_counts(axis)
        n = P[-1]
        below = P[a - 1] if a > 0 else z3.IntVal(0)
        return z3.And(2 * below < n, 2 * P[a] > n)

    def unique_weber_node(self, c: Node):
        """{c} is the set of Weber nodes (weak centrality): c is the unique median in x and in y."""
        return z3.And(self.unique_median(0, c[0]), self.unique_median(1, c[1]))

    # -- the MER as a variable ----------------------------------------------------------------------
    @_memo
    def _suffix_occupied(self, axis: int):
        occ = [self.col_occupied(a) if axis == 0 else self.row_occupied(a) for a in range(self.B)]
        suf = [None] * (self.B + 1)
        suf[self.B] = z3.BoolVal(False)
        for a in range(self.B - 1, -1, -1):
            suf[a] = self.define_bool(f"suf{'xy'[axis]}{a}", z3.Or(occ[a], suf[a + 1]))
        return occ, suf

    @_memo
    def side_is(self, axis: int, a: int):
        """With the anchor: the MER's width (axis 0) or height (axis 1) is a (its last column /
        row is a)."""
        occ, suf = self._suffix_occupied(axis)
        return self.define_bool(f"{'WH'[axis]}{a}", z3.And(occ[a], z3.Not(suf[a + 1])))

    def mer_is(self, W: int, H: int):
        assert self.anchored
        return z3.And(self.side_is(0, W), self.side_is(1, H))

    @_memo
    def _parity(self, axis: int, odd: bool):
        return z3.Or([self.side_is(axis, a) for a in range(self.B) if a % 2 == int(odd)] or [z3.BoolVal(False)])

    @_memo
    def square(self):
        return z3.Or([z3.And(self.side_is(0, a), self.side_is(1, a)) for a in range(self.B)])

    # -- images of R under the point symmetries ------------------------------------------------------
    @_memo
    def image(self, g_name: str) -> dict:
        """T_g: the anchored image of R under g, as a dict cell -> Bool (False beyond the image)."""
        assert self.anchored, "the images need the MER anchored at the origin"
        B = self.B
        if g_name == "id":
            return dict(self.r)
        if g_name in _SWAPS_AXES:
            src = self.image(_TRANSPOSE_OF[g_name])
            return {(x, y): src[(y, x)] for (x, y) in self.nodes}
        if g_name in ("flip_x", "flip_y", "rot180"):
            axis = 1 if g_name == "flip_y" else 0
            base = self.r if g_name != "rot180" else self.image("flip_x")
            if g_name == "rot180":
                axis = 1
            out = {}
            for v in self.nodes:
                terms = []
                for a in range(v[axis], B):  # the side a of the MER, a >= this coordinate
                    src = (a - v[0], v[1]) if axis == 0 else (v[0], a - v[1])
                    terms.append(z3.And(self.side_is(axis, a), base[src]))
                out[v] = self.define_bool(f"T{g_name}_{v[0]}_{v[1]}", z3.Or(terms))
            return out
        raise ValueError(g_name)

    @_memo
    def _invariant(self, g_name: str):
        T = self.image(g_name)
        return self.define_bool(f"inv_{g_name}", z3.And([self.r[v] == T[v] for v in self.nodes]))

    def invariant(self, g_name: str):
        """R is invariant under the member of g that maps its MER onto itself (R = T_g)."""
        self._invariance_facts()
        return self._invariant(g_name)

    @_memo
    def _invariance_facts(self):
        """Implied constraints (facts about the encoded objects, not assumptions): an
        automorphism maps the set of robots onto itself, so it maps the robots' rotated
        extremes onto each other.  In (u, w) the members of the point symmetries for the MER
        [0, W] x [0, H] act as flip_x: (u, w) -> (W - w, W - u); flip_y: (H + w, u - H);
        rot180: (W + H - u, W - H - w); diag: (u, -w); anti (W = H): (2W - u, w);
        rot90 (W = H): (W + w, W - u) and rot270 its inverse.  Stated so that the solver need not
        rediscover them cell by cell."""
        umin, umax, wmin, wmax = self._ext()
        W, H = self._side_value(0), self._side_value(1)
        facts = {
            "flip_x": z3.And(umin == W - wmax, umax == W - wmin),
            "flip_y": z3.And(umin == H + wmin, umax == H + wmax),
            "rot180": z3.And(umin + umax == W + H, wmin + wmax == W - H),
            "diag": wmin == -wmax,
            "anti": z3.And(W == H, umin + umax == 2 * W),
            "rot90": z3.And(W == H, umin == W + wmin, umax == W + wmax),
            "rot270": z3.And(W == H, umin == W - wmax, umax == W - wmin),
        }
        for g, f in facts.items():
            self.constraints.append(z3.Implies(self._invariant(g), f))
        return True

    _NONTRIVIAL = tuple(g.name for g in SYMMETRIES if g is not IDENTITY)
    _ROTATIONS = ("rot90", "rot180", "rot270")
    _REFLECTIONS = ("flip_x", "flip_y", "diag", "anti")

    def _member(self, g, W: int, H: int) -> Automorphism | None:
        """The automorphism v -> g(v) + t mapping [0, W] x [0, H] onto itself (None if none)."""
        corners = [(0, 0), (W, 0), (0, H), (W, H)]
        img = [g(c) for c in corners]
        t = (-min(p[0] for p in img), -min(p[1] for p in img))
        phi = Automorphism(g, t)
        return phi if {phi(c) for c in corners} == set(corners) else None

    @_memo
    def candidate_automorphisms(self) -> list[Automorphism]:
        """The automorphisms that map some anchored rectangle [0, W] x [0, H] in the box onto
        itself (as in the literal encoding; here read off from (g, W, H) directly)."""
        out = {}
        for g in SYMMETRIES:
            if g is IDENTITY:
                continue
            for W in range(self.B):
                for H in range(self.B):
                    phi = self._member(g, W, H)
                    if phi is not None:
                        out.setdefault((g.name, phi.t), phi)
        return list(out.values())

    @_memo
    def _fixed_mers(self, phi: Automorphism) -> tuple:
        return tuple((W, H) for W in range(self.B) for H in range(self.B) if self._member(phi.g, W, H) == phi)

    @_memo
    def aut(self, phi: Automorphism):
        """phi is an automorphism of R: R is invariant under phi's linear part and R's MER is one
        that phi maps onto itself."""
        mers = self._fixed_mers(phi)
        ws = {W for W, _ in mers}
        hs = {H for _, H in mers}
        if len(mers) == len(ws) * len(hs):  # a product: W in ws and H in hs
            where = z3.And(z3.Or([self.side_is(0, W) for W in sorted(ws)]), z3.Or([self.side_is(1, H) for H in sorted(hs)]))
        else:
            where = z3.Or([self.mer_is(W, H) for W, H in mers])
        return self.define_bool(f"aut_{phi.g.name}_{phi.t[0]}_{phi.t[1]}", z3.And(self.invariant(phi.g.name), where))

    # The counts and disjunctions over all candidates, through the seven invariance tests (at
    # most one candidate per linear part can hold: the one for R's MER).
    @_memo
    def n_automorphisms(self):
        return count(self.invariant(g) for g in self._NONTRIVIAL)

    @_memo
    def symmetric(self):
        return z3.Or([self.invariant(g) for g in self._NONTRIVIAL])

    @_memo
    def has_rotation(self):
        return z3.Or([self.invariant(g) for g in self._ROTATIONS])

    @_memo
    def has_hv_reflection(self):
        return z3.Or(self.invariant("flip_x"), self.invariant("flip_y"))

    @_memo
    def n_reflections(self):
        return count(self.invariant(g) for g in self._REFLECTIONS)

    @_memo
    def has_node_rotation(self):
        """A rotation about a grid node: by 180 degrees about (W/2, H/2) with W, H even, or by
        90 / 270 degrees about (W/2, W/2) with W even."""
        even_w, even_h = self._parity(0, False), self._parity(1, False)
        return z3.Or(z3.And(self.invariant("rot180"), even_w, even_h),
                     z3.And(z3.Or(self.invariant("rot90"), self.invariant("rot270")), even_w))

    @_memo
    def partitive(self):
        """Some automorphism fixes no grid node (Definition 14, :func:`verifier.paper.symmetry.is_partitive`):
        flip_x / flip_y with the axis x = W/2 / y = H/2 through edges (W / H odd); rot180 about a
        centre that is not a node; rot90 / rot270 about (W/2, W/2) with W odd.  The diagonal axes
        through the anchored MER's corners always hold nodes."""
        odd_w, odd_h = self._parity(0, True), self._parity(1, True)
        return z3.Or(z3.And(self.invariant("flip_x"), odd_w), z3.And(self.invariant("flip_y"), odd_h),
                     z3.And(self.invariant("rot180"), z3.Or(odd_w, odd_h)),
                     z3.And(z3.Or(self.invariant("rot90"), self.invariant("rot270")), odd_w))

    # -- symmetry breaking -------------------------------------------------------------------------
    @_memo
    def lex_leader(self):
        """R's MER is at least as wide as high and R is the largest of its images T_g with that
        shape (padded to the box, read column by column as the frame strings are): the identity
        frame is then a key frame.  Every image of a configuration is a configuration with the
        same answers to every registered claim (tests/test_smt_claims.py checks the invariance of
        the Python predicates under the 8 symmetries), and the images of R that are at least as
        wide as high are the same set for each of them, so one of them has this property: a
        search may keep only it (up to 8 times fewer configurations, the verdict unchanged)."""
        return z3.And(self.admissible("id"), *[z3.Implies(self.admissible(g.name), self.string_geq("id", g.name))
                                               for g in SYMMETRIES if g is not IDENTITY])

    # -- frame strings, key frames and views ----------------------------------------------------------
    @_memo
    def admissible(self, g_name: str):
        """Frame g's image has its shorter side vertical (for a square MER every frame)."""
        W, H = self._side_value(0), self._side_value(1)
        return (W <= H) if g_name in _SWAPS_AXES else (H <= W)

    @_memo
    def _side_value(self, axis: int):
        v = self.fresh_int("WH"[axis])
        self.constraints.append(z3.And([z3.Implies(self.side_is(axis, a), v == a) for a in range(self.B)]))
        return v

    def _padded_cells(self, g_name: str) -> list:
        """The image T_g padded to the box, in string order (column by column, upwards)."""
        T = self.image(g_name)
        return [T[(x, y)] for x in range(self.B) for y in range(self.B)]

    @_memo
    def _equal_prefix(self, a: str, b: str) -> list:
        """E[i]: the padded strings of frames a and b agree on their first i cells (a < b)."""
        sa, sb = self._padded_cells(a), self._padded_cells(b)
        E = [z3.BoolVal(True)]
        for i, (p, q) in enumerate(zip(sa, sb)):
            E.append(self.define_bool(f"eq_{a}_{b}_{i}", z3.And(E[-1], p == q)))
        return E

    @_memo
    def string_geq(self, a: str, b: str):
        """The padded string of frame a is lexicographically >= that of frame b (a Boolean
        comparator: equal, or equal up to a cell where a has a robot and b none)."""
        if a == b:
            return z3.BoolVal(True)
        E = self._equal_prefix(*sorted((a, b)))
        sa, sb = self._padded_cells(a), self._padded_cells(b)
        return self.define_bool(f"geq_{a}_{b}", z3.Or(E[-1], *[z3.And(E[i], sa[i], z3.Not(sb[i])) for i in range(len(sa))]))

    @_memo
    def frame_key(self, g_name: str):
        """Frame g is a key frame: admissible, and its string is the largest of the admissible ones."""
        geq = [z3.Implies(self.admissible(h), self.string_geq(g_name, h)) for h in (g.name for g in SYMMETRIES)
               if h != g_name]
        return self.define_bool(f"key_{g_name}", z3.And(self.admissible(g_name), *geq))

    @_memo
    def _key_frames_defined(self):
        names = [g.name for g in SYMMETRIES]
        keys = [self.frame_key(n) for n in names]
        # implied: finitely many strings have a maximum, so some frame is a key frame
        self.constraints.append(z3.Or(keys))
        # implied: two key frames carry equal strings, cell by cell (antisymmetry of >=), stated
        # so that the solver need not rediscover it through the comparators
        for i, a in enumerate(names):
            for b in names[i + 1:]:
                Ta, Tb = self.image(a), self.image(b)
                self.constraints.append(z3.Implies(z3.And(self.frame_key(a), self.frame_key(b)),
                                                   z3.And([Ta[v] == Tb[v] for v in self.nodes])))
        return True

    def key_frame(self, W: int, H: int, j: int):
        """Frame j of the literal ``_frames(W, H)`` is a key frame (given MER = [0,W]x[0,H])."""
        self._key_frames_defined()
        g, _, _ = self._frames(W, H)[j]
        return self.frame_key(g.name)

    def _frame_strings(self, W: int, H: int):
        return self._frames(W, H), None

    @_memo
    def unique_key_frame(self):
        """Exactly one frame attains the largest string."""
        self._key_frames_defined()
        return exactly([self.frame_key(g.name) for g in SYMMETRIES], 1)

    @_memo
    def equal_key_strings_give_automorphism(self, W: int, H: int):
        """Implied constraint for the views (Observation 6 only): two key frames carry equal
        strings, so R is invariant under g_j^-1 o g_i (see the literal encoding)."""
        if ("_eq_keys",) in self._cache:
            return True
        self._cache[("_eq_keys",)] = True
        self._key_frames_defined()
        for gi in SYMMETRIES:
            for gj in SYMMETRIES:
                if gi.name >= gj.name:
                    continue
                g = gj.inverse().compose(gi)
                if g is IDENTITY:
                    continue
                self.constraints.append(z3.Implies(z3.And(self.frame_key(gi.name), self.frame_key(gj.name)),
                                                   self.invariant(g.name)))
        return True


    def views_distinct(self, W: int, H: int, nodes) -> z3.BoolRef:
        """Given MER = [0,W]x[0,H]: the nodes have pairwise different views, without integer
        views.  In each frame the index of a node is a constant and different nodes have
        different indices, so two views (least index over the key frames) coincide iff some
        key frames g, g' give v and v' the same index c and no key frame gives either a
        smaller one; the pairs (g, v), (g', v') with equal constant indices are found here."""
        self._key_frames_defined()
        frames = self._frames(W, H)
        by_index: dict[int, list] = {}
        for g, _, idx in frames:
            for v in nodes:
                by_index.setdefault(idx[v], []).append((g.name, v))

        def least(gname, v, c):  # frame gname gives v its least index c among the key frames
            return z3.And(self.frame_key(gname), *[z3.Not(self.frame_key(h.name)) for h, _, idx in frames
                                                    if idx[v] < c])

        clashes = []
        for c, hits in by_index.items():
            for i, (g1, v1) in enumerate(hits):
                for g2, v2 in hits[i + 1:]:
                    if v1 != v2:
                        clashes.append(z3.And(least(g1, v1, c), least(g2, v2, c)))
        return z3.Not(z3.Or(clashes)) if clashes else z3.BoolVal(True)


def make_encoding(box: int, mode: str = "fast", **kw) -> Encoding:
    """An encoding of one configuration in the box: ``mode`` is ``literal`` or ``fast``."""
    if mode == "literal":
        return Encoding(box, **kw)
    if mode == "fast":
        return FastEncoding(box, **kw)
    raise ValueError(f"unknown encoding {mode!r} (literal or fast)")
