"""``verify lemmas``: the algorithm claims (Lemmas 25-41, Theorem 3) at one bound in one
resumable pass (:mod:`verifier.modelcheck.claims_sweep`, files by
:mod:`verifier.report.lemma_sweeps`)."""

from __future__ import annotations

import os
import shlex
import sys
import time

import click

from ..claims.interrupts import Interrupted
from ..report.catalogue import algorithm_claim, algorithm_claims
from ..report.cluster_runs import CLAIM_SOURCE
from .output import ProgressBar
from .params import SCHEDULER, SCRATCH_DIR, CheckerBug, UserError, cluster_option, engine_option, open_executor, parse_robots


def selected_claims(names: tuple) -> list:
    """The claims named (``25``, ``lemma 25``, ``theorem 3``), each with its liveness part;
    all of them when none is named."""
    if names:
        out = []
        for name in names:
            text = name if name.split()[0].lower() in ("lemma", "theorem") else f"lemma {name}"
            try:
                out.append(algorithm_claim(text))
            except KeyError:
                raise UserError(f"unknown algorithm claim {name!r} (Lemmas 25-41, theorem 3)") from None
    else:
        out = list(algorithm_claims().values())
    with_parts = []
    for c in out:
        with_parts.append(c)
        beside = c.liveness_claim()
        if beside is not None:
            with_parts.append(beside)
    return with_parts


@click.command("lemmas")
@click.option("--robots", required=True, metavar="N|A-B", help="Number of robots, or an inclusive range.")
@click.option("--box", type=click.IntRange(1), required=True)
@click.option("--claim", "names", multiple=True, metavar="N",
              help="Only this claim (repeatable: '25', 'lemma 25', 'theorem 3') [default: Lemmas 25-41 and Theorem 3].")
@click.option("--scheduler", type=SCHEDULER, default="async", show_default=True)
@click.option("--model", "model_name", default="gathering", show_default=True)
@click.option("--workers", type=click.IntRange(1), default=1, show_default=True)
@cluster_option()
@click.option("--max-states", default=200_000, show_default=True, type=click.IntRange(1))
@click.option("--retry-states", default=1_000_000, show_default=True, type=click.IntRange(0),
              help="A configuration past --max-states that refutes nothing is explored again, claim by claim, "
                   "with at most this many states (0: never).")
@click.option("--out", default=None, help=f"The pass's lines (JSON; .gz gzipped) [default: ./{SCRATCH_DIR}/lemmas-nN-bB-SCHEDULER.jsonl].")
@click.option("--summary", "summary_path", default=None, help="The JSON summary [default: --out with .json].")
@click.option("--report", default=None, help="Also write the Markdown table here.")
@click.option("--export", "export_dir", default=None, help="Write each counterexample's trace here (JSON, SVG, TikZ, HTML).")
@click.option("--resume", is_flag=True, help="Keep the lines already in --out and check only the others.")
@click.option("--summarise-only", is_flag=True,
              help="Check nothing: summarise the lines already in --out (a partial file gives a partial summary).")
@click.option("--compare-sweep", type=click.Path(dir_okay=False, exists=True), default=None,
              help="A 'verify algorithm' results file of the same bound: the claims made of its properties must agree.")
@engine_option
def lemmas_cmd(robots, box, names, scheduler, model_name, workers, cluster, max_states, retry_states, out,
               summary_path, report, export_dir, resume, summarise_only, compare_sweep, engine):
    """Check every algorithm claim on the initial configurations of ROBOTS robots in a BOX x BOX
    box, each configuration explored once for all the claims it concerns."""
    from models.registry import ModelError, load_model

    from ..modelcheck.claims_sweep import claims_sweep
    from ..modelcheck.cluster import ClusterError
    from ..modelcheck.sweep import robots_text
    from ..report.lemma_sweeps import write_lemma_sweep

    claims = selected_claims(names)
    lo, hi = parse_robots(robots)
    if lo > box * box:
        raise UserError(f"{lo} robots do not fit on distinct nodes of a {box} x {box} box")
    n = lo if lo == min(hi, box * box) else (lo, min(hi, box * box))
    try:
        load_model(model_name, {})
    except (ModelError, KeyError, ValueError) as exc:
        raise UserError(f"cannot load model {model_name!r}: {exc}") from None
    out = out or os.path.join(SCRATCH_DIR, f"lemmas-n{robots_text(n)}-b{box}-{scheduler}.jsonl")
    stem = out[:-3] if out.endswith(".gz") else out
    summary_path = summary_path or (stem[:-6] if stem.endswith(".jsonl") else stem) + ".json"
    # the command that reproduces the pass: --resume and --summarise-only change nothing in it
    command = "verify lemmas " + " ".join(shlex.quote(a) for a in sys.argv[2:] if a not in ("--resume", "--summarise-only"))
    prog = ProgressBar(transient=False)
    state = {"states": 0, "refuted": 0, "t0": time.perf_counter()}

    def progress(total, done_before):
        task = prog.add_task("configurations", total=total, completed=done_before)

        def advance(line):
            state["states"] += line.get("states", 0)
            state["refuted"] += any(v == "violated" for v in line.get("claims", {}).values())
            rate = state["states"] / max(time.perf_counter() - state["t0"], 1e-9)
            prog.update(task, advance=1, description=f"configurations (refuting some claim {state['refuted']}, "
                                                     f"{rate:.0f} states/s)")

        return advance

    try:
        with open_executor(workers, cluster) as executor, prog:
            summary = claims_sweep(claims, n, box, out, scheduler, model_name, {}, workers, resume, max_states,
                                   progress, executor=executor, claim_source=CLAIM_SOURCE if cluster else None,
                                   engine=engine, retry_states=retry_states or None, summarise_only=summarise_only)
    except KeyboardInterrupt:
        raise Interrupted(f"the lines so far are kept in {out}; rerun with --resume") from None
    except ValueError as exc:
        raise UserError(str(exc)) from None
    except ClusterError as exc:
        raise UserError(f"{exc}: rerun with --resume") from None
    rec = write_lemma_sweep(summary, command, summary_path, report, export_dir, claims, compare_sweep)
    width = max(len(c) for c in summary["claims_results"])
    for cid, r in summary["claims_results"].items():
        extra = (f"  from {' '.join(f'{x},{y}' for x, y in r['counterexample']['robots'])}"
                 if r["counterexample"] else "")
        click.echo(f"{cid:<{width}}  {r['verdict']:<15} {r['matching']:>7} meet it, {r['refuting']:>6} refute it{extra}")
    for row in (rec.get("agreement") or {}).get("rows", []):
        click.echo(f"{row['claim']}: {row['pass']} refute it here, {row['sweep']} violate {', '.join(row['properties'])} "
                   f"in {compare_sweep}: " + ("agree" if row["agree"] else "DISAGREE"))
    bad = [row["claim"] for row in (rec.get("agreement") or {}).get("rows", []) if not row["agree"]]
    if bad:
        raise CheckerBug(f"the pass and {compare_sweep} disagree on {', '.join(bad)}")
    click.echo(f"{summary['checked']} of {summary['configurations']} configurations, wall {summary['wall_seconds']} s "
               f"(explorations {summary['exploration_seconds']} s); "
               f"lines in {out}, summary in {summary_path}")
