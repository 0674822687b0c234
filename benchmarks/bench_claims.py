"""Seconds per registry entry for enum and smt at several boxes, with a per-query cap.

    .venv/bin/python benchmarks/bench_claims.py [--smt-boxes 4,5,7,9,11] [--enum-boxes 4,5]
        [--cap 60] [--only 'lemma 12' ...] [--out results] [--resume]

Writes OUT/bench_claims.json (one record per entry, method and box: verdict, seconds,
capped) and OUT/bench_claims.md (a table), both after every measurement, so an interrupted
run keeps what it measured; --resume skips the measurements already in the JSON.

* enum: the full bound (every robot count from the entry's min_robots); it is not started
  when it would look at more than 10^9 subsets (recorded as ``not run`` with that number),
  and is stopped at the cap (``unknown``, recorded as capped).
* smt: verifier.claims.smt.check_smt with ``timeout = cap`` (its time budget covers all its
  queries, the shrinking of a counterexample included).

The aim of issue 5 is every entry at box 9 by smt within 60 s on this 2-core machine.
Timings depend on the load of the machine (several processes share its 2 cores): the
records hold the wall-clock seconds and the load average at the start of each.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from verifier.paper import enumeration as en  # noqa: E402
from verifier.claims.dispatch import check, robot_range, smt_available  # noqa: E402
from verifier.report.catalogue import all_claims, get_claim  # noqa: E402

SCAN_LIMIT = 10**9


def measure(claim, box: int, method: str, cap: float) -> dict:
    rec = {"claim": claim.id, "box": box, "method": method, "cap": cap,
           "load": round(os.getloadavg()[0], 2)}
    if method == "enum":
        lo, hi = robot_range(claim, box, None)
        scan = en.total_to_scan(box, lo, hi) if lo <= hi else 0
        if scan > SCAN_LIMIT:
            rec.update(verdict="not run", seconds=None, capped=False,
                       reason=f"would look at {scan:.2e} subsets")
            return rec
    if method == "smt" and not smt_available():
        rec.update(verdict="not run", seconds=None, capped=False, reason="verifier.claims.smt not available")
        return rec
    t0 = time.monotonic()
    try:
        v = check(claim, box, method=method, timeout=cap)
    except Exception as exc:  # a checker bug is a result of the benchmark too
        rec.update(verdict="error", seconds=round(time.monotonic() - t0, 3), capped=False,
                   reason=f"{type(exc).__name__}: {exc}")
        return rec
    rec.update(verdict=v.verdict, seconds=round(v.seconds, 3), capped=v.verdict == "unknown",
               reason=(v.detail.get("reason") if isinstance(v.detail, dict) else v.detail)
               if v.verdict == "unknown" else None)
    return rec


def render(records: list[dict], boxes: list[int], methods: list[str], cap: float) -> str:
    cols = [(m, b) for m in methods for b in boxes]
    by = {(r["claim"], r["method"], r["box"]): r for r in records}
    lines = ["# Benchmark: seconds per claim", "",
             f"Cap {cap:g} s per entry and method (`>cap` = unknown at the cap; `—` = not run, see below; "
             "empty = not measured in the time of this run). "
             "Cells: seconds and verdict (h holds, c counterexample, v vacuous, w witness, n no-witness, "
             "u unknown). Wall-clock seconds on a shared 2-core machine; the JSON holds the load average "
             "at the start of each measurement.", "",
             "| claim | " + " | ".join(f"{m} {b}" for m, b in cols) + " |",
             "|---|" + "---:|" * len(cols)]
    letter = {"holds": "h", "counterexample": "c", "vacuous": "v", "witness": "w", "no-witness": "n",
              "unknown": "u", "error": "ERROR"}
    for cid in all_claims():
        if not any((cid, m, b) in by for m, b in cols):
            continue
        cells = []
        for m, b in cols:
            r = by.get((cid, m, b))
            if r is None:
                cells.append("")
            elif r["verdict"] == "not run":
                cells.append("—")
            elif r["capped"]:
                cells.append(">cap")
            else:
                cells.append(f"{r['seconds']:.2f} {letter.get(r['verdict'], r['verdict'])}")
        lines.append(f"| {cid} | " + " | ".join(cells) + " |")
    lines.append("")
    # summary per column
    lines += ["| column | measured | within cap | max seconds | total seconds |", "|---|---:|---:|---:|---:|"]
    for m, b in cols:
        rs = [r for r in records if r["method"] == m and r["box"] == b and r["verdict"] != "not run"]
        ok = [r for r in rs if not r["capped"] and r["seconds"] is not None]
        if not rs:
            continue
        lines.append(f"| {m} {b} | {len(rs)} | {len(ok)} | "
                     f"{max((r['seconds'] for r in ok), default=0):.2f} | {sum(r['seconds'] or 0 for r in rs):.1f} |")
    notrun = sorted({(r["method"], r["box"], r.get("reason")) for r in records if r["verdict"] == "not run"})
    if notrun:
        lines += ["", "Not run:"] + [f"- {m} box {b}: {why}" for m, b, why in notrun]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smt-boxes", default="4,5,7,9,11", help="boxes for smt ('' for none)")
    ap.add_argument("--enum-boxes", default="4,5,7,9,11", help="boxes for enum ('' for none)")
    ap.add_argument("--cap", type=float, default=60.0)
    ap.add_argument("--only", action="append", default=[])
    ap.add_argument("--out", default="results")
    ap.add_argument("--resume", action="store_true")
    a = ap.parse_args(argv)
    plan = {"enum": [int(b) for b in a.enum_boxes.split(",") if b.strip()],
            "smt": [int(b) for b in a.smt_boxes.split(",") if b.strip()]}
    boxes = sorted(set(plan["enum"]) | set(plan["smt"]) | {4, 5, 7, 9, 11})
    methods = ["enum", "smt"]
    claims = [get_claim(c) for c in a.only] if a.only else list(all_claims().values())
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    jpath = out / "bench_claims.json"
    records = json.loads(jpath.read_text())["records"] if jpath.exists() else []
    done = {(r["claim"], r["method"], r["box"]) for r in records}
    try:
        for b in boxes:
            for m in methods:
                if b not in plan[m]:
                    continue
                for c in claims:
                    if a.resume and (c.id, m, b) in done:
                        continue
                    rec = measure(c, b, m, a.cap)
                    records = [r for r in records if (r["claim"], r["method"], r["box"]) != (c.id, m, b)] + [rec]
                    jpath.write_text(json.dumps({"cap": a.cap, "records": records}, indent=1, sort_keys=True) + "\n")
                    (out / "bench_claims.md").write_text(render(records, boxes, methods, a.cap))
                    s = "—" if rec["seconds"] is None else f"{rec['seconds']:.2f}"
                    print(f"{m:4s} box {b:2d} {c.id:30s} {rec['verdict']:15s} {s}", flush=True)
    except KeyboardInterrupt:
        print("interrupted; measurements so far are in", jpath, file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
