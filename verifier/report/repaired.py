"""The repaired Gathering() of issue 17: its domain, what each change fixes, its REPORT section.

* :func:`split_by_certificate`: sweep lines with and without an impossibility certificate
  (:func:`verifier.paper.impossibility.admits_certificate`); the repaired model's domain is the
  configurations without one.
* :func:`repair_steps`: for configurations the paper's model fails on, the number of changes
  of ``specs/repairs.md`` after which each one verifies (the first k with ``repairs=k``).
* :func:`repaired_section`: the section "A repaired algorithm" of ``results/REPORT.md``, from the
  committed sweeps of ``results/checker/`` (``algorithm-gathering-repaired-*.jsonl`` beside the
  paper model's ``algorithm-gathering-*.jsonl``) and ``repairs-steps-n9-b4-async.json``.

Run ``python -m verifier.report.repaired steps`` to recompute the steps file, and
``verify algorithm --sample N --seed S`` for a seeded sample of a box (the same sample for every
model).
"""

from __future__ import annotations

import gzip
import json
import re
from collections import Counter
from pathlib import Path

from models.gathering_repaired import REPAIRS

from ..modelcheck.engine import Checker, Oracle
from ..paper.configuration import parse_config
from ..paper.impossibility import admits_certificate

CHECKER_DIR = Path("results") / "checker"
STEPS_FILE = "repairs-steps-n9-b4-async.json"
# a seeded sample is named before or after the scheduler (both spellings are committed)
SWEEP_RE = re.compile(r"^algorithm-(gathering(?:-repaired)?)-n(\d+)-b(\d+)(-sample\d+-seed\d+)?-async"
                      r"(-sample\d+-seed\d+)?\.jsonl(\.gz)?$")


def read_lines(path: Path) -> list[dict]:
    """The lines of a sweep file (``.jsonl`` or ``.jsonl.gz``)."""
    opener = gzip.open if str(path).endswith(".gz") else open
    with opener(path, "rt", encoding="utf-8") as fh:
        return [json.loads(raw) for raw in fh if raw.strip()]


def split_by_certificate(lines: list[dict]) -> tuple[list[dict], list[dict]]:
    """(without certificate, with certificate): the repaired model's domain and the excluded
    configurations (ungatherable by any algorithm, ``specs/impossibility.md``)."""
    inside, outside = [], []
    for line in lines:
        (outside if admits_certificate(parse_config(line["config"])) else inside).append(line)
    return inside, outside


def repair_steps(configs: list[str], scheduler: str = "async", max_states: int = 200_000) -> dict[str, int | None]:
    """For each configuration, the smallest k in 1..len(REPAIRS) such that the repaired model
    with ``repairs=k`` verifies it (None if even all changes do not).  Incremental: a
    configuration verified at k is not run at k + 1 (the last verdict is the one that counts;
    the full sweeps check the final model on every configuration)."""
    from models.registry import load_model

    first: dict[str, int | None] = {c: None for c in configs}
    todo = list(configs)
    for k in range(1, len(REPAIRS) + 1):
        options = {"repairs": k}
        model = load_model("gathering-repaired", options)
        oracle = Oracle(model)
        left = []
        for c in todo:
            res = Checker(model, scheduler, options=options, oracle=oracle, max_states=max_states).run(parse_config(c))
            if res.verdict == "verified":
                first[c] = k
            else:
                left.append(c)
        todo = left
    return first


def _sweeps(checker_dir: Path) -> dict[tuple, Path]:
    out = {}
    for f in sorted(checker_dir.iterdir()) if checker_dir.is_dir() else []:
        m = SWEEP_RE.match(f.name)
        if m:
            out[(m.group(1), int(m.group(2)), int(m.group(3)), m.group(4) or m.group(5) or "")] = f
    return out


def _count(lines: list[dict]) -> Counter:
    c: Counter = Counter()
    for line in lines:
        c[(line["class"], line["verdict"])] += 1
        c[("all", line["verdict"])] += 1
    return c


def _classes(*counters: Counter) -> list[str]:
    names = sorted({cls for c in counters for cls, _ in c if cls != "all"})
    return names + ["all"]


