"""``verify endgame``: does any algorithm of the paper's model gather a state on m within its
robots' budgets (:mod:`verifier.modelcheck.endgame`)?"""

from __future__ import annotations

import json
import re

import click

from ..paper.configuration import Configuration
from ..paper.grid import Node
from .params import CONFIG, UserError


def _node(text: str, what: str) -> Node:
    m = re.fullmatch(r"\s*\(?\s*(-?\d+)\s*,\s*(-?\d+)\s*\)?\s*", text)
    if not m:
        raise UserError(f"bad {what} {text!r}: expected a node 'X,Y'")
    return int(m.group(1)), int(m.group(2))


def _budget_at(text: str) -> tuple[Node, int]:
    node, sep, b = text.partition("=")
    if not sep or not re.fullmatch(r"\s*\d+\s*", b):
        raise UserError(f"bad --budget-at {text!r}: expected 'X,Y=B' with B a non-negative integer")
    return _node(node, "--budget-at node"), int(b)


@click.command("endgame")
@click.argument("config", type=CONFIG, required=False)
@click.option("--target", "target_texts", multiple=True, metavar="X,Y",
              help="The node m every robot must end on; repeated, a set of targets: every robot must end on one "
                   "common node of the set (e.g. both of two candidates a symmetry swaps).")
@click.option("--multiplicity", "mult_texts", multiple=True, metavar="X,Y",
              help="A node holding a multiplicity (two robots more than CONFIG lists there, or two if none); repeatable.")
@click.option("--budget", type=click.IntRange(min=0), default=None,
              help="Every robot's remaining travel budget (default: its distance to the nearest target, no slack).")
@click.option("--budget-at", "budget_at", multiple=True, metavar="X,Y=B",
              help="The budget of every robot on node X,Y (overrides --budget); repeatable.")
@click.option("--scheduler", type=click.Choice(["ssync", "async", "fsync", "centralized", "pairs"]), default="ssync",
              show_default=True, help="The adversary (fsync, centralized and pairs, one or two robots a round, are "
                                      "sub-schedulers of SSYNC: their 'no' is an SSYNC 'no').")
@click.option("--max-states", type=click.IntRange(min=1), default=400_000, show_default=True,
              help="States of the game expanded before answering unknown.")
@click.option("--timeout", type=click.FloatRange(min=0.1), default=900.0, show_default=True,
              help="Seconds for the SAT solver before answering unknown.")
@click.option("--all-named", is_flag=True, help="Decide every named state (specs/repairs.md) under every scheduler.")
@click.option("--only", "only", multiple=True, metavar="NAME",
              help="With --all-named: only this named state (repeatable); --out then keeps the other records.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), default=None,
              help="With --all-named: write DIR/endgame.json and DIR/endgame.md.")
@click.option("--trace", "trace_file", type=click.Path(dir_okay=False), default=None,
              help="An ASYNC counterexample trace (JSON): decide its states from the last one back, to the last "
                   "from which some algorithm gathers; the event after it is the model's losing decision.")
@click.option("--multiplicity-on-target", "on_target", is_flag=True,
              help="Also demand that no state has a multiplicity off the targets, or multiplicities on two of them "
                   "(with --trace too).")
@click.option("--checked", is_flag=True,
              help="Ask what the model checker's properties ask of CONFIG (C(0)): every min-max node a target, "
                   "every budget the radius k, multiplicities only on the meeting node unless CONFIG has a "
                   "rotation (no --target, --budget or --multiplicity then).")
@click.option("--json", "as_json", is_flag=True, help="One JSON document.")
def endgame_cmd(config, target_texts, mult_texts, budget, budget_at, scheduler, max_states, timeout, all_named,
                only, out_dir, trace_file, on_target, checked, as_json):
    """Does ANY algorithm gather CONFIG on --target within the robots' budgets?

    Decided exactly over every oblivious, anonymous, disoriented algorithm with weak
    multiplicity detection (the paper's model) against the chosen adversary.  A 'no' under
    SSYNC is a 'no' under ASYNC; a 'yes' comes with its strategy, re-checked on every play.
    """
    from ..modelcheck import endgame as eg

    if trace_file:
        if config is not None or target_texts or all_named:
            raise UserError("--trace takes no CONFIG, --target or --all-named (the trace gives the states)")
        _trace_turning_point(eg, trace_file, max_states, timeout, as_json, on_target)
        return
    if all_named:
        if config is not None or target_texts:
            raise UserError("--all-named takes no CONFIG and no --target")
        known = [n for n, *_ in eg.NAMED]
        bad = [n for n in only if n not in known]
        if bad:
            raise UserError(f"unknown named state {bad[0]!r}; choose from {', '.join(known)}")
        command = "verify endgame --all-named" + (f" --out {out_dir}" if out_dir else "")
        progress = (lambda msg: click.echo(f"... {msg}", err=True)) if not as_json else None
        if out_dir:
            js, md = eg.write_named(out_dir, command, names=list(only) or None, max_states=max_states, timeout_s=timeout,
                                    progress=progress)
            click.echo(f"wrote {js} and {md}")
            return
        recs = eg.run_named(names=list(only) or None, max_states=max_states, timeout_s=timeout, progress=progress)
        if as_json:
            click.echo(json.dumps({"command": command, "records": recs}, sort_keys=True))
        else:
            for r in recs:
                click.echo(f"{r['name']:28s} {r['scheduler']:12s} {r['answer']}")
        return
    if out_dir or only:
        raise UserError("--out and --only go with --all-named")
    if config is None:
        raise UserError("give a CONFIG and --target (or --all-named)")
    if checked:
        if target_texts or mult_texts or budget is not None or budget_at or on_target:
            raise UserError("--checked sets the targets, budgets and demand itself: no --target, --multiplicity, "
                            "--budget, --budget-at or --multiplicity-on-target")
        try:
            q = eg.checked_question(config, scheduler)
        except ValueError as exc:
            raise UserError(str(exc)) from None
        _decide_and_show(eg, q, scheduler, max_states, timeout, as_json)
        return
    if not target_texts:
        raise UserError("--target X,Y is required")
    m, *others = [_node(t, "--target") for t in target_texts]
    counts = {v: config.multiplicity(v) for v in config.nodes}
    for t in mult_texts:
        v = _node(t, "--multiplicity")
        counts[v] = max(2, counts.get(v, 0) + (2 if counts.get(v, 0) == 0 else 1))
    config = Configuration(counts)
    budgets = dict(_budget_at(t) for t in budget_at)
    for v in budgets:
        if v not in config:
            raise UserError(f"--budget-at {v[0]},{v[1]}: no robot there")
    try:
        q = eg.Question.of(config, m, budget, budgets, scheduler, tuple(others), on_target)
    except ValueError as exc:
        raise UserError(str(exc)) from None
    for x, y, b in q.robots:
        d = eg.distance_to_targets((x, y), q.targets)
        if b < d:
            click.echo(f"note: the robot on {x},{y} has budget {b} < its distance {d} to the nearest target: "
                       "the answer is no at once", err=True)
            break
    _decide_and_show(eg, q, scheduler, max_states, timeout, as_json)


