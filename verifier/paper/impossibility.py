"""Impossibility certificates: automorphisms of C(0) that no algorithm can get around.

Two notions, one function each; the argument for each is in ``specs/impossibility.md``.

* :func:`partitive_certificates`: the partitive automorphisms of R (Definition 14 as the
  project reads it, :func:`verifier.paper.symmetry.is_partitive`: the automorphism fixes no
  grid node).  Theorem 2 (cited from Di Stefano and Navarra): R is then not gatherable at
  all, on any node.
* :func:`minmax_certificates`: the non-identity automorphisms of R that fix no robot and no
  min-max node of R (a reflection whose axis holds neither, a rotation whose centre is
  neither).  Then R cannot be gathered *on a min-max node of R* (issue 11): the adversary
  keeps every configuration invariant, so the robots can only meet on a node the
  automorphism fixes, and none of those is a min-max node of C(0) = R.
* :func:`ungatherable`: both lists, ``{"partitive": [...], "minmax": [...]}``.

Every partitive automorphism fixes no node at all, so it is also a min-max certificate when
R is a set of robots on distinct nodes (every initial configuration); the tests check this
on every configuration of the small boxes.  For a configuration with multiplicities a
min-max certificate must also preserve the true numbers of robots (the adversary pairs
robots, not nodes; see ``specs/impossibility.md``), while partitive automorphisms, like every
automorphism of Section 2, only preserve lambda: a partitive automorphism that maps a node
with two robots onto a node with three is not a min-max certificate.

The records are JSON-ready dicts (:meth:`verifier.paper.symmetry.Automorphism.describe` plus
``where`` and ``reason``), in the deterministic order of :func:`verifier.paper.symmetry.automorphisms`, so
that a sweep can call these functions per configuration and store the result.
"""

from __future__ import annotations

from .configuration import Configuration
from .definitions import RotatedBox, centers_box, minmax_nodes
from .symmetry import Automorphism, automorphisms, is_partitive


def where(phi: Automorphism) -> str:
    """phi in a few words: its axis or its angle and centre."""
    if phi.kind == "reflection":
        return f"{phi.axis} axis {phi.axis_equation}"
    cx, cy = phi.describe()["center"]
    return f"rotation by {phi.angle} about ({cx}, {cy})"


def certificate_record(phi: Automorphism, reason: str) -> dict:
    """One certificate as a JSON-ready dict: the automorphism's description (kind, axis and its
    equation or angle and centre, ``partitive``), ``where`` (that in a few words) and a one-line
    ``reason``."""
    d = phi.describe()
    d["where"] = where(phi)
    d["reason"] = reason
    return d


def partitive_certificates(R: Configuration) -> list[dict]:
    """The partitive automorphisms of R (Definition 14 as read in ``specs/README.md``: phi
    generates a group of order p > 1 whose node orbits all have p elements, i.e. phi fixes no
    grid node), each with its kind and a one-line reason.  By Theorem 2 each one makes R
    ungatherable on any node."""
    out = []
    for phi in automorphisms(R):
        if not is_partitive(phi):
            continue
        if phi.kind == "reflection":
            why = (f"reflection in the {phi.axis} axis {phi.axis_equation}, which crosses edge midpoints "
                   f"and holds no grid node: partitive (Definition 14), so no gathering at all (Theorem 2)")
        else:
            why = (f"rotation by {phi.angle} about {_CENTRE_WORDS[phi.center_kind]} "
                   f"({', '.join(str(c) for c in phi.describe()['center'])}), which is no grid node: partitive "
                   f"(Definition 14), so no gathering at all (Theorem 2)")
        out.append(certificate_record(phi, why))
    return out


_CENTRE_WORDS = {"node": "a node", "edge": "an edge midpoint", "square": "a unit-square centre"}


def preserves_counts(R: Configuration, phi: Automorphism) -> bool:
    """phi maps the true numbers of robots onto themselves (not only lambda)."""
    return all(R.multiplicity(phi(v)) == c for v, c in R.items())


