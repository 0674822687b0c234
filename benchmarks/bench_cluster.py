"""Sweeps on a Dask cluster (issue 12): scheduling overhead, batch size, the wall-time ratio of
2 workers to 1, and what larger sweeps would cost.

    .venv/bin/python benchmarks/bench_cluster.py \\
        --out results/checker/cluster [--skip-ratio] [--samples 40] [--parts overhead,ratio,costs] \\
        [--repeat 2] [--first "workers 1"]

(``--parts``: what to measure again; the other parts are kept from an existing OUT.json.)

Writes OUT.json and OUT.md:

* ``overhead``: empty tasks (a batch of no configuration) through a 2-process LocalCluster,
  so a task costs only scheduling, transfer and the call: seconds per task;
* ``batches``: a sample of the nine-robot 4x4 sweep (every 10th configuration) on the same
  cluster with batches of 1, 4 and 16 configurations: wall time against the time the checks
  themselves took (the ``seconds`` of the lines), the rest being overhead and idle workers;
* ``ratio``: ``verify algorithm --robots 9 --box 4 --cluster local --workers 2`` and the same
  with ``--workers 1``, one after the other in this run, each in a fresh process (wall time
  of the whole command, cluster start included, and the sweep's own wall time);
* ``costs``: per setting (robots, box), the number of initial configurations up to symmetry
  (Burnside, :func:`verifier.paper.enumeration.burnside_counts`) and the mean states and
  seconds of the checker on ``--samples`` random configurations of that size in this process
  (one worker), hence the estimated states and worker-hours of the whole sweep.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from verifier.modelcheck.cluster import DaskExecutor  # noqa: E402
from verifier.modelcheck.sweep import sweep, worker_init  # noqa: E402

COST_SETTINGS = [(9, 4), (9, 5), (9, 6), (10, 5), (11, 5), (12, 5)]


class FixedBatches(DaskExecutor):
    """A DaskExecutor whose batch size is set by hand."""

    size = 1

    def batch_size(self, items: int) -> int:
        return self.size


def overhead(ex: DaskExecutor, tasks: int = 400) -> dict:
    init = worker_init("gathering", {}, "async", 200_000)
    list(ex.map("verifier.modelcheck.sweep:check_batch", init, [[]] * 8))  # warm the workers
    t0 = time.perf_counter()
    n = sum(1 for _ in ex.map("verifier.modelcheck.sweep:check_batch", init, [[]] * tasks))
    wall = time.perf_counter() - t0
    return {"tasks": n, "wall_seconds": round(wall, 3), "seconds_per_task": round(wall / n, 5),
            "worker_seconds_per_task": round(wall * ex.workers / n, 5)}


def batch_sizes(ex: FixedBatches, sample: int = 10) -> list[dict]:
    rows = []
    for size in (1, 4, 16):
        ex.size = size
        ex.client.restart()  # fresh workers: no cache of an earlier run helps a later one
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "s.jsonl")
            t0 = time.perf_counter()
            sweep(9, 4, out=out, sample=sample, executor=ex)
            wall = time.perf_counter() - t0
            lines = [json.loads(x) for x in open(out)]
        work = sum(ln["seconds"] for ln in lines)
        rows.append({"batch": size, "configurations": len(lines), "wall_seconds": round(wall, 3),
                     "check_seconds": round(work, 3),
                     "overhead_fraction": round(1 - work / (wall * ex.workers), 4)})
    return rows


def ratio(repeat: int = 2, first: str = "workers 2") -> dict:
    """The two commands alternately (2 workers, then 1, ``repeat`` times): wall time of the
    whole command and of the sweep, CPU seconds of the command and all its processes (the
    LocalCluster's workers are its children), and the load average before each."""
    import resource

    runs = {"workers 2": [], "workers 1": []}
    for _ in range(repeat):
        pair = [("workers 2", ["--cluster", "local", "--workers", "2"]),
                ("workers 1", ["--cluster", "local", "--workers", "1"])]
        for label, args in (pair if first == "workers 2" else pair[::-1]):
            with tempfile.TemporaryDirectory() as d:
                cmd = [sys.executable, "-m", "verifier.cli", "algorithm", "--robots", "9", "--box", "4", *args,
                       "--out", os.path.join(d, "r.jsonl"), "--json"]
                load = os.getloadavg()[0]
                cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
                t0 = time.perf_counter()
                proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=True)
                wall = time.perf_counter() - t0
                cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
            s = json.loads(proc.stdout)
            tot = s["table"][-1]
            runs[label].append({"command": "verify " + " ".join(cmd[3:-3]), "command_seconds": round(wall, 3),
                                "sweep_wall_seconds": s["wall_seconds"], "configurations": s["configurations"],
                                "states": tot["states"], "verified": tot["verified"], "violation": tot["violation"],
                                "cpu_seconds": round(cpu1.ru_utime + cpu1.ru_stime - cpu0.ru_utime - cpu0.ru_stime, 1),
                                "load_before": round(load, 2)})
            print(label, runs[label][-1], flush=True)
    one = sum(r["sweep_wall_seconds"] for r in runs["workers 1"])
    two = sum(r["sweep_wall_seconds"] for r in runs["workers 2"])
    one_c = sum(r["command_seconds"] for r in runs["workers 1"])
    two_c = sum(r["command_seconds"] for r in runs["workers 2"])
    return {"runs": runs, "first": first, "ratio_sweep": round(one / two, 3), "ratio_command": round(one_c / two_c, 3)}


