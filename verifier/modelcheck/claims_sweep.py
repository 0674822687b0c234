"""``verify lemmas``: every algorithm claim (Lemmas 25-41, Theorem 3) at one bound, in one
resumable pass over the box spread over workers.

:func:`verifier.modelcheck.sweep.check_algorithm_claims` is the one-process form: it explores
each initial configuration once for the claims whose hypothesis it meets and drops a claim at
its first counterexample.  At box 5 that is an hour or more of CPU, so this pass:

* walks every initial configuration of the box in enumeration order (the whole box, since the
  claims concern different classes) and, for each one that meets the hypothesis of at least one
  claim, explores it once with the checker properties of all those claims (their ``builtin``
  properties and their own state properties), on the sweep's workers (:mod:`.executors`);
* writes one line per configuration as soon as it is done (``--resume`` continues from the
  file): the claims it meets and, for each, ``violated``, ``holds`` or ``unknown`` (the
  exploration stopped at the state bound); no trace.  No claim is dropped at its first
  counterexample, so the file also counts how many configurations refute each claim;
* at the end (:func:`claims_sweep_summary`), explores the first configuration refuting each
  claim again, in this process, with that claim's properties alone, builds the shortest trace
  and replays it (:func:`verifier.modelcheck.trace.replay`) before reporting it.  The first
  refuting configuration in enumeration order is the counterexample ``verify lemma N`` reports
  (the test suite compares the two on the 4x4 box).

Verdict per claim, as :func:`~verifier.modelcheck.sweep.check_algorithm_claim` gives it:
``counterexample`` if some configuration refutes it (the replay confirmed), else ``vacuous``
if none meets its hypothesis, else ``unknown`` if some exploration stopped at the bound or the
pass is incomplete, else ``holds``.
"""

from __future__ import annotations

import json
import os
import time
from typing import Iterable

from .select import DEFAULT_ENGINE, make_checker
from .sweep import (_FORKED_CLAIMS, _WORKER, _by_property, _init_worker, append_lines, claim_counterexample,
                    config_key, enumerated_text, initial_configurations, open_text, robots_text, worker_init)
from ..paper.classes import configuration_class
from ..paper.configuration import Configuration, parse_config

CLAIMS_INIT_KEY = "claims_pass"


def claims_met(claims: Iterable, R: Configuration) -> list:
    """The claims whose hypothesis the initial configuration R meets, in the given order."""
    return [c for c in claims if c.hypothesis(R)]


def claim_outcome(claim, violations, complete: bool) -> str:
    """What one exploration says of one claim: ``violated`` if a violation refutes it,
    ``unknown`` if the exploration stopped at the state bound without one, else ``holds``."""
    if any(claim.violated_by(v.property) for v in violations):
        return "violated"
    return "holds" if complete else "unknown"


def check_claims_configuration(R: Configuration, claims: list, model, scheduler: str, options: dict,
                               max_states: int, oracle, engine: str = DEFAULT_ENGINE) -> dict:
    """One line of the pass: R explored once with the properties of every claim it meets."""
    t0 = time.perf_counter()
    live = claims_met(claims, R)
    line = {"config": config_key(R), "class": configuration_class(R), "claims": {}}
    if not live:
        line.update(states=0, seconds=round(time.perf_counter() - t0, 4))
        return line
    builtin = sorted({p for c in live for p in c.builtin})
    ch = make_checker(engine, model, scheduler, properties=builtin, claims=[c.as_property() for c in live],
                      max_states=max_states, options=options, oracle=oracle)
    res = ch.run(R)
    line.update(states=res.states, complete=res.complete, violations=_by_property(res.violations),
                claims={c.id: claim_outcome(c, res.violations, res.complete) for c in live},
                seconds=round(time.perf_counter() - t0, 4))
    return line


def _ensure_claims_worker(init: dict) -> list:
    """Set up this worker for ``init`` (model, oracle, and the claims: handed over at the
    fork, or looked up by id through ``source`` on a cluster); returns the claims."""
    if _WORKER.get("init") != init:
        spec = init[CLAIMS_INIT_KEY]
        if spec.get("source"):
            from .executors import resolve

            lookup = resolve(spec["source"])
            claims = {cid: lookup(cid) for cid in spec["ids"]}
        else:
            claims = {cid: _FORKED_CLAIMS[cid] for cid in spec["ids"]}
        _init_worker(export=None, claims=claims, **init["params"])
        _WORKER["init"] = init
    return [_WORKER["claims"][cid] for cid in init[CLAIMS_INIT_KEY]["ids"]]


