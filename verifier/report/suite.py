"""``verify all``: the paper's claims as a regression suite.

The bounds come from ``specs/bounds.toml`` (a ``quick`` and a ``full`` profile).  Every
registered claim is checked at its bound; the records go to ``results/claims.json`` (one per
claim, reading and profile), ``results/REPORT.md`` (the table a person reads first) and
``results/counterexamples/`` (JSON, SVG and TikZ of each counterexample or trace), written by
:mod:`verifier.report.results`.

``verify all --check results/claims.json`` re-runs the profile and lists every verdict that
differs from the committed one.
"""

from __future__ import annotations

import json
import os
import re
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable

from ..claims.dispatch import DEFAULT_MEMORY
from ..paper.configuration import Configuration
from .catalogue import algorithm_claim, algorithm_claims, all_claims, get_claim
from .results import DEFAULT_RESULTS, ROOT, profile_record, write_partial, write_profile_counterexample

DEFAULT_BOUNDS = ROOT / "specs" / "bounds.toml"


class SuiteError(ValueError):
    """Bad bounds file, unknown profile, unreadable results: one-line message."""


# ---------------------------------------------------------------------------------------
# bounds
# ---------------------------------------------------------------------------------------
def load_bounds(path: str | os.PathLike = DEFAULT_BOUNDS, profile: str = "full") -> dict:
    try:
        with open(path, "rb") as fh:
            data = tomllib.load(fh)
    except FileNotFoundError:
        raise SuiteError(f"bounds file {path} not found") from None
    except tomllib.TOMLDecodeError as exc:
        raise SuiteError(f"bounds file {path}: {exc}") from None
    if profile not in data:
        raise SuiteError(f"bounds file {path} has no profile {profile!r} (has: {', '.join(sorted(data))})")
    prof = data[profile]
    for key in ("configuration", "algorithm"):
        if key not in prof:
            raise SuiteError(f"profile {profile!r} has no [{profile}.{key}] table")
    box = prof["configuration"].get("box")
    if not isinstance(box, int) or box < 1:
        raise SuiteError(f"profile {profile!r}: configuration box must be a positive integer")
    return prof


def bound_for(prof: dict, family: str, claim_id: str) -> dict:
    b = dict(prof[family])
    b.update(prof.get("overrides", {}).get(claim_id, {}))
    return b


# ---------------------------------------------------------------------------------------
# running
# ---------------------------------------------------------------------------------------


@dataclass
class SuiteClaim:
    """A claim of either family, as the suite sees it."""

    id: str
    section: str
    statement: str
    reading: str
    family: str  # "configuration" or "algorithm"


def configuration_entries() -> list[SuiteClaim]:
    return [SuiteClaim(c.id, c.section, c.statement, c.reading, "configuration") for c in all_claims().values()]


def algorithm_entries() -> list[SuiteClaim]:
    out = []
    for cid, entry in algorithm_claims().items():
        get = entry.get if isinstance(entry, dict) else (lambda k, d=None, e=entry: getattr(e, k, d))
        out.append(
            SuiteClaim(cid, str(get("section", "5")), get("statement", ""), get("reading", get("statement", "")), "algorithm")
        )
    return out


def select_entries(families: tuple[str, ...] = ("configuration", "algorithm"),
                   only: Iterable[str] | None = None) -> list[SuiteClaim]:
    """The claims of the given families, restricted to the ids in ``only``; raises
    SuiteError naming any id of ``only`` that is not registered."""
    entries = []
    if "configuration" in families:
        entries += configuration_entries()
    if "algorithm" in families:
        entries += algorithm_entries()
    if only:
        wanted = {" ".join(w.lower().split()) for w in only}
        unknown = wanted - {e.id for e in entries}
        if unknown:
            raise SuiteError(f"unknown claim(s): {', '.join(sorted(unknown))}")
        entries = [e for e in entries if e.id in wanted]
    return entries


