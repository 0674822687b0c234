"""Which exploration engine runs the model checker (issue 10).

* ``fast`` (default): :class:`verifier.modelcheck.fast.checker.FastChecker`;
* ``reference``: :class:`verifier.modelcheck.engine.Checker`, the original checker, unchanged.

Both take the same arguments and return the same :class:`~verifier.modelcheck.engine.Result`
(verdict, violated properties and kinds, shortest traces); they count states differently (the
fast engine keeps no travel counter in a state, see its module docstring).
"""

from __future__ import annotations

from .engine import Checker
from .fast.checker import FastChecker

ENGINES = ("fast", "reference")
DEFAULT_ENGINE = "fast"


def checker_class(engine: str):
    if engine == "fast":
        return FastChecker
    if engine == "reference":
        return Checker
    raise ValueError(f"unknown engine {engine!r}; choose from {', '.join(ENGINES)}")


def make_checker(engine: str, model, scheduler: str = "async", **kwargs):
    """A checker of ``model`` under ``scheduler`` by the named engine; ``kwargs`` as
    :class:`~verifier.modelcheck.engine.Checker` (properties, claims, max_states, options, oracle)."""
    return checker_class(engine)(model, scheduler, **kwargs)