def sweep_table(paper: list[dict] | None, repaired: list[dict]) -> list[str]:
    """Markdown rows: per class, configurations in the domain, violations of the paper's model
    (if its sweep is given) and of the repaired one, and, configuration by configuration, how many
    the repaired model fixes (the paper's model violates, the repaired one verifies) and breaks (the
    paper's model verifies, the repaired one does not); a configuration the paper's model left
    unknown (its state bound) counts as neither."""
    rc = _count(repaired)
    pc = _count(paper) if paper is not None else None
    change: Counter = Counter()
    if paper is not None:
        before = {ln["config"]: ln["verdict"] for ln in paper}
        for ln in repaired:
            was = before.get(ln["config"])
            # an exploration the paper's model left unknown (state bound) is neither fixed nor broken
            if was == "violation" and ln["verdict"] == "verified":
                what = "fixed"
            elif was == "verified" and ln["verdict"] != "verified":
                what = "broken"
            else:
                continue
            change[(ln["class"], what)] += 1
            change[("all", what)] += 1
    rows = ["| class | configurations | paper: violation | repaired: verified | repaired: violation | repaired: unknown "
            "| fixed | broken |", "|---|---|---|---|---|---|---|---|"]
    for cls in _classes(rc, *( [pc] if pc else [])):
        total = sum(v for (c, _), v in rc.items() if c == cls)
        p = str(pc[(cls, "violation")]) if pc is not None else "not run"
        fixed, broken = (change[(cls, "fixed")], change[(cls, "broken")]) if pc is not None else ("", "")
        rows.append(f"| {cls} | {total} | {p} | {rc[(cls, 'verified')]} | {rc[(cls, 'violation')]} | "
                    f"{rc[(cls, 'unknown')] + rc[(cls, 'error')]} | {fixed} | {broken} |")
    return rows


MAX_LISTED = 30
"""At most this many still-violating configurations are listed per sweep (the smallest first)."""


def _box_total(checker: Path, sweep: Path) -> int | None:
    """The number of initial configurations of the sweep's box, from the first line of its table
    (``N initial configurations``), or None."""
    md = sweep.with_name(sweep.name.split(".jsonl")[0] + ".md")
    if not md.exists() or "-sample" in sweep.name:
        return None
    m = re.search(r"(\d+) initial configurations", md.read_text(encoding="utf-8"))
    return int(m.group(1)) if m else None


def _violations(lines: list[dict]) -> list[str]:
    """The configurations that do not verify, the fewest states first (then by key)."""
    out = []
    for line in sorted(lines, key=lambda ln: (ln.get("states", 0), ln["config"])):
        if line["verdict"] != "verified":
            props = ", ".join(f"{p} ({'/'.join(k)})" for p, k in sorted(line.get("violations", {}).items()))
            out.append(f"`{line['config']}` ({line['class']}, {line['verdict']}: {props or 'no property'})")
    return out


FAILURES_PREFIX = "failures-"
"""``checker/failures-<sweep stem>.jsonl``: the mechanism of each violating configuration of that
sweep (``verify failures``, :mod:`verifier.modelcheck.mechanisms`)."""

MECHANISM_ROWS = 5
"""Rows per shape table of the mechanisms in REPORT.md (the .md beside the file has more)."""


def failures_file(sweep: Path) -> Path:
    """Where the mechanisms of ``sweep``'s violations are committed: ``.jsonl``, or ``.jsonl.gz``
    when only that exists."""
    plain = sweep.with_name(FAILURES_PREFIX + sweep.name.split(".jsonl")[0].removeprefix("algorithm-") + ".jsonl")
    packed = plain.with_name(plain.name + ".gz")
    return packed if packed.exists() and not plain.exists() else plain


def mechanism_lines(sweep: Path, domain: set[str]) -> tuple[list[str], list[dict]]:
    """Why the configurations of ``domain`` that violate in ``sweep`` fail, from the committed
    :func:`failures_file` (no lines if it is missing; a note if it covers fewer configurations
    than the sweep's violations); and the records read."""
    from ..modelcheck.mechanisms import mechanism_tables, summarise_mechanisms
    from ..modelcheck.sweep import open_text

    path = failures_file(sweep)
    if not path.exists():
        return [], []
    with open_text(str(path)) as fh:
        recs = [r for r in map(json.loads, filter(str.strip, fh)) if r["config"] in domain]
    opts = {json.dumps((r.get("model") or {}).get("options") or {}, sort_keys=True) for r in recs}
    options = json.loads(opts.pop()) if len(opts) == 1 else {}
    flags = "".join(f" --option {k}={v}" for k, v in sorted(options.items()))
    earlier = (f" The records were made with{flags}, an earlier state of the model than this sweep's defaults: they "
               "say why that model fails, configuration by configuration." if options else "")
    out = [f"Why they fail (`checker/{path.name}`, made by `verify failures checker/{sweep.name} --model "
           f"gathering-repaired{flags} --out checker/{path.name}`; each configuration re-checked and its shortest "
           "traces read back; shapes up to the grid's symmetries and translations, `*` a multiplicity)." + earlier, "",
           *mechanism_tables(summarise_mechanisms(recs), MECHANISM_ROWS), ""]
    violating = {ln["config"] for ln in read_lines(sweep) if ln["verdict"] == "violation"} & domain
    missing = len(violating - {r["config"] for r in recs})
    if missing and not options:
        out.insert(1, f"(The file covers {len(recs)} of the {len(violating)} violating configurations.)")
    return out, recs