def costs(samples: int, seed: int = 12) -> list[dict]:
    from models.registry import load_model
    from verifier.modelcheck.engine import Checker, Oracle
    from verifier.modelcheck.simulate import random_configuration
    from verifier.paper.enumeration import burnside_counts

    model = load_model("gathering", {})
    oracle = Oracle(model)
    rows = []
    for robots, box in COST_SETTINGS:
        rng = random.Random(seed)
        states = seconds = capped = 0
        for _ in range(samples):
            R = random_configuration(rng, robots, box)
            t0 = time.perf_counter()
            res = Checker(model, "async", max_states=200_000, oracle=oracle).run(R)
            seconds += time.perf_counter() - t0
            states += res.states
            capped += not res.complete
        n = burnside_counts(box)[robots]
        rows.append({"robots": robots, "box": box, "configurations": n, "samples": samples,
                     "mean_states": round(states / samples), "mean_seconds": round(seconds / samples, 4),
                     "samples_at_state_cap": capped, "estimated_states": round(n * states / samples),
                     "estimated_worker_hours": round(n * seconds / samples / 3600, 2)})
        print(rows[-1], flush=True)
    return rows


def render(data: dict) -> str:
    o = data["overhead"]
    lines = ["# Sweeps on a Dask cluster: overhead, batch size, two workers against one, costs", "",
             f"Made by `{data['command']}` on {data['date']} (2 cores, shared; load average at the start "
             f"{data['load_start']}).", "",
             "## Scheduling overhead", "",
             f"{o['tasks']} empty tasks through a LocalCluster of 2 worker processes: {o['wall_seconds']} s, "
             f"{o['seconds_per_task'] * 1000:.2f} ms per task ({o['worker_seconds_per_task'] * 1000:.2f} ms of a "
             "worker per task).", "",
             "| batch (configurations per task) | configurations | wall s | check s | overhead and idle |",
             "|---|---|---|---|---|"]
    for r in data["batches"]:
        lines.append(f"| {r['batch']} | {r['configurations']} | {r['wall_seconds']} | {r['check_seconds']} | "
                     f"{r['overhead_fraction'] * 100:.1f}% |")
    if data.get("ratio"):
        r = data["ratio"]
        lines += ["", "## Two workers against one (side by side in this run, alternately)", "",
                  "| command | whole command s | sweep wall s | CPU s (all processes) | load before | configurations "
                  "| states | verified | violation |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for i in range(len(r["runs"]["workers 2"])):
            for k in (r.get("first", "workers 2"), "workers 1" if r.get("first", "workers 2") == "workers 2" else "workers 2"):
                x = r["runs"][k][i]
                lines.append(f"| `{x['command']}` | {x['command_seconds']} | {x['sweep_wall_seconds']} | "
                             f"{x['cpu_seconds']} | {x['load_before']} | {x['configurations']} | {x['states']} | "
                             f"{x['verified']} | {x['violation']} |")
        lines += ["", f"Ratio of wall times (sums over the runs), `--workers 1` / `--workers 2`: {r['ratio_sweep']} "
                      f"for the sweep, {r['ratio_command']} for the whole command (cluster start included)."]
    if data.get("ratio_first_pair"):
        f = data["ratio_first_pair"]
        lines += ["", f"An earlier pair (2 workers first, then 1, no CPU seconds recorded): sweep wall "
                      f"{f['workers 2']['sweep_wall_seconds']} s with 2 workers, {f['workers 1']['sweep_wall_seconds']} s "
                      f"with 1, ratio {f['ratio_sweep']}."]
    lines += ["", "## What larger sweeps would cost", "",
              "Configurations up to symmetry (Burnside); states and seconds per configuration: the mean over "
              "random configurations of that size checked in one process (state cap 200,000).", "",
              "| robots | box | configurations | mean states | mean s | at cap | est. states | est. worker-hours |",
              "|---|---|---|---|---|---|---|---|"]
    for c in data["costs"]:
        lines.append(f"| {c['robots']} | {c['box']} | {c['configurations']} | {c['mean_states']} | {c['mean_seconds']} | "
                     f"{c['samples_at_state_cap']}/{c['samples']} | {c['estimated_states']:.3g} | "
                     f"{c['estimated_worker_hours']} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="results/checker/cluster")
    ap.add_argument("--samples", type=int, default=40)
    ap.add_argument("--skip-ratio", action="store_true")
    ap.add_argument("--repeat", type=int, default=2, help="pairs of ratio runs")
    ap.add_argument("--first", choices=["workers 1", "workers 2"], default="workers 2",
                    help="which command of a pair runs first")
    ap.add_argument("--parts", default="overhead,ratio,costs",
                    help="which parts to (re)measure; the others are kept from an existing OUT.json")
    a = ap.parse_args()
    parts = set(a.parts.split(","))
    old = json.loads(Path(a.out + ".json").read_text()) if Path(a.out + ".json").exists() else {}
    data = {**old, "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
            "load_start": " ".join(f"{x:.2f}" for x in os.getloadavg())}
    data.setdefault("commands", {k: old["command"] for k in ("overhead", "ratio", "costs") if "command" in old})
    cmd = "python benchmarks/bench_cluster.py " + " ".join(sys.argv[1:])
    if "overhead" in parts:
        with FixedBatches("local", workers=2) as ex:
            data["overhead"] = overhead(ex)
            print(data["overhead"], flush=True)
            data["batches"] = batch_sizes(ex)
            print(data["batches"], flush=True)
        data["commands"]["overhead"] = cmd
    if "ratio" in parts and not a.skip_ratio:
        data["ratio"] = ratio(a.repeat, a.first)
        data["commands"]["ratio"] = cmd
    if "costs" in parts:
        data["costs"] = costs(a.samples)
        data["commands"]["costs"] = cmd
    data["command"] = "; ".join(sorted(set(data["commands"].values())))
    data["load_end"] = " ".join(f"{x:.2f}" for x in os.getloadavg())
    Path(a.out + ".json").write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")
    Path(a.out + ".md").write_text(render(data))
    print(render(data))


if __name__ == "__main__":
    main()
