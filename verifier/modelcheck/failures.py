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
* :func:`mechanism`: the record of one configuration: its failing properties, the shape of its
  dead state up to the grid's symmetries and translations, and its orbit entry;
* :func:`classify` / :func:`summarise_mechanisms`: a whole sweep file, and the table by shape.

``verify failures SWEEP.jsonl[.gz] --model M --out OUT.jsonl`` writes one line per violating
configuration (resumable) and ``--report OUT.md`` the tables.
"""

from __future__ import annotations

import json
import os
from collections import Counter, defaultdict
from contextlib import contextmanager
from typing import Iterable

from ..paper.configuration import Configuration, parse_config
from ..paper.impossibility import partitive_certificates
from ..paper.symmetry import automorphisms, canonical_form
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


def mechanism(line: dict, traces: list[dict]) -> dict:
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
    out["label"] = label(out)
    return out


def label(rec: dict) -> str:
    """A one-line name of the mechanism (the table's row)."""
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
    violations must come back; if they do not, the record says so under ``"mismatch"``)."""
    from . import sweep

    again = sweep.check_configuration(parse_config(line["config"]))
    rec = mechanism(line, again.get("traces") or [])
    if again["verdict"] != line["verdict"] or again.get("violations") != line.get("violations"):
        rec["mismatch"] = {"verdict": again["verdict"], "violations": again.get("violations")}
    return rec


def classify(path: str, model: str, options: dict | None = None, scheduler: str = "async", out: str | None = None,
             max_states: int = 200_000, progress=None) -> list[dict]:
    """The mechanism of every violating configuration of the sweep file ``path``
    (:func:`recheck`).  With ``out``, records are appended as they are made and the ones already
    there are kept (resume)."""
    done = {}
    if out and os.path.exists(out):
        with open(out, encoding="utf-8") as fh:
            done = {r["config"]: r for r in map(json.loads, filter(str.strip, fh))}
    records = []
    fh = open(out, "a", encoding="utf-8") if out else None
    try:
        with checker_worker(model, options, scheduler, max_states):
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


def summarise_mechanisms(records: Iterable[dict]) -> dict:
    """Counts by label, by (label, dead-state shape) and by orbit-entry shape, each with its
    first configuration in the order given."""
    by_label: Counter = Counter()
    by_shape: dict = defaultdict(lambda: {"count": 0, "first": None, "classes": Counter()})
    by_entry: dict = defaultdict(lambda: {"count": 0, "first": None})
    for r in records:
        by_label[r["label"]] += 1
        d = r.get("dead_end")
        if d:
            s = by_shape[(r["label"], d["shape"])]
            s["count"] += 1
            s["classes"][r["class"]] += 1
            s["first"] = s["first"] or r["config"]
            if "orbit_entry" in d:
                e = by_entry[d["orbit_entry"]["shape"]]
                e["count"] += 1
                e["first"] = e["first"] or r["config"]
    return {"labels": dict(by_label.most_common()),
            "shapes": sorted(({"label": k[0], "shape": k[1], "count": v["count"], "first": v["first"],
                               "classes": dict(sorted(v["classes"].items()))} for k, v in by_shape.items()),
                             key=lambda s: (-s["count"], s["shape"])),
            "entries": sorted(({"shape": k, **v} for k, v in by_entry.items()), key=lambda s: (-s["count"], s["shape"]))}


def render_mechanisms(summary: dict, title: str, limit: int = 15) -> str:
    """The Markdown tables of :func:`summarise_mechanisms`."""
    total = sum(summary["labels"].values())
    out = [f"# {title}", "", f"{total} violating configurations, each re-checked and reduced to its shortest traces.", "",
           "| mechanism | configurations |", "|---|---|"]
    out += [f"| {k} | {v} |" for k, v in summary["labels"].items()]
    out += ["", f"Dead states up to the grid's symmetries (the {limit} most frequent; `*` a multiplicity):", "",
            "| dead state | kind | configurations | by class | first configuration |", "|---|---|---|---|---|"]
    for s in summary["shapes"][:limit]:
        cls = ", ".join(f"{c} {n}" for c, n in s["classes"].items())
        out.append(f"| `{s['shape']}` | {s['label']} | {s['count']} | {cls} | `{s['first']}` |")
    if summary["entries"]:
        out += ["", f"One-orbit states the dead ends pass through last (the {limit} most frequent):", "",
                "| one-orbit state | configurations | first configuration |", "|---|---|---|"]
        out += [f"| `{e['shape']}` | {e['count']} | `{e['first']}` |" for e in summary["entries"][:limit]]
    return "\n".join(out) + "\n"
