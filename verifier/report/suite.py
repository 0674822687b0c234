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
from .catalogue import algorithm_claim, algorithm_claims, all_claims, get_claim, unknown_claim_hint
from .results import DEFAULT_RESULTS, ROOT, profile_record, write_partial, write_profile_counterexample

DEFAULT_BOUNDS = ROOT / "specs" / "bounds.toml"


class SuiteError(ValueError):
    """Bad bounds file, unknown profile, unreadable results: one-line message."""


# ---------------------------------------------------------------------------------------
# bounds
# ---------------------------------------------------------------------------------------
def _read_bounds_file(path: str | os.PathLike) -> dict:
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except FileNotFoundError:
        raise SuiteError(f"bounds file {path} not found") from None
    except tomllib.TOMLDecodeError as exc:
        raise SuiteError(f"bounds file {path}: {exc}") from None


def load_bounds(path: str | os.PathLike = DEFAULT_BOUNDS, profile: str = "full") -> dict:
    data = _read_bounds_file(path)
    profiles = sorted(k for k, v in data.items() if isinstance(v, dict))
    if profile not in profiles:
        raise SuiteError(f"bounds file {path} has no profile {profile!r} (has: {', '.join(profiles)})")
    prof = data[profile]
    for key in ("configuration", "algorithm"):
        if key not in prof:
            raise SuiteError(f"profile {profile!r} has no [{profile}.{key}] table")
    box = prof["configuration"].get("box")
    if not isinstance(box, int) or box < 1:
        raise SuiteError(f"profile {profile!r}: configuration box must be a positive integer")
    return prof


def load_extra_runs(path: str | os.PathLike = DEFAULT_BOUNDS) -> list[dict]:
    """The ``[[extra_runs]]`` of the bounds file: runs committed at a larger bound than a
    profile's (claim, box, robots, scheduler, model, file, command), re-read by
    :func:`reread_extra_run` in every profile."""
    runs = _read_bounds_file(path).get("extra_runs", [])
    if not isinstance(runs, list):
        raise SuiteError(f"bounds file {path}: extra_runs must be an array of tables ([[extra_runs]])")
    known = set(all_claims()) | set(algorithm_claims())
    out = []
    for i, r in enumerate(runs):
        need = () if r.get("rerun") or "sweep" in r else ("file",)  # a re-run or a committed sweep has no trace file
        missing = [k for k in ("claim", "box", "command") + need if k not in r]
        if missing:
            raise SuiteError(f"bounds file {path}: extra run {i + 1} has no {missing[0]!r}")
        cid = " ".join(str(r["claim"]).lower().split())
        if cid not in known:
            raise SuiteError(f"bounds file {path}: extra run {i + 1}: {unknown_claim_hint(cid)}")
        if not isinstance(r["box"], int) or r["box"] < 1:
            raise SuiteError(f"bounds file {path}: extra run {i + 1}: box must be a positive integer")
        if "profiles" in r and not (isinstance(r["profiles"], list) and all(isinstance(p, str) for p in r["profiles"])):
            raise SuiteError(f"bounds file {path}: extra run {i + 1}: profiles must be a list of profile names")
        out.append({**r, "claim": cid})
    return out