def fixes_a_node_of(phi: Automorphism, B: RotatedBox) -> bool:
    """phi fixes some grid node of the rotated box B (its nodes are the pairs (u, w) = (x + y,
    x - y) of equal parity inside it), decided from the fixed set of phi without listing B.

    The fixed set of an automorphism of a finite configuration: for flip_x the vertical line
    x = tx/2 (u + w = tx), for flip_y the horizontal line y = ty/2 (u - w = ty), for diag the
    line w = tx, for anti the line u = tx (when these are node lines), for a rotation its
    centre when that is a node.  A line u + w = const or u - w = const meets only pairs of
    equal parity, so it meets B's nodes iff it meets B; a line w = w0 needs a u of w0's parity
    in B's u-range (likewise u = u0)."""
    if B.is_empty() or not phi.fixes_a_node():
        return False
    if phi.kind == "rotation":
        cx, cy = phi.center
        return B.contains((int(cx), int(cy)))
    tx, ty = phi.t
    name = phi.g.name
    if name == "flip_x":  # x = tx / 2
        return max(B.u_lo, tx - B.w_hi) <= min(B.u_hi, tx - B.w_lo)
    if name == "flip_y":  # y = ty / 2
        return max(B.u_lo, B.w_lo + ty) <= min(B.u_hi, B.w_hi + ty)

    def meets(c: int, lo: int, hi: int, olo: int, ohi: int) -> bool:
        return lo <= c <= hi and olo + (olo - c) % 2 <= ohi

    if name == "diag":  # x - y = tx
        return meets(tx, B.w_lo, B.w_hi, B.u_lo, B.u_hi)
    return meets(tx, B.u_lo, B.u_hi, B.w_lo, B.w_hi)  # anti: x + y = tx


def fixes_no_robot_and_no_minmax_node(R: Configuration, phi: Automorphism) -> bool:
    """phi(v) != v for every robot position v and every min-max node v of R.  The min-max
    nodes are the grid nodes of the rotated box ``centers_box(R)`` (Lemma 2), so the test does
    not list them (:func:`fixes_a_node_of`): it answers at once on huge coordinates."""
    return not any(phi(v) == v for v in R.nodes) and not fixes_a_node_of(phi, centers_box(R))


def is_minmax_certificate(R: Configuration, phi: Automorphism) -> bool:
    """phi is a non-identity automorphism of R, preserving the true numbers of robots, that
    fixes no robot and no min-max node of R (issue 11; ``specs/impossibility.md``)."""
    return phi.kind != "identity" and preserves_counts(R, phi) and fixes_no_robot_and_no_minmax_node(R, phi)


def minmax_certificates(R: Configuration) -> list[dict]:
    """The non-identity automorphisms of R that fix no robot and no min-max node of R: for a
    reflection, no robot and no min-max node on its axis; for a rotation, a centre that is
    neither a robot position nor a min-max node (a centre that is no grid node qualifies).
    Each makes gathering on a min-max node of R impossible under ASYNC, SSYNC and FSYNC (the
    argument: ``specs/impossibility.md``); Lemma 16 and 17 state it for one axis and for a
    rotation.  With multiplicities the automorphism must also preserve the true counts."""
    out = []
    for phi in automorphisms(R):
        if not is_minmax_certificate(R, phi):
            continue
        if is_partitive(phi):
            what = "it fixes no grid node at all (partitive)"
        elif phi.kind == "reflection":
            what = "no robot and no min-max node lies on the axis"
        else:  # never met: a rotation about a node has its centre in V_M (specs/impossibility.md)
            what = "the centre is a node holding no robot and not a min-max node"
        out.append(certificate_record(
            phi, f"{where(phi)}: {what}, so the robots can only meet on a node it fixes, none of them "
                 f"a min-max node (specs/impossibility.md)"))
    return out


def ungatherable(R: Configuration) -> dict[str, list[dict]]:
    """``{"partitive": partitive_certificates(R), "minmax": minmax_certificates(R)}``: both
    kinds of impossibility certificate (empty lists when there is none)."""
    return {"partitive": partitive_certificates(R), "minmax": minmax_certificates(R)}


def admits_minmax_certificate(R: Configuration) -> bool:
    """Some automorphism of R is a min-max certificate (:func:`minmax_certificates` non-empty)."""
    return any(is_minmax_certificate(R, phi) for phi in automorphisms(R))


def admits_certificate(R: Configuration) -> bool:
    """R admits a partitive automorphism or a min-max certificate."""
    return any(is_partitive(phi) or is_minmax_certificate(R, phi) for phi in automorphisms(R))


# ---------------------------------------------------------------------------------------
# The configurations that U misses (issue 11, item 3b)
# ---------------------------------------------------------------------------------------
def certificates(R: Configuration) -> list[dict]:
    """Every certificate of R once: the min-max certificates, then the partitive automorphisms
    that are not min-max certificates (only with multiplicities), in automorphism order."""
    u = ungatherable(R)
    seen = {(c["map"], tuple(c["translation"])) for c in u["minmax"]}
    return u["minmax"] + [c for c in u["partitive"] if (c["map"], tuple(c["translation"])) not in seen]


_AXIS_CLASS = {"vertical": "vertical/horizontal", "horizontal": "vertical/horizontal",
               "diagonal": "diagonal", "anti-diagonal": "diagonal"}


