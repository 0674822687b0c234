"""The results of the checks, one pipeline for ``verify all`` and ``verify claims --box B``.

* records: ``verify all`` keeps one per claim, reading and profile in ``claims.json``
  (:func:`merge_results`); ``verify claims --box B`` one per claim and run (method, box,
  robots) in ``claims-by-box.json`` (:func:`merge_box_record`).  Both files are read by
  :func:`read_records` and written by :func:`write_json`;
* Markdown: ``REPORT.md`` (:func:`write_report`) and ``claims-by-box.md``
  (:func:`render_box_markdown`), written by :func:`write_text`;
* counterexample files: JSON and its pictures (SVG, TikZ), by
  :func:`write_counterexample_files`, named after :func:`slug`;
* explanations of verdicts other than "holds": :func:`explain_record` (from a record of
  ``verify all``) and :func:`explain_verdict` (from a :class:`~verifier.claims.verdict.Verdict`
  and its claim, with what the definitions compute on the counterexample).

Every file is written atomically (a temporary file, then a rename).
"""

from __future__ import annotations

import json
import os
import re
import tomllib
from pathlib import Path
from typing import Iterable

from ..claims.dispatch import mer_side
from ..claims.registry import Claim
from ..claims.verdict import Verdict
from ..paper.analysis import picture
from ..paper.configuration import Configuration
from ..paper.definitions import gm_class, minmax_nodes
from ..paper.symmetry import automorphisms, canonical_form
from .catalogue import all_claims
from .export import ExportInput, export, load_export_input
from .html import page, reading_parts

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_RESULTS = ROOT / "results"


# ---------------------------------------------------------------------------------------
# files, shared by both commands
# ---------------------------------------------------------------------------------------
def slug(claim_id: str, keep: str = "") -> str:
    """A file name for a claim id: lower case, every run of other characters than letters,
    digits and those of ``keep`` replaced by ``-``.  ``verify all`` keeps nothing
    (``corollary-2-1``), the files of ``verify claims --box`` and ``verify lemma N --export``
    keep dots (``corollary-2.1-box4-enum``)."""
    return re.sub(rf"[^a-z0-9{re.escape(keep)}]+", "-", claim_id.lower()).strip("-")


