"""Why a sweep's configurations fail: each violating configuration's shortest traces, read back.

A sweep file records, for each violating configuration, which properties fail and how (dead
end, fair cycle, state), not where.  This module re-runs the checker on those configurations
(the same model, options, scheduler and engine), builds the shortest trace of each violation and
reduces it to a *mechanism*, so that thousands of failures can be named in a few lines:

* :func:`final_configuration`: the configuration (true numbers of robots) a trace ends in;
* :func:`dead_state_kind`: for a dead end, whether its weak configuration (what robots perceive,
  Section 2's lambda) has a partitive automorphism.  Such a state is ungatherable by every
  algorithm (Theorem 2, applied to what the robots can see: with weak multiplicity detection two
  states with the same lambda look alike, and the adversary keeps the symmetric robots moving
  symmetrically), so reaching it, not the state itself, is the algorithm's fault;
* :func:`orbit_entry`: the last configuration on the trace, before its end, with no pending move
  in which every robot off the most crowded node lies in one orbit of the automorphism group of
  the weak configuration.  That is the state from which snapshot rules can no longer tell those
  robots apart (the "square mechanism" of ``specs/repairs.md``);
* :data:`UNGATHERABLE_STATE` / :func:`reach_ungatherable`: the shortest execution into a
  configuration with no pending move whose weak configuration is partitive.  Once there, every
  continuation fails, whatever the algorithm does next; so such a configuration fails because of
  the moves that led there, and a change of the rules after that point cannot repair it;
* :func:`mechanism`: the record of one configuration: its failing properties, the shape of its
  dead state up to the grid's symmetries and translations, its orbit entry, and C(0)'s
  frozen-axis certificate when it has one (:mod:`verifier.paper.frozen`: then no algorithm
  gathers it on a min-max node within k with multiplicities only where it gathers, so no
  change of the rules can make it pass every property);
* :func:`classify` / :func:`summarise_mechanisms`: a whole sweep file, and the table by shape.

``verify failures SWEEP.jsonl[.gz] --model M --out OUT.jsonl`` writes one line per violating
configuration (resumable) and ``--report OUT.md`` the tables.
"""

from __future__ import annotations

import json
import os
from collections import Counter
from contextlib import contextmanager
from typing import Iterable

from ..paper.configuration import Configuration, parse_config
from ..paper.frozen import frozen_axis_certificate_found
from ..paper.impossibility import partitive_certificates
from ..paper.symmetry import automorphisms, canonical_form
from .engine import StateProperty
from .sweep import config_key, open_text


def final_configuration(trace: dict) -> Configuration:
    """The configuration a trace ends in: its last event's configuration, or C(0) without events."""
    events = trace.get("events") or []
    if not events:
        return Configuration([tuple(p) for p in trace["initial"]])
    return Configuration([tuple(p) for p in events[-1]["configuration"]])


def shape(R: Configuration) -> str:
    """R's weak configuration up to the 8 grid symmetries and translations, as text: the nodes of
    :func:`verifier.paper.symmetry.canonical_form`, a multiplicity written ``x,y*``."""
    return " ".join(f"{x},{y}{'*' if lam > 1 else ''}" for x, y, lam in canonical_form(R, weak=True))


def dead_state_kind(R: Configuration) -> str:
    """``partitive`` if the weak configuration of the dead state R has a partitive automorphism
    (Definition 14; no algorithm gathers from it, Theorem 2), else ``no certificate``."""
    return "partitive" if partitive_certificates(R.weak()) else "no certificate"


def crowded_node(R: Configuration):
    """The node holding the most robots (the smallest such node on a tie)."""
    return min(R.nodes, key=lambda v: (-R.multiplicity(v), v))


def one_orbit_off(R: Configuration, centre) -> bool:
    """Every occupied node of R other than ``centre`` lies in one orbit of the automorphism group
    of R's weak configuration, and there are at least two such nodes."""
    rest = [v for v in R.nodes if v != centre]
    if len(rest) < 2:
        return False
    W = R.weak()
    orbit = {phi(rest[0]) for phi in automorphisms(W, include_identity=True)}
    return set(rest) <= orbit


def orbit_entry(trace: dict) -> Configuration | None:
    """The last configuration before the end of ``trace`` with no pending move in which the robots
    off the final state's most crowded node form one orbit (:func:`one_orbit_off`); None if none."""
    centre = crowded_node(final_configuration(trace))
    states = [Configuration([tuple(p) for p in trace["initial"]])]
    quiet = [True]
    for e in trace.get("events") or []:
        states.append(Configuration([tuple(p) for p in e["configuration"]]))
        quiet.append(not _pending_after(e))
    for R, ok in zip(reversed(states[:-1]), reversed(quiet[:-1])):
        if ok and centre in R and one_orbit_off(R, centre):
            return R
    return None


