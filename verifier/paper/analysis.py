"""``verify analyze``: everything the definitions say about one configuration.

Every quantity is computed from the robots' rotated extremes and medians
(:mod:`verifier.paper.extremes`), never by scanning the box, so that two robots 10^11 apart
are analysed at once.  What really needs the box is bounded: the picture is drawn when the
MER has at most :data:`PICTURE_LIMIT` nodes a side, and a set of nodes (V_M, the Weber
nodes) is listed up to :data:`verifier.paper.extremes.LIST_LIMIT` nodes and described
beyond (a box in rotated coordinates, a rectangle, segments); ``omitted`` says what was left
out and why.
"""

from __future__ import annotations

from .classes import algorithm_class, in_U, in_U_literal
from .configuration import Configuration, render_ascii
from .definitions import centers_box, gm_class, intersection_rectangle, interior_robots_ir, mer, minmax_nodes, radius
from .extremes import LIST_LIMIT, TooLarge, conditions_fast, rect_count, weber_minmax_segments, weber_rectangle
from .frozen import frozen_axis_certificate
from .impossibility import ungatherable
from .symmetry import automorphisms, is_asymmetric, key_corners

PICTURE_LIMIT = 200
"""The picture is drawn when the MER has at most this many nodes on each side."""


def analyze(R: Configuration) -> dict:
    """A JSON-ready summary of R: radius, V_M, kind of G_M, symmetries, class, C1-C3,
    Weber nodes, and the impossibility certificates (``ungatherable``: partitive and min-max,
    :mod:`.impossibility`; ``frozen_axis``: :mod:`.frozen`, None when there is none).
    ``minmax_nodes``, ``weber_nodes`` and ``weber_minmax_nodes`` are None when they hold more
    than LIST_LIMIT nodes; ``minmax_box``, ``weber_rectangle`` and
    ``weber_minmax_segments`` describe them whatever their size; ``omitted`` lists what was
    left out."""
    omitted: list[str] = []
    box = centers_box(R)
    n_vm = box.count()
    if n_vm <= LIST_LIMIT:
        vm = [[x, y] for x, y in minmax_nodes(R)]
    else:
        vm = None
        omitted.append(f"the list of the {n_vm} min-max nodes (more than {LIST_LIMIT}; minmax_box describes them)")
    ir = intersection_rectangle(R)
    weber = weber_rectangle(R)
    n_weber = rect_count(weber)
    if n_weber <= LIST_LIMIT:
        weber_list = [[x, y] for x, y in sorted(weber.nodes())]
    else:
        weber_list = None
        omitted.append(f"the list of the {n_weber} Weber nodes (more than {LIST_LIMIT}; weber_rectangle "
                       "describes them)")
    try:
        _, segs = weber_minmax_segments(R)
        n_wm = sum(s.count for s in segs)
        if n_wm <= LIST_LIMIT:
            wm = sorted([x, y] for s in segs for x, y in s.nodes())
        else:
            wm = None
            omitted.append(f"the list of the {n_wm} Weber min-max nodes (more than {LIST_LIMIT}; "
                           "weber_minmax_segments describes them)")
        wm_segments = [s.to_json() for s in segs]
    except TooLarge as exc:  # a V_M that no configuration has (Theorem 1)
        wm, wm_segments = None, None
        omitted.append(f"the Weber min-max nodes ({exc})")
    rect = mer(R)
    if not drawable(R):
        omitted.append(f"the picture (the MER is {rect.width + 1} x {rect.height + 1} nodes; pictures are drawn "
                       f"up to {PICTURE_LIMIT} x {PICTURE_LIMIT})")
    literal_u = in_U_literal(R)
    if R.has_multiplicity() or n_vm > LIST_LIMIT:
        frozen = None
        omitted.append("the frozen-axis certificate (defined for initial configurations with a listed V_M)")
    else:
        try:
            res = frozen_axis_certificate(R)
        except ValueError as exc:  # the exploration's state bound: no answer, never a guess
            res = None
            omitted.append(f"the frozen-axis certificate ({exc})")
        frozen = res.describe() if res is not None else None
    return {
        "robots": [[x, y] for x, y in R.robots()],
        "n": R.n,
        "radius": radius(R),
        "minmax_nodes": vm,
        "num_minmax": n_vm,
        "minmax_box": {"u": [box.u_lo, box.u_hi], "w": [box.w_lo, box.w_hi], "count": n_vm,
                       "coordinates": "u = x + y, w = x - y; the nodes are the pairs of equal parity"},
        "gm_class": gm_class(R),
        "symmetries": [a.describe() for a in automorphisms(R)],
        "asymmetric": is_asymmetric(R),
        "class": "U" if literal_u else algorithm_class(R),
        "algorithm_class": algorithm_class(R),
        "in_U": {"literal": literal_u, "partitive": in_U(R, "partitive"),
                 "literal-parallel": in_U(R, "literal-parallel")},
        "ungatherable": ungatherable(R),
        "frozen_axis": frozen,
        "conditions": conditions_fast(R),
        "weber_nodes": weber_list,
        "weber_rectangle": {"x": [weber.xmin, weber.xmax], "y": [weber.ymin, weber.ymax], "count": n_weber},
        "weber_minmax_nodes": wm,
        "weber_minmax_segments": wm_segments,
        "intersection_rectangle": {"u": [ir.u_lo, ir.u_hi], "w": [ir.w_lo, ir.w_hi],
                                   "coordinates": "u = x + y, w = x - y"},
        "interior_robots_ir": [[x, y] for x, y in interior_robots_ir(R)],
        "key_corners": [[x, y] for x, y in key_corners(R)],
        "mer": {"x": [rect.xmin, rect.xmax], "y": [rect.ymin, rect.ymax]},
        "omitted": omitted,
    }


def drawable(R: Configuration) -> bool:
    """Whether :func:`picture` stays within :data:`PICTURE_LIMIT` nodes a side."""
    rect = mer(R)
    return max(rect.width, rect.height) + 1 <= PICTURE_LIMIT


MARKED_MULTIPLICITY = "@"
"""What :func:`picture` draws on a min-max node that holds a multiplicity (its digit would hide
the mark)."""


def picture(R: Configuration, margin: int = 1) -> str:
    """ASCII picture with min-max nodes marked ``*`` (``O`` for a robot on a min-max node,
    ``@`` for a multiplicity on one; a multiplicity elsewhere keeps its digit)."""
    return render_ascii(R, {v: "*" for v in minmax_nodes(R)}, margin=margin, marked_multiplicity=MARKED_MULTIPLICITY)