def run_configuration_claim(entry: SuiteClaim, bound: dict) -> tuple[dict, Configuration | None, object]:
    """Check one configuration claim at its bound; returns (record fields, counterexample, detail)."""
    from ..claims.dispatch import check

    claim = get_claim(entry.id)
    method = bound.get("method", "smt")
    timeout = bound.get("timeout")
    robots = bound.get("robots")
    memory = bound.get("memory", DEFAULT_MEMORY)
    v = check(claim, bound["box"], method=method, robots=robots, timeout=timeout, memory=memory)
    fields = {"box": bound["box"], "method": v.method, "verdict": v.verdict, "seconds": round(v.seconds, 3),
              "robots": list(v.robots) if v.robots else None}
    extra = []
    enum_box = bound.get("enum_box")
    if enum_box and method != "enum":
        ve = check(claim, enum_box, method="enum", robots=robots, timeout=timeout)
        vs = check(claim, enum_box, method="smt", robots=robots, timeout=timeout) if method == "smt" else None
        extra.append({"box": enum_box, "method": "enum", "verdict": ve.verdict, "seconds": round(ve.seconds, 3)})
        if vs is not None:
            extra.append({"box": enum_box, "method": "smt", "verdict": vs.verdict, "seconds": round(vs.seconds, 3)})
            if "unknown" not in (ve.verdict, vs.verdict) and ve.verdict != vs.verdict:
                raise AssertionError(
                    f"{entry.id}: enum says {ve.verdict} and smt says {vs.verdict} at box {enum_box}"
                )
    solver_box = bound.get("solver_box")
    if solver_box:
        # z3 and cvc5 on the same formulas; a disagreement raises SolverDisagreement (an
        # AssertionError: the suite stops loudly, it is a bug of an encoding or a solver)
        vb = check(claim, solver_box, method="smt", robots=robots, timeout=timeout, memory=memory, solver="both")
        d = vb.detail if isinstance(vb.detail, dict) else {}
        extra.append({"box": solver_box, "method": "z3 and cvc5", "verdict": vb.verdict, "seconds": round(vb.seconds, 3),
                      "z3": (d.get("z3") or {}).get("verdict"), "cvc5": (d.get("cvc5") or {}).get("verdict")})
    if extra:
        fields["cross_checks"] = extra
    return fields, v.counterexample, v.detail


def _algo_key(bound: dict) -> tuple:
    return (bound.get("robots", 9), bound.get("box", 4), bound.get("scheduler", "async"), bound.get("model", "gathering"))


def run_algorithm_claim(entry: SuiteClaim, bound: dict, batch: dict | None = None,
                        group: list[str] | None = None) -> tuple[dict, dict | None, object]:
    """Model-check one algorithm claim.  With ``batch`` (a cache) and ``group`` (the ids of
    every algorithm claim with the same bound), all of the group is checked in one pass over
    the initial configurations (:func:`verifier.modelcheck.sweep.check_algorithm_claims`)."""
    from ..modelcheck.sweep import check_algorithm_claim, check_algorithm_claims

    t0 = time.time()
    robots, box, scheduler, model = _algo_key(bound)
    if batch is not None and group:
        key = _algo_key(bound)
        if key not in batch:
            batch[key] = check_algorithm_claims([algorithm_claim(c) for c in group], robots=robots, box=box, scheduler=scheduler, model=model)
        res = batch[key][entry.id]
    else:
        res = check_algorithm_claim(algorithm_claim(entry.id), robots=robots, box=box, scheduler=scheduler, model=model)
    fields = {
        "box": bound.get("box", 4),
        "robots": [bound.get("robots", 9), bound.get("robots", 9)],
        "method": f"model-checker ({bound.get('scheduler', 'async')}, {bound.get('model', 'gathering')})",
        "verdict": res.get("verdict", "unknown"),
        "seconds": round(res.get("seconds", time.time() - t0), 3),
        "configurations": res.get("configurations"),
        "states": res.get("states"),
        "matching": res.get("matching"),
    }
    if res.get("counterexample"):
        fields["counterexample_robots"] = res["counterexample"]["robots"]
        fields["message"] = res["counterexample"].get("message")
    detail = {k: res.get(k) for k in ("concerns", "matching", "checked", "incomplete", "configurations")}
    return fields, res.get("trace") or (res.get("counterexample") or {}).get("trace"), detail


