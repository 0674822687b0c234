"""Re-check a committed sweep after a change of the model that alters only some rules' plans:
only the configurations whose recorded exploration fired one of those rules are re-run
(:func:`verifier.modelcheck.sweep.needs_recheck` gives the argument), the others keep their
line; the new file has the old order.

    python benchmarks/recheck_sweep.py OLD.jsonl[.gz] --out NEW.jsonl[.gz] --model gathering-repaired \\
        --change R11 [--workers 1] [--option NAME=VALUE ...] [--rerun FILE] [--report NEW.md --robots 9 --box 5]
        [--took-note TEXT]

``--change Rk[,Rj...]``: the rules are those the changes list (``models.gathering_repaired.REPAIRS``;
``"all"``: every rule of the model).
``--option``: a model option for the re-run lines (e.g. ``repairs=14`` before that change is the
model's default; the report then names it).
Interrupted, it resumes from ``--rerun`` (default NEW + ``.rerun.jsonl.gz``); NEW and the
report are written only once every line is re-run.  The report keeps the "Sample: ..." sentence
of OLD's report (OLD without ``.jsonl``/``.gz``, plus ``.md``) when OLD is a sample."""

from __future__ import annotations

import argparse
import json
import re
import sys
import time
from pathlib import Path

from verifier.modelcheck.sweep import model_rules, read_done, recheck, render_report, summarise


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old")
    ap.add_argument("--out", required=True)
    ap.add_argument("--model", default="gathering-repaired")
    ap.add_argument("--change", required=True)
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--option", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--rerun")
    ap.add_argument("--report")
    ap.add_argument("--robots", default="9")
    ap.add_argument("--box", type=int, default=5)
    ap.add_argument("--took-note", default="", help="what the report adds about earlier (resumed) runs")
    a = ap.parse_args(argv)
    from models.gathering_repaired import REPAIRS
    from models.registry import ModelError, load_model, parse_options

    try:
        opts = parse_options(a.option)
        load_model(a.model, opts)
    except ModelError as exc:
        print(f"Error: {exc}", file=sys.stderr)
        return 2
    rules: list[str] = []
    for cid in a.change.split(","):
        change = next((r for r in REPAIRS if r["id"] == cid and "rules" in r), None)
        if change is None:
            print(f"Error: change {cid} lists no rules", file=sys.stderr)
            return 2
        # "all": the change can alter the plan of every rule (every exploration is re-run)
        more = model_rules(a.model, {}) if change["rules"] == "all" else change["rules"]
        rules += [r for r in more if r not in rules]
    change = {"rules": rules}
    rerun = a.rerun or a.out + ".rerun.jsonl.gz"
    t0 = time.perf_counter()
    info = recheck(a.old, a.out, change["rules"], model=a.model, options=opts, workers=a.workers, rerun=rerun)
    info["wall_seconds"] = round(time.perf_counter() - t0, 1)
    print(json.dumps(info))
    if info["complete"] and a.report:
        lines = list(read_done(a.out).values())
        summary = summarise(lines, model_rules(a.model, {}))
        summary.update(robots=a.robots, box=a.box, cls=None, scheduler="async", model=a.model, options=opts,
                       configurations=len(lines), wall_seconds=info["wall_seconds"])
        text = render_report(summary)
        head, _, rest = text.partition("\n\n")
        shown = ", ".join("`%s`" % r for r in change["rules"]) if len(change["rules"]) <= 8 else \
            f"the {len(change['rules'])} rules the change(s) list"
        took = f" This run took {info['wall_seconds']} s with {a.workers} worker(s)" + \
            (f"; {a.took_note}" if a.took_note else "") + "."
        note = (f"Incremental re-check after change(s) {a.change} (`python benchmarks/recheck_sweep.py`): of the "
                f"{info['lines']} configurations, the {info['rerun']} whose committed exploration fired one of "
                f"{shown} were re-run with the current model; the others "
                f"keep their line, since their explorations are unchanged.{took} Verdicts changed: "
                f"{info['changed'] or 'none'}.")
        text = head + "\n\n" + note + "\n\n" + rest
        old_md = Path(re.sub(r"\.jsonl(\.gz)?$", "", a.old) + ".md")
        if old_md.exists():
            text = with_sample_sentence(text, old_md.read_text(encoding="utf-8"))
        with open(a.report, "w") as fh:
            fh.write(text)
    return 0


def with_sample_sentence(text: str, old_report: str) -> str:
    """The re-checked report with the committed report's "Sample: ... seed K." sentence put back
    after its options line (the re-check does not know how the sample was drawn)."""
    m = re.search(r"  Sample: [^\n]*?seed \d+\.", old_report)
    if not m or "Sample:" in text:
        return text
    return re.sub(r"(Options: [^\n]*?wall time [\d.]+ s\.)", lambda k: k.group(1) + m.group(0), text, count=1)


if __name__ == "__main__":
    sys.exit(main())