def _pending_after(event: dict) -> bool:
    """Whether some robot holds a pending move after ``event`` (each event of a trace lists the
    pending moves that follow it; rounds leave none)."""
    return bool(event.get("pending"))


def ungatherable_state_check(view, _anchor) -> str | None:
    """A state with no pending move whose weak configuration has a partitive automorphism.

    Theorem 2 applied to what the robots perceive: if phi is partitive for lambda, the adversary
    activates every robot in every round (an SSYNC, hence ASYNC, fair schedule) with frames
    related by phi, so the robots on v and on phi(v) move symmetrically; a single robot stays
    single and a multiplicity stays one, so lambda stays phi-invariant and the robots never
    gather on one node, which phi would have to fix."""
    if view.has_pending() or len(view.counts) < 2:
        return None
    W = view.config().weak()
    certs = partitive_certificates(W)
    if certs:
        return f"the weak configuration has a partitive automorphism ({certs[0]['kind']}): no algorithm gathers from it"
    return None


UNGATHERABLE_STATE = StateProperty("ungatherable-state", ungatherable_state_check,
                                   description="no quiet reachable state is partitive for lambda (Theorem 2)")


def reach_ungatherable(R: Configuration) -> dict | None:
    """Inside :func:`checker_worker`: the shortest execution of the worker's model from R into an
    :data:`UNGATHERABLE_STATE`, replayed by :func:`verifier.modelcheck.trace.replay` (which re-checks
    the last state with the plain definitions); None if every reachable quiet state is
    non-partitive, ``{"unknown": ...}`` if the state bound stopped the search first."""
    from . import sweep
    from .select import make_checker
    from .trace import build_trace, replay

    w = sweep._WORKER
    name = UNGATHERABLE_STATE.name
    ch = make_checker(w.get("engine", sweep.DEFAULT_ENGINE), w["model"], w["scheduler"], properties=[],
                      claims=[UNGATHERABLE_STATE], max_states=w["max_states"], options=w["options"], oracle=w["oracle"])
    res = ch.run(R)
    v = next((v for v in res.violations if v.property == name), None)
    if v is None:
        return None if res.complete else {"unknown": f"state bound {w['max_states']} reached"}
    tr = build_trace(v, R, w["model"], w["scheduler"], w["options"], w["name"], anchors=res.anchors, claim=name,
                     oracle=w["oracle"], claim_properties={name: UNGATHERABLE_STATE})
    rep = replay(tr, w["model"], claim_properties={name: UNGATHERABLE_STATE})
    S = final_configuration(tr)
    out = {"events": len(tr["events"]), "state": config_key(S), "shape": shape(S), "confirmed": rep.confirmed}
    entry = orbit_entry(tr)
    if entry is not None:
        out["orbit_entry"] = {"state": config_key(entry), "shape": shape(entry)}
    if w.get("turning_points") and rep.confirmed:
        out["turning_point"] = losing_look(tr, w["turning_points"])
    return out


def losing_look(trace: dict, max_states: int, multiplicity_on_target: bool = False) -> dict:
    """Where ``trace`` loses (:func:`verifier.modelcheck.endgame.turning_point`, each decided
    state's game bounded by ``max_states``): the events before the last state from which some
    algorithm gathers and before the first after it from which none does, and the Look between
    them (its rule, the event in words); ``undecided`` when a bound stopped the walk back first.
    ``multiplicity_on_target``: "gathers" also demands no multiplicity off the min-max nodes of
    C(0) (never on two), for a trace into a multiplicity off the target."""
    from .endgame import turning_point
    from .trace import describe_event

    tp = turning_point(trace, max_states=max_states, timeout_s=120.0, multiplicity_on_target=multiplicity_on_target)
    out = {"last_yes": tp.last_yes, "first_no": tp.first_no, "decided": len(tp.decided)}
    if tp.event is not None:
        out.update(rule=tp.event.get("rule"), look=describe_event(tp.event))
    else:
        out["undecided"] = True
    return out


def _turning_point_budget() -> int:
    """The game bound of the turning points asked of the current :func:`checker_worker` (0: none)."""
    from . import sweep

    return sweep._WORKER.get("turning_points") or 0


