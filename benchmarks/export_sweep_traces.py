"""Re-make the exported traces of a committed sweep after its lines were re-checked (e.g. by
``recheck_sweep.py``, which writes no traces): the first trace of each (class, property, kind)
in the file's line order, as ``verify algorithm --export`` writes them.

    python benchmarks/export_sweep_traces.py SWEEP.jsonl[.gz] --out DIR --model gathering-repaired
        [--option NAME=VALUE ...] [--max-states N]

Only the violating lines are run again, one after the other in this process, until every
(class, property, kind) of the file has its trace; a line whose new run does not give the
file's verdict and violations is an error (the file is not the model's).  DIR's old ``.json``
and ``.txt`` files are removed first, so DIR holds exactly the new traces."""

from __future__ import annotations

import argparse
import glob
import json
import os
import sys


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep")
    ap.add_argument("--out", required=True)
    ap.add_argument("--model", default="gathering-repaired")
    ap.add_argument("--option", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--max-states", type=int, default=200_000)
    a = ap.parse_args(argv)
    from models.registry import ModelError, load_model, parse_options
    from verifier.modelcheck.sweep import _export_traces, _init_worker, check_configuration, open_text
    from verifier.paper.configuration import parse_config

    try:
        opts = parse_options(a.option)
        load_model(a.model, opts)
    except ModelError as exc:
        print(f"Error: {exc}", file=sys.stderr)
        return 2
    with open_text(a.sweep) as fh:
        lines = [json.loads(raw) for raw in fh if raw.strip()]
    wanted = {(ln["class"], p, k) for ln in lines for p, kinds in ln.get("violations", {}).items() for k in kinds}
    for path in glob.glob(os.path.join(a.out, "*.json")) + glob.glob(os.path.join(a.out, "*.txt")):
        os.remove(path)
    _init_worker(a.model, opts, "async", a.max_states, a.out, traces="first")
    exported: set = set()
    for ln in lines:
        if ln["verdict"] == "verified":
            continue
        keys = {(ln["class"], p, k) for p, kinds in ln["violations"].items() for k in kinds}
        if keys <= exported:
            continue
        new = check_configuration(parse_config(ln["config"]))
        if (new["verdict"], new["violations"]) != (ln["verdict"], ln["violations"]):
            print(f"Error: {ln['config']}: the model gives {new['verdict']} {new['violations']}, "
                  f"the file {ln['verdict']} {ln['violations']}", file=sys.stderr)
            return 1
        _export_traces(a.out, new, new.pop("traces", []), exported, False)
        if wanted <= exported:
            break
    print(f"{len(exported)} traces in {a.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
