"""``verify run``, ``verify algorithm``, ``verify replay``, ``verify simulate`` (the model checker)."""

from __future__ import annotations

import json
import os
import time

import click

from ..claims.interrupts import Interrupted
from ..modelcheck.engine import PROPERTY_NAMES
from ..report.catalogue import algorithm_claim, algorithm_claims, claim_properties
from .output import ProgressBar
from .params import (CONFIG, SCHEDULER, SCRATCH_DIR, UserError, check_extent, cluster_option, engine_option, export_option,
                     open_executor)
from ..paper.configuration import Configuration, render_ascii


def _write_partial_report(report: str, out: str, robots, box: int, scheduler: str, model_name: str, opts: dict,
                          cls) -> None:
    """The report of an interrupted sweep: the table of the lines in its results file, marked PARTIAL."""
    from ..modelcheck.sweep import render_report, summary_of_file

    os.makedirs(os.path.dirname(report) or ".", exist_ok=True)
    with open(report, "w", encoding="utf-8") as fh:
        fh.write(render_report(summary_of_file(out, robots, box, scheduler, model_name, opts, cls)))


def _model(name: str, option_pairs):
    from models.registry import ModelError, load_model, parse_options

    try:
        opts = parse_options(option_pairs)
        return load_model(name, opts), opts
    except ModelError as exc:
        raise UserError(str(exc)) from None


def _properties(text: str | None):
    if not text:
        return None
    props = [p.strip() for p in text.split(",") if p.strip()]
    bad = [p for p in props if p not in PROPERTY_NAMES]
    if bad:
        raise UserError(f"unknown property {bad[0]!r}; choose from {', '.join(PROPERTY_NAMES)}")
    return props


def _write_export(directory: str, stem: str, trace: dict) -> str:
    """Write the trace as DIR/STEM.json, its ASCII frames (.txt) and its page (.html)."""
    from ..modelcheck.trace import render_trace
    from ..report.html import trace_page

    os.makedirs(directory, exist_ok=True)
    path = os.path.join(directory, f"{stem}.json")
    with open(path, "w", encoding="utf-8") as fh:
        json.dump(trace, fh, indent=1, sort_keys=True)
        fh.write("\n")
    with open(os.path.join(directory, f"{stem}.txt"), "w", encoding="utf-8") as fh:
        fh.write(render_trace(trace) + "\n")
    with open(os.path.join(directory, f"{stem}.html"), "w", encoding="utf-8") as fh:
        fh.write(trace_page(trace))
    return path


def paper_hypotheses(R: Configuration, model) -> dict:
    """Whether R meets the hypotheses of the paper's correctness claims (Theorem 3, Lemmas
    25-41): at least ``min_robots`` robots, and not in U under the model's ``u_reading``
    (literal for a model without that option).  ``notes`` says what is not met: outside
    them the paper claims nothing, and a verdict only says what the model does."""
    from ..paper.classes import in_U

    theorem = algorithm_claim("theorem 3")
    reading = (getattr(model, "options", None) or {}).get("u_reading", "literal")
    in_u = in_U(R, reading)
    notes = []
    if R.n < theorem.min_robots:
        notes.append(f"outside the paper's hypotheses: {R.n} robots, the paper assumes n >= {theorem.min_robots} "
                     "(Section 4), so it claims nothing here; the verdict says what the model does")
    if in_u:
        notes.append(f"outside the paper's hypotheses: C(0) is in U, the ungatherable configurations (u_reading={reading}; "
                     "Corollaries 2-4), where the paper claims nothing (the algorithm's robots stay)")
    return {"robots": R.n, "min_robots": theorem.min_robots, "u_reading": reading, "in_U": in_u,
            "met": not notes, "notes": notes}


READINGS_OPTION = click.option(
    "--readings", type=click.Choice(["default", "all"]), default="default", show_default=True,
    help="default: the model's options as given; all: every combination of the options the exploration "
         "reads (iterated until closed), a table reading -> verdict and a summary robust / reading-dependent "
         "/ verified (verify algorithm: for every violating configuration).")