def certificate_kind(c: dict) -> str:
    """The kind of a certificate record up to the grid's symmetries: partitive or min-max only,
    reflection (vertical/horizontal or diagonal axis, through edge midpoints or nodes) or
    rotation (by 90 or 180 degrees, 270 counted as 90, about a node, an edge midpoint or a
    unit-square centre)."""
    tag = "partitive" if c["partitive"] else "min-max"
    if c["kind"] == "reflection":
        through = "edge midpoints" if c["through"] == "edges" else "nodes"
        return f"{tag} reflection, {_AXIS_CLASS[c['axis']]} axis through {through}"
    angle = 90 if c["angle"] in (90, 270) else 180
    return f"{tag} rotation by {angle} about {_CENTRE_WORDS[c['center_kind']]}"


def configuration_kind(R: Configuration, certs: list[dict] | None = None) -> str:
    """The kind of a configuration with certificates: the shape of G_M (for a step-graph, 2
    nodes or more, the threshold of Corollary 4's item 1) and the set of its certificate kinds
    (:func:`certificate_kind`), joined by ``+``."""
    from .definitions import gm_class

    certs = certificates(R) if certs is None else certs
    g = gm_class(R)
    if g == "step":
        g = "step-graph, 2 nodes" if len(minmax_nodes(R)) == 2 else "step-graph, 3+ nodes"
    return f"{g}: " + " + ".join(sorted({certificate_kind(c) for c in certs}))


def u_gaps(box: int, robots: tuple[int, int] | None = None,
           tick=None) -> dict:
    """Every configuration of the box (robots on distinct nodes, once up to the grid's
    automorphisms) that admits a certificate (a partitive automorphism or a min-max
    certificate), counted by MER side, number of robots, membership in U (Corollaries 2-4 as
    stated, :func:`verifier.paper.classes.in_U_literal`) and, for those outside U (the
    counterexamples of the claim ``remark u-complete``), by :func:`configuration_kind`.

    A configuration without automorphisms has no certificate and is never in U, so only the
    symmetric configurations are looked at
    (:func:`verifier.paper.enumeration.symmetric_configurations`); the number of all
    configurations per side and robot count comes from Burnside's lemma.  Each kind also gets
    an example: its smallest configuration (fewest robots, then smallest side, then robots in
    lexicographic order).  Ctrl-C stops the walk and returns what was counted, with
    ``complete`` False and ``sides_done`` the MER sides counted in full.  ``tick(k)`` is called
    with numbers of sets looked at (for a progress bar).  Returns a JSON-ready dict whose
    ``rows`` are sorted by (side, robots)."""
    from . import enumeration as en
    from .classes import in_U_literal

    lo, hi = en.robot_counts(box, robots)
    rows: dict[tuple[int, int], dict] = {}

    def row(s: int, n: int) -> dict:
        if (s, n) not in rows:
            rows[(s, n)] = {"side": s, "robots": n, "configurations": 0, "symmetric": 0, "certified": 0,
                            "partitive": 0, "in_U": 0, "in_U_without_certificate": 0, "gaps": 0, "by_kind": {}}
        return rows[(s, n)]

    for s in range(1, box + 1):
        for w, h in en.shapes(s):
            for n, c in enumerate(en.burnside_shape_counts(w, h)):
                if c and lo <= n <= hi:
                    row(s, n)["configurations"] += c
    examples: dict[str, tuple] = {}
    complete, sides_done, current = True, [], None
    try:
        for n, s, R in en.symmetric_configurations(box, lo, hi, tick):
            if s != current:
                if current is not None:
                    sides_done.append(current)
                current = s
            r = row(s, n)
            r["symmetric"] += 1
            certs = certificates(R)
            inu = in_U_literal(R)
            r["in_U"] += inu
            if not certs:
                r["in_U_without_certificate"] += inu
                continue
            r["certified"] += 1
            r["partitive"] += any(c["partitive"] for c in certs)
            if inu:
                continue
            r["gaps"] += 1
            kind = configuration_kind(R, certs)
            r["by_kind"][kind] = r["by_kind"].get(kind, 0) + 1
            key = (n, s, R.robots())
            if kind not in examples or key < examples[kind]:
                examples[kind] = key
        if current is not None:
            sides_done.append(current)
    except KeyboardInterrupt:
        complete = False
    out_rows = []
    for key in sorted(rows):
        r = rows[key]
        r["by_kind"] = dict(sorted(r["by_kind"].items()))
        out_rows.append(r)
    return {
        "box": box,
        "robots": [lo, hi],
        "complete": complete,
        "sides_done": sides_done,
        "rows": out_rows,
        "examples": {k: [list(v) for v in examples[k][2]] for k in sorted(examples)},
    }