def _decide_and_show(eg, q, scheduler: str, max_states: int, timeout: float, as_json: bool) -> None:
    """Decide the question ``q`` and print the answer (one JSON document with ``as_json``)."""
    progress = None if as_json else (lambda msg: click.echo(f"... {msg}", err=True))
    v = eg.decide(q, max_states=max_states, timeout_s=timeout, progress=progress)
    if as_json:
        click.echo(json.dumps(v.to_json(), sort_keys=True))
        return
    where = f"m = {q.target}" if not q.others else \
        f"targets {', '.join(map(str, q.targets))} (any one, all robots on it)"
    click.echo(f"state: {' '.join(f'{x},{y}(budget {b})' for x, y, b in q.robots)}; {where}; scheduler {scheduler}")
    click.echo(f"class: {eg.CLASS_TEXT}")
    if q.multiplicity_on_target:
        click.echo("demanded too: no multiplicity off the targets, and never multiplicities on two targets at once")
    click.echo(f"answer: {v.answer.upper()}: {v.reason}")
    click.echo(f"game: {v.states} states, {v.observations} observations, {v.clauses} clauses, {v.seconds:.1f} s")
    if scheduler in ("ssync",) + eg.SUB_SSYNC and v.answer == "no":
        sub = "" if scheduler == "ssync" else f", a {scheduler} execution is an SSYNC one,"
        click.echo(f"so no algorithm of the class gathers it under SSYNC{sub} or ASYNC either (an SSYNC execution is an ASYNC one)")
    if scheduler in eg.SUB_SSYNC and v.answer == "yes":
        click.echo(f"(a 'yes' against the {scheduler} adversary says nothing about SSYNC or ASYNC)")
    if v.answer == "yes":
        click.echo(f"re-check: {v.recheck.message} ({v.recheck.states} states)")
        if v.engine:
            click.echo(f"model checker ({scheduler}): {v.engine['verdict']} {v.engine['message']}".rstrip())
        rows = eg._strategy_rows(v)
        click.echo(f"strategy: {len(rows)} observations move, every other one met stays:")
        for row in rows:
            click.echo(f"  {row}")


def _trace_turning_point(eg, path: str, max_states: int, timeout: float, as_json: bool, on_target: bool = False) -> None:
    """``verify endgame --trace``: :func:`verifier.modelcheck.endgame.turning_point`."""
    from ..modelcheck.trace import TraceError, describe_event, load_trace

    try:
        trace = load_trace(path)
        eg.trace_questions(trace)
    except (TraceError, ValueError, KeyError) as exc:
        raise UserError(f"{path}: {exc}") from None
    progress = None if as_json else (lambda msg: click.echo(f"... {msg}", err=True))
    tp = eg.turning_point(trace, max_states=max_states, timeout_s=timeout, progress=progress,
                          multiplicity_on_target=on_target)
    if as_json:
        click.echo(json.dumps({"trace": path, **tp.to_json()}, sort_keys=True))
        return
    n = len(trace["events"])
    click.echo(f"trace {path}: {trace['model']}, {n} events, {trace['property']} ({trace['kind']}); "
               "targets: the min-max nodes of C(0); budgets: k minus the edges walked"
               + ("; demanded too: no multiplicity off the targets, never on two" if on_target else ""))
    click.echo("states decided (ASYNC, pending moves kept), last first:")
    for d in tp.decided:
        why = d.get("reason") or f"{d['states']} game states, {d['seconds']} s"
        click.echo(f"  after {d['events']:3d} events: {d['answer']:7s} ({why})")
    if tp.event is not None:
        click.echo(f"some algorithm gathers after {tp.last_yes} events, none after {tp.first_no}: the model's "
                   f"losing decision is event {tp.first_no}: {describe_event(tp.event)}")
    elif tp.last_yes == n:
        click.echo(f"some algorithm gathers from the trace's last state: the model's own "
                   f"{'dead end' if trace['kind'] == 'dead-end' else 'choice there'} is the losing decision")
    elif tp.last_yes is not None:
        click.echo(f"some algorithm gathers after {tp.last_yes} events (every later state undecided)")
    elif tp.first_no == 0:
        click.echo("no algorithm gathers even from C(0): the configuration is ungatherable within the budgets")
    else:
        click.echo("undecided: a bound was hit before a state from which some algorithm gathers")