def reread_extra_run(run: dict) -> dict:
    """Check a committed run's file again and give its verdict at its bound.

    A trace (algorithm claim): its claim and model must be the run's, its initial
    configuration must have the run's number of robots, fit the box and meet the claim's
    hypothesis, and replaying it with the model must confirm the violation; then the verdict
    is ``counterexample``.  A configuration (configuration claim) must be a counterexample by
    the claim's own predicates, inside the bound.  Anything else is ``unknown``, with the
    reason: a committed file never gives a verdict the checks do not confirm again.  An entry
    ``sweep = FILE`` (the summary of a ``verify lemmas`` pass) is read by
    :func:`verifier.report.lemma_sweeps.reread_sweep_run`."""
    from ..claims.dispatch import mer_side
    from ..modelcheck.trace import TraceError, load_trace, replay

    cid, box = run["claim"], run["box"]
    if run.get("rerun"):
        return rerun_extra_run(run)
    if "sweep" in run:
        from .lemma_sweeps import reread_sweep_run

        return reread_sweep_run(run, reread_extra_run)
    path = ROOT / run["file"]
    out = {"box": box, "file": run["file"], "command": run["command"], "source": "committed run"}

    def unknown(reason: str) -> dict:
        return {**out, "verdict": "unknown", "reason": reason}

    if cid in algorithm_claims():
        claim = algorithm_claim(cid)
        n = run.get("robots", claim.min_robots)
        out.update(robots=[n, n], method=f"model-checker ({run.get('scheduler', 'async')}, {run.get('model', 'gathering')})")
        try:
            trace = load_trace(str(path))
        except TraceError as exc:
            return unknown(str(exc))
        if trace.get("claim") != cid and not claim.violated_by(trace.get("property")):
            return unknown(f"the trace is about {trace.get('claim') or trace.get('property')}, not {cid}")
        if (trace.get("model"), trace.get("scheduler")) != (run.get("model", "gathering"), run.get("scheduler", "async")):
            return unknown(f"the trace is of model {trace.get('model')} under {trace.get('scheduler')}")
        R = Configuration([tuple(p) for p in trace["initial"]])
        if R.n != n or mer_side(R) > box or not claim.hypothesis(R):
            return unknown("the trace's initial configuration is outside the run's bound or hypothesis")
        rr = replay(trace, claim_properties={cid: claim.as_property()})
        if not rr.confirmed:
            return unknown(f"the committed trace does not replay: {rr.reason}")
        return {**out, "verdict": "counterexample", "counterexample_robots": [list(p) for p in R.robots()],
                "message": trace.get("message"), "fails": trace_fails(trace), "replay": rr.reason}
    claim = get_claim(cid)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        R = Configuration([tuple(p) for p in data["robots"]])
    except (OSError, ValueError, KeyError, TypeError) as exc:
        return unknown(f"cannot read {run['file']}: {exc}")
    out.update(robots=[R.n, R.n], method=run.get("method", "committed"))
    if R.has_multiplicity() or mer_side(R) > box or not claim.is_counterexample(R):
        return unknown("the committed configuration is not a counterexample inside the bound")
    return {**out, "verdict": "counterexample", "counterexample_robots": [list(p) for p in R.robots()],
            "fails": claim.failing_parts(R)}


def rerun_extra_run(run: dict) -> dict:
    """An extra run with ``rerun = true`` (an algorithm claim whose verdict at the larger bound
    is not a counterexample, so no file can carry it): checked again, at its bound, every time
    (:func:`verifier.modelcheck.sweep.check_algorithm_claim` on the claim's class; ``robots``
    a number or ``[A, B]``, ``max_states``, ``workers``).  The bound must stay cheap: the
    command says what it costs."""
    from ..modelcheck.sweep import check_algorithm_claim

    cid, box = run["claim"], run["box"]
    if cid not in algorithm_claims():
        raise SuiteError(f"extra run of {cid}: rerun = true is for algorithm claims")
    claim = algorithm_claim(cid)
    robots = run.get("robots", claim.min_robots)
    lo, hi = (robots, robots) if isinstance(robots, int) else tuple(robots)
    scheduler, model = run.get("scheduler", "async"), run.get("model", "gathering")
    res = check_algorithm_claim(claim, lo if lo == hi else (lo, hi), box, scheduler, model,
                                max_states=run.get("max_states", 200_000), workers=run.get("workers", 1))
    out = {"box": box, "robots": [lo, hi], "file": None, "command": run["command"], "source": "re-run",
           "method": f"model-checker ({scheduler}, {model})", "verdict": res["verdict"],
           "reason": (f"re-run by verify all: {res['matching']} initial configurations ({res.get('enumerated')}), "
                      f"{res['states']} states, at most {run.get('max_states', 200_000)} each"
                      + (f", {res['incomplete']} past it" if res.get("incomplete") else ""))}
    if res.get("counterexample"):
        cx = res["counterexample"]
        out.update(counterexample_robots=cx["robots"], message=cx.get("message"), fails=trace_fails(cx["trace"]),
                   replay=cx.get("replay"))
    return out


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
            raise SuiteError(unknown_claim_hint(sorted(unknown)[0]))
        entries = [e for e in entries if e.id in wanted]
    return entries


REPRO_ENUM_LIMIT = 3_000_000
"""A reproduction command uses enumeration when it looks at no more subsets than this."""


def claim_command(claim_id: str, *options) -> list[str]:
    """``verify`` arguments that check ``claim_id``: ``lemma 23/b`` -> ``verify lemma 23/b``."""
    word, _, number = claim_id.partition(" ")
    return [word, number, *map(str, options)]


def command_text(args: list[str]) -> str:
    """The command line a user types for ``verify`` arguments (shell quoting where needed)."""
    import shlex

    return " ".join(["verify", *map(shlex.quote, args)])