def mechanism(line: dict, traces: list[dict], ungatherable: dict | None = None) -> dict:
    """The mechanism record of one violating configuration from its shortest traces."""
    out = {"config": line["config"], "class": line["class"],
           "failures": {p: sorted(set(k)) for p, k in sorted((line.get("violations") or {}).items())}}
    dead = next((t for t in traces if t["property"] == "gathering" and t["kind"] == "dead-end"), None)
    if dead is not None:
        D = final_configuration(dead)
        out["dead_end"] = {"events": len(dead.get("events") or []), "state": config_key(D), "shape": shape(D),
                           "kind": dead_state_kind(D)}
        entry = orbit_entry(dead)
        if entry is not None:
            out["dead_end"]["orbit_entry"] = {"state": config_key(entry), "shape": shape(entry)}
    if ungatherable is not None:
        out["ungatherable"] = ungatherable
    mult = next((t for t in traces if t["property"] == "multiplicity"), None)
    budget = _turning_point_budget()
    if mult is not None and budget and mult.get("scheduler") == "async" and set(out["failures"]) == {"multiplicity"}:
        # a configuration the model gathers but through a multiplicity off the target: where
        # that multiplicity becomes unavoidable for every algorithm (the other failing records
        # have the turning point of their trace into an ungatherable state, when they reach one)
        out["multiplicity_turning_point"] = losing_look(mult, budget, multiplicity_on_target=True)
    frozen = frozen_axis_certificate_found(parse_config(line["config"]))
    if frozen is not None:
        out["frozen_axis"] = frozen.describe()
    out["label"] = label(out)
    return out


def label(rec: dict) -> str:
    """A one-line name of the mechanism (the table's row)."""
    if rec.get("frozen_axis"):
        return "no algorithm can pass every property (frozen-axis certificate of C(0))"
    u = rec.get("ungatherable")
    if u is not None and u.get("confirmed"):
        via = " through a one-orbit state" if "orbit_entry" in u else ""
        return f"reaches an ungatherable (partitive) state{via}"
    d = rec.get("dead_end")
    if d is not None:
        if d["events"] == 0:
            return "dead end at C(0)"
        via = " after a one-orbit state" if "orbit_entry" in d else ""
        what = "an ungatherable state (partitive)" if d["kind"] == "partitive" else "a state without certificate"
        return f"dead end in {what}{via}"
    kinds = rec["failures"]
    if "gathering" in kinds:
        return "fair cycle"
    return "state property only: " + ", ".join(sorted(kinds))


# -- a sweep file -----------------------------------------------------------------------------
def violating_lines(path: str) -> list[dict]:
    """The lines of a sweep file whose verdict is ``violation``, in file order."""
    with open_text(path) as fh:
        return [ln for ln in map(json.loads, filter(str.strip, fh)) if ln.get("verdict") == "violation"]


@contextmanager
def checker_worker(model: str, options: dict | None = None, scheduler: str = "async", max_states: int = 200_000):
    """The sweep's worker set up in this process for ``model`` (as a sweep's worker runs it), torn
    down afterwards."""
    from .sweep import _WORKER, _init_worker

    _init_worker(model, dict(options or {}), scheduler, max_states, None)
    try:
        yield
    finally:
        _WORKER.clear()


def recheck(line: dict) -> dict:
    """The mechanism of one sweep line, re-checked inside :func:`checker_worker` (its verdict and
    violations must come back; if they do not, the record says so under ``"mismatch"``).  The
    record names the model and options it was made with (``"model"``)."""
    from . import sweep

    R = parse_config(line["config"])
    again = sweep.check_configuration(R)
    rec = mechanism(line, again.get("traces") or [], reach_ungatherable(R))
    rec["model"] = {"name": sweep._WORKER["name"], "options": dict(sweep._WORKER["options"])}
    if again["verdict"] != line["verdict"] or again.get("violations") != line.get("violations"):
        rec["mismatch"] = {"verdict": again["verdict"], "violations": again.get("violations")}
    return rec


def classify(path: str, model: str, options: dict | None = None, scheduler: str = "async", out: str | None = None,
             max_states: int = 200_000, progress=None, turning_points: int = 0) -> list[dict]:
    """The mechanism of every violating configuration of the sweep file ``path``
    (:func:`recheck`).  With ``out`` (gzipped if it ends in ``.gz``), records are appended as they are made and the ones already
    there are kept (resume).  ``turning_points`` > 0: also the losing Look of each trace into an
    ungatherable state (:func:`losing_look`, games bounded by that many states)."""
    done = {}
    if out and os.path.exists(out):
        with open_text(out) as fh:
            done = {r["config"]: r for r in map(json.loads, filter(str.strip, fh))}
        want = {"name": model, "options": dict(options or {})}
        other = next((r["model"] for r in done.values() if r.get("model", want) != want), None)
        if other is not None:
            raise ValueError(f"{out} holds records made with model {other['name']} and options {other['options']}, "
                             f"not {want['options']}: write to another file")
    records = []
    fh = open_text(out, "a") if out else None
    try:
        with checker_worker(model, options, scheduler, max_states):
            from .sweep import _WORKER

            _WORKER["turning_points"] = turning_points
            for i, line in enumerate(violating_lines(path)):
                rec = done.get(line["config"])
                if rec is None:
                    rec = recheck(line)
                    if fh:
                        fh.write(json.dumps(rec, sort_keys=True) + "\n")
                        fh.flush()
                records.append(rec)
                if progress:
                    progress(i + 1)
    finally:
        if fh:
            fh.close()
    return records