def _run_readings(config, model, model_name, scheduler, opts, properties, claims, max_states, u_scope, as_json):
    """``verify run --readings all``: :func:`verifier.modelcheck.readings.check_readings`."""
    from ..modelcheck.readings import ReadingsError, check_readings, counterexample_category, cube_text, reading_text

    try:
        res = check_readings(config, scheduler, model_name, fixed=opts, properties=properties, claims=claims,
                             max_states=max_states, checker_options={"u_scope": u_scope})
    except ReadingsError as exc:
        raise UserError(str(exc)) from None
    hyp = paper_hypotheses(config, model)
    cat = counterexample_category(config, res["summary"]) if res["violating_under"] else None
    if as_json:
        click.echo(json.dumps({**res, "category": cat, "hypotheses": hyp}, sort_keys=True))
    else:
        click.echo(render_ascii(config))
        click.echo("")
        fixed = f", fixed {reading_text(opts, model_name)}" if opts else ""
        click.echo(f"model {model_name}, scheduler {scheduler}: {res['combinations']} combinations of "
                   f"{', '.join(res['varied']) or 'no option'}{fixed}; {res['explored']} explored, the others decide "
                   "alike on every configuration reached")
        for note in hyp["notes"]:
            click.echo(f"note: {note}")
        click.echo("")
        click.echo("| reading (non-default values) | combinations | verdict | violated | states |")
        click.echo("|---|---|---|---|---|")
        for c in res["classes"]:
            viol = ", ".join(f"{p} ({', '.join(k)})" for p, k in sorted(c["violated"].items())) or "-"
            click.echo(f"| {reading_text(c['options'], model_name)} | {c['combinations']} | {c['verdict']} | {viol} | "
                       f"{c['states']} |")
        click.echo("")
        line = f"summary: {res['summary']}"
        if res["summary"] == "reading-dependent":
            line += f" (violates under {res['violating_under']} of {res['combinations']}; gathers under: " + \
                    "; ".join(cube_text(c) for c in res["saved_by"]) + ")"
        elif res["summary"] == "robust":
            line += f" (violates under all {res['combinations']}; under every one: {', '.join(res['robust_properties'])})"
        click.echo(line)
        if cat:
            click.echo(f"category: {cat['label']}")
        if not res["closed"]:
            click.echo("note: an exploration reached the state bound, so the options it would read are not all known")
    if res["violating_under"]:
        raise SystemExit(1)


def _check_distinct(config: Configuration):
    if config.has_multiplicity():
        raise UserError("an initial configuration has robots on distinct nodes (Section 2): no multiplicity")


@click.command("run", context_settings={"ignore_unknown_options": True})
@click.argument("config", type=CONFIG)
@click.option("--scheduler", type=SCHEDULER, default="async", show_default=True)
@click.option("--model", "model_name", default="gathering", show_default=True, help="gathering, stay, line-gather, min-view-step")
@click.option("--option", "option_pairs", multiple=True, metavar="NAME=VALUE",
              help="A model option (repeatable); 'verify options' lists them with their values.")
