"""Run the repaired model with some options on a list of configurations, one worker, and
compare each verdict with a reference sweep file: one JSON line per configuration whose
verdict differs, then a summary line (counts ``old -> new`` per class).

    python benchmarks/candidate_verdicts.py CONFIGS --ref SWEEP.jsonl[.gz] [--option NAME=VALUE ...]
        [--out FILE] [--model gathering-repaired]

CONFIGS: a JSON list of configuration strings (or of objects with a ``config`` field), or a
sweep file (every line's configuration).  Configurations missing from ``--ref`` count as
``None -> verdict``.  Used to evaluate a candidate change before it is adopted."""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter

from verifier.modelcheck import sweep as sw
from verifier.modelcheck.sweep import open_text
from verifier.paper.configuration import parse_config


def load_configs(path: str) -> list[str]:
    if path.endswith(".json"):
        data = json.load(open(path))
        return [d["config"] if isinstance(d, dict) else d for d in data]
    with open_text(path) as fh:
        return [json.loads(raw)["config"] for raw in fh if raw.strip()]


def load_ref(path: str) -> dict:
    with open_text(path) as fh:
        return {ln["config"]: ln for ln in (json.loads(raw) for raw in fh if raw.strip())}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("configs")
    ap.add_argument("--ref", required=True)
    ap.add_argument("--option", action="append", default=[])
    ap.add_argument("--model", default="gathering-repaired")
    ap.add_argument("--out")
    a = ap.parse_args(argv)
    opts = dict(o.split("=", 1) for o in a.option)
    configs = load_configs(a.configs)
    ref = load_ref(a.ref)
    out = open(a.out, "w") if a.out else sys.stdout
    sw._ensure_worker(sw.worker_init(a.model, opts, "async", 200_000))
    changed: Counter = Counter()
    verdicts: Counter = Counter()
    t0 = time.perf_counter()
    for cfg in configs:
        line = sw.check_configuration(parse_config(cfg))
        old = ref.get(cfg, {}).get("verdict")
        verdicts[line["verdict"]] += 1
        if line["verdict"] != old:
            changed[f"{line['class']} {old} -> {line['verdict']}"] += 1
            out.write(json.dumps({"config": cfg, "class": line["class"], "old": old, "new": line["verdict"],
                                  "violations": line["violations"], "states": line["states"]}) + "\n")
            out.flush()
    out.write(json.dumps({"summary": True, "configurations": len(configs), "options": opts,
                          "verdicts": dict(verdicts), "changed": dict(sorted(changed.items())),
                          "seconds": round(time.perf_counter() - t0, 1)}) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
