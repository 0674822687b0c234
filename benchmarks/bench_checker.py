"""Model-checker throughput: both engines on the same seeded sample, in one run (issue 10).

    .venv/bin/python benchmarks/bench_checker.py [--robots 9] [--box 5] [--sample 150] [--seed 1]
        [--model gathering] [--scheduler async] [--max-states 200000] [--out results/checker]

The sample is ``verifier.modelcheck.sweep.sample_configurations(configs, SAMPLE, SEED)`` (what
``verify algorithm --sample SAMPLE --seed SEED`` checks).  Each engine gets a fresh model and
oracle (cold caches for both) and checks the sample one configuration after the other in this
process (one core): the reference first, then the fast engine.  Writes OUT/bench.json and
OUT/bench.md: per engine the states (each engine counts its own: the reference's states carry
travel counters, the fast engine's do not), the seconds, states per second and seconds per
configuration; the ratio of the seconds per configuration (the speed-up on the same work) and
the ratio of the states per second; and whether the engines agree configuration by
configuration (verdict and set of violated properties and kinds; a configuration on which the
reference stops at the state bound is compared on the violations it found, which the fast
engine must also report).  The load average at the start and at the end is recorded: several
processes share this machine's 2 cores.  A section of bench.md headed
"## Side by side with another checkout" (see :data:`KEPT_HEADING`) is kept when bench.md is
rewritten.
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
from verifier.modelcheck.sweep import config_key, initial_configurations, sample_configurations  # noqa: E402


def run_engine(engine: str, configs: list, model_name: str, scheduler: str, max_states: int) -> dict:
    model = load_model(model_name, {})
    oracle = Oracle(model)
    per = []
    t0 = time.perf_counter()
    for R in configs:
        t = time.perf_counter()
        res = make_checker(engine, model, scheduler, max_states=max_states, oracle=oracle).run(R)
        per.append({"config": config_key(R), "verdict": res.verdict, "complete": res.complete, "states": res.states,
                    "seconds": round(time.perf_counter() - t, 4),
                    "violations": sorted({(v.property, v.kind) for v in res.violations})})
    wall = time.perf_counter() - t0
    states = sum(p["states"] for p in per)
    return {
        "engine": engine,
        "configurations": len(per),
        "states": states,
        "seconds": round(wall, 3),
        "states_per_second": round(states / wall, 1) if wall else None,
        "seconds_per_configuration": round(wall / len(per), 5) if per else None,
        "states_per_configuration": round(states / len(per), 1) if per else None,
        "incomplete": sum(not p["complete"] for p in per),
        "per_configuration": per,
    }


KEPT_HEADING = "## Side by side with another checkout"
"""bench.md keeps the section under this heading when it is rewritten: measurements of two
checkouts running the same command, made by hand (no single run can make them)."""


def compare(ref: dict, fast: dict) -> dict:
    same = differ = covered = 0
    diffs = []
    for a, b in zip(ref["per_configuration"], fast["per_configuration"]):
        va, vb = set(map(tuple, a["violations"])), set(map(tuple, b["violations"]))
        if a["complete"]:
            ok = a["verdict"] == b["verdict"] and va == vb
            same += ok
        else:
            ok = va <= vb and (not va or b["verdict"] == "violation")
            covered += ok
        if not ok:
            differ += 1
            diffs.append(a["config"])
    return {"agree": same, "reference_incomplete_covered": covered, "disagree": differ, "disagreements": diffs}


def render_md(doc: dict) -> str:
    r, f = doc["reference"], doc["fast"]
    lines = [
        "# Model-checker benchmark: both engines on one seeded sample",
        "",
        f"`{doc['command']}`",
        "",
        f"{doc['sample']} initial configurations of {doc['robots']} robots in the {doc['box']}x{doc['box']} box "
        f"(of {doc['configurations']}), seed {doc['seed']}, model `{doc['model']}`, {doc['scheduler']}, "
        f"state bound {doc['max_states']}; one process, cold caches for each engine; load average "
        f"{doc['load_start']} at the start, {doc['load_end']} at the end.",
        "",
        "| engine | states | seconds | states/s | s/config | states/config | stopped at the bound |",
        "|---|---|---|---|---|---|---|",
    ]
    for e in (r, f):
        lines.append(f"| {e['engine']} | {e['states']} | {e['seconds']} | {e['states_per_second']} | "
                     f"{e['seconds_per_configuration']} | {e['states_per_configuration']} | {e['incomplete']} |")
    lines += [
        "",
        f"Speed-up on the same configurations (reference s/config / fast s/config): **{doc['speedup']}x**; "
        f"ratio of states per second: {doc['states_per_second_ratio']}x (the engines count different states: "
        "the reference's carry travel counters).",
        "",
        f"Agreement: {doc['agreement']['agree']} configurations with the same verdict and the same violated "
        f"properties and kinds; {doc['agreement']['reference_incomplete_covered']} on which the reference stopped at "
        f"the state bound and the fast engine reports every violation it found; "
        f"{doc['agreement']['disagree']} disagreements.",
        "",
    ]
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--robots", type=int, default=9)
    ap.add_argument("--box", type=int, default=5)
    ap.add_argument("--sample", type=int, default=150)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--model", default="gathering")
    ap.add_argument("--scheduler", default="async")
    ap.add_argument("--max-states", type=int, default=200_000)
    ap.add_argument("--out", default="results/checker")
    a = ap.parse_args()
    load_start = [round(x, 2) for x in os.getloadavg()]
    configs = initial_configurations(a.robots, a.box)
    chosen = sample_configurations(configs, a.sample, a.seed)
    ref = run_engine("reference", chosen, a.model, a.scheduler, a.max_states)
    fast = run_engine("fast", chosen, a.model, a.scheduler, a.max_states)
    doc = {
        "command": f"python benchmarks/bench_checker.py --robots {a.robots} --box {a.box} --sample {a.sample} "
                   f"--seed {a.seed} --model {a.model} --scheduler {a.scheduler} --max-states {a.max_states}",
        "robots": a.robots, "box": a.box, "sample": len(chosen), "seed": a.seed, "configurations": len(configs),
        "model": a.model, "scheduler": a.scheduler, "max_states": a.max_states, "cpus": os.cpu_count(),
        "load_start": load_start, "load_end": [round(x, 2) for x in os.getloadavg()],
        "speedup": round(ref["seconds_per_configuration"] / fast["seconds_per_configuration"], 1),
        "states_per_second_ratio": round(fast["states_per_second"] / ref["states_per_second"], 1),
        "agreement": compare(ref, fast),
        "reference": ref,
        "fast": fast,
    }
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "bench.json").write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    md = out / "bench.md"
    kept = ""
    if md.exists():  # a hand-written side-by-side section (two checkouts, same command) is kept
        text = md.read_text(encoding="utf-8")
        if KEPT_HEADING in text:
            kept = "\n" + text[text.index(KEPT_HEADING):]
    md.write_text(render_md(doc) + kept, encoding="utf-8")
    print(render_md(doc))


if __name__ == "__main__":
    main()
