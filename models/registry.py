"""Models by name: ``--model NAME`` with ``--option key=value`` (repeated).

A factory takes the options dict and returns an object with ``name``, ``rules`` (list of
rule names, for coverage) and ``compute(snapshot) -> Decision``.  ``gathering`` is the
paper's algorithm (:mod:`models.gathering`), loaded only when asked for; ``gathering-repaired``
the same with the named changes of :mod:`models.gathering_repaired` (``specs/repairs.md``).
"""

from __future__ import annotations

from typing import Callable


class ModelError(ValueError):
    """Unknown model or bad option (one-line message)."""


def _gathering(options: dict):
    try:
        from models.gathering import GatheringModel
    except ImportError as exc:  # pragma: no cover - depends on the other module
        raise ModelError(f"model 'gathering' is not available: {exc}") from None
    return GatheringModel(options)


def _gathering_repaired(options: dict):
    from models.gathering_repaired import GatheringRepairedModel

    return GatheringRepairedModel(options)


def _reference(cls_name: str) -> Callable[[dict], object]:
    def make(options: dict):
        from models import reference

        return getattr(reference, cls_name)(options)

    return make


MODELS: dict[str, Callable[[dict], object]] = {
    "gathering": _gathering,
    "gathering-repaired": _gathering_repaired,
    "stay": _reference("StayModel"),
    "line-gather": _reference("LineGatherModel"),
    "min-view-step": _reference("MinViewStepModel"),
}


def model_names() -> list[str]:
    return list(MODELS)


def parse_options(pairs) -> dict:
    """``["k=v", ...]`` -> dict; values "true"/"false" and integers are converted."""
    out: dict = {}
    for p in pairs or ():
        if "=" not in p:
            raise ModelError(f"bad option {p!r}: expected name=value")
        k, v = p.split("=", 1)
        k = k.strip()
        if not k:
            raise ModelError(f"bad option {p!r}: empty name")
        v = v.strip()
        if v.lower() in ("true", "false"):
            out[k] = v.lower() == "true"
        else:
            try:
                out[k] = int(v)
            except ValueError:
                out[k] = v
    return out


def model_options(name: str) -> dict[str, tuple]:
    """The model's own table of options, ``NAME -> (default, allowed values, meaning)``, as
    ``--option NAME=VALUE`` sets them; empty for a model without options."""
    return dict(getattr(load_model(name), "OPTIONS", {}) or {})


def load_model(name: str, options: dict | None = None):
    if name not in MODELS:
        raise ModelError(f"unknown model {name!r}; choose from {', '.join(MODELS)}")
    try:
        return MODELS[name](dict(options or {}))
    except ModelError:
        raise
    except (TypeError, ValueError, KeyError) as exc:
        raise ModelError(f"model {name!r} rejected its options: {exc}") from None
