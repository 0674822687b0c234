"""``verify u-gaps --box B``: the configurations with an impossibility certificate that U misses,
counted by kind (:func:`verifier.paper.impossibility.u_gaps`)."""

from __future__ import annotations

import json
import sys
from contextlib import contextmanager
from pathlib import Path

import click

from ..paper import enumeration as en
from ..paper.impossibility import u_gaps
from ..report.ugaps import kind_labels, kind_totals, write_u_gaps
from .params import UserError, parse_robots

SCAN_LIMIT = 20_000_000
"""Most unions of symmetry cycles a count may look at (box 6 looks at 5.5 million; box 7 at
1.1 billion, which does not finish)."""


@contextmanager
def _progress(total: int):
    """A progress bar on stderr when it is a terminal; yields the ``tick`` callback."""
    if not sys.stderr.isatty():
        yield None
        return
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    with Progress(TextColumn("[bold]u-gaps[/]"), BarColumn(), MofNCompleteColumn(), TextColumn("unions"),
                  TimeElapsedColumn(), TextColumn("eta"), TimeRemainingColumn(),
                  console=Console(stderr=True), transient=True) as prog:
        task = prog.add_task("count", total=total)
        yield lambda k: prog.advance(task, k)


@click.command("u-gaps")
@click.option("--box", type=int, default=5, show_default=True, help="Side of the box (nodes).")
@click.option("--robots", default=None, metavar="N|A-B", help="Number of robots, or an inclusive range (default all).")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
@click.option("--out", "out_prefix", type=click.Path(dir_okay=False), default=None, metavar="PREFIX",
              help="Also write PREFIX.json and PREFIX.md (e.g. results/u-gaps).")
def u_gaps_cmd(box, robots, as_json, out_prefix):
    """Count the configurations of the box that admit a partitive automorphism or a min-max
    certificate but are not in U (Corollaries 2-4): the counterexamples of 'remark u-complete',
    by kind, MER side and number of robots.  Ctrl-C stops and keeps what was counted."""
    if box < 1:
        raise UserError(f"bad --box {box}: use a side of at least 1")
    scan = en.symmetric_sets_to_scan(box)
    if scan > SCAN_LIMIT:
        raise UserError(f"bad --box {box}: the count would look at {scan:.1e} unions of symmetry cycles "
                        f"(at most {SCAN_LIMIT:.0e}); use --box 6 or less")
    rng = parse_robots(robots)
    if rng is not None and rng[0] > box * box:
        raise UserError(f"bad --robots {robots}: a {box}x{box} box holds at most {box * box} robots")
    command = "verify u-gaps --box " + str(box) + (f" --robots {robots}" if robots else "") + \
        (f" --out {out_prefix}" if out_prefix else "")
    with _progress(scan) as tick:
        result = u_gaps(box, rng, tick)
    if out_prefix:
        try:
            js, md = write_u_gaps(result, out_prefix, command)
        except OSError as exc:
            raise UserError(f"cannot write {out_prefix}.json / .md: {exc.strerror or exc}") from None
    if as_json:
        click.echo(json.dumps({"command": command, "labels": kind_labels(result), **result}, sort_keys=True))
    else:
        lo, hi = result["robots"]
        rows = result["rows"]
        click.echo(f"box {box}x{box}, {lo}-{hi} robots on distinct nodes, each configuration once up to symmetry")
        for key, text in (("configurations", "configurations"), ("symmetric", "symmetric"),
                          ("certified", "with a certificate (partitive or min-max)"), ("in_U", "in U (literal)"),
                          ("gaps", "with a certificate, not in U (counterexamples of 'remark u-complete')")):
            click.echo(f"  {sum(r[key] for r in rows):>9}  {text}")
        totals = kind_totals(result, box)
        for kind, label in kind_labels(result).items():
            ex = " ".join(f"{x},{y}" for x, y in result["examples"][kind])
            click.echo(f"  {label:>4} {totals[kind]:>6}  {kind}  (e.g. {ex})")
        if out_prefix:
            click.echo(f"wrote {js} and {md}")
    if not result["complete"]:
        click.echo(f"Error: interrupted; the counts cover the MER sides {result['sides_done'] or 'none'} "
                   "in full" + (" and were written" if out_prefix else ""), err=True)
        sys.exit(130)