def reproduce(claim, found: Configuration, timeout: float | None = None) -> tuple[list[str], object]:
    """The command that prints a smallest counterexample (or witness) like ``found``, and the
    verdict it prints; the record and REPORT.md show that verdict's configuration, so that the
    report and its command agree by construction.

    The command's bound is the counterexample's own: its number of robots n and the side s of
    its box.  Enumeration walks that bound in a fixed order (fewest robots, then the smallest
    box, then lexicographically), so ``verify CLAIM --box s --robots n --method enum`` prints
    the first counterexample of that order, whatever ran before; the suite calls the same
    function with the same arguments.  Where enumeration would look at more than
    :data:`REPRO_ENUM_LIMIT` subsets the command uses z3, whose answer depends on what the
    process asked before, so it is run as that very command in a fresh process."""
    import subprocess
    import sys

    from ..claims.dispatch import check, mer_side
    from ..claims.verdict import Verdict
    from ..paper import enumeration as en

    n, side = found.n, mer_side(found)
    if en.total_to_scan(side, n, n) <= REPRO_ENUM_LIMIT:
        args = claim_command(claim.id, "--box", side, "--robots", n, "--method", "enum")
        return args, check(claim, side, method="enum", robots=(n, n))
    args = claim_command(claim.id, "--box", side, "--robots", n, "--method", "smt",
                         *(("--timeout", f"{timeout:g}") if timeout else ()))
    proc = subprocess.run([sys.executable, "-m", "verifier.cli", *args, "--json"], cwd=ROOT, capture_output=True,
                          text=True)
    if proc.returncode != 0:
        raise AssertionError(f"{command_text(args)} failed: {proc.stderr.strip() or proc.stdout.strip()}")
    d = json.loads(proc.stdout)
    R = Configuration([tuple(p) for p in d["counterexample"]["robots"]]) if d.get("counterexample") else None
    return args, Verdict(claim=claim.id, box=side, method="smt", verdict=d["verdict"], seconds=d["seconds"],
                         counterexample=R, detail=d.get("detail"), robots=tuple(d["robots"]) if d.get("robots") else None)


def run_configuration_claim(entry: SuiteClaim, bound: dict) -> tuple[dict, Configuration | None, object]:
    """Check one configuration claim at its bound; returns (record fields, counterexample, detail).

    A counterexample or witness is then reproduced (:func:`reproduce`): the record keeps the
    command and the configuration it prints."""
    from ..claims.dispatch import check

    claim = get_claim(entry.id)
    method = bound.get("method", "smt")
    timeout = bound.get("timeout")
    robots = bound.get("robots")
    memory = bound.get("memory", DEFAULT_MEMORY)
    v = check(claim, bound["box"], method=method, robots=robots, timeout=timeout, memory=memory)
    fields = {"box": bound["box"], "method": v.method, "verdict": v.verdict, "seconds": round(v.seconds, 3),
              "robots": list(v.robots) if v.robots else None}
    if v.counterexample is not None:
        args, vr = reproduce(claim, v.counterexample, timeout)
        if vr.verdict == "unknown":  # the command ran out of time: keep what the check found, quote no command
            fields["reproduction"] = f"{command_text(args)} answered unknown; the counterexample is the check's own"
        elif vr.verdict != v.verdict:
            raise AssertionError(f"{entry.id}: {v.verdict} at box {bound['box']} but {command_text(args)} "
                                 f"prints {vr.verdict}")
        else:
            fields["command"] = command_text(args)
            v.counterexample, v.detail = vr.counterexample, vr.detail
    if v.verdict == "counterexample":
        fields["fails"] = claim.failing_parts(v.counterexample)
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


def trace_fails(trace: dict) -> list[dict]:
    """What an algorithm counterexample breaks: the checker's property (and its kind) that the
    trace violates, with its message."""
    prop, kind = trace.get("property"), trace.get("kind")
    what = f"property {prop!r}" + (f" ({kind})" if kind and kind != "state" else "")
    return [{"part": what, "text": trace.get("message") or "see the trace", "property": prop, "kind": kind}]


def _algo_key(bound: dict) -> tuple:
    return (bound.get("robots", 9), bound.get("box", 4), bound.get("scheduler", "async"), bound.get("model", "gathering"))


def _counterexample_readings(claim, robots, scheduler: str, model) -> dict | None:
    """The counterexample under every reading of the model's options
    (:func:`verifier.modelcheck.readings.claim_readings`): robust or reading-dependent, for
    the REPORT's lead (:mod:`.headline`).  None for a model given as an object."""
    from ..modelcheck.readings import claim_readings

    if not isinstance(model, str):
        return None
    return claim_readings(claim, Configuration([tuple(p) for p in robots]), scheduler, model)


