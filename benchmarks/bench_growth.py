"""How the model checker's work grows with the box and with the number of robots (issue 10).

    .venv/bin/python benchmarks/bench_growth.py [--points 9x4,10x4,9x5,10x5] [--sample 150] [--seed 1]
        [--max-states 200000] [--out results/checker]

For each point ROBOTSxBOX: a seeded sample of its initial configurations (what ``verify
algorithm --robots ROBOTS --box BOX --sample SAMPLE --seed SEED`` checks), checked by the fast
engine (default options, ASYNC) one after the other in this process, with a fresh model and
cold caches for each point (so the points are comparable with each other, not with a sweep,
whose caches stay warm across thousands of configurations).  Writes OUT/growth.json and
OUT/growth.md: per point the number of initial configurations, states and seconds per
configuration, the explorations stopped at the state bound, the fraction that violate, and the
ratios between neighbouring points (box 4 -> 5 at a fixed number of robots, 9 -> 10 robots at a
fixed box).  The load average at the start and at the end is recorded: the machine is shared.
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
from verifier.modelcheck.engine import Oracle  # noqa: E402
from verifier.modelcheck.select import make_checker  # noqa: E402
from verifier.modelcheck.sweep import initial_configurations, sample_configurations  # noqa: E402


def measure(robots: int, box: int, sample: int, seed: int, max_states: int) -> dict:
    configs = initial_configurations(robots, box)
    chosen = sample_configurations(configs, sample, seed)
    model = load_model("gathering", {})
    oracle = Oracle(model)
    states = incomplete = violating = 0
    t0 = time.perf_counter()
    for R in chosen:
        res = make_checker("fast", model, "async", max_states=max_states, oracle=oracle).run(R)
        states += res.states
        incomplete += not res.complete
        violating += res.verdict == "violation"
    wall = time.perf_counter() - t0
    n = len(chosen)
    return {"robots": robots, "box": box, "configurations": len(configs), "sample": n, "states": states,
            "seconds": round(wall, 3), "states_per_configuration": round(states / n, 1),
            "seconds_per_configuration": round(wall / n, 5), "incomplete": incomplete,
            "violating_fraction": round(violating / n, 3)}


def ratios(points: list[dict]) -> list[dict]:
    """The growth between two points that differ in one coordinate (box or robots)."""
    out = []
    for a in points:
        for b in points:
            step = (b["box"] == a["box"] + 1 and b["robots"] == a["robots"]) or \
                   (b["robots"] == a["robots"] + 1 and b["box"] == a["box"])
            if step:
                out.append({"from": f"{a['robots']}x{a['box']}", "to": f"{b['robots']}x{b['box']}",
                            "configurations": round(b["configurations"] / a["configurations"], 2),
                            "states_per_configuration": round(b["states_per_configuration"] / a["states_per_configuration"], 2),
                            "seconds_per_configuration": round(b["seconds_per_configuration"] / a["seconds_per_configuration"], 2),
                            "whole_sweep": round(b["configurations"] * b["seconds_per_configuration"]
                                                 / (a["configurations"] * a["seconds_per_configuration"]), 1)})
    return out


def render_md(doc: dict) -> str:
    lines = ["# Growth of the model checker's work (box and robots)", "", f"`{doc['command']}`", "",
             f"Fast engine, model `gathering` (defaults), ASYNC, state bound {doc['max_states']}; a seeded sample of "
             f"{doc['sample']} initial configurations per point (seed {doc['seed']}), one process, cold caches per point; "
             f"load average {doc['load_start']} at the start, {doc['load_end']} at the end.", "",
             "| robots | box | initial configurations | states/config | s/config | at the bound | violating |",
             "|---|---|---|---|---|---|---|"]
    for p in doc["points"]:
        lines.append(f"| {p['robots']} | {p['box']} | {p['configurations']} | {p['states_per_configuration']} | "
                     f"{p['seconds_per_configuration']} | {p['incomplete']} | {p['violating_fraction']} |")
    lines += ["", "| from | to | configurations | states/config | s/config | whole sweep (time) |", "|---|---|---|---|---|---|"]
    for r in doc["ratios"]:
        lines.append(f"| {r['from']} | {r['to']} | {r['configurations']}x | {r['states_per_configuration']}x | "
                     f"{r['seconds_per_configuration']}x | {r['whole_sweep']}x |")
    lines.append("")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", default="9x4,10x4,9x5,10x5")
    ap.add_argument("--sample", type=int, default=150)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--max-states", type=int, default=200_000)
    ap.add_argument("--out", default="results/checker")
    a = ap.parse_args()
    try:
        pts = [tuple(int(v) for v in p.split("x")) for p in a.points.split(",")]
    except ValueError:
        sys.exit(f"error: --points takes ROBOTSxBOX pairs separated by commas, not {a.points!r}")
    load_start = [round(x, 2) for x in os.getloadavg()]
    points = [measure(r, b, a.sample, a.seed, a.max_states) for r, b in pts]
    doc = {"command": f"python benchmarks/bench_growth.py --points {a.points} --sample {a.sample} --seed {a.seed} "
                      f"--max-states {a.max_states}",
           "sample": a.sample, "seed": a.seed, "max_states": a.max_states, "load_start": load_start,
           "load_end": [round(x, 2) for x in os.getloadavg()], "points": points, "ratios": ratios(points)}
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "growth.json").write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    (out / "growth.md").write_text(render_md(doc), encoding="utf-8")
    print(render_md(doc))


if __name__ == "__main__":
    main()
