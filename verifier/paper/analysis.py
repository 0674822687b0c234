"""``verify analyze``: everything the definitions say about one configuration."""

from __future__ import annotations

from .classes import algorithm_class, in_U, in_U_literal
from .configuration import Configuration, render_ascii
from .definitions import (
    conditions,
    gm_class,
    intersection_rectangle,
    interior_robots_ir,
    minmax_nodes,
    radius,
    weber_minmax_nodes,
    weber_nodes,
)
from .symmetry import automorphisms, is_asymmetric, key_corners


def analyze(R: Configuration) -> dict:
    """A JSON-ready summary of R: radius, V_M, kind of G_M, symmetries, class, C1-C3."""
    vm = minmax_nodes(R)
    ir = intersection_rectangle(R)
    literal_u = in_U_literal(R)
    return {
        "robots": [[x, y] for x, y in R.robots()],
        "n": R.n,
        "radius": radius(R),
        "minmax_nodes": [[x, y] for x, y in vm],
        "num_minmax": len(vm),
        "gm_class": gm_class(R),
        "symmetries": [a.describe() for a in automorphisms(R)],
        "asymmetric": is_asymmetric(R),
        "class": "U" if literal_u else algorithm_class(R),
        "algorithm_class": algorithm_class(R),
        "in_U": {"literal": literal_u, "partitive": in_U(R, "partitive"),
                 "literal-parallel": in_U(R, "literal-parallel")},
        "conditions": conditions(R),
        "weber_nodes": [[x, y] for x, y in weber_nodes(R)],
        "weber_minmax_nodes": [[x, y] for x, y in weber_minmax_nodes(R)],
        "intersection_rectangle": {"u": [ir.u_lo, ir.u_hi], "w": [ir.w_lo, ir.w_hi],
                                   "coordinates": "u = x + y, w = x - y"},
        "interior_robots_ir": [[x, y] for x, y in interior_robots_ir(R)],
        "key_corners": [[x, y] for x, y in key_corners(R)],
    }


def picture(R: Configuration, margin: int = 1) -> str:
    """ASCII picture with min-max nodes marked ``*`` (``O`` for an occupied min-max node)."""
    return render_ascii(R, {v: "*" for v in minmax_nodes(R)}, margin=margin)