def run_suite(
    profile: str = "full",
    bounds_path: str | os.PathLike = DEFAULT_BOUNDS,
    out_dir: str | os.PathLike | None = DEFAULT_RESULTS,
    only: Iterable[str] | None = None,
    families: tuple[str, ...] = ("configuration", "algorithm"),
    on_record: Callable[[dict], None] | None = None,
) -> list[dict]:
    """Run every claim at the profile's bounds; returns the records (and writes them when
    ``out_dir`` is given: counterexample files as they are found, and a partial results
    file after each claim so that an interrupted run keeps what it computed)."""
    prof = load_bounds(bounds_path, profile)
    entries = select_entries(families, only)
    out = Path(out_dir) if out_dir is not None else None
    records: list[dict] = []
    batch: dict = {}
    groups: dict = {}
    for e in entries:
        if e.family == "algorithm":
            groups.setdefault(_algo_key(bound_for(prof, "algorithm", e.id)), []).append(e.id)
    try:
        for e in entries:
            records.append(_run_entry(e, prof, profile, out, batch, groups))
            if out is not None:
                write_partial(out, profile, records)
            if on_record:
                on_record(records[-1])
    except KeyboardInterrupt:
        # keep what was finished (the file the command names), then stop: never a verdict
        if out is not None:
            write_partial(out, profile, records)
        raise
    return records


def _run_entry(e: SuiteClaim, prof: dict, profile: str, out: Path | None, batch: dict, groups: dict) -> dict:
    """Check one entry at its bound and make its record (counterexample files written)."""
    bound = bound_for(prof, e.family, e.id)
    t0 = time.time()
    try:
        if e.family == "configuration":
            fields, cex, detail = run_configuration_claim(e, bound)
        else:
            fields, cex, detail = run_algorithm_claim(e, bound, batch, groups[_algo_key(bound)])
    except (KeyboardInterrupt, AssertionError):
        raise
    except Exception as exc:  # a claim that cannot be run is reported, never "holds"
        fields = {"box": bound.get("box"), "method": bound.get("method", "?"), "verdict": "unknown",
                  "seconds": round(time.time() - t0, 3), "error": f"{type(exc).__name__}: {exc}"}
        cex, detail = None, None
    cex_file = write_profile_counterexample(e, cex, detail, out, profile) if out is not None else None
    return profile_record(e, profile, fields, cex, cex_file)


# ---------------------------------------------------------------------------------------
# the committed results, comparison
# ---------------------------------------------------------------------------------------
def load_results(path: str | os.PathLike) -> dict:
    try:
        with open(path, encoding="utf-8") as fh:
            data = json.load(fh)
    except FileNotFoundError:
        raise SuiteError(f"results file {path} not found") from None
    except json.JSONDecodeError as exc:
        raise SuiteError(f"results file {path} is not JSON: {exc.msg}") from None
    if not isinstance(data, dict) or "records" not in data:
        raise SuiteError(f"results file {path} has no 'records' list")
    return data


_KIND_ORDER = {"observation": 0, "definition": 0, "lemma": 0, "corollary": 0, "theorem": 0, "remark": 1}


def _paper_order(cid: str):
    word, _, rest = cid.partition(" ")
    m = re.match(r"(\d+)", rest)
    return (_KIND_ORDER.get(word, 2), word, int(m.group(1)) if m else 0, rest)


def compare(committed: list[dict], fresh: list[dict], profile: str) -> list[str]:
    """Differences of verdict between the committed records of ``profile`` and a fresh run."""
    old = {r["id"]: r for r in committed if r.get("profile") == profile}
    new = {r["id"]: r for r in fresh}
    diffs = []
    for cid in sorted(set(old) | set(new), key=_paper_order):
        if cid not in old:
            diffs.append(f"{cid}: new claim, verdict {new[cid]['verdict']} (not in the committed results)")
        elif cid not in new:
            diffs.append(f"{cid}: committed verdict {old[cid]['verdict']} but the claim was not run")
        elif old[cid]["verdict"] != new[cid]["verdict"]:
            diffs.append(f"{cid}: committed {old[cid]['verdict']}, now {new[cid]['verdict']}")
        elif old[cid].get("counterexample_robots") != new[cid].get("counterexample_robots"):
            diffs.append(f"{cid}: same verdict {new[cid]['verdict']} but a different counterexample")
    return diffs