@click.option("--properties", default=None, help=f"Comma-separated subset of: {', '.join(PROPERTY_NAMES)}.")
@click.option("--claim", "claim_ids", multiple=True, help="Also check an algorithm claim, e.g. 'lemma 28' (repeatable).")
@click.option("--max-states", default=200_000, show_default=True, type=click.IntRange(1))
@click.option("--u-scope", type=click.Choice(["all", "distinct", "quiescent"]), default="all", show_default=True,
              help="Which reachable configurations the never-U property applies to.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
@export_option("each violation's trace (JSON, ASCII, and an HTML page to step through)")
@click.option("--show-trace/--no-show-trace", default=True, help="Print the ASCII trace of each violation.")
@engine_option
@READINGS_OPTION
def run_cmd(config, scheduler, model_name, option_pairs, properties, claim_ids, max_states, u_scope, as_json,
            export_dir, show_trace, engine, readings):
    """Model-check every execution of the model from the initial configuration CONFIG."""
    from ..modelcheck.select import make_checker
    from ..modelcheck.trace import build_trace, render_trace

    _check_distinct(config)
    check_extent(config, "verify run")
    model, opts = _model(model_name, option_pairs)
    claims = []
    if claim_ids:
        known = algorithm_claims()
        for c in claim_ids:
            cid = " ".join(c.lower().split())
            if cid not in known:
                raise UserError(f"unknown algorithm claim {c!r}; known: {', '.join(known)}")
            claims.append(known[cid].as_property())
    if readings == "all":
        if export_dir:
            raise UserError("--export writes the traces of one reading: use it with --readings default "
                            "(and --option NAME=VALUE for the reading wanted)")
        _run_readings(config, model, model_name, scheduler, opts, _properties(properties), claims, max_states,
                      u_scope, as_json)
        return
    checker = make_checker(engine, model, scheduler, properties=_properties(properties), claims=claims,
                           max_states=max_states, options={**opts, "u_scope": u_scope})
    res = checker.run(config)
    for i, v in enumerate(res.violations):
        v.trace = build_trace(v, config, model, scheduler, opts, model_name, anchors=res.anchors,
                              claim=v.property if v.property.startswith("lemma") else None, oracle=checker.oracle,
                              claim_properties={p.name: p for p in claims})
        if export_dir:
            _write_export(export_dir, f"trace-{i + 1}-{v.property.replace(' ', '')}-{v.kind}", v.trace)
    hyp = paper_hypotheses(config, model)
    if as_json:
        click.echo(json.dumps({**res.to_json(), "engine": engine, "hypotheses": hyp}, sort_keys=True))
    else:
        click.echo(render_ascii(config))
        click.echo("")
        click.echo(f"model {model_name}, scheduler {scheduler}: {res.verdict}")
        for note in hyp["notes"]:
            click.echo(f"note: {note}")
        click.echo(f"engine {engine}: states {res.states}, transitions {res.transitions}, final states {res.final_states}, "
                   f"{res.seconds:.2f} s ({res.states / res.seconds if res.seconds else 0:.0f} states/s)")
        for note in res.notes:
            click.echo(f"note: {note}")
        for v in res.violations:
            click.echo(f"violation of {v.property} ({v.kind}, {len(v.trace['events'])} events): {v.message}")
            if show_trace:
                click.echo("")
                click.echo(render_trace(v.trace))
                click.echo("")
        cov = res.rule_counts
        if cov:
            click.echo("rule coverage (states): " + ", ".join(f"{r} {c}" for r, c in sorted(cov.items())))
        if res.rules_never:
            click.echo("rules never exercised: " + ", ".join(res.rules_never))
    if export_dir and not as_json:
        click.echo(f"traces written to {export_dir}")
    if res.verdict == "violation":
        raise SystemExit(1)


@click.command("replay")
@click.argument("trace_file", type=click.Path(dir_okay=False))
@click.option("--json", "as_json", is_flag=True)
@click.option("--quiet", is_flag=True, help="Do not print the ASCII frames.")
def replay_cmd(trace_file, as_json, quiet):
    """Re-execute TRACE_FILE with its model, event by event, and confirm its violation."""
    from models.registry import ModelError

    from ..modelcheck.trace import TraceError, load_trace, render_trace, replay

    try:
        trace = load_trace(trace_file)
        res = replay(trace, claim_properties=claim_properties())
    except (TraceError, ModelError) as exc:
        raise UserError(str(exc)) from None
    if as_json:
        click.echo(json.dumps(res.to_json(), sort_keys=True))
    else:
        if not quiet:
            click.echo(render_trace(trace))
            click.echo("")
        click.echo(("confirmed: " if res.confirmed else "NOT confirmed: ") + res.reason)
    if not res.confirmed:
        raise SystemExit(1)


@click.command("algorithm")
@click.option("--robots", required=True, metavar="N|A-B", help="Number of robots, or an inclusive range.")
@click.option("--box", type=click.IntRange(1), required=True)
@click.option("--class", "cls", type=click.Choice(["I1", "I2", "I3", "I4", "U"]), default=None,
              help="Only the initial configurations of this class (I3, I4, U built from orbits of their symmetries).")
@click.option("--scheduler", type=SCHEDULER, default="async", show_default=True)
@click.option("--model", "model_name", default="gathering", show_default=True)
@click.option("--option", "option_pairs", multiple=True, metavar="NAME=VALUE",
              help="A model option (repeatable); 'verify options' lists them.")
@click.option("--workers", type=click.IntRange(1), default=1, show_default=True)
@cluster_option()
@click.option("--resume", is_flag=True, help="Skip the configurations already in the results file.")
@click.option("--out", default=None,
              help=f"Results file (JSON lines) [default: ./{SCRATCH_DIR}/algorithm-MODEL-nN-bB-SCHEDULER.jsonl].")
@click.option("--max-states", default=200_000, show_default=True, type=click.IntRange(1))
@click.option("--report", default=None, help="Also write the Markdown table here.")
@export_option("traces: the first per class, property and kind (all with --export-all)")
@click.option("--export-all", is_flag=True)
@click.option("--json", "as_json", is_flag=True)
@engine_option
@click.option("--sample", type=click.IntRange(1), default=None,
              help="Check only N initial configurations drawn at random (reproducible with --seed).")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of --sample.")
@READINGS_OPTION
@click.option("--readings-max-states", type=click.IntRange(1), default=None,
              help="With --readings all: the state bound of each exploration under another reading "
                   "[default: --max-states].")
def algorithm_cmd(robots, box, cls, scheduler, model_name, option_pairs, workers, cluster, resume, out, max_states,
                  report, export_dir, export_all, as_json, engine, sample, seed, readings, readings_max_states):
    """Model-check every initial configuration of ROBOTS robots inside a BOX x BOX box
    (with --class, those of one class)."""
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    from ..modelcheck.cluster import ClusterError
    from ..modelcheck.sweep import render_report, render_table, sweep, sweep_stem
    from .params import parse_robots

    lo, hi = parse_robots(robots)
    if lo > box * box:
        raise UserError(f"{lo} robots do not fit on distinct nodes of a {box} x {box} box")
    hi = min(hi, box * box)
    robots = lo if lo == hi else (lo, hi)
    _model(model_name, option_pairs)  # validate name and options before starting workers
    if readings_max_states is not None and readings != "all":
        raise UserError("--readings-max-states bounds the explorations of --readings all; give --readings all")
    from models.registry import parse_options

    opts = parse_options(option_pairs)
    if out is None:
        out = os.path.join(SCRATCH_DIR, sweep_stem(robots, box, scheduler, model_name, cls) + ".jsonl")
    prog = ProgressBar(TextColumn("[progress.description]{task.description}"), BarColumn(), MofNCompleteColumn(),
                       TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn(), TextColumn("{task.fields[info]}"),
                       transient=False, enabled=not as_json)
    state = {"viol": 0, "states": 0, "t0": time.perf_counter()}

    def progress(total, done_before):
        task = prog.add_task("configurations", total=total, completed=done_before, info="")

        def advance(line):
            state["states"] += line.get("states", 0)
            state["viol"] += line.get("verdict") == "violation"
            rate = state["states"] / max(time.perf_counter() - state["t0"], 1e-9)
            prog.update(task, advance=1, info=f"violations {state['viol']}, states {state['states']} ({rate:.0f}/s)")

        return advance

    try:
        with open_executor(workers, cluster) as executor, prog:
            state["t0"] = time.perf_counter()
            summary = sweep(robots, box, scheduler, model_name, opts, workers, resume, out, max_states, progress,
                            export=export_dir, export_all=export_all, executor=executor, engine=engine,
                            sample=sample, seed=seed, readings=readings, readings_max_states=readings_max_states,
                            cls=cls)
    except KeyboardInterrupt:
        if report and sample is None:  # a sample's table would need the sample's own size
            _write_partial_report(report, out, robots, box, scheduler, model_name, opts, cls)
        raise Interrupted(f"the results so far are kept in {out or 'the results file'}"
                          + (f" (table of them in {report})" if report else "") + "; rerun with --resume") from None
    except ClusterError as exc:
        raise UserError(f"{exc}: rerun with --resume") from None
    if report:
        os.makedirs(os.path.dirname(report) or ".", exist_ok=True)
        with open(report, "w", encoding="utf-8") as fh:
            fh.write(render_report(summary))
    if as_json:
        click.echo(json.dumps(summary, sort_keys=True))
        return
    click.echo(render_table(summary))
    click.echo("")
    click.echo(f"{summary['configurations']} configurations ({summary['resumed']} resumed), wall {summary['wall_seconds']} s; "
               f"results in {summary['out']}")
    if summary["rules_never"]:
        click.echo("rules never exercised: " + ", ".join(summary["rules_never"]))


@click.command("simulate", context_settings={"ignore_unknown_options": True})
@click.argument("config", type=CONFIG, required=False)
@click.option("--runs", type=click.IntRange(1), default=10, show_default=True)
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--robots", type=click.IntRange(1), default=None, help="Random initial configurations (with --box).")
@click.option("--box", type=click.IntRange(1), default=None)
@click.option("--scheduler", type=SCHEDULER, default="async", show_default=True)
@click.option("--model", "model_name", default="gathering", show_default=True)
@click.option("--option", "option_pairs", multiple=True, metavar="NAME=VALUE",
              help="A model option (repeatable); 'verify options' lists them.")
@click.option("--max-steps", type=click.IntRange(1), default=2000, show_default=True)
@click.option("--json", "as_json", is_flag=True)
@export_option("the trace of each violation (JSON + ASCII)")
def simulate_cmd(config, runs, seed, robots, box, scheduler, model_name, option_pairs, max_steps, as_json, export_dir):
    """Random fair schedules from CONFIG (or random configurations: --robots N --box B)."""
    from ..modelcheck.simulate import simulate

    if config is not None and (robots is not None or box is not None):
        raise UserError("give a CONFIG or --robots N --box B (random initial configurations), not both")
    if config is None and (robots is None or box is None):
        raise UserError("give a CONFIG, or --robots and --box for random initial configurations")
    if config is not None:
        _check_distinct(config)
        check_extent(config, "verify simulate")
    if config is None and robots > box * box:
        raise UserError(f"{robots} robots do not fit on distinct nodes of a {box} x {box} box")
    model, opts = _model(model_name, option_pairs)
    with ProgressBar(enabled=not as_json, transient=True) as prog:
        task = prog.add_task("runs", total=runs)
        outs = simulate(model, scheduler, runs, seed, config, robots, box, max_steps, model_name, opts,
                        progress=lambda: prog.update(task, advance=1))
    for o in outs:
        if o.trace and export_dir:
            _write_export(export_dir, f"sim-{o.run}-{o.property}-{o.kind}", o.trace)
    if as_json:
        click.echo(json.dumps({"scheduler": scheduler, "model": model_name, "seed": seed,
                               "runs": [o.to_json() for o in outs]}, sort_keys=True))
    else:
        tally: dict = {}
        if config is not None:
            click.echo(f"initial configuration: {' '.join(f'{x},{y}' for x, y in config.robots())}")
            click.echo(render_ascii(config))
            click.echo(f"model {model_name}, scheduler {scheduler}, seed {seed}, {runs} runs")
        for o in outs:
            tally[o.outcome] = tally.get(o.outcome, 0) + 1
            extra = f" {o.property} ({o.kind}): {o.message}" if o.outcome == "violation" else ""
            where = f" on {tuple(o.node)}" if o.outcome == "gathered" else ""
            start = "" if config is not None else f" from {' '.join(f'{x},{y}' for x, y in o.initial)}"
            click.echo(f"run {o.run} (seed {o.seed}){start}: {o.outcome}{where} after {o.steps} events, "
                       f"{o.rounds} rounds{extra}")
        click.echo("summary: " + ", ".join(f"{k} {v}" for k, v in sorted(tally.items())))
    if any(o.outcome == "violation" for o in outs):
        raise SystemExit(1)


@click.command("options")
@click.option("--model", "model_name", default="gathering", show_default=True)
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
def options_cmd(model_name, as_json):
    """List the options of a model (what --option NAME=VALUE of verify run, algorithm and
    simulate sets): default, allowed values and meaning, from the model's own table."""
    from models.registry import ModelError, model_names, model_options

    try:
        table = model_options(model_name)
    except ModelError as exc:
        raise UserError(str(exc)) from None
    if as_json:
        click.echo(json.dumps({"model": model_name, "options": {
            k: {"default": d, "values": list(vals), "meaning": text} for k, (d, vals, text) in table.items()}},
            sort_keys=True))
        return
    if not table:
        others = [m for m in model_names() if model_options(m)]
        click.echo(f"model {model_name} has no options" + (f" (models with options: {', '.join(others)})" if others else ""))
        return
    click.echo(f"Options of model {model_name}: --option NAME=VALUE (repeatable) for verify run, algorithm, simulate")
    for name, (default, values, text) in table.items():
        click.echo("")
        click.echo(f"  {name}={default}  (one of: {', '.join(map(str, values))})")
        click.echo(f"      {text}")
