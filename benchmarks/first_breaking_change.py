"""For each configuration of a list, the first number of changes k (``--option repairs=k``,
k = 1..N) under which the repaired model violates a property, with the dead state or the
first violation's kind; one JSON line per configuration.

    python benchmarks/first_breaking_change.py CONFIGS.json [--kmax 10] [--out FILE]
        [--model-option NAME=VALUE ...]

CONFIGS.json: a JSON list of configuration strings.  Run with one worker (sequentially)."""

from __future__ import annotations

import argparse
import json
import sys
import time

from verifier.modelcheck import sweep as sw
from verifier.paper.configuration import parse_config


def first_breaking(configs, kmax: int, extra: dict, out) -> None:
    inits = {}
    for cfg in configs:
        t0 = time.perf_counter()
        rec = {"config": cfg, "first_k": None}
        for k in range(1, kmax + 1):
            opts = dict(extra, repairs=k)
            key = json.dumps(opts, sort_keys=True)
            if key not in inits:
                inits[key] = sw.worker_init("gathering-repaired", opts, "async", 200_000)
            sw._ensure_worker(inits[key])
            line = sw.check_configuration(parse_config(cfg))
            if line["verdict"] != "verified":
                rec.update(first_k=k, verdict=line["verdict"], violations=line["violations"],
                           states=line["states"], rules=sorted(line["rules"]))
                break
        rec["seconds"] = round(time.perf_counter() - t0, 2)
        out.write(json.dumps(rec) + "\n")
        out.flush()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("configs")
    ap.add_argument("--kmax", type=int, default=10)
    ap.add_argument("--out")
    ap.add_argument("--model-option", action="append", default=[])
    a = ap.parse_args(argv)
    extra = dict(o.split("=", 1) for o in a.model_option)
    configs = json.load(open(a.configs))
    out = open(a.out, "w") if a.out else sys.stdout
    first_breaking(configs, a.kmax, extra, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
