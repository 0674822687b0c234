"""The registry of the paper's claims: one :class:`Claim` per entry, found by its id.

Configuration claims (about a single configuration, Sections 2-4) live in
``specs/configuration_claims.py``; algorithm claims (Lemmas 25-41, about executions) in
``specs/claims_algorithm.py``.  This module does not import them: a :class:`Registry` is
handed the claims by the layer that loads them (:mod:`verifier.report.catalogue`).  Ids are
lower case, as the paper numbers things: ``lemma 12``, ``theorem 1``, ``corollary 2``,
``observation 3``, ``definition 10``; an item of a corollary is ``corollary 2.1``; an
alternative reading of the same text gets a suffix, ``lemma 23/b``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Mapping

from ..paper.configuration import Configuration

Predicate = Callable[[Configuration], bool]
Witness = Callable[[Configuration], Any]


@dataclass(frozen=True)
class Claim:
    """One claim of the paper with its formal reading.

    * ``kind == "universal"``: for every configuration R (robots on distinct nodes),
      ``hypothesis(R)`` implies ``conclusion(R)``.  A counterexample is an R with the
      hypothesis and not the conclusion; if no R in the bound has the hypothesis the
      verdict is ``vacuous``.
    * ``kind == "existential"``: some R has ``witness(R)`` not None (the witness describes
      what happens, e.g. the robot and the move of Observation 2).

    ``statement`` is the claim in a line (our words); ``reading`` is the formal reading in
    words; ``notes`` record every place where the text leaves a choice and what we chose.
    ``min_robots`` is the least number of robots for which the claim is meant.
    """

    id: str
    section: str
    statement: str
    reading: str
    kind: str = "universal"
    hypothesis: Predicate | None = None
    conclusion: Predicate | None = None
    witness: Witness | None = None
    notes: tuple[str, ...] = ()
    alternatives: tuple[str, ...] = ()  # ids of the other readings of the same text
    min_robots: int = 1
    tags: tuple[str, ...] = field(default=())

    def __post_init__(self):
        if self.kind == "universal":
            assert self.hypothesis is not None and self.conclusion is not None, self.id
        elif self.kind == "existential":
            assert self.witness is not None, self.id
        else:  # pragma: no cover
            raise ValueError(self.kind)

    def is_counterexample(self, R: Configuration) -> bool:
        return bool(self.hypothesis(R)) and not self.conclusion(R)


class UnknownClaim(KeyError):
    pass


def normalize_id(text: str) -> str:
    return " ".join(text.strip().lower().split())


class Registry:
    """The configuration claims by id, in the order they are handed over (paper order)."""

    def __init__(self, claims: Mapping[str, Claim]):
        self._claims = dict(claims)

    def all_claims(self) -> dict[str, Claim]:
        """Every registered configuration claim, by id, in paper order."""
        return dict(self._claims)

    def get_claim(self, claim_id: str) -> Claim:
        cid = normalize_id(claim_id)
        if cid not in self._claims:
            raise UnknownClaim(f"unknown claim {claim_id!r}; 'verify claims' lists the registered ones")
        return self._claims[cid]
