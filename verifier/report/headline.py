"""The lead of REPORT.md's part on Gathering() (Section 4 of the paper; issue 11, item 5):
the strongest findings first.

1. The smallest *robust algorithm flaw* of each kind: a configuration without an
   impossibility certificate (so some algorithm might gather it on a min-max node) on which
   Gathering() fails under every combination of the model's options that its explorations
   read (:mod:`verifier.modelcheck.readings`): a dead end, a fair cycle, an optimality
   violation (from the committed readings sweep), a lemma (from the algorithm claims'
   counterexamples, each checked under every reading by ``verify all``).
2. The configurations U misses (``results/u-gaps.json``): certificates outside U, with
   counts by kind.
3. The reading-dependent findings, each naming the readings that save it.

"Smallest": fewest robots, then the smallest side of the minimum enclosing rectangle, then
the robots in lexicographic order.  Inputs are the records of ``claims.json``, the lines of a
``verify algorithm --readings all`` sweep and the u-gaps document; a missing input is said,
not guessed.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from ..modelcheck.readings import ALGORITHM_FLAW, UNGATHERABLE, cube_text

READINGS_SWEEP = "results/checker/readings-n9-b4-async.jsonl"
READINGS_COMMAND = ("verify algorithm --robots 9 --box 4 --readings all --readings-max-states 2000 --workers 2 "
                    "--out results/checker/readings-n9-b4-async.jsonl --report results/checker/readings-n9-b4-async.md")
U_GAPS = "results/u-gaps.json"

#: the kinds of algorithm flaw, as (title, tag in ``robust_properties``)
KINDS = (("dead end", "gathering:dead-end"), ("fair cycle", "gathering:fair-cycle"), ("optimality", "optimality"))


def read_lines(path: str | os.PathLike) -> list[dict] | None:
    """The lines of a sweep's JSONL file (``.gz`` accepted), None when it does not exist."""
    import gzip

    p = Path(path)
    if not p.exists() and Path(str(p) + ".gz").exists():
        p = Path(str(p) + ".gz")
    if not p.exists():
        return None
    opener = gzip.open if p.suffix == ".gz" else open
    with opener(p, "rt", encoding="utf-8") as fh:
        return [json.loads(x) for x in fh if x.strip()]


def size_key(robots) -> tuple:
    """Fewest robots, smallest MER side, then lexicographic."""
    pts = sorted(tuple(p) for p in robots)
    xs, ys = [x for x, _ in pts], [y for _, y in pts]
    side = max(max(xs) - min(xs), max(ys) - min(ys)) + 1 if pts else 0
    return (len(pts), side, pts)


def _pts(config: str) -> list[tuple[int, int]]:
    return [tuple(int(c) for c in p.split(",")) for p in config.split()]


def _saved(cubes: list[dict], limit: int = 4) -> str:
    text = "; ".join(f"`{cube_text(c)}`" for c in cubes[:limit])
    return text + (f" and {len(cubes) - limit} more" if len(cubes) > limit else "")


def robust_flaws(lines: list[dict]) -> dict[str, dict | None]:
    """For each kind of :data:`KINDS`, the smallest line of the sweep that is a robust
    algorithm flaw of that kind (no certificate; the kind violated under every reading)."""
    out: dict = {}
    for title, tag in KINDS:
        cands = [ln for ln in lines if (ln.get("category") or {}).get("certificate") == ALGORITHM_FLAW
                 and (ln.get("readings") or {}).get("summary") == "robust"
                 and tag in ln["readings"].get("robust_properties", [])]
        out[title] = min(cands, key=lambda ln: size_key(_pts(ln["config"])), default=None)
    return out