def check_claims_batch(init: dict, keys: list) -> list:
    """Worker function of the pass (:mod:`.executors`): one line per configuration key."""
    claims = _ensure_claims_worker(init)
    w = _WORKER
    return [check_claims_configuration(parse_config(k), claims, w["model"], w["scheduler"], w["options"],
                                       w["max_states"], w["oracle"], w.get("engine", DEFAULT_ENGINE)) for k in keys]


def claims_sweep(claims: Iterable, robots, box: int, out: str, scheduler: str = "async", model: str = "gathering",
                 options: dict | None = None, workers: int = 1, resume: bool = False, max_states: int = 200_000,
                 progress=None, executor=None, claim_source: str | None = None, engine: str = DEFAULT_ENGINE,
                 limit: int | None = None, retry_states: int | None = None, summarise_only: bool = False) -> dict:
    """Run the pass (see the module docstring), writing lines to ``out`` (``.gz``: gzipped);
    returns :func:`claims_sweep_summary`.  ``limit``: only the first that many initial
    configurations of the enumeration (tests; the summary then says the pass is partial).
    ``retry_states``: see :func:`claims_sweep_summary`.  ``summarise_only``: check nothing new,
    summarise the lines already in ``out`` (a partial file gives a partial summary).
    A resumed file made with other claims, model, options, scheduler or state bound is refused
    (``ValueError``), so one file never mixes two passes."""
    claims = list(claims)
    options = dict(options or {})
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    t0 = time.perf_counter()
    configs = initial_configurations(robots, box)
    if limit is not None:
        configs = configs[:limit]
    header = {"pass": "claims", "claims": [c.id for c in claims], "model": model, "options": options,
              "scheduler": scheduler, "max_states": max_states, "robots": robots_text(robots), "box": box,
              "engine": engine}
    if summarise_only and not os.path.exists(out):
        raise ValueError(f"no such file: {out}")
    done = _read_pass(out, header) if resume or summarise_only else {}
    if not summarise_only:  # the file is left as it is when only summarised (it may still be written)
        tmp = out[:-3] + ".tmp.gz" if out.endswith(".gz") else out + ".tmp"
        with open_text(tmp, "w") as fh:  # the header, then what is kept (a torn last line is dropped)
            fh.write(json.dumps({"header": header}, sort_keys=True) + "\n")
            for line in done.values():
                fh.write(json.dumps(line, sort_keys=True) + "\n")
        os.replace(tmp, out)
    todo = [] if summarise_only else [config_key(R) for R in configs if config_key(R) not in done]
    advance = progress(len(configs), len(configs) - len(todo)) if progress else None
    lines = dict(done)
    from .executors import LocalPool, batches

    ex = executor or LocalPool(workers)
    if claim_source is None and not isinstance(ex, LocalPool):
        raise ValueError("a cluster gets the claims by name: give claim_source ('module:function')")
    init = worker_init(model, options, scheduler, max_states, engine=engine)
    init[CLAIMS_INIT_KEY] = {"ids": [c.id for c in claims], "source": claim_source}
    if claim_source is None:
        _FORKED_CLAIMS.update({c.id: c for c in claims})
    t1 = time.perf_counter()
    if todo:
        append_lines(out, ex.map(f"{__name__}:check_claims_batch", init, batches(todo, ex.batch_size(len(todo)))),
                     lines, advance)
    wall = time.perf_counter() - t1
    ordered = [lines[k] for k in (config_key(R) for R in configs) if k in lines]
    whole = limit is None and len(ordered) == len(configs)
    summary = claims_sweep_summary(claims, ordered, model, scheduler, options, max_states, engine, complete_pass=whole,
                                   retry_states=retry_states)
    summary.update(header, out=out, configurations=len(configs), resumed=len(done),
                   enumeration_seconds=round(t1 - t0, 3), wall_seconds=round(wall, 3),
                   exploration_seconds=round(sum(ln.get("seconds", 0.0) for ln in ordered), 1),
                   summarise_only=summarise_only,
                   executor=ex.label, partial=limit is not None, enumerated=enumerated_text(None))
    return summary


