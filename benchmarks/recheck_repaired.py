"""Re-check every committed sweep of the repaired model after a change, in one command:
``benchmarks/recheck_sweep.py`` on each ``results/checker/algorithm-gathering-repaired-*``
sweep (the small ones first, the full 5x5 box last), then a table of what changed.

    python benchmarks/recheck_repaired.py --change R29[,R30...] --out DIR [--workers 2]
        [--option repairs=29] [--only SUBSTRING ...] [--adopt]

For each sweep NAME it writes DIR/NAME.jsonl[.gz] and DIR/NAME.md (the report) and prints one row: the lines re-run, the lines
whose record changed (the ``seconds`` field ignored), and the verdict changes by class
(``I2 violation -> verified``).  DIR/summary.json keeps the rows; a sweep already in it is not
re-run (interrupt and run the same command again to go on; recheck_sweep.py resumes inside a
sweep too).  ``--adopt`` copies each sweep whose lines changed, with its report, over the
committed one; nothing is copied while a sweep is unfinished.  A verdict that goes from
``verified`` to ``violation`` is a regression: the command then exits 1 (and ``--adopt``
copies nothing), so that a change which breaks a committed verdict cannot be adopted by
accident."""

from __future__ import annotations

import argparse
import json
import re
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import recheck_sweep  # noqa: E402

from verifier.modelcheck.sweep import open_text  # noqa: E402

CHECKER = Path("results/checker")
NAME_RE = re.compile(r"^algorithm-gathering-repaired-n(?P<robots>\d+)-b(?P<box>\d+)-.*?(\.jsonl|\.jsonl\.gz)$")


def committed_sweeps(directory: Path = CHECKER) -> list[Path]:
    """The repaired model's committed sweep files, smallest first (by size on disk)."""
    found = [p for p in directory.glob("algorithm-gathering-repaired-*") if NAME_RE.match(p.name)]
    return sorted(found, key=lambda p: (p.stat().st_size, p.name))


def stem(path: Path) -> str:
    """NAME without ``.jsonl`` / ``.jsonl.gz``."""
    return re.sub(r"\.jsonl(\.gz)?$", "", path.name)


def load_lines(path) -> list[dict]:
    with open_text(str(path)) as fh:
        return [json.loads(r) for r in fh if r.strip()]


def compare(old: list[dict], new: list[dict]) -> dict:
    """Lines whose record differs (``seconds`` ignored) and the verdict changes by class."""
    if [a["config"] for a in old] != [b["config"] for b in new]:
        raise ValueError("the re-checked sweep does not list the same configurations in the same order")
    differ, verdicts = 0, {}
    for a, b in zip(old, new):
        a2 = {k: v for k, v in a.items() if k != "seconds"}
        b2 = {k: v for k, v in b.items() if k != "seconds"}
        if a2 != b2:
            differ += 1
        if a.get("verdict") != b.get("verdict"):
            key = f"{a.get('class')} {a.get('verdict')} -> {b.get('verdict')}"
            verdicts[key] = verdicts.get(key, 0) + 1
    return {"lines": len(old), "differ": differ, "verdicts": dict(sorted(verdicts.items()))}


def regressions(row: dict) -> int:
    """How many verdicts went from verified to violation."""
    return sum(n for k, n in row["verdicts"].items() if k.endswith("verified -> violation"))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--change", required=True, help="Rk[,Rj...]: the changes whose rules are re-run")
    ap.add_argument("--out", required=True, help="directory for the re-checked sweeps")
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--option", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--only", action="append", default=[], help="only sweeps whose name contains this")
    ap.add_argument("--adopt", action="store_true", help="copy the changed sweeps over the committed ones")
    ap.add_argument("--checker", default=str(CHECKER), help="where the committed sweeps are (default results/checker)")
    a = ap.parse_args(argv)
    checker = Path(a.checker)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    summary_path = out / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.exists() else {}
    sweeps = [p for p in committed_sweeps(checker) if not a.only or any(s in p.name for s in a.only)]
    if not sweeps:
        print("Error: no committed repaired sweep matches", file=sys.stderr)
        return 2
    for path in sweeps:
        name = stem(path)
        if name in summary:
            continue
        m = NAME_RE.match(path.name)
        new = out / path.name
        md = out / f"{name}.md"
        args = [str(path), "--out", str(new), "--change", a.change, "--workers", str(a.workers),
                "--report", str(md), "--robots", m["robots"], "--box", m["box"]]
        for opt in a.option:
            args += ["--option", opt]
        print(f"== {name}", flush=True)
        rc = recheck_sweep.main(args)
        if rc != 0:
            return rc
        if not new.exists():
            print(f"Error: {name} did not finish; run the same command again to resume", file=sys.stderr)
            return 1
        row = compare(load_lines(path), load_lines(new))
        summary[name] = row
        summary_path.write_text(json.dumps(summary, indent=1, sort_keys=True) + "\n")
    print(f"{'sweep':60} {'lines':>7} {'differ':>7}  verdict changes")
    for name, row in summary.items():
        print(f"{name:60} {row['lines']:>7} {row['differ']:>7}  {row['verdicts'] or 'none'}")
    bad = sum(regressions(r) for r in summary.values())
    if bad:
        print(f"{bad} verdict(s) went from verified to violation: nothing adopted", file=sys.stderr)
        return 1
    if a.adopt:
        for name, row in summary.items():
            if row["differ"]:
                src = out / f"{name}.jsonl.gz"
                if not src.exists():
                    src = out / f"{name}.jsonl"
                shutil.copy(src, checker / src.name)
                shutil.copy(out / f"{name}.md", checker / f"{name}.md")
                print(f"adopted {src.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