def robust_lemma(records: list[dict]) -> dict | None:
    """The smallest counterexample of a lemma (an algorithm claim ``lemma N``) that fails
    under every reading and has no certificate."""
    from ..modelcheck.readings import certificate_category
    from ..paper.configuration import Configuration

    cands = []
    for r in records:
        rd = r.get("readings") or {}
        if (r.get("family") == "algorithm" and r["id"].startswith("lemma") and r.get("counterexample_robots")
                and rd.get("summary") == "robust"
                and certificate_category(Configuration([tuple(p) for p in r["counterexample_robots"]])) == ALGORITHM_FLAW):
            cands.append(r)
    return min(cands, key=lambda r: size_key(r["counterexample_robots"]), default=None)


def sweep_extent(lines: list[dict], robots: list[int]) -> str:
    """One line: how much of its box the committed readings sweep covers (a partial sweep says so,
    so that no count below is read as the whole box's)."""
    from ..modelcheck.sweep import initial_configurations

    total = sum(len(initial_configurations(n, 4)) for n in robots)
    if len(lines) >= total:
        return f"The readings sweep (`{READINGS_SWEEP}`) covers all {total} initial configurations of the 4x4 box."
    return (f"The readings sweep (`{READINGS_SWEEP}`) is PARTIAL: {len(lines)} of the {total} initial configurations "
            f"of the 4x4 box (complete it with `{READINGS_COMMAND} --resume`); every count below is of those.")