def _read_pass(path: str, header: dict) -> dict:
    """The lines of an earlier run of the same pass (empty if there is no file)."""
    if not os.path.exists(path):
        return {}
    with open_text(path) as fh:
        first = fh.readline()
    try:
        old = json.loads(first).get("header")
    except (json.JSONDecodeError, AttributeError):
        old = None
    if old != header:
        raise ValueError(f"{path} was made by another pass ({_differs(old, header)}): "
                         "give another --out or drop --resume")
    return _lines_only(path)


def _lines_only(path: str) -> dict:
    done = {}
    try:
        with open_text(path) as fh:
            for raw in fh:
                try:
                    line = json.loads(raw)
                except json.JSONDecodeError:
                    continue  # a line cut by an interruption: that configuration is redone
                if "config" in line:
                    done[line["config"]] = line
    except EOFError:  # a gzip stream cut by an interruption (the process killed): what was read is kept
        pass
    return done


def _differs(old: dict | None, new: dict) -> str:
    if not isinstance(old, dict):
        return "no header"
    keys = [k for k in new if old.get(k) != new[k]]
    return ", ".join(f"{k} {old.get(k)!r} here, {new[k]!r} asked" for k in keys) or "another header"


def claims_sweep_summary(claims: list, lines: list[dict], model: str, scheduler: str, options: dict,
                         max_states: int, engine: str = DEFAULT_ENGINE, complete_pass: bool = True,
                         retry_states: int | None = None) -> dict:
    """Per claim: the configurations meeting its hypothesis, how many refute it, how many
    stopped at the bound, states, and the counterexample (the first refuting configuration in
    the lines' order, explored again with the claim's properties alone and its shortest trace
    replayed).  ``lines`` in enumeration order.

    ``retry_states``: a configuration whose exploration stopped at ``max_states`` without
    refuting a claim (``unknown``) is explored again with that claim alone and this larger
    bound; its outcome there replaces ``unknown`` (``retried`` counts them, ``retried_states``
    their states).  A refutation found only by a retry makes the claim's counterexample as
    any other (the first in enumeration order)."""
    from models.registry import load_model

    from .engine import Oracle

    mobj = load_model(model, options)
    oracle = Oracle(mobj)
    out = {}
    for c in claims:
        mine = [ln for ln in lines if c.id in ln.get("claims", {})]
        outcome = {ln["config"]: ln["claims"][c.id] for ln in mine}
        retried = retried_states = 0
        bound_of: dict = {}  # the state bound each outcome was reached with, where it is not max_states
        if retry_states and retry_states > max_states:
            for ln in mine:
                if outcome[ln["config"]] == "unknown":
                    ch = make_checker(engine, mobj, scheduler, properties=list(c.builtin), claims=[c.as_property()],
                                      max_states=retry_states, options=options, oracle=oracle)
                    res = ch.run(parse_config(ln["config"]))
                    outcome[ln["config"]] = claim_outcome(c, res.violations, res.complete)
                    bound_of[ln["config"]] = retry_states
                    retried += 1
                    retried_states += res.states
        refuting = [ln for ln in mine if outcome[ln["config"]] == "violated"]
        unknown = sum(1 for ln in mine if outcome[ln["config"]] == "unknown")
        cx = None
        if refuting:
            R = parse_config(refuting[0]["config"])
            ch = make_checker(engine, mobj, scheduler, properties=list(c.builtin), claims=[c.as_property()],
                              max_states=bound_of.get(refuting[0]["config"], max_states), options=options,
                              oracle=oracle)
            res = ch.run(R)
            bad = [v for v in res.violations if c.violated_by(v.property)]
            if not bad:
                raise AssertionError(f"{c.id}: {refuting[0]['config']} refutes it in the pass but not alone")
            cx = claim_counterexample(c, R, bad[0], res.anchors, mobj, scheduler, options, model, oracle)
            cx["max_states"] = bound_of.get(refuting[0]["config"], max_states)  # the bound it was found with
        if cx is not None:
            verdict = "counterexample"
        elif not mine:
            verdict = "vacuous"
        elif unknown or not complete_pass:
            verdict = "unknown"
        else:
            verdict = "holds"
        out[c.id] = {"claim": c.id, "statement": c.statement, "reading": c.reading, "verdict": verdict,
                     "matching": len(mine), "refuting": len(refuting), "incomplete": unknown,
                     "retried": retried, "retried_states": retried_states, "retry_states": retry_states,
                     "states": sum(ln.get("states", 0) for ln in mine), "counterexample": cx}
    return {"claims_results": out, "checked": len(lines)}