def frozen_lines(lines: list[dict]) -> list[str]:
    """The violating configurations of ``lines`` whose C(0) has a frozen-axis certificate
    (:func:`verifier.paper.frozen.frozen_axis_certificate`): no algorithm gathers them on a
    min-max node within k with multiplicities only where it gathers, so no change of the rules
    makes them pass gathering, optimality and the multiplicity property together."""
    from ..paper.frozen import frozen_axis_certificate_found

    found = []
    for ln in lines:
        if ln["verdict"] == "violation":
            res = frozen_axis_certificate_found(parse_config(ln["config"]))
            if res is not None:
                found.append((ln["config"], res))
    if not found:
        return []
    words = {1: "one robot", 2: "two robots"}
    counts = sorted({len(r.fixed_robots) for _, r in found})
    fixed = " or ".join(words.get(n, f"{n} robots") for n in counts)
    many = len(found) > 1
    has = "of the violating configurations have" if many else "violating configuration has"
    out = [f"{len(found)} {has} a **frozen-axis certificate** "
           "(`verifier/paper/frozen.py`): an involution of C(0) that fixes no min-max node and fixes "
           f"{fixed}. While the adversary moves the other robots in mirror pairs, the fixed "
           f"robot{'s' if counts != [1] else ''} can never step off the axis (or centre) without a multiplicity off the "
           "meeting node or a walk longer than k. So no algorithm gathers "
           f"{'them' if many else 'it'} on a min-max node within k with multiplicities only where it gathers: "
           f"{'they resist' if many else 'it resists'} every change. "
           + ", ".join(f"`{c}`" for c, _ in found[:MAX_LISTED])
           + (f" and {len(found) - MAX_LISTED} more." if len(found) > MAX_LISTED else "."), ""]
    return out


ENDGAME_FILE = "endgame.json"
"""``checker/endgame.json``: whether any algorithm gathers from named states (``verify endgame
--all-named``, :mod:`verifier.modelcheck.endgame`)."""