def section4_lead(records: list[dict], lines: list[dict] | None, gaps: dict | None) -> list[str]:
    """The Markdown lines of the lead (module docstring)."""
    out = ["## Gathering() (Section 4): the strongest findings", ""]
    out += ["### Robust flaws of Gathering()", ""]
    out.append("Configurations with no impossibility certificate (no partitive automorphism, no min-max certificate, no "
               "frozen-axis certificate: `verify analyze`), on which Gathering() fails under *every* combination of the model's options that "
               "its explorations read (`verify run CONFIG --readings all`), so no reading of Section 4 that the model "
               "knows answers them.")
    out.append("")
    if lines is None:
        out.append(f"No readings sweep is committed (`{READINGS_SWEEP}`; made by `{READINGS_COMMAND}`).")
    else:
        n9 = sorted({len(_pts(ln["config"])) for ln in lines})
        out.append(sweep_extent(lines, n9))
        out.append("")
        flaws = robust_flaws(lines)
        for title, _tag in KINDS:
            ln = flaws[title]
            if ln is None:
                out.append(f"- **{title}**: none robust in the sweep ({', '.join(map(str, n9))} robots).")
                continue
            rd = ln["readings"]
            out.append(f"- **{title}**: `{ln['config']}` ({len(_pts(ln['config']))} robots, class {ln['class']}): "
                       f"violates under all {rd['combinations']} combinations of {', '.join(rd['varied'])} "
                       f"({rd['explored']} explored); under each: {', '.join(rd['robust_properties'])}. "
                       f"Reproduce: `verify run \"{ln['config']}\" --readings all`.")
    lem = robust_lemma(records)
    lemmas = [r for r in records if r.get("family") == "algorithm" and r["id"].startswith("lemma")
              and r.get("counterexample_robots")]
    if lem is not None:
        rd = lem["readings"]
        out.append(f"- **lemma**: {lem['id']} fails from `{' '.join(f'{x},{y}' for x, y in lem['counterexample_robots'])}` "
                   f"({len(lem['counterexample_robots'])} robots) under all {rd['combinations']} combinations of "
                   f"{', '.join(rd['varied']) or 'no option'}. Reproduce: `{lem.get('command')}`.")
    elif lemmas and not any(r.get("readings") for r in lemmas):
        out.append("- **lemma**: the lemma counterexamples were not checked under every reading (regenerate with "
                   "`verify all`).")
    else:
        out.append("- **lemma**: no lemma counterexample is robust and without a certificate.")
    out.append("")

    out += ["### The configurations U misses", ""]
    if gaps is None:
        out.append(f"No `{U_GAPS}` (made by `verify u-gaps --box 6 --out results/u-gaps`).")
    else:
        tot: dict[str, int] = {}
        for row in gaps["rows"]:
            for k, c in row["by_kind"].items():
                tot[k] = tot.get(k, 0) + c
        n = sum(row["gaps"] for row in gaps["rows"])
        lo, hi = gaps.get("robots", [None, None])
        out.append(f"{n} configurations up to box {gaps['box']} ({lo}-{hi} robots, once up to symmetry) have an "
                   "impossibility certificate and are not in U (Corollaries 2-4 as stated): no algorithm gathers them "
                   "on a min-max node, yet Theorem 3 quantifies over them (`remark u-complete`; details in "
                   "[u-gaps.md](u-gaps.md)). By kind:")
        out.append("")
        out.append("| kind | label | configurations | smallest example |")
        out.append("|---|---|---|---|")
        for k, c in sorted(tot.items(), key=lambda kv: (-kv[1], kv[0])):
            ex = gaps.get("examples", {}).get(k)
            ex_text = f"`{' '.join(f'{x},{y}' for x, y in ex)}`" if ex else "-"
            out.append(f"| {k} | {gaps.get('labels', {}).get(k, '')} | {c} | {ex_text} |")
        out.append("")
        if lines is not None:
            ug = [ln for ln in lines if (ln.get("category") or {}).get("certificate") == UNGATHERABLE]
            rob = sum((ln.get("readings") or {}).get("summary") == "robust" for ln in ug)
            out.append(f"In the readings sweep, {len(ug)} violating configurations are of this kind (a flaw of U, "
                       f"not of Gathering()); {rob} of them violate under every reading.")
            out.append("")

    out += ["### Reading-dependent findings", ""]
    if lines is not None:
        dep = [ln for ln in lines if (ln.get("readings") or {}).get("summary") == "reading-dependent"]
        viol = [ln for ln in lines if ln.get("verdict") == "violation"]
        groups: dict[str, list] = {}
        for ln in dep:
            groups.setdefault(_saved(ln["readings"]["saved_by"], 3), []).append(ln)
        out.append(f"Of the {len(viol)} configurations of the sweep that violate under the defaults, {len(dep)} gather "
                   "(every property kept) under some other combination of options; grouped by the readings that "
                   "save them (an option left out takes any value), the smallest of each group named:")
        out.append("")
        for text, lns in sorted(groups.items(), key=lambda kv: (-len(kv[1]), kv[0])):
            ln = min(lns, key=lambda x: size_key(_pts(x["config"])))
            out.append(f"- {len(lns)} saved by {text}: e.g. `{ln['config']}` ({ln['class']}, {ln['category']['certificate']}).")
        other = [ln for ln in viol if (ln.get("readings") or {}).get("summary") not in ("robust", "reading-dependent")]
        if other:
            out.append(f"- {len(other)} undecided (an exploration under some reading reached the state bound without a "
                       "violation).")
        out.append("")
        out.append(f"Every configuration with its readings: [checker/readings-n9-b4-async.md](checker/readings-n9-b4-async.md) "
                   f"(`{READINGS_COMMAND}`).")
    said = set()
    for r in lemmas:  # one line per claim and counterexample, whichever profiles found it
        rd = r.get("readings") or {}
        seen = (r["id"], str(r.get("counterexample_robots")))
        if rd.get("summary") == "reading-dependent" and seen not in said:
            said.add(seen)
            out.append(f"- {r['id']}: reading-dependent; on its counterexample the lemma holds under "
                       f"{_saved(rd['saved_by'])}.")
    out.append("")
    return out


def load_lead_inputs(root: Path) -> tuple[list[dict] | None, dict | None]:
    """The committed readings sweep and u-gaps document under ``root`` (None when absent)."""
    lines = read_lines(root / READINGS_SWEEP)
    p = root / U_GAPS
    gaps = json.loads(p.read_text(encoding="utf-8")) if p.exists() else None
    return lines, gaps
