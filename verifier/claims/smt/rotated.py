"""A faster encoding of the radius and the min-max nodes, beside the literal one.

In rotated coordinates (u, w) = (x + y, x - y) the eccentricity of c is
max(|u_c - u_i|, |w_c - w_i|) over the robots i, so the nodes of eccentricity <= k form the box
[umax - k, umin + k] x [wmax - k, wmin + k] (umin ... the robots' extents).  The radius is the
least k for which that box holds a grid node (a pair of equal parity):

    k0 = max(ceil(du / 2), ceil(dw / 2)),   du = umax - umin, dw = wmax - wmin;
    k  = k0 + 1 if du = dw = 2 k0 and umax - wmax is odd (the box is then one point that is not
         a node), else k = k0.

(When one side of the box is at least 1 long it holds both parities in that coordinate.)
This is :func:`verifier.paper.definitions.radius` / :func:`centers_box`; the literal encoding uses
eccentricities over all cell pairs instead (O(B^4) atoms against O(B^2) here).  Everything else
(boundaries, G_M, symmetry, ...) is inherited unchanged.  tests/test_smt_encoding.py checks
that both give the same k and V_M on fixed configurations and equisatisfiable claim queries.
"""

from __future__ import annotations

import z3

from ...paper.grid import rotated
from .encoding import Encoding


class FastEncoding(Encoding):
    mode = "fast"

    def _define_radius_and_minmax(self):
        if "_k" in self._cache:
            return
        umin, umax = self.robot_extent("u", "lo"), self.robot_extent("u", "hi")
        wmin, wmax = self.robot_extent("w", "lo"), self.robot_extent("w", "hi")
        du, dw = umax - umin, wmax - wmin
        k0 = self.fresh_int("k0")
        # k0 = max(ceil(du/2), ceil(dw/2)): the least integer with 2 k0 >= du and 2 k0 >= dw
        self.constraints.append(z3.And(2 * k0 >= du, 2 * k0 >= dw, z3.Or(2 * k0 - 2 < du, 2 * k0 - 2 < dw)))
        fix = z3.And(du == 2 * k0, dw == 2 * k0, (umax - wmax) % 2 == 1)
        k = self.fresh_int("k")
        self.constraints.append(k == k0 + z3.If(fix, 1, 0))
        mm = {}
        for v in self.nodes:
            u, w = rotated(v)
            mm[v] = self.define_bool(
                f"mm_{v[0]}_{v[1]}",
                z3.And(umax - k <= u, u <= umin + k, wmax - k <= w, w <= wmin + k),
            )
        self._cache["_k"] = k
        self._cache["_mm"] = mm


def make_encoding(box: int, mode: str = "fast", **kw) -> Encoding:
    """An encoding of one configuration in the box: ``mode`` is ``literal`` or ``fast``."""
    if mode == "literal":
        return Encoding(box, **kw)
    if mode == "fast":
        return FastEncoding(box, **kw)
    raise ValueError(f"unknown encoding {mode!r} (literal or fast)")