def endgame_lines(checker: Path, records: list[dict]) -> list[str]:
    """The named states of :data:`ENDGAME_FILE` with each scheduler's answer, and how many of the
    failing configurations of ``records`` (the largest committed set of mechanism records) pass
    through each as their last one-orbit state (matched by shape up to the grid's symmetries and
    translations)."""
    from ..modelcheck.mechanisms import record_orbit_entry, shape

    path = checker / ENDGAME_FILE
    if not path.exists():
        return []
    data = json.loads(path.read_text(encoding="utf-8"))
    through = Counter(e["shape"] for e in map(record_orbit_entry, records) if e)
    names: dict = {}
    for r in data["records"]:
        row = names.setdefault(r["name"], {"shape": shape(parse_config(r["configuration"])), "answers": {},
                                           "demand": bool(r.get("multiplicity_on_target"))})
        row["answers"][r["scheduler"]] = r["answer"]
    scheds = ("ssync", "async", "fsync", "centralized", "pairs")
    out = [f"Can any algorithm gather from these states? (`checker/endgame.md`, made by `{data['command']}`: an exact "
           "game over every algorithm of the paper's robot model, within the robots' travel budgets; `no` under SSYNC "
           "implies `no` under ASYNC, `yes` under ASYNC implies `yes` under SSYNC and below; `pairs`, one or two robots "
           "a round, is below SSYNC, so its `no` is an SSYNC `no`; a state marked *on m* is asked with every "
           "multiplicity on the meeting node demanded too.)", "",
           "| state | shape | failing configurations of the largest mechanism file above passing through it last | " + " | ".join(scheds) + " |",
           "|---|---|---|" + "---|" * len(scheds)]
    for name, row in names.items():
        answers = dict(row["answers"])
        if not answers.get("async"):  # an SSYNC no, or a no of its sub-scheduler pairs, holds under ASYNC
            below = next((sc for sc in ("ssync", "pairs") if answers.get(sc) == "no"), None)
            if below:
                answers["async"] = f"no (from {'SSYNC' if below == 'ssync' else below})"
        cells = [answers.get(sc, "") for sc in scheds]
        shown = f"{name} (*on m*)" if row["demand"] else name
        out.append(f"| {shown} | `{row['shape']}` | {through.get(row['shape'], 0)} | " + " | ".join(cells) + " |")
    # a state decided with the multiplicity demand says nothing of the traces without it
    lost = {row["shape"] for row in names.values() if not row["demand"]
            and any(row["answers"].get(sc) == "no" for sc in ("async", "ssync", "pairs"))}
    n_lost = sum(through.get(sh, 0) for sh in lost)
    if records:
        made = (records[0].get("model") or {}).get("options") or {}
        under = ("the model that file was made with (" + ", ".join(f"{k}={v}" for k, v in sorted(made.items())) + ")"
                 if made else "the repaired model")
        if n_lost:
            out += ["", f"So {n_lost} of those {len(records)} failing configurations pass, under {under}, through "
                    "a state from which no algorithm of the class gathers under ASYNC: a change of the rules applied in "
                    "that state cannot repair them; a repair has to act before it (the order of the finalisation)."]
        else:
            out += ["", f"None of those {len(records)} failing configurations passes, under {under}, through one of "
                    "these states with no move pending (the only one-orbit states the records name); a trace may still "
                    "pass through one while a robot holds a move (`specs/repairs.md`, \"The 5x5 failures under R1-R13, "
                    "by mechanism\")."]
    return out + [""]


