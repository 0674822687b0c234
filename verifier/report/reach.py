"""The reach of the model checker on Section 4 (issue 13): two sections of ``results/REPORT.md``.

* :func:`sweep_rows` / :func:`reach_section`: "Section 4 by (robots, box)", one row per
  committed sweep file ``results/checker/algorithm-*.jsonl[.gz]`` (``verify algorithm --out``):
  model, robots, box, class filter, scheduler, the configurations in the file and how many of
  them are verified, violated and incomplete (unknown: the state bound was reached without a
  violation; or an error), and whether the file is the whole box (exhaustive), a seeded
  sample of it, or a partial run.  The counts come from the file's lines; robots, box, class,
  scheduler and model from the first line of the file's Markdown table (``--report``, the same
  name ending in ``.md``; its ``Sample:``, ``State bound:`` and ``PARTIAL:`` sentences), else
  from the file name.
* :func:`coverage_lines`: the rule coverage of ``results/checker/coverage.json``
  (``verify coverage``, :mod:`verifier.report.coverage`): every rule with its status, its
  witness (robots, box) and the lemmas of its paragraph; for each rule that never fired, the
  argument or the bound searched.

Both say so, instead of failing, when the files are missing.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

SWEEP_GLOB = "algorithm-*.jsonl*"
HEAD_RE = re.compile(r"^# verify algorithm --robots (\S+) --box (\d+)(?: --class (\S+))? --scheduler (\S+) --model (\S+)")
SAMPLE_RE = re.compile(r"Sample: (\d+) of the (\d+) configurations, drawn with seed (-?\d+)")
BOUND_RE = re.compile(r"State bound: (\d+) per configuration")
PARTIAL_RE = re.compile(r"^PARTIAL: (\d+) of (\d+) configurations", re.M)
TOTAL_RE = re.compile(r"(\d+) initial configurations \(up to symmetry\)")
NAME_RE = re.compile(r"^algorithm-(?P<model>.+?)-n(?P<robots>\d+(?:-\d+)?)-b(?P<box>\d+)(?P<rest>.*)\.jsonl(?:\.gz)?$")
SCHEDULERS = ("async", "ssync", "fsync")
CLASSES = ("I1", "I2", "I3", "I4", "U")


def sweep_files(checker_dir: Path) -> list[Path]:
    """The sweep files directly under ``checker_dir`` (not the engines' or bench's copies)."""
    if not checker_dir.is_dir():
        return []
    return sorted(p for p in checker_dir.glob(SWEEP_GLOB) if NAME_RE.match(p.name) and ".tmp" not in p.name)


def _lines(path: Path):
    from .coverage import read_lines  # a torn last line (an interrupted sweep) is skipped

    return read_lines(str(path))


def _md_of(path: Path) -> Path:
    name = path.name[:-3] if path.name.endswith(".gz") else path.name
    return path.with_name(name[: -len(".jsonl")] + ".md")


def describe_file(path: Path) -> dict:
    """What one sweep file says (see the module docstring)."""
    m = NAME_RE.match(path.name)
    if not m:
        raise ValueError(f"not a sweep file name: {path.name}")
    rest = m["rest"].split("-")
    sample = re.search(r"-sample(\d+)-seed(-?\d+)", m["rest"])
    row = {"file": path.name, "model": m["model"], "robots": m["robots"], "box": int(m["box"]),
           "cls": next((t for t in rest if t in CLASSES), None),
           "scheduler": next((t for t in rest if t in SCHEDULERS), "async"),
           "sample": int(sample[1]) if sample else None, "seed": int(sample[2]) if sample else None,
           "population": None, "max_states": None, "partial": None, "total": None}
    md = _md_of(path)
    if md.exists():
        text = md.read_text(encoding="utf-8")
        h = HEAD_RE.match(text)
        if h:
            row.update(robots=h[1], box=int(h[2]), cls=h[3], scheduler=h[4], model=h[5])
        if s := SAMPLE_RE.search(text):
            row.update(sample=int(s[1]), population=int(s[2]), seed=int(s[3]))
        if b := BOUND_RE.search(text):
            row["max_states"] = int(b[1])
        if p := PARTIAL_RE.search(text):
            row["partial"] = [int(p[1]), int(p[2])]
        if t := TOTAL_RE.search(text):
            row["total"] = int(t[1])
    counts = {"configurations": 0, "verified": 0, "violation": 0, "incomplete": 0}
    ns, rules, props = set(), set(), {}
    for ln in _lines(path):
        counts["configurations"] += 1
        v = ln.get("verdict")
        counts["violation" if v == "violation" else "verified" if v == "verified" else "incomplete"] += 1
        ns.add(len(str(ln.get("config", "")).split()))
        rules.update(ln.get("rules") or {})
        for p in ln.get("violations") or {}:
            props[p] = props.get(p, 0) + 1
    row.update(counts)
    row["robots_seen"] = sorted(ns)
    row["rules"] = sorted(rules)
    row["properties"] = dict(sorted(props.items()))
    return row


def new_rules(rows: list[dict]) -> dict[str, list[str] | None]:
    """For each row (by file): the rules that fire in it and in no file of the same model at a
    smaller box (None for the model's smallest box: nothing to compare with)."""
    out: dict[str, list[str] | None] = {}
    for r in rows:
        smaller = [x for x in rows if x["model"] == r["model"] and x["box"] < r["box"]]
        if not smaller:
            out[r["file"]] = None
            continue
        seen = set().union(*(set(x["rules"]) for x in smaller))
        out[r["file"]] = [x for x in r["rules"] if x not in seen]
    return out


def extent(row: dict) -> str:
    """Exhaustive, a seeded sample, or partial: what part of the box the file covers."""
    if row["sample"] is not None:
        of = f" of {row['population']}" if row.get("population") else ""
        text = f"sample of {row['sample']}{of}, seed {row['seed']}"
        if row["configurations"] < row["sample"]:
            text += f" (PARTIAL: {row['configurations']} done)"
        return text
    total = (row["partial"] or [None, row.get("total")])[1]
    if row["partial"] or (total is not None and row["configurations"] < total):
        return f"PARTIAL: {row['configurations']} of {total}"
    return "exhaustive"


def sweep_rows(checker_dir: Path) -> list[dict]:
    """Every sweep file's row, ordered by model (the paper's first), robots, box, class."""
    rows = [describe_file(p) for p in sweep_files(checker_dir)]

    def key(r):
        lo = int(str(r["robots"]).split("-")[0])
        return (r["model"] != "gathering", r["model"], lo, str(r["robots"]), r["box"], r["cls"] or "", r["scheduler"],
                r["sample"] or 0, r["file"])

    return sorted(rows, key=key)


def _verdict(row: dict) -> str:
    if row["violation"]:
        return "fails"
    if row["incomplete"] or extent(row).startswith("PARTIAL"):
        return "no violation found (incomplete)"
    return "holds" if extent(row) == "exhaustive" else "no violation in the sample"


def reach_section(results_dir: Path | str = "results") -> list[str]:
    """The sections "Section 4 by (robots, box)" and "Rule coverage of Section 4", as lines."""
    checker = Path(results_dir) / "checker"
    rows = sweep_rows(checker)
    out = ["## Section 4 by (robots, box)", ""]
    if not rows:
        return out + ["No sweep file under `results/checker/` (`verify algorithm --out`).", ""] + coverage_lines(checker)
    out += ["Every committed sweep of `verify algorithm` (`results/checker/algorithm-*.jsonl`, one line per initial "
            "configuration; the table of each is the `.md` of the same name). A configuration is *violated* when "
            "some execution breaks a property (gathering, optimality, never-U, multiplicity); *incomplete* when "
            "its exploration reached the state bound without a violation. *fails*: some configuration is "
            "violated; *holds*: every configuration of the box (and class) verified.", "",
            "*violated properties*: configurations violating each property; *new rules*: the rules of the model "
            "that fire in the file and in no file of the same model at a smaller box ('-' at the smallest box).", "",
            "| model | robots | box | class | scheduler | configurations | verified | violated | incomplete | "
            "state bound | extent | verdict | violated properties | new rules | file |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    fresh = new_rules(rows)
    for r in rows:
        props = ", ".join(f"{p} {n}" for p, n in r["properties"].items()) or "-"
        new = fresh[r["file"]]
        new_text = "-" if new is None else (", ".join(f"`{x}`" for x in new) or "none")
        out.append(f"| {r['model']} | {r['robots']} | {r['box']} | {r['cls'] or 'all'} | {r['scheduler']} | "
                   f"{r['configurations']} | {r['verified']} | {r['violation']} | {r['incomplete']} | "
                   f"{r['max_states'] or 200000} | {extent(r)} | {_verdict(r)} | {props} | {new_text} | "
                   f"`checker/{r['file']}` |")
    out.append("")
    return out + coverage_lines(checker)


STATUS = {"fired": "fired in a sweep", "found": "found by the directed search", "unreachable": "unreachable (argument)",
          "not-found": "not found"}


def coverage_lines(checker_dir: Path) -> list[str]:
    """The rule coverage table of ``coverage.json`` (see the module docstring)."""
    path = Path(checker_dir) / "coverage.json"
    out = ["## Rule coverage of Section 4", ""]
    if not path.exists():
        return out + ["No `checker/coverage.json` (`verify coverage --out results/checker/coverage`).", ""]
    cov = json.loads(path.read_text(encoding="utf-8"))
    c = cov["counts"]
    out += [f"`checker/coverage.md`, made by `{cov.get('command') or 'verify coverage'}`: model `{cov['model']}`, "
            f"{len(cov['rules'])} rules: {c['fired']} fired in the sweeps, {c['found']} found by the directed search "
            f"(the rule of an initial configuration's own plan, confirmed by the checker), {c['unreachable']} "
            f"unreachable by an argument (each with a test), {c['not-found']} not found. The witness is the "
            f"smallest initial configuration firing the rule; `verify run WITNESS` shows it in its rule coverage.", "",
            "| rule | status | witness (robots, box) | lemmas |", "|---|---|---|---|"]
    for t in cov["rules"]:
        w = t.get("witness")
        wit = f"`{w['config']}` ({w['robots']}, {w['box']})" if w else "-"
        out.append(f"| `{t['rule']}` | {STATUS.get(t['status'], t['status'])} | {wit} | "
                   f"{', '.join(t.get('lemmas') or []) or '-'} |")
    from .coverage import never_fired_notes

    out += never_fired_notes(cov, "Rules that never fired:")
    out.append("")
    return out
