"""The claims about impossibility certificates and the set U (issue 11) as z3 formulas.

Registered into :data:`verifier.claims.smt.encoders.ENCODERS` by that module; kept apart so
that the encodings of the other claims can change without touching these.  Each encoder
follows the Python predicate of the same entry in ``specs/configuration_claims.py`` and the
definitions of :mod:`verifier.paper.impossibility`:

* a *min-max certificate* is a candidate automorphism phi (:meth:`Encoding.auts_where`) that
  is an automorphism of the configuration and such that every grid node phi fixes holds no
  robot and is no min-max node.  Only nodes of the box can hold a robot or be a min-max node
  (the window argument of :mod:`verifier.claims.smt.encoding`), so the fixed nodes outside the
  box impose nothing; a reflection's fixed nodes are those of its axis, a rotation's its
  centre when the centre is a node.  Configurations are sets, so "preserves the true counts"
  is automatic;
* U is :func:`verifier.paper.classes.in_U_literal`: the disjunction of
  :meth:`Encoding.corollary2_applies`, :meth:`Encoding.corollary3_applies` and
  :meth:`Encoding.corollary4_applies` (the ``crosses`` reading of the fixed line).
"""

from __future__ import annotations

from typing import Callable

import z3

from .encoding import Encoding


def _and(xs) -> z3.BoolRef:
    xs = list(xs)
    return z3.And(xs) if xs else z3.BoolVal(True)


def _or(xs) -> z3.BoolRef:
    xs = list(xs)
    return z3.Or(xs) if xs else z3.BoolVal(False)


def fixes_no_robot_and_no_minmax_node(e: Encoding, phi) -> z3.BoolRef:
    """Every node of the box that phi fixes is empty and not a min-max node."""
    return _and(z3.And(z3.Not(e.r[v]), z3.Not(e.mm(v))) for v in e.nodes if phi(v) == v)


def minmax_certificate(e: Encoding, pred=lambda p: True) -> z3.BoolRef:
    """Some candidate automorphism satisfying ``pred`` is a min-max certificate
    (:func:`verifier.paper.impossibility.admits_minmax_certificate` when ``pred`` accepts all)."""
    return _or(z3.And(a, fixes_no_robot_and_no_minmax_node(e, phi)) for phi, a in e.auts_where(pred))


def lemma16c(e: Encoding):
    """Lemma 16's hypothesis (one reflection, its axis free of robots and min-max nodes), a
    min-max certificate as the conclusion."""
    hyp = _or(z3.And(e.single_reflection(phi), fixes_no_robot_and_no_minmax_node(e, phi))
              for phi, _ in e.auts_where(lambda p: p.kind == "reflection"))
    return hyp, minmax_certificate(e)


def lemma17c(e: Encoding):
    """Lemma 17's hypothesis (a rotation whose centre is neither a robot nor a min-max node; a
    centre that is no node fixes no node), a min-max certificate as the conclusion."""
    return minmax_certificate(e, lambda p: p.kind == "rotation"), minmax_certificate(e)


def in_u_literal(e: Encoding) -> z3.BoolRef:
    """:func:`verifier.paper.classes.in_U_literal`."""
    return z3.Or(e.corollary2_applies(), e.corollary3_applies(), e.corollary4_applies("crosses"))


def remark_u_complete(e: Encoding):
    """A partitive automorphism or a min-max certificate implies membership in U."""
    return z3.Or(e.partitive(), minmax_certificate(e)), in_u_literal(e)


CERTIFICATE_ENCODERS: dict[str, Callable] = {
    "lemma 16/c": lemma16c,
    "lemma 17/c": lemma17c,
    "remark u-complete": remark_u_complete,
}