def repaired_section(results_dir: Path | str = "results") -> list[str]:
    """The section "A repaired algorithm" of REPORT.md, as lines, from the committed files.
    Says so when a file it needs is missing instead of failing."""
    checker = Path(results_dir) / "checker"
    sweeps = _sweeps(checker)
    lines = ["## A repaired algorithm", ""]
    lines.append("Model `gathering-repaired` (`models/gathering_repaired.py`): the paper's Gathering() with the "
                 "changes of `specs/repairs.md`, in order, each amending one paragraph of Section 4; everything "
                 "else is the paper's model. Domain: initial configurations without an impossibility "
                 "certificate (partitive or min-max, `specs/impossibility.md`); those with one are ungatherable "
                 "by any algorithm and are counted apart.")
    lines.append("")
    for r in REPAIRS:
        if "option" in r:
            how = f"option `{r['option'][0]}={r['option'][1]}`"
        else:
            how = "replaces " + ", ".join(f"`{h[0]}`" for h in [r["hook"], *r.get("also", [])])
        lines.append(f"- **{r['id']}** ({r['paragraph']}): {r['change']} ({how}).")
    lines.append("")
    steps_path = checker / STEPS_FILE
    if steps_path.exists():
        steps = json.loads(steps_path.read_text(encoding="utf-8"))
        first = steps["first"]
        lines.append(f"What each change fixes: the {len(first)} configurations of 9 robots in the 4x4 box on which "
                     f"the paper's model violates a property under {steps['scheduler'].upper()} (none has a "
                     "certificate), by the number of changes after which each one verifies "
                     f"(`{steps['command']}`):")
        lines.append("")
        lines.append("| changes applied | verified from here on (new) | smallest new one (fewest states) | still violating |")
        lines.append("|---|---|---|---|")
        left = len(first)
        for k, r in enumerate(REPAIRS, start=1):
            new = sorted((c for c, v in first.items() if v == k), key=lambda c: (c,))
            left -= len(new)
            smallest = f"`{steps['smallest'][str(k)]}`" if steps.get("smallest", {}).get(str(k)) else ""
            label = "R1" if k == 1 else f"R1-{r['id']}"
            lines.append(f"| {label} | {len(new)} | {smallest} | {left} |")
        lines.append("")
    else:
        lines.append(f"(`checker/{STEPS_FILE}` is not committed: no per-change table.)")
        lines.append("")
    repaired_keys = sorted(k for k in sweeps if k[0] == "gathering-repaired")
    if not repaired_keys:
        lines.append("No sweep of the repaired model is committed under `results/checker/`.")
        lines.append("")
        return lines
    most: list[dict] = []  # the largest set of mechanism records, for the endgame table
    for key in repaired_keys:
        _, n, box, sample = key
        rep_all = read_lines(sweeps[key])
        rep, rep_cert = split_by_certificate(rep_all)
        paper_path = sweeps.get(("gathering", n, box, sample))
        paper = None
        if paper_path:  # the paper's model on the same configurations (all of them when both are complete)
            done = {ln["config"] for ln in rep}
            paper = [ln for ln in read_lines(paper_path) if ln["config"] in done]
        m = re.match(r"-sample(\d+)-seed(\d+)", sample)
        what = f"{n} robots, {box}x{box} box" + (f", a seeded sample of {m.group(1)} (seed {m.group(2)})" if m else "")
        lines.append(f"### {what} (ASYNC)")
        lines.append("")
        total = _box_total(checker, sweeps[key])
        partial = (f" PARTIAL: {len(rep_all)} of {total} configurations (the sweep is resumable with `--resume`); "
                   "the paper's column counts the same configurations." if total and len(rep_all) < total else "")
        lines.append(f"`checker/{sweeps[key].name}`: {len(rep_all)} initial configurations, {len(rep_cert)} with a "
                     f"certificate (excluded), {len(rep)} in the domain." + partial
                     + ("" if paper_path else " The paper's model was not swept here."))
        lines.append("")
        lines += sweep_table(paper, rep)
        lines.append("")
        if paper is not None:
            lines.append("Fixed: the paper's model violates a property and the repaired one verifies; broken: the "
                         "paper's model verifies and the repaired one does not (configuration by configuration).")
            lines.append("")
        bad = _violations(rep)
        why, recs = mechanism_lines(sweeps[key], {ln["config"] for ln in rep})
        lines += why
        lines += frozen_lines(rep)
        if len(recs) > len(most):
            most = recs
        if bad:
            lines.append("Configurations of the domain on which the repaired model still violates a property "
                         "(why they resist: `specs/repairs.md`, \"What resists\"):")
            lines.append("")
            lines += [f"- {b}" for b in bad[:MAX_LISTED]]
            if len(bad) > MAX_LISTED:
                lines.append(f"- and {len(bad) - MAX_LISTED} more (every one in the sweep file)")
        else:
            lines.append("No configuration of the domain violates a property under the repaired model.")
        lines.append("")
    end = endgame_lines(checker, most)
    if end:
        lines.append("### What no algorithm can do")
        lines.append("")
        lines += end
    return lines


def main(argv: list[str] | None = None) -> int:
    """``python -m verifier.report.repaired steps [SWEEP] [OUT]``: reads the paper model's
    sweep (default ``results/checker/algorithm-gathering-n9-b4-async.jsonl``), runs
    :func:`repair_steps` on its violations without a certificate and writes OUT (default
    ``results/checker/repairs-steps-n9-b4-async.json``)."""
    import sys

    args = list(sys.argv[1:] if argv is None else argv)
    if not args or args[0] != "steps":
        print("Error: usage: python -m verifier.report.repaired steps [SWEEP] [OUT]", file=sys.stderr)
        return 2
    sweep = Path(args[1]) if len(args) > 1 else CHECKER_DIR / "algorithm-gathering-n9-b4-async.jsonl"
    out = Path(args[2]) if len(args) > 2 else CHECKER_DIR / STEPS_FILE
    lines, _ = split_by_certificate(read_lines(sweep))
    configs = [line["config"] for line in lines if line["verdict"] != "verified"]
    first = repair_steps(configs)
    states = {line["config"]: line.get("states", 0) for line in lines}
    smallest = {}
    for k in range(1, len(REPAIRS) + 1):
        mine = [c for c in configs if first[c] == k]
        if mine:  # the fewest reachable states under the paper's model, then the text
            smallest[str(k)] = min(mine, key=lambda c: (states[c], c))
    data = {"command": "python -m verifier.report.repaired steps", "sweep": str(sweep), "scheduler": "async",
            "first": first, "smallest": smallest, "changes": [r["id"] for r in REPAIRS]}
    out.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    print(f"wrote {out}: {sum(1 for v in first.values() if v is not None)} of {len(first)} verified with all changes")
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
