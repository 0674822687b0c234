"""``verify coverage``: every rule of the model, where the sweeps fired it, the directed search
for the others (:func:`verifier.report.coverage.coverage`)."""

from __future__ import annotations

import glob
import json
import os

import click

from ..report.coverage import coverage, write_coverage
from .params import SCRATCH_DIR, UserError, parse_robots

DEFAULT_SWEEPS = "results/checker/algorithm-{model}-n*.jsonl*"  # the model's own sweeps (not gathering-repaired's)


@click.command("coverage")
@click.option("--sweep", "sweeps", multiple=True, metavar="FILE",
              help=f"A sweep file of 'verify algorithm' (repeatable; .gz read) [default: {DEFAULT_SWEEPS}].")
@click.option("--model", "model_name", default="gathering", show_default=True)
@click.option("--no-search", is_flag=True, help="Only the sweeps: no directed search for the rules they miss.")
@click.option("--robots", default="9-12", show_default=True, metavar="N|A-B", help="Robots of the directed search.")
@click.option("--boxes", default="4-8", show_default=True, metavar="A-B", help="Boxes of the directed search.")
@click.option("--samples", type=click.IntRange(0), default=1500, show_default=True,
              help="Random samples per stage and method of the search.")
@click.option("--exhaustive-limit", type=click.IntRange(0), default=3000, show_default=True,
              help="A class with at most this many configurations at a stage is looked at in full.")
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--budget", type=click.FloatRange(min=0), default=1200.0, show_default=True, metavar="S",
              help="Seconds the directed search may take; it then stops and says so.")
@click.option("--out", "out_prefix", default=os.path.join(SCRATCH_DIR, "coverage"), show_default=True,
              metavar="PREFIX", help="Write PREFIX.md and PREFIX.json (results/checker/coverage for the committed one).")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
def coverage_cmd(sweeps, model_name, no_search, robots, boxes, samples, exhaustive_limit, seed, budget, out_prefix,
                 as_json):
    """Which rules of the model the sweeps fire, with the smallest initial configuration
    firing each, the lemmas about its paragraph, and a directed search for the others."""
    pattern = DEFAULT_SWEEPS.format(model=model_name)
    files = list(sweeps) or sorted(glob.glob(pattern))
    if not files:
        raise UserError(f"no sweep file: give --sweep FILE (none matches {pattern})")
    for f in files:
        if not os.path.isfile(f):
            raise UserError(f"no such sweep file: {f}")
    rng_r = parse_robots(robots)
    try:
        rng_b = parse_robots(boxes)
    except UserError:
        raise UserError(f"bad --boxes {boxes!r}: expected A-B") from None
    try:
        from models.registry import load_model

        load_model(model_name, {})
    except Exception as exc:
        raise UserError(f"cannot load model {model_name!r}: {exc}") from None
    command = " ".join(["verify coverage"] + [f"--sweep {f}" for f in sweeps] +
                       (["--no-search"] if no_search else
                        [f"--robots {robots} --boxes {boxes} --samples {samples} --exhaustive-limit {exhaustive_limit} "
                         f"--seed {seed} --budget {budget:g}"]) + [f"--out {out_prefix}"])
    progress = None if as_json else (lambda msg: click.echo(f"found {msg}", err=True))
    cov = coverage(files, model_name, search=not no_search, seed=seed, robots=rng_r, boxes=rng_b, samples=samples,
                   exhaustive_limit=exhaustive_limit, budget_seconds=budget, progress=progress)
    js, md = write_coverage(cov, out_prefix, command)
    if as_json:
        click.echo(json.dumps(cov, sort_keys=True))
        return
    c = cov["counts"]
    click.echo(f"{len(cov['rules'])} rules: {c['fired']} fired in the sweeps, {c['found']} found by the search, "
               f"{c['unreachable']} unreachable (argument), {c['not-found']} not found")
    for t in cov["rules"]:
        if t["status"] == "not-found":
            click.echo(f"  not found: {t['rule']} (searched {t['searched']['bound']}; {t['searched']['stopped']})")
    click.echo(f"wrote {md} and {js}")
