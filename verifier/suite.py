"""``verify all``: the paper's claims as a regression suite.

The bounds come from ``specs/bounds.toml`` (a ``quick`` and a ``full`` profile).  Every
registered claim is checked at its bound; the records go to ``results/claims.json`` (one per
claim, reading and profile), ``results/REPORT.md`` (the table a person reads first) and
``results/counterexamples/`` (JSON, SVG and TikZ of each counterexample or trace).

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

from .checkers import DEFAULT_MEMORY
from .config import Configuration

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_BOUNDS = ROOT / "specs" / "bounds.toml"
DEFAULT_RESULTS = ROOT / "results"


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
def slug(claim_id: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", claim_id.lower()).strip("-")


@dataclass
class SuiteClaim:
    """A claim of either family, as the suite sees it."""

    id: str
    section: str
    statement: str
    reading: str
    family: str  # "configuration" or "algorithm"


def configuration_entries() -> list[SuiteClaim]:
    from .registry import all_claims

    return [SuiteClaim(c.id, c.section, c.statement, c.reading, "configuration") for c in all_claims().values()]


def algorithm_entries() -> list[SuiteClaim]:
    try:
        from specs.claims_algorithm import ALGORITHM_CLAIMS
    except ImportError:
        return []
    out = []
    for cid, entry in ALGORITHM_CLAIMS.items():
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
    from .checkers import check
    from .registry import get_claim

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
    the initial configurations (:func:`verifier.sweep.check_algorithm_claims`)."""
    from .sweep import check_algorithm_claim, check_algorithm_claims

    t0 = time.time()
    robots, box, scheduler, model = _algo_key(bound)
    if batch is not None and group:
        key = _algo_key(bound)
        if key not in batch:
            batch[key] = check_algorithm_claims(group, robots=robots, box=box, scheduler=scheduler, model=model)
        res = batch[key][entry.id]
    else:
        res = check_algorithm_claim(entry.id, robots=robots, box=box, scheduler=scheduler, model=model)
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


def export_counterexample(entry: SuiteClaim, cex, detail, out_dir: Path, profile: str = "full") -> str | None:
    """Write JSON, SVG and TikZ of a counterexample (a Configuration) or a trace (a dict):
    ``counterexamples/<claim>.*`` for the full profile, ``counterexamples/<profile>/<claim>.*``
    for any other."""
    if cex is None:
        return None
    cdir = out_dir / "counterexamples" if profile == "full" else out_dir / "counterexamples" / profile
    cdir.mkdir(parents=True, exist_ok=True)
    base = cdir / slug(entry.id)
    if isinstance(cex, Configuration):
        payload = {"claim": entry.id, "statement": entry.statement, "reading": entry.reading,
                   "robots": [[x, y] for x, y in cex.robots()], "detail": detail}
    else:
        payload = dict(cex)
        payload.setdefault("claim", entry.id)
    text = json.dumps(payload, indent=1, sort_keys=True) + "\n"
    base.with_suffix(".json").write_text(text)
    from .export import export, load_export_input

    inp = load_export_input(text)
    base.with_suffix(".svg").write_text(export(inp, "svg"))
    base.with_suffix(".tikz").write_text(export(inp, "tikz"))
    try:
        return base.with_suffix(".json").resolve().relative_to(ROOT).as_posix()
    except ValueError:
        return base.with_suffix(".json").as_posix()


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
                _write_partial(out, profile, records)
            if on_record:
                on_record(records[-1])
    except KeyboardInterrupt:
        # keep what was finished (the file the command names), then stop: never a verdict
        if out is not None:
            _write_partial(out, profile, records)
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
    rec = {"id": e.id, "profile": profile, "family": e.family, "section": e.section,
           "statement": e.statement, "reading": e.reading, "counterexample": None, **fields}
    if out is not None and cex is not None:
        rec["counterexample"] = export_counterexample(e, cex, detail, out, profile)
    if isinstance(cex, Configuration):
        rec["counterexample_robots"] = [[x, y] for x, y in cex.robots()]
    return rec


def _write_partial(out: Path, profile: str, records: list[dict]) -> None:
    out.mkdir(parents=True, exist_ok=True)
    path = out / f".partial-{profile}.json"
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(records, indent=1, sort_keys=True))
    os.replace(tmp, path)  # atomic: an interrupt never leaves half a file


# ---------------------------------------------------------------------------------------
# results file, comparison, report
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


def merge_results(path: Path, profile: str, records: list[dict]) -> dict:
    """Replace the records of ``profile`` in the results file, keeping the other profile's."""
    old = []
    if path.exists():
        try:
            old = [r for r in load_results(path)["records"] if r.get("profile") != profile]
        except SuiteError:
            old = []
    order = {"full": 0, "quick": 1}
    merged = sorted(old + records, key=lambda r: order.get(r["profile"], 2))  # stable: run order kept
    data = {"tool": "minmax-verify", "paper": "Min-Max Gathering on Infinite Grid", "records": merged}
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")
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


SECTION_TITLES = {
    "2": "Section 2: models and definitions",
    "3": "Section 3: technical difficulties (observations)",
    "3.1": "Section 3.1: characterisation of the min-max nodes",
    "3.2": "Section 3.2: impossibility results",
    "4": "Section 4: the algorithm (claims about configurations)",
    "5": "Section 5: correctness of Gathering() (model checker)",
}