def write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` atomically (a temporary file beside it, then a rename)."""
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


def write_json(path: Path, data) -> None:
    """``data`` as JSON (indent 1, sorted keys, a final newline), atomically."""
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text(path, json.dumps(data, indent=1, sort_keys=True, default=str) + "\n")


def read_records(path: Path) -> list[dict]:
    """The records of a results file; none when it is missing or unreadable."""
    if not path.exists():
        return []
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError):
        return []
    return list(data.get("records", [])) if isinstance(data, dict) else []


def write_counterexample_files(base: Path, payload: dict, formats: Iterable[str],
                               picture_of: ExportInput | None = None) -> Path:
    """Write ``base.json`` (``payload``) and one picture per format (``svg``, ``tikz``) beside
    it: of ``picture_of``, or else of the JSON itself (a configuration or a trace, read as
    ``verify export`` reads it); format ``html`` is the page of the payload
    (:func:`verifier.report.html.page`).  Returns the path of the JSON file."""
    base.parent.mkdir(parents=True, exist_ok=True)
    text = json.dumps(payload, indent=1, sort_keys=True, default=str) + "\n"
    jpath = base.parent / f"{base.name}.json"
    write_text(jpath, text)
    inp = picture_of if picture_of is not None else load_export_input(text)
    for fmt in formats:
        text = page(payload) if fmt == "html" else export(inp, fmt)
        if fmt == "tikz" and isinstance(payload.get("category"), dict):
            text = f"% category: {payload['category']['label']}\n" + text
        write_text(base.parent / f"{base.name}.{fmt}", text)
    return jpath


def section_key(section: str) -> list[int]:
    """Sections in the paper's order: "2" < "3" < "3.1" < "3.2" < "4"."""
    return [int(x) for x in section.split(".")]


# ---------------------------------------------------------------------------------------
# explanations of verdicts
# ---------------------------------------------------------------------------------------
def describe(R: Configuration) -> str:
    """A short description of R in the paper's terms (for explanations)."""
    auts = automorphisms(R)
    sym = "asymmetric" if not auts else "symmetries: " + "; ".join(a.sentence() for a in auts)
    return f"|V_M| = {len(minmax_nodes(R))}, G_M is {gm_class(R)}, {sym}"


def explain_verdict(v: Verdict, claim: Claim) -> str:
    """One sentence saying what a non-'holds' verdict means for this claim (the explanation of
    a record of ``verify claims --box B``)."""
    lo, hi = v.robots or (None, None)
    rng = f"{lo}-{hi} robots" if lo != hi else f"{lo} robots"
    d = v.detail if isinstance(v.detail, dict) else {}
    if v.verdict == "counterexample":
        R = v.counterexample
        small = "a smallest" if d.get("minimal") else "a"
        hyp = _hyp(claim)
        why = "; ".join(p["text"] for p in claim.failing_parts(R))
        return (f"{small.capitalize()} counterexample has {R.n} robots in a box of side {mer_side(R)}: "
                + (f"it meets the hypothesis ({hyp}) and breaks the conclusion" if hyp else "it breaks the claim")
                + f"; {describe(R)}" + (f"; what fails: {why}" if why else "") + ".")
    if v.verdict == "vacuous":
        return (f"No configuration with {rng} inside a {v.box}x{v.box} box meets the hypothesis "
                f"({_hyp(claim) or claim.reading}), so the claim says nothing there.")
    if v.verdict == "witness":
        R = v.counterexample
        w = d.get("witness")
        small = "a smallest" if d.get("minimal") else "a (not proven smallest)"
        return (f"Existential claim, shown by {small} witness with {R.n} robots in a box of side "
                f"{mer_side(R)}; {describe(R)}" + (f"; witness: {json.dumps(w, default=str)}." if w else "."))
    if v.verdict == "no-witness":
        return f"No configuration with {rng} inside a {v.box}x{v.box} box is a witness."
    reason = d.get("reason") or "; ".join(v.notes) or "the method could not decide"
    return f"Undecided at box {v.box}: {reason}."


def _hyp(claim: Claim) -> str:
    """The hypothesis part of the reading ('' when the claim has none)."""
    return reading_parts(claim.reading)[0]


def explain_record(rec: dict) -> str:
    """One sentence for a verdict that is not 'holds', from a record of ``verify all``."""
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
    if v == "holds":
        return f"Holds at {bound} as read ({rec['reading']})."
    return ""


# ---------------------------------------------------------------------------------------
# verify all: one record per claim, reading and profile (claims.json, REPORT.md)
# ---------------------------------------------------------------------------------------
def write_profile_counterexample(entry, cex, detail, out_dir: Path, profile: str = "full") -> str | None:
    """Write JSON, SVG, TikZ and the HTML page of a counterexample (a Configuration) or a trace (a dict):
    ``counterexamples/<claim>.*`` for the full profile, ``counterexamples/<profile>/<claim>.*``
    for any other."""
    if cex is None:
        return None
    cdir = out_dir / "counterexamples" if profile == "full" else out_dir / "counterexamples" / profile
    base = cdir / slug(entry.id)
    if isinstance(cex, Configuration):
        payload = {"claim": entry.id, "statement": entry.statement, "reading": entry.reading,
                   "robots": [[x, y] for x, y in cex.robots()], "detail": detail}
    else:
        payload = dict(cex)
        payload.setdefault("claim", entry.id)
        for k in ("category", "readings"):  # an algorithm counterexample: flaw of U or of Gathering(), robust or not
            if (detail or {}).get(k):
                payload[k] = detail[k]  # the check just made decides, not what a trace carried
    return repo_path(write_counterexample_files(base, payload, ("svg", "tikz", "html")))


def profile_record(entry, profile: str, fields: dict, cex, cex_file: str | None) -> dict:
    """The record of one claim of ``verify all``: the claim, the profile, the fields of its
    check, the path of its counterexample files and its robots."""
    rec = {"id": entry.id, "profile": profile, "family": entry.family, "section": entry.section,
           "statement": entry.statement, "reading": entry.reading, "counterexample": None, **fields}
    rec["counterexample"] = cex_file
    if isinstance(cex, Configuration):
        rec["counterexample_robots"] = [[x, y] for x, y in cex.robots()]
    return rec


def partial_path(out: Path, profile: str) -> Path:
    """Where an unfinished ``verify all`` keeps the records computed so far."""
    return out / f".partial-{profile}.json"


def write_partial(out: Path, profile: str, records: list[dict]) -> None:
    write_json(partial_path(out, profile), records)


def merge_results(path: Path, profile: str, records: list[dict]) -> dict:
    """Put the records of a run of ``profile`` into the results file: each replaces the record of
    the same claim in place, new claims follow; the claims the run did not check (a run with
    ``--only`` or ``--family``) and the other profile's records are kept."""
    new = {r["id"]: r for r in records}
    merged, placed = [], set()
    for r in read_records(path):
        if r.get("profile") == profile and r.get("id") in new:
            merged.append(new[r["id"]])
            placed.add(r["id"])
        else:
            merged.append(r)
    merged += [r for r in records if r["id"] not in placed]
    order = {"full": 0, "quick": 1}
    families = {"configuration": 0, "algorithm": 1}
    merged.sort(key=lambda r: (order.get(r["profile"], 2), families.get(r.get("family"), 2)))  # stable
    data = {"tool": "minmax-verify", "paper": "Min-Max Gathering on Infinite Grid", "records": merged}
    write_json(path, data)
    return data


PROFILE_SECTION_TITLES = {
    "2": "Section 2: models and definitions",
    "3": "Section 3: technical difficulties (observations)",
    "3.1": "Section 3.1: characterisation of the min-max nodes",
    "3.2": "Section 3.2: impossibility results",
    "4": "Section 4: the algorithm (claims about configurations)",
    "5": "Section 5: correctness of Gathering() (model checker)",
}

DEFAULT_FINDINGS = ROOT / "specs" / "findings.toml"


def load_findings(path: str | os.PathLike = DEFAULT_FINDINGS) -> dict[str, str]:
    """The hand-written explanations of specs/findings.toml (claim id -> text)."""
    try:
        with open(path, "rb") as fh:
            return {k: " ".join(str(v).split()) for k, v in tomllib.load(fh).items()}
    except FileNotFoundError:
        return {}


def _rel(path: str) -> str:
    """A path of results/ as REPORT.md (which lives there) links it."""
    return path[len("results/"):] if path.startswith("results/") else path


def _pairs(robots) -> str:
    return " ".join(f"{x},{y}" for x, y in sorted(tuple(p) for p in robots))


def _bound_text(r: dict) -> str:
    return f"box {r.get('box')}" + (f", n {r['robots'][0]}-{r['robots'][1]}" if r.get("robots") else "")


def failures(rec: dict) -> list[dict]:
    """Every failure a record of ``verify all`` carries, as lines of the summary: the verdict
    at the profile's bound, a committed run at a larger bound, the liveness part checked
    beside the claim.  Each: what, bound, robots, fails, command, trace (or None)."""
    out = []
    algo = rec.get("family") == "algorithm"
    if rec["verdict"] == "counterexample":
        out.append({"what": rec["id"], "bound": f"{_bound_text(rec)} ({rec['method']})",
                    "robots": rec.get("counterexample_robots"), "fails": rec.get("fails") or [],
                    "command": rec.get("command"), "trace": rec.get("counterexample") if algo else None})
    for x in rec.get("extra_runs") or []:
        if x["verdict"] == "counterexample":
            out.append({"what": rec["id"], "bound": f"{_bound_text(x)} ({x.get('method')}, {x.get('source') or 'committed run'}; "
                                                    f"{rec['verdict']} at the profile's {_bound_text(rec)})",
                        "robots": x.get("counterexample_robots"), "fails": x.get("fails") or [],
                        "command": x.get("reproduce") or x["command"], "trace": x.get("file") if algo else None})
    b = rec.get("beside") or {}
    if b.get("verdict") == "counterexample":
        out.append({"what": f"{rec['id']}, its liveness part ({b['property']})",
                    "bound": f"{_bound_text(rec)} ({rec['method']}; the claim itself: {rec['verdict']})",
                    "robots": b.get("counterexample_robots"), "fails": b.get("fails") or [],
                    "command": b.get("command"), "trace": b.get("counterexample")})
    return out


def summary_lines(recs: list[dict]) -> list[str]:
    """'What fails': one line per failing claim (and per failing part), from the first profile
    (full, then quick) in which it fails, with the bound, the smallest counterexample, the
    command that prints it and, for an algorithm claim, the trace file."""
    order = {"full": 0, "quick": 1}
    by_claim: dict[str, list] = {}
    for r in sorted(recs, key=lambda r: order.get(r["profile"], 2)):
        f = failures(r)
        if f and r["id"] not in by_claim:
            by_claim[r["id"]] = [(r["profile"], x) for x in f]
    ids = [r["id"] for r in recs if r["profile"] == min((r["profile"] for r in recs), key=lambda p: order.get(p, 2))]
    ids += [i for i in by_claim if i not in ids]
    lines = []
    for cid in ids:
        for profile, x in by_claim.get(cid, []):
            parts = [f"**{x['what']}** fails at {x['bound']}, profile `{profile}`"]
            if x["robots"]:
                n = len(x["robots"])
                word = "from the initial configuration" if x["trace"] else "smallest counterexample"
                parts.append(f"{word} ({n} robots) `{_pairs(x['robots'])}`")
            if x["fails"]:
                parts.append("; ".join(f"{p['part']}: {p['text']}" for p in x["fails"]))
            if x["command"]:
                parts.append(f"reproduce: `{x['command']}`")
            if x["trace"]:
                parts.append(f"trace: [{_rel(x['trace'])}]({_rel(x['trace'])}) (`verify replay {x['trace']}`)")
            lines.append("- " + "; ".join(parts) + ".")
    return lines


def _verdict_cell(r: dict) -> str:
    v = r["verdict"]
    cell = f"**{v}**" if v not in ("holds", "witness") else v
    for x in r.get("extra_runs") or []:
        src = {"re-run": "re-run", "committed sweep": "committed sweep"}.get(x.get("source"), "committed run")
        if "(async" not in (x.get("method") or "(async"):  # another scheduler: say which
            src += ", " + x["method"]
        cell += f"; {_bound_text(x)} ({src}): " + (f"**{x['verdict']}**" if x["verdict"] != "holds" else "holds")
    b = r.get("beside")
    if b:
        bv = b["verdict"]
        cell += f"; liveness ({b['property']}): " + (f"**{bv}**" if bv not in ("holds",) else bv)
    return cell


def _needs_block(r: dict) -> bool:
    return (r["verdict"] != "holds" or bool(r.get("extra_runs"))
            or (r.get("beside") or {}).get("verdict") not in (None, "holds"))


def _same_as(r: dict, other: dict | None) -> bool:
    """Whether record r says what ``other`` (the same claim in another profile) says."""
    if other is None:
        return False
    keys = ("verdict", "counterexample_robots", "extra_runs")
    return (all(r.get(k) == other.get(k) for k in keys)
            and (r.get("beside") or {}).get("verdict") == (other.get("beside") or {}).get("verdict")
            and (r.get("beside") or {}).get("counterexample_robots") == (other.get("beside") or {}).get("counterexample_robots"))


def _block(r: dict, findings: dict[str, str], report_dir: Path | None = None) -> list[str]:
    lines = [f"**{r['id']}** ({r['verdict']}). {explain_record(r)}"]
    if r.get("fails"):
        lines += ["", "What fails: " + "; ".join(f"{p['part']}: {p['text']}" for p in r["fails"]) + "."]
    for x in r.get("extra_runs") or []:
        what = {"re-run": "re-run by verify all", "committed sweep": "a committed sweep"}.get(x.get("source"),
                                                                                          "a committed run")
        text = f"At {_bound_text(x)} ({what}, `{x['command']}`): **{x['verdict']}**"
        if x["verdict"] == "counterexample" and x.get("file"):
            text += (f", from `{_pairs(x['counterexample_robots'])}`: {x.get('message')}; the trace "
                     f"[{_rel(x['file'])}]({_rel(x['file'])}) replays ({x.get('replay')})")
            if x.get("reproduce"):
                text += f"; this configuration alone: `{x['reproduce']}`"
        elif x["verdict"] == "counterexample":
            text += f", from `{_pairs(x['counterexample_robots'])}`: {x.get('message')} ({x.get('reason')})"
        else:
            text += f" ({x.get('reason')})"
        lines += ["", text + "."]
    b = r.get("beside")
    if b:
        text = f"Liveness part, checked beside the verdict ({b['reading']}): **{b['verdict']}**"
        if b.get("counterexample_robots"):
            text += f", from `{_pairs(b['counterexample_robots'])}`: {b.get('message')}"
            if b.get("counterexample"):
                text += f"; trace [{_rel(b['counterexample'])}]({_rel(b['counterexample'])})"
        lines += ["", text + "."]
    if isinstance(r.get("category"), dict):
        rd = r.get("readings") or {}
        text = f"Category: {r['category']['label']}"
        if rd.get("summary"):
            text += (f" (under {rd.get('combinations')} combinations of {', '.join(rd.get('varied') or []) or 'no option'}: "
                     f"fails under {rd.get('failing_under')}")
            if rd.get("saved_by"):
                text += "; holds under " + "; ".join(" ".join(f"{k}={v}" for k, v in sorted(c.items())) or "any reading"
                                                     for c in rd["saved_by"][:4])
            text += ")"
        lines += ["", text + "."]
    if r["id"] in findings and r["verdict"] not in ("holds", "witness"):
        lines += ["", f"Why: {findings[r['id']]}"]
    if r.get("counterexample_robots"):
        R = Configuration([tuple(p) for p in r["counterexample_robots"]])
        lines += ["", "```", picture(R), "```",
                  f"Robots: `{' '.join(f'{x},{y}' for x, y in R.robots())}` "
                  "(`o` robot, `*` min-max node, `O` robot on a min-max node)."]
        if r.get("command"):
            lines.append(f"Printed by `{r['command']}`.")
    if r.get("counterexample"):
        rel = _rel(Path(r["counterexample"]).with_suffix(".svg").as_posix())
        page = Path(rel).with_suffix(".html").as_posix()
        step = (f"[{page}]({page}) (open it in a browser to step through it), "
                if report_dir is not None and (report_dir / page).exists() else "")
        lines.append(f"Files: {step}[{rel}]({rel}), JSON and TikZ beside it.")
    lines.append("")
    return lines


def write_report(data: dict, path: Path, findings: dict[str, str] | None = None, lead_inputs: tuple | None = None) -> None:
    """REPORT.md: what fails first (:func:`summary_lines`), then each profile's verdict tables
    by section with the explanation of every verdict that is not 'holds'.  Between them, the
    lead of the part on Gathering() (:func:`verifier.report.headline.section4_lead`, from
    ``lead_inputs`` = (readings sweep lines, u-gaps document), by default the committed
    ones).  A profile after
    the first (quick after full) explains only the verdicts that differ from the first's; the
    others point back to it."""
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
    summary = summary_lines(recs)
    lines += ["## What fails", ""]
    if summary:
        lines.append("Every claim that fails, at the largest bound where it was checked, with its smallest "
                     "counterexample: the command after it prints that very counterexample (its bound is the "
                     "counterexample's own number of robots and box side; enumeration walks it in a fixed order). "
                     "An algorithm claim's trace replays with `verify replay`.")
        lines.append("")
        lines += summary
    else:
        lines.append("No claim fails at the bounds checked.")
    lines.append("")
    from .headline import load_lead_inputs, section4_lead

    lines += section4_lead(recs, *(lead_inputs if lead_inputs is not None else load_lead_inputs(ROOT)))
    from .larger_box import larger_box_section  # issue 10: the committed 4x4 and 5x5 nine-robot sweeps

    lines += larger_box_section(path.parent)
    profiles = sorted({r["profile"] for r in recs}, key=lambda p: ({"full": 0, "quick": 1}.get(p, 2), p))
    first = {r["id"]: r for r in recs if profiles and r["profile"] == profiles[0]}
    for profile in profiles:
        prs = [r for r in recs if r["profile"] == profile]
        if not prs:
            continue
        lines.append(f"## Profile `{profile}`")
        lines.append("")
        counts: dict[str, int] = {}
        for r in prs:
            counts[r["verdict"]] = counts.get(r["verdict"], 0) + 1
        lines.append("Totals at the profile's bounds: " + ", ".join(f"{v} {c}" for v, c in sorted(counts.items())))
        more = [r["id"] for r in prs if r["verdict"] != "counterexample" and failures(r)]
        if more:
            lines.append("")
            lines.append(f"Failing beyond these verdicts (a committed run at a larger bound, or the liveness part "
                         f"checked beside the claim): {', '.join(more)}.")
        lines.append("")
        collapsed = []
        sections = sorted({r["section"] for r in prs}, key=section_key)
        for sec in sections:
            lines.append(f"### {PROFILE_SECTION_TITLES.get(sec, 'Section ' + sec)}")
            lines.append("")
            lines.append("| claim | statement | bound | method | verdict | seconds |")
            lines.append("|---|---|---|---|---|---|")
            for r in [r for r in prs if r["section"] == sec]:
                method = r["method"]
                for c in r.get("cross_checks") or []:
                    method += f"; {c['method']} box {c['box']}: {c['verdict']}"
                cells = [r["id"], r["statement"], _bound_text(r), method, _verdict_cell(r), str(r["seconds"])]
                lines.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
            lines.append("")
            for r in [r for r in prs if r["section"] == sec and _needs_block(r)]:
                if profile != profiles[0] and _same_as(r, first.get(r["id"])):
                    collapsed.append(r["id"])
                    continue
                lines += _block(r, findings, path.parent)
        if collapsed:
            lines.append(f"As in profile `{profiles[0]}` (same verdict and counterexample, explained there): "
                         f"{', '.join(collapsed)}.")
            lines.append("")
    if any((path.parent / "checker").glob("algorithm-*.jsonl*")):
        from .reach import reach_section  # issue 13: every committed sweep by (robots, box), the rule coverage

        lines += reach_section(path.parent)
    if any((path.parent / "checker").glob("algorithm-gathering-repaired-*.jsonl*")):
        from .repaired import repaired_section  # issue 17: the committed sweeps of the repaired model

        lines += repaired_section(path.parent)
    write_text(path, "\n".join(lines) + "\n")


def write_profile(results_dir: Path, profile: str, records: list[dict]) -> tuple[Path, Path]:
    """Merge the records of a finished ``verify all`` into ``claims.json``, rewrite
    ``REPORT.md`` and drop the partial file; returns the paths of the two files."""
    claims_json, report = results_dir / "claims.json", results_dir / "REPORT.md"
    data = merge_results(claims_json, profile, records)
    write_report(data, report)
    partial = partial_path(results_dir, profile)
    if partial.exists():
        partial.unlink()
    return claims_json, report


# ---------------------------------------------------------------------------------------
# verify claims --box B: one record per claim and run (claims-by-box.json, claims-by-box.md)
# ---------------------------------------------------------------------------------------
BOX_SECTION_TITLES = {
    "2": "Section 2 (model, views)",
    "3": "Section 3 (min-max nodes: observations)",
    "3.1": "Section 3.1 (characterisation of min-max nodes)",
    "3.2": "Section 3.2 (impossibility)",
    "4": "Section 4 (remarks used by the algorithm)",
}
LEGEND = "o robot, * min-max node, O robot on a min-max node"

# `verify claims --box B` keeps one column per run (method, box, robots) in these files;
# results/claims.json and REPORT.md belong to `verify all` (one record per claim and profile).
RUNS_JSON = "claims-by-box.json"
RUNS_MD = "claims-by-box.md"


def run_label(method: str, box: int, robots) -> str:
    return f"{method} box {box}" + (f" robots {robots[0]}-{robots[1]}" if robots else "")


def write_box_counterexample(v: Verdict, claim: Claim, directory: Path, robots=None) -> str | None:
    """Write the counterexample / witness of v as JSON and SVG; return the JSON path.
    ``robots``: the requested range, when given, is part of the file name."""
    if v.counterexample is None:
        return None
    base = f"{slug(claim.id, keep='.')}-box{v.box}-{v.method}" + (f"-robots{robots[0]}-{robots[1]}" if robots else "")
    R = v.counterexample
    data = {"claim": claim.id, "statement": claim.statement, "box": v.box, "method": v.method,
            "verdict": v.verdict, "robots": [[x, y] for x, y in R.robots()],
            "minmax_nodes": [[x, y] for x, y in minmax_nodes(R)], "detail": v.detail,
            "fails": claim.failing_parts(R) if v.verdict == "counterexample" else None}
    title = f"{claim.id}: {v.verdict} ({R.n} robots, box {v.box}, {v.method})"
    return repo_path(write_counterexample_files(directory / base, data, ("svg",), ExportInput(config=R, title=title)))


def repo_path(path: Path) -> str:
    """``path`` relative to the repository when it lies inside it (as the committed files name
    each other), else as given."""
    try:
        return path.resolve().relative_to(ROOT).as_posix()
    except ValueError:
        return path.as_posix()


def box_record(claim: Claim, v: Verdict, run: str, requested, cx_file: str | None) -> dict:
    d = v.detail if isinstance(v.detail, dict) else {}
    return {
        "claim": claim.id,
        "section": claim.section,
        "statement": claim.statement,
        "reading": claim.reading,
        "box": v.box,
        "method": v.method,
        "run": run,
        "robots_requested": list(requested) if requested else None,
        "robots": list(v.robots) if v.robots else None,
        "verdict": v.verdict,
        "seconds": round(v.seconds, 3),
        "configurations": v.configurations,
        "hypothesis_met": v.hypothesis_met,
        "counterexample": [[x, y] for x, y in v.counterexample.robots()] if v.counterexample else None,
        "fails": claim.failing_parts(v.counterexample) if v.verdict == "counterexample" else None,
        "counterexample_file": cx_file,
        "smallest": {k: d[k] for k in ("n", "mer_side", "minimal") if k in d} or None,
        "witness": d.get("witness"),
        "reason": d.get("reason"),
        "error": None,
        "explanation": explain_verdict(v, claim) if v.verdict != "holds" else None,
        "notes": v.notes,
    }


def merge_box_record(rec: dict, out: Path) -> None:
    """Put one record into OUT/claims-by-box.json (replacing the same claim and run) and rewrite
    claims-by-box.md; the file is re-read under a lock each time, so runs in parallel do not lose
    each other's records."""
    import fcntl
    import hashlib
    import tempfile

    tag = hashlib.sha1(str(out.resolve()).encode()).hexdigest()[:12]
    with open(Path(tempfile.gettempdir()) / f"minmax-claims-{tag}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        records = [r for r in read_records(out / RUNS_JSON)
                   if not (r["run"] == rec["run"] and r["claim"] == rec["claim"])]
        write_box_results(records + [rec], out)


def write_box_results(records: list[dict], out: Path) -> None:
    order = {cid: i for i, cid in enumerate(all_claims())}
    records.sort(key=lambda r: (order.get(r["claim"], 10**6), r["run"]))
    write_json(out / RUNS_JSON, {"records": records})
    write_text(out / RUNS_MD, render_box_markdown(records))


def render_box_markdown(records: list[dict]) -> str:
    claims = all_claims()
    runs = sorted({r["run"] for r in records}, key=lambda s: (s.split()[0] != "enum", s))
    by = {(r["claim"], r["run"]): r for r in records}
    lines = ["# Verdicts of the paper's configuration claims", "",
             "Generated by `verify claims --box B --method M` (one column per run). Each verdict comes from a "
             "check that can fail: enumeration of every configuration of the box up to the grid's symmetries "
             "(`enum`), the z3 encoding (`smt`), or both required to agree (`both`). Counterexamples are the "
             "smallest found (fewest robots, then smallest box) and are re-checked with the Python definitions; "
             "JSON and SVG files under `counterexamples/`. Robot counts start at each claim's `min_robots`.", ""]
    sections: dict[str, list[Claim]] = {}
    for c in claims.values():
        if any((c.id, run) in by for run in runs):
            sections.setdefault(c.section, []).append(c)
    for sec in sorted(sections, key=section_key):
        lines += [f"## {BOX_SECTION_TITLES.get(sec, 'Section ' + sec)}", ""]
        lines.append("| claim | statement | " + " | ".join(runs) + " |")
        lines.append("|---|---|" + "---|" * len(runs))
        for c in sections[sec]:
            cells = []
            for run in runs:
                r = by.get((c.id, run))
                if r is None:
                    cells.append("")
                    continue
                cell = f"{r['verdict']} ({r['seconds']:.1f} s)"
                if r["verdict"] not in ("holds",):
                    cell = f"**{r['verdict']}** ({r['seconds']:.1f} s)"
                cells.append(cell)
            lines.append(f"| {c.id} | {c.statement.replace('|', '/')} | " + " | ".join(cells) + " |")
        lines.append("")
    lines += ["## Every verdict other than 'holds'", ""]
    for cid in claims:
        recs = [r for r in records if r["claim"] == cid and r["verdict"] != "holds"]
        if not recs:
            continue
        c = claims[cid]
        lines += [f"### {cid}", "", f"*{c.statement}*  ", f"Reading: {c.reading}", ""]
        drawn: dict = {}
        recs.sort(key=lambda r: runs.index(r["run"]) if r["run"] in runs else 99)
        for r in recs:
            fig = ""
            text = r.get("explanation") or ""
            if r["counterexample"]:
                R = Configuration([tuple(p) for p in r["counterexample"]])
                key = canonical_form(R)
                if key not in drawn:
                    drawn[key] = len(drawn) + 1
                    fig = f" (figure {cid} #{drawn[key]} below)"
                else:
                    fig = ""
                    text = (f"The same {r['verdict']} as figure #{drawn[key]} (up to the grid's symmetries)"
                            + (", a smallest one." if (r.get("smallest") or {}).get("minimal") else "."))
            err = f" **Checker error:** {r['error']}." if r.get("error") else ""
            lines.append(f"- **{r['run']}: {r['verdict']}**{fig}. {text}{err}")
        lines.append("")
        shown: set = set()
        for r in recs:
            if not r["counterexample"]:
                continue
            R = Configuration([tuple(p) for p in r["counterexample"]])
            key = canonical_form(R)
            if key in shown:
                continue
            shown.add(key)
            lines += ["```", f"{cid} #{drawn[key]} ({r['run']}): robots {' '.join(f'{x},{y}' for x, y in R.robots())}",
                      picture(R), f"({LEGEND})", "```"]
            if r.get("counterexample_file"):
                f = r["counterexample_file"]
                lines.append(f"Files: `{os.path.relpath(f, 'results') if f.startswith('results') else f}` (and `.svg`).")
            lines.append("")
    return "\n".join(lines) + "\n"


