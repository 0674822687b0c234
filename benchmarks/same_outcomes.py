"""Re-check the configurations of a committed sweep with the current code and compare, line by line.

    python benchmarks/same_outcomes.py SWEEP.jsonl[.gz] [--start N] [--first N] [--engine fast|reference]
                                       [--model NAME] [--max-states N] [--out FILE.jsonl] [--only FIELD,...]
                                       [--traces all|first|none]

Reads the sweep file that ``verify algorithm --out`` wrote (its robots, box and scheduler are
read off the lines: ASYNC, default options; the model is ``--model``, default ``gathering``),
runs the checker in this process (one worker, the sweep's own
:func:`verifier.modelcheck.sweep.check_configuration`) on N consecutive configurations from the
``--start``-th line (0-based; default: every line from the first), and compares every field of every line except
the wall-clock ``seconds``: class, verdict, violated properties and their kinds, states,
transitions, rule counts, category and readings.  Prints the number of lines that agree and
the first differences; exit status 1 when a line differs.  Used to show that a speed-up
changes no verdict, no trace outcome and no counted state.  ``--only verdict,violations``
compares those fields alone (a file written by an older version, whose counts differ).
``--traces`` is the workers' trace policy (:func:`verifier.modelcheck.sweep._init_worker`):
``first`` (the default) is what ``verify algorithm --export DIR`` does, ``none`` what it does
without ``--export``; traces are not compared (a line on file has none).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from verifier.modelcheck.sweep import _init_worker, check_configuration, open_text  # noqa: E402
from verifier.paper.configuration import parse_config  # noqa: E402

IGNORED = ("seconds",)


def comparable(line: dict) -> dict:
    return {k: v for k, v in line.items() if k not in IGNORED}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep")
    ap.add_argument("--first", type=int, default=None, help="this many lines (default: all)")
    ap.add_argument("--start", type=int, default=0, help="skip this many lines first")
    ap.add_argument("--model", default="gathering")
    ap.add_argument("--engine", default="fast")
    ap.add_argument("--max-states", type=int, default=200_000)
    ap.add_argument("--out", default=None, help="write the new lines here (JSONL)")
    ap.add_argument("--only", default=None, help="compare only these comma-separated fields")
    ap.add_argument("--traces", default="first", choices=("all", "first", "none"))
    args = ap.parse_args(argv)
    if args.start < 0 or (args.first is not None and args.first < 0):
        print("same_outcomes: --start and --first must not be negative", file=sys.stderr)
        return 2
    old = []
    with open_text(args.sweep) as fh:
        skip = args.start
        for raw in fh:
            if not raw.strip():
                continue
            if skip:
                skip -= 1
                continue
            old.append(json.loads(raw))
            if args.first is not None and len(old) >= args.first:
                break
    _init_worker(args.model, {}, "async", args.max_states, None, engine=args.engine, traces=args.traces)
    t0 = time.process_time()
    differ = []
    out = open(args.out, "w") if args.out else None
    for line in old:
        new = check_configuration(parse_config(line["config"]))
        new.pop("traces", None)
        if out:
            out.write(json.dumps(new, sort_keys=True) + "\n")
        a, b = comparable(line), comparable(new)
        if args.only:
            a = {k: a.get(k) for k in args.only.split(",")}
            b = {k: b.get(k) for k in args.only.split(",")}
        if a != b:
            keys = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
            differ.append((line["config"], {k: (a.get(k), b.get(k)) for k in keys}))
    cpu = time.process_time() - t0
    print(f"{len(old) - len(differ)} of {len(old)} lines agree ({args.only or 'every field but seconds'}); "
          f"{len(differ)} differ; {cpu:.1f} s CPU, {cpu / max(1, len(old)):.4f} s per configuration")
    for cfg, d in differ[:10]:
        print(f"  {cfg}: {json.dumps(d)[:400]}")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