def explain(rec: dict) -> str:
    """One sentence for a verdict that is not 'holds'."""
    v = rec["verdict"]
    bound = f"box {rec.get('box')}" + (f", robots {rec['robots'][0]}-{rec['robots'][1]}" if rec.get("robots") else "")
    if v == "counterexample" and rec.get("family") == "algorithm":
        n = len(rec.get("counterexample_robots") or [])
        return (f"Fails: from the initial configuration below ({n} robots) some execution violates the reading "
                f"({rec['reading']}): {rec.get('message') or 'see the trace'}. The shortest such trace is in the "
                "JSON file; `verify replay` re-executes it.")
    if v == "counterexample":
        n = len(rec.get("counterexample_robots") or [])
        who = f"a configuration of {n} robots" if n else "an execution"
        return f"Fails: {who} meets the hypothesis but not the conclusion of the reading ({rec['reading']})."
    if v == "vacuous":
        return f"Vacuous at {bound}: no configuration meets the hypothesis of the reading ({rec['reading']})."
    if v == "unknown":
        why = rec.get("error") or "the method could not decide within its time cap"
        return f"Unknown at {bound}: {why}."
    if v == "no-witness":
        return f"No configuration in {bound} shows what the claim says can happen."
    if v == "witness":
        return "Shown possible by the witness below."
    return ""


DEFAULT_FINDINGS = ROOT / "specs" / "findings.toml"


def load_findings(path: str | os.PathLike = DEFAULT_FINDINGS) -> dict[str, str]:
    """The hand-written explanations of specs/findings.toml (claim id -> text)."""
    try:
        with open(path, "rb") as fh:
            return {k: " ".join(str(v).split()) for k, v in tomllib.load(fh).items()}
    except FileNotFoundError:
        return {}


def write_report(data: dict, path: Path, findings: dict[str, str] | None = None) -> None:
    from .analysis import picture

    findings = load_findings() if findings is None else findings

    lines = ["# minmax-verify: verdicts on the claims of *Min-Max Gathering on Infinite Grid*", ""]
    lines.append("Generated by `verify all`; bounds in `specs/bounds.toml`; one record per claim, reading and "
                 "profile in `results/claims.json`. Verdicts: holds / counterexample / vacuous / unknown "
                 "(universal claims), witness / no-witness (existential claims). A counterexample has been "
                 "re-checked by the plain Python definitions; \"holds\" means within the stated bound only.")
    lines.append("")
    lines.append("Also: the model checker's sweep of Gathering() by class with its rule coverage "
                 "(`checker/algorithm-gathering-n9-b4-async.md`), the algorithm's rules and readings with the "
                 "findings F1-F5 (`specs/algorithm.md`), the readings of every claim (`verify claims`, "
                 "`specs/configuration_claims.py`), the paper's figures rebuilt (`figures/README.md`).")
    lines.append("")
    recs = data["records"]
    profiles = sorted({r["profile"] for r in recs}, key=lambda p: ({"full": 0, "quick": 1}.get(p, 2), p))
    for profile in profiles:
        prs = [r for r in recs if r["profile"] == profile]
        if not prs:
            continue
        lines.append(f"## Profile `{profile}`")
        lines.append("")
        counts: dict[str, int] = {}
        for r in prs:
            counts[r["verdict"]] = counts.get(r["verdict"], 0) + 1
        lines.append("Totals: " + ", ".join(f"{v} {c}" for v, c in sorted(counts.items())))
        lines.append("")
        sections = sorted({r["section"] for r in prs}, key=lambda s: [int(x) for x in s.split(".")])
        for sec in sections:
            lines.append(f"### {SECTION_TITLES.get(sec, 'Section ' + sec)}")
            lines.append("")
            lines.append("| claim | statement | bound | method | verdict | seconds |")
            lines.append("|---|---|---|---|---|---|")
            for r in [r for r in prs if r["section"] == sec]:
                bound = f"box {r.get('box')}" + (f", n {r['robots'][0]}-{r['robots'][1]}" if r.get("robots") else "")
                verdict = f"**{r['verdict']}**" if r["verdict"] not in ("holds", "witness") else r["verdict"]
                method = r["method"]
                for c in r.get("cross_checks") or []:
                    method += f"; {c['method']} box {c['box']}: {c['verdict']}"
                cells = [r["id"], r["statement"], bound, method, verdict, str(r["seconds"])]
                lines.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
            lines.append("")
            for r in [r for r in prs if r["section"] == sec and r["verdict"] not in ("holds",)]:
                lines.append(f"**{r['id']}** ({r['verdict']}). {explain(r)}")
                if r["id"] in findings and r["verdict"] not in ("holds", "witness"):
                    lines.append("")
                    lines.append(f"Why: {findings[r['id']]}")
                if r.get("counterexample_robots"):
                    R = Configuration([tuple(p) for p in r["counterexample_robots"]])
                    lines.append("")
                    lines.append("```")
                    lines.append(picture(R))
                    lines.append("```")
                    lines.append(f"Robots: `{' '.join(f'{x},{y}' for x, y in R.robots())}` "
                                 "(`o` robot, `*` min-max node, `O` robot on a min-max node).")
                if r.get("counterexample"):
                    svg = Path(r["counterexample"]).with_suffix(".svg").as_posix()
                    rel = svg[len("results/"):] if svg.startswith("results/") else svg
                    lines.append(f"Files: [{rel}]({rel}), JSON and TikZ beside it.")
                lines.append("")
    path.write_text("\n".join(lines) + "\n")
