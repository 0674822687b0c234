"""Seconds to build the endgame game (``verifier.modelcheck.endgame.encode``) of a few fixed
questions (benchmark, not a test): the named states of ``specs/repairs.md`` and the last state of
a committed counterexample trace, each up to a state bound.

    .venv/bin/python benchmarks/bench_endgame.py [--max-states 60000] [--out FILE.json]

One row per question: game states, clauses, seconds, the 1-minute load average (the machine is
shared).  To compare two versions, run this script in two checkouts side by side and report the
ratio of their seconds on equal states and clauses (the encoding is deterministic, so equal
counts mean the same game).  The last such comparison: results/checker/bench-endgame.md.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from verifier.modelcheck import endgame as eg  # noqa: E402
from verifier.paper.configuration import parse_config  # noqa: E402

TRACE = os.path.join(ROOT, "results", "checker", "traces-repaired-n9-b5",
                     "I2-gathering-dead-end-0_0-0_1-0_2-1_0-2_0-2_1-3_4-4_3-4_4.json")


def questions():
    yield "square-c0 (ssync)", eg.named_question("square-c0", "ssync")
    yield "orbit-5x3 (async)", eg.named_question("orbit-5x3", "async")
    with open(TRACE, encoding="utf-8") as fh:
        yield "I2 dead end, last state (async, 3 targets)", eg.trace_questions(json.load(fh))[-1][1]
    yield "square-c0 checked (pairs)", eg.checked_question(parse_config(eg.SQUARE), "pairs")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max-states", type=int, default=60_000)
    ap.add_argument("--out")
    ap.add_argument("--only", action="append", default=[], help="only the questions whose name starts so")
    a = ap.parse_args(argv)
    rows = []
    for name, q in questions():
        if a.only and not any(name.startswith(o) for o in a.only):
            continue
        t0 = time.perf_counter()
        enc = eg.encode(q, a.max_states)
        row = {"question": name, "states": len(enc.states), "clauses": len(enc.clauses), "complete": enc.complete,
               "seconds": round(time.perf_counter() - t0, 2), "load": round(os.getloadavg()[0], 2)}
        rows.append(row)
        print(json.dumps(row), flush=True)
    if a.out:
        with open(a.out, "w", encoding="utf-8") as fh:
            json.dump(rows, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