def record_orbit_entry(rec: dict) -> dict | None:
    """The one-orbit state of a record: on its trace into an ungatherable state if it has one,
    else on its dead end's."""
    for part in ("ungatherable", "dead_end"):
        e = (rec.get(part) or {}).get("orbit_entry")
        if e:
            return e
    return None


def _tally(rows: dict, key: str, rec: dict) -> None:
    row = rows.setdefault(key, {"count": 0, "first": None, "classes": Counter()})
    row["count"] += 1
    row["classes"][rec["class"]] += 1
    row["first"] = row["first"] or rec["config"]


def _rows(rows: dict, name: str) -> list[dict]:
    return sorted(({name: k, "count": v["count"], "first": v["first"], "classes": dict(sorted(v["classes"].items()))}
                   for k, v in rows.items()), key=lambda r: (-r["count"], r[name]))


def summarise_mechanisms(records: Iterable[dict]) -> dict:
    """Counts by label; by the shape of the ungatherable state reached, of the dead state and of
    the one-orbit state passed last (:func:`record_orbit_entry`); each row with its first configuration in
    the order given and its count per class."""
    labels: Counter = Counter()
    ungatherable: dict = {}
    dead: dict = {}
    entries: dict = {}
    losing: dict = {}
    losing_mult: dict = {}
    for r in records:
        labels[r["label"]] += 1
        tm = r.get("multiplicity_turning_point")
        if tm:
            _tally(losing_mult, tm.get("rule") or "(undecided: a game bound)", r)
        u = r.get("ungatherable")
        if u and u.get("confirmed"):
            _tally(ungatherable, u["shape"], r)
            tp = u.get("turning_point")
            if tp:
                _tally(losing, tp.get("rule") or "(undecided: a game bound)", r)
        if r.get("dead_end"):
            _tally(dead, r["dead_end"]["shape"], r)
        e = record_orbit_entry(r)
        if e:
            _tally(entries, e["shape"], r)
    return {"labels": dict(labels.most_common()), "ungatherable": _rows(ungatherable, "shape"),
            "dead": _rows(dead, "shape"), "entries": _rows(entries, "shape"), "losing": _rows(losing, "shape"),
            "losing_multiplicity": _rows(losing_mult, "shape")}


def _table(rows: list[dict], head: str, limit: int) -> list[str]:
    out = [f"| {head} | configurations | by class | first configuration |", "|---|---|---|---|"]
    for r in rows[:limit]:
        cls = ", ".join(f"{c} {n}" for c, n in r["classes"].items())
        out.append(f"| `{r['shape']}` | {r['count']} | {cls} | `{r['first']}` |")
    if len(rows) > limit:
        out.append(f"| ({len(rows) - limit} more) | {sum(r['count'] for r in rows[limit:])} | | |")
    return out


def mechanism_tables(summary: dict, limit: int = 15) -> list[str]:
    """The Markdown tables of :func:`summarise_mechanisms`, as lines: the labels, then the shapes
    (up to the grid's symmetries and translations, ``*`` a multiplicity), ``limit`` rows each."""
    out = ["| mechanism | configurations |", "|---|---|"]
    out += [f"| {k} | {v} |" for k, v in summary["labels"].items()]
    for key, head, words in (("ungatherable", "ungatherable state", "Ungatherable (partitive) states reached first"),
                             ("losing", "rule of the losing Look",
                              "The model's losing decision on the trace into the ungatherable state (the Look after "
                              "the last state from which some algorithm gathers, `verify endgame --trace`), by rule"),
                             ("losing_multiplicity", "rule of the losing Look",
                              "The model's losing decision on the trace into a multiplicity off the target (the Look "
                              "after the last state from which some algorithm gathers with multiplicities only on a "
                              "min-max node of C(0), `verify endgame --trace --multiplicity-on-target`), by rule"),
                             ("entries", "one-orbit state", "One-orbit states passed last before the end of the trace"),
                             ("dead", "dead state", "Dead states of the shortest dead ends")):
        if summary.get(key):
            out += ["", f"{words}:", ""] + _table(summary[key], head, limit)
    return out


def render_mechanisms(summary: dict, title: str, limit: int = 15) -> str:
    """The page ``verify failures --report`` writes."""
    total = sum(summary["labels"].values())
    head = [f"# {title}", "", f"{total} violating configurations, each re-checked; their shortest traces read back "
            "(`verify failures`). Shapes are up to the grid's symmetries and translations; `*` marks a multiplicity.", ""]
    return "\n".join(head + mechanism_tables(summary, limit)) + "\n"
