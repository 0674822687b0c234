"""Re-check a committed sweep after a change of the model that alters only some rules' plans:
only the configurations whose recorded exploration fired one of those rules are re-run
(:func:`verifier.modelcheck.sweep.needs_recheck` gives the argument), the others keep their
line; the new file has the old order.

    python benchmarks/recheck_sweep.py OLD.jsonl[.gz] --out NEW.jsonl[.gz] --model gathering-repaired \\
        --change R11 [--workers 1] [--rerun FILE] [--report NEW.md --robots 9 --box 5]

``--change Rk``: the rules are those the change lists (``models.gathering_repaired.REPAIRS``).
Interrupted, it resumes from ``--rerun`` (default NEW + ``.rerun.jsonl.gz``); NEW and the
report are written only once every line is re-run."""

from __future__ import annotations

import argparse
import json
import sys
import time

from verifier.modelcheck.sweep import model_rules, read_done, recheck, render_report, summarise


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old")
    ap.add_argument("--out", required=True)
    ap.add_argument("--model", default="gathering-repaired")
    ap.add_argument("--change", required=True)
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--rerun")
    ap.add_argument("--report")
    ap.add_argument("--robots", default="9")
    ap.add_argument("--box", type=int, default=5)
    a = ap.parse_args(argv)
    from models.gathering_repaired import REPAIRS

    change = next((r for r in REPAIRS if r["id"] == a.change and "rules" in r), None)
    if change is None:
        print(f"Error: change {a.change} lists no rules", file=sys.stderr)
        return 2
    rerun = a.rerun or a.out + ".rerun.jsonl.gz"
    t0 = time.perf_counter()
    info = recheck(a.old, a.out, change["rules"], model=a.model, workers=a.workers, rerun=rerun)
    info["wall_seconds"] = round(time.perf_counter() - t0, 1)
    print(json.dumps(info))
    if info["complete"] and a.report:
        lines = list(read_done(a.out).values())
        summary = summarise(lines, model_rules(a.model, {}))
        summary.update(robots=a.robots, box=a.box, cls=None, scheduler="async", model=a.model, options={},
                       configurations=len(lines), wall_seconds=None)
        text = render_report(summary)
        head, _, rest = text.partition("\n\n")
        note = (f"Incremental re-check after change {a.change} (`python benchmarks/recheck_sweep.py`): of the "
                f"{info['lines']} configurations, the {info['rerun']} whose committed exploration fired one of "
                f"{', '.join('`%s`' % r for r in change['rules'])} were re-run with the current model; the others "
                f"keep their line, since their explorations are unchanged. Verdicts changed: "
                f"{info['changed'] or 'none'}.")
        with open(a.report, "w") as fh:
            fh.write(head + "\n\n" + note + "\n\n" + rest)
    return 0


if __name__ == "__main__":
    sys.exit(main())
