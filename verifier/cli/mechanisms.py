"""``verify failures``: the mechanism of each violating configuration of a sweep file
(:func:`verifier.modelcheck.mechanisms.classify`)."""

from __future__ import annotations

import os

import click

from ..claims.interrupts import Interrupted
from .output import ProgressBar
from .params import SCHEDULER, UserError


@click.command("failures")
@click.argument("sweep", type=click.Path(dir_okay=False))
@click.option("--model", "model_name", default="gathering", show_default=True)
@click.option("--option", "option_pairs", multiple=True, metavar="NAME=VALUE", help="A model option (repeatable).")
@click.option("--scheduler", type=SCHEDULER, default="async", show_default=True)
@click.option("--out", required=True, metavar="FILE", help="One JSON line per violating configuration (resumable).")
@click.option("--report", metavar="FILE", help="Also write the Markdown tables here.")
@click.option("--title", default="Why the configurations fail", show_default=True)
@click.option("--turning-points", "turning_points", type=click.IntRange(min=0), default=0, metavar="N",
              help="Also find where each trace into an ungatherable state loses (verify endgame --trace; each game "
                   "bounded by N states; 0: not).")
def failures_cmd(sweep, model_name, option_pairs, scheduler, out, report, title, turning_points):
    """Re-check every violating configuration of SWEEP and name how it fails: the shape of its
    dead state, whether that state is partitive, the last one-orbit state before it."""
    from models.registry import ModelError, load_model, parse_options

    from ..modelcheck.mechanisms import classify, render_mechanisms, summarise_mechanisms

    if not os.path.isfile(sweep):
        raise UserError(f"no such sweep file: {sweep}")
    try:
        opts = parse_options(option_pairs)
        load_model(model_name, opts)
    except ModelError as exc:
        raise UserError(str(exc)) from None
    with ProgressBar(transient=True) as prog:
        task = prog.add_task("configurations", total=None)
        try:
            recs = classify(sweep, model_name, opts, scheduler, out, progress=lambda i: prog.update(task, completed=i),
                            turning_points=turning_points)
        except ValueError as exc:
            raise UserError(str(exc)) from None
        except KeyboardInterrupt:
            raise Interrupted(f"the records made so far are in {out}; run again to resume") from None
    if report:
        with open(report, "w", encoding="utf-8") as fh:
            fh.write(render_mechanisms(summarise_mechanisms(recs), title))
    mism = sum(1 for r in recs if "mismatch" in r)
    click.echo(f"{len(recs)} violating configurations named in {out}" + (f"; {mism} did not re-check" if mism else ""))
    if mism:
        raise SystemExit(1)
