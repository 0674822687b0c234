"""Time and peak memory of ``verify analyze`` on far-apart robots (issue 18, item 4).

    .venv/bin/python benchmarks/bench_analyze.py [--repeat 3]

Each configuration is analysed in a fresh process (``verify analyze CONFIG --json``) and its
wall time and peak resident memory are printed, so that the numbers do not depend on what
ran before.  The same can be measured by hand with

    /usr/bin/time -v .venv/bin/verify analyze "99999999999,0 0,0"

The goal: answers at once and with bounded memory, whatever the coordinates; nothing here
is a pass/fail test (the tests check the answers).
"""

from __future__ import annotations

import argparse
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

CONFIGS = [
    "0,0 3,0 2,1",
    "0,0 10000000,0",
    "99999999999,0 0,0",
    "0,0 10000000,10000000",
    "0,0 99999999999,99999999999 5,-7",
]


def measure(config: str) -> tuple[float, int]:
    """Wall seconds and peak RSS (kB) of one ``verify analyze`` in a child process."""
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", "from verifier.cli import main; main()", "analyze", config, "--json"],
                   cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    dt = time.perf_counter() - t0
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss  # the largest child so far
    return dt, peak


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    print(f"{'configuration':<40} {'best s':>8} {'peak RSS kB (all children so far)':>34}")
    for cfg in CONFIGS:
        runs = [measure(cfg) for _ in range(args.repeat)]
        print(f"{cfg:<40} {min(t for t, _ in runs):8.2f} {max(m for _, m in runs):34d}")


if __name__ == "__main__":
    main()
