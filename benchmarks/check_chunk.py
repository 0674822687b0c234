"""Check a consecutive chunk of a sweep file's configurations with the code of another checkout.

    python benchmarks/check_chunk.py ROOT SWEEP.jsonl[.gz] START N MODEL OUT.jsonl [all|first|none]

Runs :func:`verifier.modelcheck.sweep.check_configuration` (a sweep worker's function) of the
checkout at ROOT (its ``verifier`` and ``models`` are imported from there) on the N
configurations of SWEEP from line START (0-based), one after the other in this process (a
worker's caches and memos warm as in a sweep), and writes their lines to OUT without traces;
prints the CPU seconds of the loop.  The last argument is the trace policy of a checkout that
has one (``_init_worker(traces=...)``); leave it out for one that has not.  Used to time the
full sweep's workload on two checkouts side by side (results/checker/bench.md); compare the
lines with ``benchmarks/same_outcomes.py OUT``.
"""

import json
import sys
import time

if len(sys.argv) not in (7, 8):
    sys.exit("usage: check_chunk.py ROOT SWEEP START N MODEL OUT [all|first|none]")
root, sweep, start, n, model, out = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5], sys.argv[6]
sys.path.insert(0, root)
from verifier.modelcheck.sweep import _init_worker, check_configuration, open_text  # noqa: E402
from verifier.paper.configuration import parse_config  # noqa: E402

keys = []
with open_text(sweep) as fh:
    for i, raw in enumerate(fh):
        if i < start:
            continue
        if len(keys) >= n:
            break
        keys.append(json.loads(raw)["config"])
_init_worker(model, {}, "async", 200_000, None, **({"traces": sys.argv[7]} if len(sys.argv) > 7 else {}))
t0 = time.process_time()
with open(out, "w") as fh:
    for k in keys:
        line = check_configuration(parse_config(k))
        line.pop("traces", None)
        fh.write(json.dumps(line, sort_keys=True) + "\n")
print(f"{len(keys)} lines, {time.process_time() - t0:.1f} s CPU", file=sys.stderr)
