"""``verify all``: every registered claim at the bounds of specs/bounds.toml."""

from __future__ import annotations

import functools
from pathlib import Path

import click

from .output import ProgressBar
from .params import UserError, cluster_option, engine_option, open_executor
from ..report.cluster_runs import run_suite_on
from ..claims.interrupts import Interrupted
from ..report.results import DEFAULT_RESULTS, partial_path, write_profile
from ..report.suite import (
    DEFAULT_BOUNDS,
    SuiteError,
    compare,
    load_bounds,
    load_results,
    run_suite,
    select_entries,
)


@click.command("all")
@click.option("--quick", is_flag=True, help="Use the quick profile (a few minutes).")
@click.option("--profile", default=None, help="Profile of the bounds file (default: full, or quick with --quick).")
@click.option("--check", "check_file", type=click.Path(dir_okay=False), default=None,
              help="Re-run and compare with this committed results file; exit 1 on any difference. Writes nothing.")
@click.option("--bounds", "bounds_file", type=click.Path(dir_okay=False), default=str(DEFAULT_BOUNDS), show_default=True)
@click.option("--results", "results_dir", type=click.Path(file_okay=False), default=str(DEFAULT_RESULTS), show_default=True)
@click.option("--only", multiple=True, help="Run only this claim id (repeatable), e.g. --only 'lemma 16'.")
@click.option("--family", type=click.Choice(["all", "configuration", "algorithm"]), default="all", show_default=True)
@cluster_option()
@click.option("--workers", type=click.IntRange(min=1), default=1, show_default=True,
              help="Worker processes of --cluster local.")
@engine_option
def run_all(quick, profile, check_file, bounds_file, results_dir, only, family, cluster, workers, engine):
    """Run the paper's claims as a regression suite and write results/ (claims.json,
    REPORT.md, counterexamples/)."""
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn

    profile = profile or ("quick" if quick else "full")
    families = ("configuration", "algorithm") if family == "all" else (family,)
    try:
        load_bounds(bounds_file, profile)
        committed = load_results(check_file)["records"] if check_file else None
        entries = select_entries(families, only)
    except SuiteError as exc:
        raise UserError(str(exc)) from None
    if workers > 1 and cluster != "local":
        raise UserError("--workers K is the size of --cluster local here (the claims run one after another without it)")
    out_dir = None if check_file else Path(results_dir)
    executor = open_executor(workers, cluster) if cluster else None
    run = run_suite if executor is None else functools.partial(run_suite_on, executor)
    with ProgressBar(TextColumn("[bold]verify all[/] {task.description}"), BarColumn(), MofNCompleteColumn(),
                     TimeElapsedColumn(), transient=True) as progress:
        task = progress.add_task(profile, total=len(entries))

        def on_record(rec):
            progress.advance(task)
            more = "".join(f"; box {x['box']} ({x.get('source') or 'committed run'}"
                           f"{', ' + x['method'] if '(async' not in (x.get('method') or '(async') else ''}): {x['verdict']}"
                           for x in rec.get("extra_runs") or [])
            if rec.get("beside"):
                more += f"; liveness ({rec['beside']['property']}): {rec['beside']['verdict']}"
            progress.line(f"{rec['id']:<30} {rec['verdict']:<15} {rec['seconds']:>8.2f}s  {rec['method']}{more}")

        try:
            records = run(profile=profile, bounds_path=bounds_file, out_dir=out_dir, only=only or None,
                          families=families, on_record=on_record, engine=engine)
        except SuiteError as exc:
            raise UserError(str(exc)) from None
        except KeyboardInterrupt:
            if out_dir is None:
                raise Interrupted("nothing was written (--check)") from None
            raise Interrupted(f"the claims finished before it are kept in {partial_path(Path(results_dir), profile)}") from None
        finally:
            if executor is not None:
                executor.close()
    if check_file:
        diffs = compare(committed, records, profile)
        if only:
            diffs = [d for d in diffs if d.split(":")[0] in {e.id for e in entries}]
        if diffs:
            click.echo(f"{len(diffs)} verdict(s) differ from {check_file}:")
            for d in diffs:
                click.echo(f"  {d}")
            raise SystemExit(1)
        click.echo(f"all {len(records)} verdicts of profile {profile!r} agree with {check_file}")
        return
    claims_json, report = write_profile(Path(results_dir), profile, records)
    click.echo(f"wrote {claims_json} and {report} ({len(records)} records)")
