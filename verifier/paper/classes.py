"""The classes I1-I4 of Section 4 and the set U of ungatherable configurations.

U is defined by Corollaries 2-4.  :func:`in_U_literal` implements them as literally stated;
:func:`in_U` takes a ``reading`` so that other readings can be compared with it.
"""

from __future__ import annotations

from .configuration import Configuration
from .memo import trim_oldest
from .definitions import (
    centers_box,
    gm_class,
    intersection_rectangle,
    num_minmax,
)
from .symmetry import Automorphism, automorphisms

CLASSES = ("I1", "I2", "I3", "I4", "U")


def reflections(R: Configuration) -> list[Automorphism]:
    return [a for a in automorphisms(R) if a.kind == "reflection"]


def rotations(R: Configuration) -> list[Automorphism]:
    return [a for a in automorphisms(R) if a.kind == "rotation"]


def algorithm_class(R: Configuration) -> str:
    """I1-I4 of Section 4 (ignoring U).

    I1: |V_M| = 1.  I2: |V_M| >= 2 and asymmetric.  I3: |V_M| >= 2 and a single line of
    reflection.  I4: |V_M| >= 2 and a rotational symmetry.  Reading: the paper calls the
    classes disjoint; a configuration with two or more reflection axes also has a rotation
    (their composition), so it is put in I4.
    """
    if num_minmax(R) == 1:
        return "I1"
    if rotations(R):
        return "I4"
    refl = reflections(R)
    if len(refl) == 1:
        return "I3"
    if not refl:
        return "I2"
    raise AssertionError("two reflections without a rotation cannot happen")  # pragma: no cover


def ir_fixed_sides(R: Configuration) -> list[str]:
    """The "fixed lines" of IR(R) for a step-graph G_M (Lemma 23's proof).

    The proof calls fixed the two sides of IR whose length does not change as the number of
    min-max nodes grows, of length (k - 1/2) sqrt 2.  V_M is the set of nodes of a box in
    rotated coordinates (u, w) = (x + y, x - y) that is 1 wide in one coordinate and longer
    in the other; the fixed sides are the two sides on which the *long* coordinate is
    constant (they span the thin direction).  Names as in RotatedBox.side: ``u_lo``,
    ``u_hi``, ``w_lo``, ``w_hi``.  When both widths are 1 (two adjacent min-max nodes) all
    four sides qualify.  Returns [] unless G_M is a step-graph.
    """
    if gm_class(R) != "step":
        return []
    box = centers_box(R)
    du, dw = box.u_hi - box.u_lo, box.w_hi - box.w_lo
    out = []
    if du >= dw:
        out += ["u_lo", "u_hi"]
    if dw >= du:
        out += ["w_lo", "w_hi"]
    return out


def diagonal_axis_relation(R: Configuration, phi: Automorphism) -> set[str]:
    """How the axis of a diagonal reflection phi meets the fixed lines of IR(R).

    ``crosses``: the axis meets a fixed side transversally (reading (a) of "passing through
    the fixed line"); ``contains``: the axis is the line of a fixed side (reading (c));
    ``parallel``: the axis is parallel to the fixed sides and lies strictly between them
    (reading (b)).  An axis x - y = c is the line w = c; x + y = c is the line u = c.
    """
    sides = ir_fixed_sides(R)
    if phi.kind != "reflection" or phi.axis not in ("diagonal", "anti-diagonal") or not sides:
        return set()
    ir = intersection_rectangle(R)
    c = phi.t[0]
    axis_coord = "w" if phi.axis == "diagonal" else "u"
    out = set()
    for s in sides:
        coord = s[0]
        lo, hi = getattr(ir, coord + "_lo"), getattr(ir, coord + "_hi")
        if coord == axis_coord:
            if c == getattr(ir, s):
                out.add("contains")
            elif lo < c < hi:
                out.add("parallel")
        else:
            # the side is the segment {coord = const} spanning the other coordinate's range
            other = "w" if coord == "u" else "u"
            olo, ohi = getattr(ir, other + "_lo"), getattr(ir, other + "_hi")
            if olo <= c <= ohi:
                out.add("crosses")
    return out


def corollary2_applies(R: Configuration, rotation_reading: str = "node") -> bool:
    """Corollary 2: G_M a four-cycle and (a vertical/horizontal reflection, or a rotation
    about a node).  ``rotation_reading='any'`` drops "about a node" (what Lemma 19 proves)."""
    if gm_class(R) != "four-cycle":
        return False
    if any(a.axis in ("vertical", "horizontal") for a in reflections(R)):
        return True
    return any(rotation_reading == "any" or a.center_kind == "node" for a in rotations(R))