def run_algorithm_claim(entry: SuiteClaim, bound: dict, batch: dict | None = None,
                        group: list[str] | None = None, engine: str = "fast") -> tuple[dict, dict | None, object]:
    """Model-check one algorithm claim.  With ``batch`` (a cache) and ``group`` (the ids of
    every algorithm claim with the same bound), all of the group is checked in one pass over
    the initial configurations (:func:`verifier.modelcheck.sweep.check_algorithm_claims`)."""
    from ..modelcheck.sweep import check_algorithm_claim, check_algorithm_claims

    t0 = time.time()
    robots, box, scheduler, model = _algo_key(bound)
    claim = algorithm_claim(entry.id)
    beside = claim.liveness_claim()
    if batch is not None and group:
        key = _algo_key(bound)
        if key not in batch:
            claims = [algorithm_claim(c) for c in group]
            claims += [c.liveness_claim() for c in claims if c.liveness_claim() is not None]
            batch[key] = check_algorithm_claims(claims, robots=robots, box=box, scheduler=scheduler, model=model,
                                                engine=engine)
        res = batch[key][entry.id]
        res_beside = batch[key][beside.id] if beside is not None else None
    else:
        both = check_algorithm_claims([claim] + ([beside] if beside else []), robots=robots, box=box,
                                      scheduler=scheduler, model=model, engine=engine)
        res, res_beside = both[claim.id], both.get(beside.id) if beside else None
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
    command = command_text(claim_command(entry.id, "--robots", robots, "--box", box, "--scheduler", scheduler,
                                         "--model", model))
    if res.get("counterexample"):
        fields["counterexample_robots"] = res["counterexample"]["robots"]
        fields["message"] = res["counterexample"].get("message")
        fields["fails"] = trace_fails(res["counterexample"]["trace"])
        fields["command"] = command
        fields["readings"] = _counterexample_readings(claim, res["counterexample"]["robots"], scheduler, model)
        from ..modelcheck.readings import counterexample_category

        fields["category"] = counterexample_category(Configuration([tuple(p) for p in res["counterexample"]["robots"]]),
                                                     (fields["readings"] or {}).get("summary"))
    detail = {k: res.get(k) for k in ("concerns", "matching", "checked", "incomplete", "configurations")}
    for k in ("category", "readings"):
        if fields.get(k):
            detail[k] = fields[k]  # carried into the counterexample's files
    if res_beside is not None:
        b = {"claim": beside.id, "property": ", ".join(beside.builtin), "verdict": res_beside["verdict"],
             "statement": beside.statement, "reading": beside.reading}
        if res_beside.get("counterexample"):
            cx = res_beside["counterexample"]
            b.update(counterexample_robots=cx["robots"], message=cx.get("message"), fails=trace_fails(cx["trace"]),
                     command=command)
            detail["beside_trace"] = cx["trace"]
        fields["beside"] = b
    return fields, res.get("trace") or (res.get("counterexample") or {}).get("trace"), detail


def run_suite(
    profile: str = "full",
    bounds_path: str | os.PathLike = DEFAULT_BOUNDS,
    out_dir: str | os.PathLike | None = DEFAULT_RESULTS,
    only: Iterable[str] | None = None,
    families: tuple[str, ...] = ("configuration", "algorithm"),
    on_record: Callable[[dict], None] | None = None,
    plan: Callable | None = None,
    engine: str = "fast",
) -> list[dict]:
    """Run every claim at the profile's bounds; returns the records (and writes them when
    ``out_dir`` is given: counterexample files as they are found, and a partial results
    file after each claim so that an interrupted run keeps what it computed).  ``plan(entries,
    prof, groups)`` yields ``(entry, outcome)`` computed elsewhere (a cluster:
    :func:`verifier.report.cluster_runs.run_suite_on`); the records are the same, in the same
    order, and only this process writes them.  ``engine``: the model checker's engine for the
    algorithm claims (:mod:`verifier.modelcheck.select`)."""
    prof = load_bounds(bounds_path, profile)
    extra_runs = load_extra_runs(bounds_path)
    entries = select_entries(families, only)
    out = Path(out_dir) if out_dir is not None else None
    records: list[dict] = []
    batch: dict = {}
    groups: dict = {}
    for e in entries:
        if e.family == "algorithm":
            groups.setdefault(_algo_key(bound_for(prof, "algorithm", e.id)), []).append(e.id)
    if plan is not None:
        work = ((e, _computed(outcome, batch)) for e, outcome in plan(entries, prof, groups))
    else:
        work = ((e, None) for e in entries)
    try:
        for e, computed in work:
            records.append(_run_entry(e, prof, profile, out, batch, groups, extra_runs, computed, engine))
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


