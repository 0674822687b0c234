"""The result of checking one claim with one method in one bound.

Verdicts (never a guess):

* ``holds``: a universal claim has no counterexample in the bound and its hypothesis is met
  by at least one configuration there;
* ``vacuous``: no configuration in the bound meets the hypothesis;
* ``counterexample``: a configuration meeting the hypothesis and not the conclusion, already
  re-checked by the plain Python predicates of the registry;
* ``witness`` / ``no-witness``: for an existential claim;
* ``unknown``: the method could not decide (solver timeout, ``unknown`` answer, interrupted).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..paper.configuration import Configuration

VERDICTS = ("holds", "counterexample", "vacuous", "unknown", "witness", "no-witness")


class EncodingBug(AssertionError):
    """A model returned by a solver is not confirmed by the Python definitions."""


class SolverDisagreement(AssertionError):
    """z3 and cvc5 gave different decided answers to the same encoding (``--solver both``)."""


@dataclass
class Verdict:
    claim: str
    box: int
    method: str
    verdict: str
    seconds: float
    counterexample: Configuration | None = None
    detail: Any = None  # e.g. the witness description, or why unknown
    robots: tuple[int, int] | None = None  # inclusive range of robot counts considered
    configurations: int | None = None  # configurations examined (enum)
    hypothesis_met: int | None = None  # configurations meeting the hypothesis (enum)
    notes: list[str] = field(default_factory=list)
    # Set by a method that shrank its own counterexample / witness: {"n", "mer_side",
    # "proven"} (proven: every query for fewer robots / a smaller MER side was unsat).
    minimality: dict | None = None
    solver: str | None = None  # z3, cvc5 or both (SMT only)
    caps: dict | None = None  # {"timeout_s", "memory_mb"} in force (SMT only; None = no cap)

    def __post_init__(self):
        if self.verdict not in VERDICTS:
            raise ValueError(f"unknown verdict {self.verdict!r}")

    def to_json(self) -> dict:
        return {
            "claim": self.claim,
            "box": self.box,
            "method": self.method,
            "verdict": self.verdict,
            "seconds": round(self.seconds, 3),
            "counterexample": (
                {"robots": [[x, y] for x, y in self.counterexample.robots()]}
                if self.counterexample is not None
                else None
            ),
            "detail": self.detail,
            "robots": list(self.robots) if self.robots else None,
            "configurations": self.configurations,
            "hypothesis_met": self.hypothesis_met,
            "notes": self.notes,
            "minimality": self.minimality,
            "solver": self.solver,
            "caps": self.caps,
        }
