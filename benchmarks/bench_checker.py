"""Model-checker throughput: a full sweep (robots 9, box 4), then samples at larger sizes.

    .venv/bin/python benchmarks/bench_checker.py [--model gathering] [--workers 2]
        [--scheduler async] [--sample 120] [--skip-full] [--out results/checker]

Writes OUT/bench.json (and prints a summary):

* ``full``: ``verify algorithm --robots 9 --box 4`` in full: configurations, states, wall
  seconds, states per second (sum of per-configuration times), states per configuration.
* ``samples``: for (n, box) in (7, 4), (8, 4), (9, 5), (10, 5): ``--sample`` initial
  configurations spread evenly over the enumeration order, checked one by one; mean states
  and seconds per configuration and the extrapolated time of the whole sweep.  Enumerating
  the configurations is timed separately.

Timings depend on the load of the machine (several processes share its 2 cores); the load
average at the start is recorded.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from models.registry import load_model  # noqa: E402
from verifier.modelcheck.engine import Checker, Oracle  # noqa: E402
from verifier.paper.classes import configuration_class  # noqa: E402
from verifier.modelcheck.sweep import initial_configurations, sweep  # noqa: E402


def sample(model_name: str, scheduler: str, robots: int, box: int, k: int, max_states: int) -> dict:
    t0 = time.perf_counter()
    configs = initial_configurations(robots, box)
    enum_s = time.perf_counter() - t0
    step = max(1, len(configs) // k)
    chosen = configs[::step][:k]
    model = load_model(model_name)
    oracle = Oracle(model)
    states = 0
    secs = 0.0
    verdicts: dict = {}
    classes: dict = {}
    for R in chosen:
        t = time.perf_counter()
        res = Checker(model, scheduler, max_states=max_states, oracle=oracle).run(R)
        secs += time.perf_counter() - t
        states += res.states
        verdicts[res.verdict] = verdicts.get(res.verdict, 0) + 1
        c = configuration_class(R)
        classes[c] = classes.get(c, 0) + 1
    per = secs / len(chosen) if chosen else 0.0
    return {
        "robots": robots,
        "box": box,
        "configurations": len(configs),
        "enumeration_seconds": round(enum_s, 2),
        "sampled": len(chosen),
        "states_per_configuration": round(states / len(chosen), 1) if chosen else None,
        "seconds_per_configuration": round(per, 4),
        "states_per_second": round(states / secs, 1) if secs else None,
        "extrapolated_sweep_hours_one_worker": round(per * len(configs) / 3600, 2),
        "verdicts": verdicts,
        "classes": classes,
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--model", default="gathering")
    ap.add_argument("--scheduler", default="async")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--sample", type=int, default=120)
    ap.add_argument("--max-states", type=int, default=200_000)
    ap.add_argument("--skip-full", action="store_true")
    ap.add_argument("--out", default="results/checker")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "bench.json")
    record: dict = {"model": args.model, "scheduler": args.scheduler, "workers": args.workers,
                    "loadavg_start": os.getloadavg(), "cpus": os.cpu_count()}
    if os.path.exists(path):
        try:
            old = json.load(open(path))
            if args.skip_full and "full" in old:
                record["full"] = old["full"]
        except (OSError, json.JSONDecodeError):
            pass

    def save():
        with open(path, "w", encoding="utf-8") as fh:
            json.dump(record, fh, indent=1, sort_keys=True)
            fh.write("\n")

    if not args.skip_full:
        t0 = time.perf_counter()
        s = sweep(9, 4, args.scheduler, args.model, {}, workers=args.workers,
                  out=os.path.join(args.out, f"bench-{args.model}-n9-b4-{args.scheduler}.jsonl"),
                  max_states=args.max_states)
        wall = time.perf_counter() - t0
        tot = s["table"][-1]
        record["full"] = {
            "robots": 9, "box": 4, "configurations": s["configurations"], "states": tot["states"],
            "wall_seconds": round(wall, 1), "cpu_seconds_in_checker": tot["seconds"],
            "states_per_second": tot["states_per_second"],
            "states_per_configuration": round(tot["states"] / max(1, s["configurations"]), 1),
            "verified": tot["verified"], "violation": tot["violation"], "unknown": tot["unknown"],
            "table": s["table"],
        }
        save()
        print(json.dumps(record["full"], indent=1)[:2000])
    record["samples"] = []
    for robots, box in ((7, 4), (8, 4), (9, 5), (10, 5)):
        r = sample(args.model, args.scheduler, robots, box, args.sample, args.max_states)
        record["samples"].append(r)
        save()
        print(json.dumps(r))
    save()


if __name__ == "__main__":
    main()