def corollary3_applies(R: Configuration, rotation_reading: str = "node") -> bool:
    """Corollary 3: G_M a disconnected step-graph and (a vertical/horizontal reflection, or
    a rotation about a node with |V_M| even)."""
    if gm_class(R) != "disconnected-step":
        return False
    if any(a.axis in ("vertical", "horizontal") for a in reflections(R)):
        return True
    even = num_minmax(R) % 2 == 0
    return even and any(rotation_reading == "any" or a.center_kind == "node" for a in rotations(R))


def corollary4_applies(
    R: Configuration, fixed_line_reading: str = "crosses", rotation_reading: str = "node", single_is_step: bool = False
) -> bool:
    """Corollary 4: G_M a step-graph and (a vertical/horizontal reflection with more than two
    min-max nodes, or a diagonal reflection "passing through the fixed line" of IR, or a
    rotation about a node).

    Readings: ``fixed_line_reading`` is ``crosses`` (literal default), ``parallel`` or
    ``contains`` (see :func:`diagonal_axis_relation`); ``single_is_step`` counts a single
    min-max node as a step-graph (Lemma 12's proof does; then every rotationally symmetric
    I1 configuration would be in U, contradicting the I1 rotational case of Section 4, so the
    default is False).
    """
    kind = gm_class(R)
    if not (kind == "step" or (single_is_step and kind == "single")):
        return False
    nm = num_minmax(R)
    if nm > 2 and any(a.axis in ("vertical", "horizontal") for a in reflections(R)):
        return True
    if any(fixed_line_reading in diagonal_axis_relation(R, a) for a in reflections(R)):
        return True
    return any(rotation_reading == "any" or a.center_kind == "node" for a in rotations(R))


def in_U_literal(R: Configuration) -> bool:
    """R is in U as Corollaries 2, 3 and 4 literally state it (see their functions)."""
    return corollary2_applies(R) or corollary3_applies(R) or corollary4_applies(R)


def in_U(R: Configuration, reading: str = "literal") -> bool:
    """U under a named reading.

    * ``literal``: :func:`in_U_literal`.
    * ``partitive``: R admits a partitive automorphism (Theorem 2's hypothesis), which is
      what Lemmas 16-24 reduce every item of Corollaries 2-4 to.
    * ``literal-parallel``: as literal, with the "fixed line" of Corollary 4 read as an axis
      parallel to the fixed sides.
    """
    from .symmetry import admits_partitive_automorphism

    if reading == "literal":
        return in_U_literal(R)
    if reading == "partitive":
        return admits_partitive_automorphism(R)
    if reading == "literal-parallel":
        return corollary2_applies(R) or corollary3_applies(R) or corollary4_applies(R, fixed_line_reading="parallel")
    raise ValueError(f"unknown reading of U: {reading!r}")


_U_BY_KEY: dict = {}
_U_BY_KEY_MAX = 500_000


def in_U_of_key(key: tuple, reading: str = "literal", R: Configuration | None = None) -> bool:
    """:func:`in_U` of the weak configuration whose canonical form is ``key`` (the tuple of
    :func:`verifier.paper.symmetry.canonical_form` with ``weak=True``: sorted ``(x, y, lambda)``
    of the least image), memoised per key and reading; ``R`` (optional) is that configuration
    if the caller has it built.

    Membership in U depends only on the orbit of the weak configuration under the grid
    automorphisms (Corollaries 2-4 speak of G_M, the radius, IR and the automorphisms, all
    carried along by a grid automorphism), so one evaluation on the canonical representative
    answers for every configuration of its orbit.  The model's plan and the checker's never-U
    property share this memo, so each configuration is classified once (the memo is bounded)."""
    memo = _U_BY_KEY.get(reading)
    if memo is None:
        memo = _U_BY_KEY[reading] = {}
    val = memo.get(key)
    if val is None:
        if len(memo) > _U_BY_KEY_MAX:
            trim_oldest(memo, _U_BY_KEY_MAX // 2)
        if R is None:
            R = Configuration({(x, y): lam for x, y, lam in key})
        val = memo[key] = in_U(R, reading)
    return val


_CLASS_OF: dict = {}
"""The last few (configuration, reading) -> class answers: a sweep asks twice per initial
configuration (its line, and the checker's context)."""


def configuration_class(R: Configuration, u_reading: str = "literal") -> str:
    """"U" if R is in U (under ``u_reading``), otherwise its class I1-I4.  U is decided
    through the per-orbit memo of :func:`in_U_of_key`."""
    from .symmetry import weak_canonical

    cls = _CLASS_OF.get((R, u_reading))
    if cls is None:
        W = R.weak()
        cls = "U" if in_U_of_key(weak_canonical(dict(W.items())), u_reading, W) else algorithm_class(R)
        if len(_CLASS_OF) >= 64:
            trim_oldest(_CLASS_OF, 32)
        _CLASS_OF[(R, u_reading)] = cls
    return cls