def _computed(outcome: tuple, batch: dict):
    """What a task of ``plan`` (:func:`verifier.report.cluster_runs.suite_on_executor`) computed, as
    :func:`_run_entry` takes it (an algorithm group's results go into ``batch``)."""
    kind = outcome[0]
    if kind == "bug":
        raise AssertionError(outcome[1])
    if kind == "batch":
        batch[outcome[1]] = outcome[2]
    if kind in ("batch", "cached"):
        return None
    return outcome[1] if kind == "done" else (outcome[1], None, None)


def _run_entry(e: SuiteClaim, prof: dict, profile: str, out: Path | None, batch: dict, groups: dict,
               extra_runs: list[dict] = (), computed: tuple | None = None, engine: str = "fast") -> dict:
    """Check one entry at its bound and make its record (counterexample files written, the
    liveness part's trace beside it, the committed runs at larger bounds re-read).
    ``computed``: the entry's ``(fields, counterexample, detail)`` when a task computed them."""
    bound = bound_for(prof, e.family, e.id)
    t0 = time.time()
    try:
        if computed is not None:
            fields, cex, detail = computed
        elif e.family == "configuration":
            fields, cex, detail = run_configuration_claim(e, bound)
        else:
            fields, cex, detail = run_algorithm_claim(e, bound, batch, groups[_algo_key(bound)], engine)
    except (KeyboardInterrupt, AssertionError):
        raise
    except Exception as exc:  # a claim that cannot be run is reported, never "holds"
        fields = {"box": bound.get("box"), "method": bound.get("method", "?"), "verdict": "unknown",
                  "seconds": round(time.time() - t0, 3), "error": f"{type(exc).__name__}: {exc}"}
        cex, detail = None, None
    beside_trace = detail.pop("beside_trace", None) if isinstance(detail, dict) else None
    cex_file = write_profile_counterexample(e, cex, detail, out, profile) if out is not None else None
    if beside_trace is not None and out is not None:
        b = fields["beside"]
        b["counterexample"] = write_profile_counterexample(
            SuiteClaim(b["claim"], e.section, b["statement"], b["reading"], e.family), beside_trace, None, out, profile)
    rec = profile_record(e, profile, fields, cex, cex_file)
    extras = [reread_extra_run(r) for r in extra_runs if r["claim"] == e.id and profile in r.get("profiles", [profile])]
    if extras:
        rec["extra_runs"] = extras
    return rec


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


def _runs_key(runs) -> list:
    return [(r.get("box"), tuple(r.get("robots") or ()), r.get("verdict")) for r in runs or []]


def compare(committed: list[dict], fresh: list[dict], profile: str) -> list[str]:
    """Differences between the committed records of ``profile`` and a fresh run: the verdict
    at the profile's bound and its counterexample; the verdicts of the committed runs at
    larger bounds (``extra_runs``) and of the liveness part checked beside a claim
    (``beside``) when the committed record has them (a results file written before they
    existed has neither, and is compared on the rest)."""
    old = {r["id"]: r for r in committed if r.get("profile") == profile}
    new = {r["id"]: r for r in fresh}
    diffs = []
    for cid in sorted(set(old) | set(new), key=_paper_order):
        if cid not in old:
            diffs.append(f"{cid}: new claim, verdict {new[cid]['verdict']} (not in the committed results)")
            continue
        if cid not in new:
            diffs.append(f"{cid}: committed verdict {old[cid]['verdict']} but the claim was not run")
            continue
        o, f = old[cid], new[cid]
        if o["verdict"] != f["verdict"]:
            diffs.append(f"{cid}: committed {o['verdict']}, now {f['verdict']}")
        elif o.get("counterexample_robots") != f.get("counterexample_robots"):
            diffs.append(f"{cid}: same verdict {f['verdict']} but a different counterexample")
        if "extra_runs" in o and _runs_key(o["extra_runs"]) != _runs_key(f.get("extra_runs")):
            diffs.append(f"{cid}: committed runs at larger bounds were {_runs_key(o['extra_runs'])}, "
                         f"now {_runs_key(f.get('extra_runs'))}")
        if "beside" in o and (o["beside"] or {}).get("verdict") != (f.get("beside") or {}).get("verdict"):
            diffs.append(f"{cid}: its {(o['beside'] or {}).get('property', 'liveness')} part was "
                         f"{(o['beside'] or {}).get('verdict')}, now {(f.get('beside') or {}).get('verdict')}")
    return diffs
