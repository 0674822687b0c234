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


# ---------------------------------------------------------------------------------------
# what to tell a user who names a claim that is not registered
# ---------------------------------------------------------------------------------------
CITED = {
    "theorem 2": ("theorem 2 is cited from Di Stefano and Navarra (a configuration admitting a partitive "
                  "automorphism cannot be gathered) and used, not checked: the claims of Section 3.2 are read as "
                  "'admits a partitive automorphism', its hypothesis (specs/README.md)"),
}
"""Statements of the paper that are cited from elsewhere, not checked here."""


def _ranges(numbers: list[int]) -> str:
    """[1, 2, 3, 5, 7, 8] -> '1-3, 5, 7-8'."""
    out, start, prev = [], None, None
    for n in sorted(set(numbers)) + [None]:
        if start is not None and (n is None or n != prev + 1):
            out.append(f"{start}" if start == prev else f"{start}-{prev}")
            start = None
        if n is not None and start is None:
            start = n
        prev = n
    return ", ".join(out)


def unknown_claim_hint(claim_id: str) -> str:
    """One line for a claim id that is not registered: why (a cited theorem, a definition
    implemented rather than claimed), the readings of the same number, or the numbers that
    exist for that kind of statement."""
    cid = normalize_id(claim_id)
    if cid in CITED:
        return CITED[cid]
    word, _, number = cid.partition(" ")
    ids = [c for c in list(all_claims()) + list(ALGORITHM_CLAIMS) if c.split(" ", 1)[0] == word]
    if not ids:
        kinds = sorted({c.split(" ", 1)[0] for c in list(all_claims()) + list(ALGORITHM_CLAIMS)})
        return f"unknown claim {claim_id!r}: claims are named {', '.join(kinds)} (e.g. 'lemma 12'); 'verify claims' lists them"
    base = number.split("/")[0]
    same = [c for c in ids if c.split(" ", 1)[1].split("/")[0] == base]
    if same:
        return f"unknown claim {claim_id!r}: {word} {base} is registered as {', '.join(same)} ('verify claims' lists them)"
    if word == "definition":
        return (f"{cid} is not a claim: the definitions are implemented in verifier/paper/ (one function each); "
                f"the only definition with a claim to check is {', '.join(ids)}")
    if word == "remark":
        return f"unknown claim {claim_id!r}: the remarks are {', '.join(c.split(' ', 1)[1] for c in ids)}"
    whole = [int(c.split(" ", 1)[1].split("/")[0].split(".")[0]) for c in ids if c.split(" ", 1)[1][:1].isdigit()]
    def order(s: str):
        num, _, suffix = s.partition("/")
        return [int(x) for x in num.split(".")], suffix

    items = sorted({c.split(" ", 1)[1] for c in ids if "." in c or "/" in c}, key=order)
    plural = {"corollary": "corollaries"}.get(word, word + "s")
    text = f"unknown claim {claim_id!r}: the {plural} registered are {_ranges(whole)}"
    alg = sorted(int(c.split(" ", 1)[1]) for c in ALGORITHM_CLAIMS if c.startswith(word + " "))
    if alg and len(alg) < len(ids):
        conf = sorted({n for n in whole if n not in alg})
        text += f" ({_ranges(conf)} about configurations, {_ranges(alg)} about the algorithm)"
    if items:
        text += f"; items and readings: {', '.join(items)}"
    cited = [c for c in CITED if c.startswith(word + " ")]
    if cited:
        text += f"; {', '.join(cited)} is cited, not checked"
    return text + "; 'verify claims' lists them"