def rerender_box(out: Path) -> int:
    """Recompute every record's explanation from its stored counterexample and rewrite
    claims-by-box.json / claims-by-box.md (after a change of the wording; verdicts are not recomputed)."""
    records = read_records(out / RUNS_JSON)
    registry = all_claims()
    for r in records:
        c = registry.get(r["claim"])
        if c is None or r["verdict"] == "holds":
            continue
        R = Configuration([tuple(p) for p in r["counterexample"]]) if r["counterexample"] else None
        detail = {"minimal": (r.get("smallest") or {}).get("minimal"), "witness": r.get("witness"),
                  "reason": r.get("reason")}
        v = Verdict(claim=c.id, box=r["box"], method=r["method"], verdict=r["verdict"], seconds=r["seconds"],
                    counterexample=R, detail=detail, robots=tuple(r["robots"]) if r["robots"] else None,
                    notes=list(r.get("notes") or []))
        r["explanation"] = explain_verdict(v, c)
    write_box_results(records, out)
    return len(records)


def write_trace_files(claim_id: str, trace: dict, directory: Path) -> str:
    """``verify lemma N --export DIR``: the counterexample trace of an algorithm claim as JSON,
    SVG, TikZ and its HTML page; returns the path of the JSON file."""
    return repo_path(write_counterexample_files(directory / slug(claim_id, keep="."), trace, ("svg", "tikz", "html")))