def render_claims_sweep(summary: dict, command: str, traces: dict | None = None) -> str:
    """The pass as Markdown: one row per claim (verdict, configurations meeting the
    hypothesis, refuting, past the bound, states), the counterexamples with their traces."""
    traces = traces or {}
    s = summary
    opts = ", ".join(f"{k}={v}" for k, v in sorted(s["options"].items())) or "defaults"
    lines = [f"# {command}", "",
             f"Model `{s['model']}` ({opts}), {s['scheduler']}, {s['robots']} robots, box {s['box']}: "
             f"{s['checked']} of {s['configurations']} initial configurations checked"
             + (" (partial)" if s.get("partial") or s["checked"] < s["configurations"] else "")
             + f", at most {s['max_states']} states each, engine {s['engine']}. " + _time_sentence(s), "",
             "Each initial configuration is explored once with the properties of every claim whose hypothesis it "
             "meets; a counterexample is the first refuting configuration in enumeration order, explored again "
             "with its claim alone, its shortest trace replayed.", "",
             "| claim | verdict | meet the hypothesis | refute it | past the bound | states |",
             "|---|---|---|---|---|---|"]
    for cid, r in s["claims_results"].items():
        v = r["verdict"] if r["verdict"] in ("holds", "vacuous") else f"**{r['verdict']}**"
        past = str(r["incomplete"])
        if r.get("retried"):
            past += (f" ({r['retried']} past {s['max_states']} re-explored alone with at most "
                     f"{r['retry_states']}: {r['retried_states']} states)")
        lines.append(f"| {cid} | {v} | {r['matching']} | {r['refuting']} | {past} | {r['states']} |")
    lines.append("")
    for cid, r in s["claims_results"].items():
        cx = r["counterexample"]
        if cx:
            where = f"; trace `{traces[cid]}`" if cid in traces else ""
            pairs = " ".join(f"{x},{y}" for x, y in cx["robots"])
            lines.append(f"- **{cid}**: from `{pairs}`: {cx['message']} (replay: {cx['replay']}){where}.")
    return "\n".join(lines).rstrip() + "\n"


def _time_sentence(s: dict) -> str:
    """How long the pass took, as the lines and this run can tell: a ``--summarise-only`` run
    explores nothing, so its own wall time says nothing of the pass; the lines' seconds (each
    configuration's exploration, on whichever worker ran it) add up to the pass's CPU."""
    spent = s.get("exploration_seconds")
    lines_part = (f"The lines' explorations took {spent:.0f} s in all (the sum of their seconds: CPU on the "
                  f"workers, not wall time)." if spent is not None else "")
    if s.get("summarise_only"):
        return f"Summarised from the {s['resumed']} lines of the file (`--summarise-only`). " + lines_part
    return (f"Wall time of this run {s['wall_seconds']:.0f} s ({s['resumed']} lines resumed from the file). "
            + lines_part).rstrip()


def summary_record(summary: dict, traces: dict, command: str) -> dict:
    """The JSON summary committed beside the lines (what ``verify all`` re-reads): per claim its
    verdict and counts, and the file of its counterexample's trace."""
    keep = ("model", "options", "scheduler", "max_states", "robots", "box", "engine", "configurations", "checked",
            "partial", "wall_seconds", "exploration_seconds", "summarise_only", "resumed", "out")
    return {"command": command, **{k: summary.get(k) for k in keep},
            "claims": {cid: {k: v for k, v in r.items() if k != "counterexample"}
                       | ({"trace": traces[cid], "robots": r["counterexample"]["robots"],
                           "message": r["counterexample"]["message"],
                           "counterexample_max_states": r["counterexample"].get("max_states")} if cid in traces else {})
                       for cid, r in summary["claims_results"].items()}}
