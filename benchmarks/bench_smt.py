"""Seconds per registry entry for the z3 checker at several box sizes (benchmark, not a test).

    .venv/bin/python benchmarks/bench_smt.py --boxes 4 5 7 9 --cap 60 --out results/smt_bench.json

Each (entry, box) is one call of :func:`verifier.claims.smt.check_smt` with ``timeout=cap`` (solver
time; building the encoding is extra and included in the seconds reported).  Results are
written after every entry, and a rerun skips the pairs already in the output file, so the
run can be interrupted (Ctrl-C) without losing work.  The 1-minute load average is recorded
with each row, since the machine is shared.
"""

from __future__ import annotations

import argparse
import json
import os
import time

from verifier.report.catalogue import all_claims
from verifier.claims.smt import check_smt


def _load(path):
    if os.path.exists(path):
        with open(path) as f:
            return json.load(f)
    return {"rows": []}


def _save(path, data):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1, sort_keys=True)
    os.replace(tmp, path)


def write_markdown(data, path):
    rows = data["rows"]
    boxes = sorted({r["box"] for r in rows})
    ids = list(all_claims())
    by = {(r["claim"], r["box"]): r for r in rows}
    lines = ["# z3 checker: seconds per entry", "",
             f"encoding `{data.get('encoding', 'fast')}`, solver cap {data.get('cap')} s per entry "
             "(build time extra, included); load = 1-minute load average at the start of the entry "
             "(2 cores, shared).", "",
             "| claim | " + " | ".join(f"box {b}" for b in boxes) + " |",
             "|---|" + "---|" * len(boxes)]
    for cid in ids:
        cells = []
        for b in boxes:
            r = by.get((cid, b))
            if r is None:
                cells.append("")
                continue
            c = f"{r['verdict']} {r['seconds']:.1f}s"
            if r.get("robots"):
                c += f" ({len(r['robots'])} robots)"
            cells.append(c)
        lines.append(f"| {cid} | " + " | ".join(cells) + " |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--boxes", type=int, nargs="+", default=[4, 5, 7, 9])
    ap.add_argument("--cap", type=float, default=60.0)
    ap.add_argument("--encoding", default="fast")
    ap.add_argument("--claims", nargs="*", default=None)
    ap.add_argument("--out", default="results/smt_bench.json")
    args = ap.parse_args()
    data = _load(args.out)
    data["cap"], data["encoding"] = args.cap, args.encoding
    done = {(r["claim"], r["box"]) for r in data["rows"]}
    ids = args.claims or list(all_claims())
    for box in args.boxes:
        for cid in ids:
            if (cid, box) in done:
                continue
            load = os.getloadavg()[0]
            t = time.monotonic()
            v = check_smt(all_claims()[cid], box, timeout=args.cap, encoding=args.encoding)
            row = {"claim": cid, "box": box, "verdict": v.verdict, "seconds": round(time.monotonic() - t, 2),
                   "load": round(load, 2),
                   "robots": [list(p) for p in v.counterexample.robots()] if v.counterexample else None,
                   "notes": v.notes}
            data["rows"].append(row)
            _save(args.out, data)
            write_markdown(data, os.path.splitext(args.out)[0] + ".md")
            print(f"box {box:2d} {cid:30s} {v.verdict:14s} {row['seconds']:7.2f}s load {load:.1f}", flush=True)


if __name__ == "__main__":
    main()
