"""The catalogue of the paper's claims: the one module of :mod:`verifier` that imports ``specs/``.

* ``specs/configuration_claims.py``: the claims about one configuration (Sections 2-4),
  handed to a :class:`verifier.claims.registry.Registry` and checked by
  :mod:`verifier.claims` (enumeration or z3);
* ``specs/claims_algorithm.py``: the claims about the executions of Gathering()
  (Lemmas 25-41, Theorem 3), handed to the model checker (:mod:`verifier.modelcheck`) as
  parameters.

``specs/`` imports :mod:`verifier` (the ``Claim`` type, the definitions, the engine's
``StateProperty``); the lower layers never import ``specs/``, so there is no cycle between
the checkers and the claims they check.  :mod:`verifier.report` and :mod:`verifier.cli` find
the claims here.
"""

from __future__ import annotations

from specs.claims_algorithm import ALGORITHM_CLAIMS, AlgorithmClaim
from specs.configuration_claims import CLAIMS

from ..claims.registry import Claim, Registry, normalize_id
from ..modelcheck.engine import StateProperty

REGISTRY = Registry(CLAIMS)
"""The configuration claims, in paper order."""


def all_claims() -> dict[str, Claim]:
    """Every configuration claim, by id, in paper order."""
    return REGISTRY.all_claims()


def get_claim(claim_id: str) -> Claim:
    """The configuration claim ``claim_id`` (raises :class:`verifier.claims.registry.UnknownClaim`)."""
    return REGISTRY.get_claim(claim_id)


def algorithm_claims() -> dict[str, AlgorithmClaim]:
    """Every algorithm claim (Lemmas 25-41, Theorem 3), by id, in paper order."""
    return dict(ALGORITHM_CLAIMS)


def is_algorithm_claim(claim_id: str) -> bool:
    return normalize_id(claim_id) in ALGORITHM_CLAIMS


def algorithm_claim(claim_id: str) -> AlgorithmClaim:
    """The algorithm claim ``claim_id`` (raises KeyError)."""
    cid = normalize_id(claim_id)
    if cid not in ALGORITHM_CLAIMS:
        raise KeyError(f"unknown algorithm claim {claim_id!r}")
    return ALGORITHM_CLAIMS[cid]


def claim_properties() -> dict[str, StateProperty]:
    """The model checker's property of every algorithm claim, by claim id: what
    :func:`verifier.modelcheck.trace.replay` needs to re-check a trace that names a claim."""
    return {cid: c.as_property() for cid, c in ALGORITHM_CLAIMS.items()}
