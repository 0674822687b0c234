"""Counterexample traces: the JSON format, ASCII rendering, and replay.

Format (``"format": "minmax-verify-trace/1"``)::

    {"format", "model", "options", "scheduler", "property", "kind", "message", "claim",
     "initial": [[x, y], ...],          # C(0), robots numbered 0.. in this order
     "k": radius of C(0),
     "events": [{"step", "kind": "look" | "move" | "round",
                 "robot", "node", "frame", "destination",      # look / move
                 "rule", "class", "phase", "target",           # look: what the model reported
                 "activations": [{"robot", "node", "frame", "destination",
                                  "rule", "class", "phase", "target"}, ...],  # round
                 "configuration": [[x, y], ...],               # after the event
                 "pending": [{"robot", "node", "destination"}, ...]}, ...],
     "loop_start": int | null}          # fair cycle: events[loop_start:] is the loop

``rule``, ``class``, ``phase`` and ``target`` are what the model's Compute step reported
(:class:`models.base.Decision`; ``target`` in C(0)'s coordinates, null when the model names
none).  Traces written before ``class``, ``phase`` and ``target`` were recorded lack them;
:func:`replay` does not read them, so it replays old and new traces alike.

``kind`` is ``state`` (the state after the last event breaks a safety property),
``dead-end`` (nothing can move after the last event, and it is not final) or ``fair-cycle``
(the state after ``events[:loop_start]`` and the state after all events are images of each
other under a grid automorphism, and every robot completes a Look-Compute-Move cycle in the
loop).  Robots are anonymous for the algorithm; the numbers only let a replay follow them.

:func:`build_trace` turns a checker path (canonical coordinates) into such a trace in the
coordinates of C(0); :func:`replay` re-executes a trace with the model, event by event, using
only :class:`models.base.Snapshot` and :func:`models.base.to_global`, and re-checks the
violation with the plain definitions.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Mapping

from models.base import Snapshot, to_global
from .engine import (
    FRAME_NAMES,
    MATS,
    Oracle,
    RunContext,
    StateProperty,
    StateView,
    builtin_properties,
    canonical_with_transform,
    initial_context,
    multiplicities,
    relative_view,
)
from ..paper.configuration import Configuration
from ..paper.grid import BY_NAME, SYMMETRIES, Node

FORMAT = "minmax-verify-trace/1"


class TraceError(ValueError):
    """A trace that cannot be read or does not replay (one-line message)."""


def _mat_index(m) -> int:
    return MATS.index(m)


def _compose(f, g):
    """Matrix of f o g (apply g first)."""
    a, b, c, d = f
    e, f2, g2, h = g
    return (a * e + b * g2, a * f2 + b * h, c * e + d * g2, c * f2 + d * h)


def _apply(m, v):
    a, b, c, d = m
    return (a * v[0] + b * v[1], c * v[0] + d * v[1])


class _Robots:
    """Labelled robots for rebuilding a trace: id -> [x, y, dx, dy, moves, bit]."""

    def __init__(self, initial: Configuration):
        self.r = [[x, y, 0, 0, 0, 0] for x, y in initial.robots()]

    def records(self, cap: int, bits: bool):
        return [(x, y, dx, dy, min(mv, cap), bt if bits else 0) for x, y, dx, dy, mv, bt in self.r]

    def counts(self) -> dict:
        return multiplicities(self.r)

    def config(self) -> Configuration:
        return Configuration(self.counts())

    def pending(self) -> list:
        return [
            {"robot": i, "node": [x, y], "destination": [x + dx, y + dy]}
            for i, (x, y, dx, dy, _, _) in enumerate(self.r)
            if dx or dy
        ]


def build_trace(violation, initial: Configuration, model, scheduler: str, options: dict,
                model_name: str, anchors: tuple = (), claim: str | None = None, oracle: Oracle | None = None,
                claim_properties: Mapping[str, StateProperty] | None = None) -> dict:
    """The trace of a checker :class:`~verifier.modelcheck.engine.Violation` in C(0)'s coordinates.

    ``claim`` names the algorithm claim the violation refutes (recorded in the trace);
    ``claim_properties`` maps claim ids to their checker properties, to re-check a violated claim's
    property (the caller has them: this layer does not import ``specs/``).

    The checker finds a violation in a canonical (reduced) state, so the nodes its message names
    are in that state's coordinates.  The message is recomputed here on the rebuilt last state, in
    C(0)'s coordinates, and written back to ``violation.message``: every message the tool prints
    or stores then names nodes where the trace puts them (issue 18, item 1)."""
    from ..paper.definitions import radius

    oracle = oracle or Oracle(model)
    k = radius(initial)
    cap = k + 1
    rob = _Robots(initial)
    events = []
    bits_from = violation.bits_from
    for j, (key, ev) in enumerate(violation.path):
        bits = bits_from is not None and j >= bits_from
        if bits_from is not None and j == bits_from:
            for r in rob.r:
                r[5] = 0
        ckey, gi, t = canonical_with_transform(rob.records(cap, bits), _concrete_anchor(anchors))
        if ckey != key:
            raise AssertionError(f"trace rebuild diverged at event {j}")
        G = MATS[gi]
        Ginv = (G[0], G[2], G[1], G[3])
        recs = key[0]

        def robot_of(i):
            x, y, dx, dy, mv, bt = recs[i]
            p = _apply(Ginv, (x + t[0], y + t[1]))
            dd = _apply(Ginv, (dx, dy))
            for rid, (rx, ry, rdx, rdy, rmv, rbt) in enumerate(rob.r):
                if (rx, ry) == p and (rdx, rdy) == dd and min(rmv, cap) == mv and (not bits or rbt == bt) and rid not in used:
                    return rid
            raise AssertionError(f"trace rebuild: no robot matches event {j}")

        def frame_of(f):
            return _mat_index(_compose(MATS[f], G))

        config = rob.config()
        used: set = set()
        if ev[0] == "look":
            rid = robot_of(ev[1])
            fr = frame_of(ev[2])
            x, y = rob.r[rid][0], rob.r[rid][1]
            dec = model.compute(Snapshot.take(config, (x, y), SYMMETRIES[fr]))
            dest = to_global((x, y), SYMMETRIES[fr], dec.move)
            if dest == (x, y):
                rob.r[rid][5] = 1
            else:
                rob.r[rid][2], rob.r[rid][3] = dest[0] - x, dest[1] - y
            entry = {"kind": "look", "robot": rid, "node": [x, y], "frame": FRAME_NAMES[fr], "destination": list(dest),
                     **_reported(dec, (x, y), fr)}
        elif ev[0] == "move":
            rid = robot_of(ev[1])
            r = rob.r[rid]
            src = (r[0], r[1])
            r[0], r[1], r[2], r[3], r[4], r[5] = r[0] + r[2], r[1] + r[3], 0, 0, r[4] + 1, 1
            entry = {"kind": "move", "robot": rid, "node": list(src), "destination": [r[0], r[1]]}
        else:
            acts = []
            plan = []
            for i, f in ev[1]:
                rid = robot_of(i)
                used.add(rid)
                if f is None:
                    continue
                fr = frame_of(f)
                x, y = rob.r[rid][0], rob.r[rid][1]
                dec = model.compute(Snapshot.take(config, (x, y), SYMMETRIES[fr]))
                dest = to_global((x, y), SYMMETRIES[fr], dec.move)
                plan.append((rid, dest))
                acts.append({"robot": rid, "node": [x, y], "frame": FRAME_NAMES[fr], "destination": list(dest),
                             **_reported(dec, (x, y), fr)})
            for rid, dest in plan:
                r = rob.r[rid]
                if dest != (r[0], r[1]):
                    r[4] += 1
                r[0], r[1], r[5] = dest[0], dest[1], 1
            entry = {"kind": "round", "activations": acts}
        if bits and all(r[5] for r in rob.r):
            for r in rob.r:
                r[5] = 0
        entry["step"] = j + 1
        entry["configuration"] = [[x, y] for x, y in rob.config().robots()]
        entry["pending"] = rob.pending()
        events.append(entry)
    if violation.final_key is not None:
        bits = bits_from is not None
        ckey, _, _ = canonical_with_transform(rob.records(cap, bits), _concrete_anchor(anchors))
        if ckey != violation.final_key:
            raise AssertionError("trace rebuild: the last state is not the violating state")
    message = violation.message
    if violation.kind == "state":
        # re-check the violating state with the plain property, in C(0)'s coordinates
        ctx = initial_context(initial, scheduler, options)
        prop = _property(violation.property, claim, claim_properties)
        anchor = tuple(sorted(prop.anchor(initial))) if prop.anchor else ()
        view = _plain_view(model, rob.r, ctx, scheduler, oracle)
        message = prop.check(view, anchor)
        if not message:
            raise AssertionError(f"trace rebuild: the last state does not violate {violation.property}")
        violation.message = message
    return {
        "format": FORMAT,
        "model": model_name,
        "options": dict(options),
        "scheduler": scheduler,
        "property": violation.property,
        "kind": violation.kind,
        "message": message,
        "claim": claim,
        "initial": [[x, y] for x, y in initial.robots()],
        "k": k,
        "events": events,
        "loop_start": violation.loop_start,
    }


def _reported(dec, node: Node, frame: int) -> dict:
    """What the model reported at a Look (its :class:`models.base.Decision`): the rule that
    fired, the class and phase it believes in, and its target in C(0)'s coordinates (the
    decision gives it in the robot's local frame); None where the model reports nothing."""
    target = to_global(node, SYMMETRIES[frame], dec.target) if dec.target is not None else None
    return {"rule": dec.rule, "class": dec.cls, "phase": dec.phase,
            "target": list(target) if target is not None else None}


def _concrete_anchor(anchors: tuple) -> tuple:
    return tuple(tuple(sorted(a)) for a in anchors)


# ---------------------------------------------------------------------------------------
# Rendering
# ---------------------------------------------------------------------------------------
_ARROW = {(1, 0): ">", (-1, 0): "<", (0, 1): "^", (0, -1): "v"}


def _picture(positions: list, pending: list, extent) -> str:
    counts: dict = {}
    for x, y in positions:
        counts[(x, y)] = counts.get((x, y), 0) + 1
    arrows = {}
    for p in pending:
        (x, y), (a, b) = p["node"], p["destination"]
        arrows[(x, y)] = _ARROW.get((a - x, b - y), "?")
    marks = {v: arrows[v] for v in arrows if counts.get(v) == 1}
    xmin, ymin, xmax, ymax = extent
    lines = []
    for y in range(ymax, ymin - 1, -1):
        row = []
        for x in range(xmin, xmax + 1):
            c = counts.get((x, y), 0)
            if c >= 2:
                row.append(str(c) if c <= 9 else "#")
            elif c == 1:
                row.append(marks.get((x, y), "o"))
            else:
                row.append(".")
        lines.append("".join(row))
    return "\n".join(lines)


def render_trace(trace: dict) -> str:
    """ASCII frames: C(0), then one frame per event (``o`` idle robot, ``> < ^ v`` a robot
    holding a pending move in that direction, digits a multiplicity)."""
    pts = [tuple(p) for p in trace["initial"]]
    for e in trace["events"]:
        pts += [tuple(p) for p in e["configuration"]]
    xs = [p[0] for p in pts]
    ys = [p[1] for p in pts]
    extent = (min(xs), min(ys), max(xs), max(ys))
    out = [f"{trace['property']} ({trace['kind']}): {trace['message']}",
           f"model {trace['model']}, scheduler {trace['scheduler']}, k = {trace['k']}, {len(trace['events'])} events",
           "", "C(0):", _picture(trace["initial"], [], extent)]
    for i, e in enumerate(trace["events"]):
        if trace.get("loop_start") is not None and i == trace["loop_start"]:
            out.append("")
            out.append("---- the loop starts here (it returns to this state up to a grid symmetry) ----")
        out.append("")
        out.append(f"{e['step']}. {describe_event(e)}")
        out.append(_picture(e["configuration"], e["pending"], extent))
    return "\n".join(out)


def describe_event(e: dict) -> str:
    if e["kind"] == "look":
        what = "null move" if e["node"] == e["destination"] else f"pending move to {tuple(e['destination'])}"
        return f"robot {e['robot']} on {tuple(e['node'])} looks (frame {e['frame']}, rule {e.get('rule')}): {what}"
    if e["kind"] == "move":
        return f"robot {e['robot']} moves {tuple(e['node'])} -> {tuple(e['destination'])}"
    parts = [f"{a['robot']}@{tuple(a['node'])}->{tuple(a['destination'])} [{a['frame']}]" for a in e["activations"]]
    return "round: " + (", ".join(parts) if parts else "no robot moves")


# ---------------------------------------------------------------------------------------
# Replay
# ---------------------------------------------------------------------------------------
@dataclass
class ReplayResult:
    confirmed: bool
    reason: str
    events: int

    def to_json(self) -> dict:
        return {"confirmed": self.confirmed, "reason": self.reason, "events": self.events}


def load_trace(path: str) -> dict:
    try:
        with open(path, encoding="utf-8") as fh:
            data = json.load(fh)
    except OSError as exc:
        raise TraceError(f"cannot read {path}: {exc.strerror}") from None
    except json.JSONDecodeError as exc:
        raise TraceError(f"{path} is not JSON: {exc.msg} at line {exc.lineno}") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise TraceError(f"{path} is not a trace (expected \"format\": \"{FORMAT}\")")
    for f in ("initial", "events", "property", "kind", "model", "scheduler"):
        if f not in data:
            raise TraceError(f"{path}: the trace has no {f!r}")
    return data


def _stays_everywhere(model, config: Configuration, v: Node) -> bool:
    return all(to_global(v, g, model.compute(Snapshot.take(config, v, g)).move) == v for g in SYMMETRIES)


def _is_final(model, robots) -> bool:
    config = Configuration(multiplicities(robots))
    return len(config) == 1 and not any(r[2] or r[3] for r in robots) and _stays_everywhere(model, config, config.nodes[0])


def _congruent(a, b) -> bool:
    """Two labelled-robot states equal up to a grid automorphism (positions and pending
    destinations; labels, counters and bits ignored)."""
    def norm(robots, g):
        pts = [(g((x, y)), g((x + dx, y + dy))) for x, y, dx, dy, _, _ in robots]
        mx = min(p[0][0] for p in pts)
        my = min(p[0][1] for p in pts)
        return sorted(((p[0][0] - mx, p[0][1] - my), (p[1][0] - mx, p[1][1] - my)) for p in pts)

    target = norm(b, SYMMETRIES[0])
    return any(norm(a, g) == target for g in SYMMETRIES)


def replay(trace: dict, model=None, claim_properties: Mapping[str, StateProperty] | None = None) -> ReplayResult:
    """Re-execute ``trace`` with the model and re-check its violation.  ``claim_properties``: the
    checker properties of the algorithm claims by claim id, for a trace of a claim
    (:func:`verifier.report.catalogue.claim_properties`)."""
    from models.registry import load_model

    if model is None:
        model = load_model(trace["model"], trace.get("options") or {})
    try:
        initial = Configuration([tuple(p) for p in trace["initial"]])
    except (TypeError, ValueError):
        raise TraceError("the trace's initial configuration is malformed") from None
    if initial.has_multiplicity():
        raise TraceError("the trace's initial configuration has a multiplicity")
    robots = [[x, y, 0, 0, 0, 0] for x, y in initial.robots()]
    scheduler = trace["scheduler"]
    loop_start = trace.get("loop_start")
    states = [[r[:] for r in robots]]
    completed_from_loop: set = set()
    events = trace["events"]

    def look(rid, frame_name, config):
        if frame_name not in BY_NAME:
            raise TraceError(f"unknown frame {frame_name!r}")
        x, y, dx, dy, _, _ = robots[rid]
        if dx or dy:
            raise TraceError(f"robot {rid} looks while holding a pending move")
        g = BY_NAME[frame_name]
        dec = model.compute(Snapshot.take(config, (x, y), g))
        return to_global((x, y), g, dec.move)

    for i, e in enumerate(events):
        config = Configuration(multiplicities(robots))
        kind = e.get("kind")
        try:
            if kind == "look":
                if scheduler != "async":
                    return ReplayResult(False, f"event {i + 1}: a single look under {scheduler}", i)
                rid = e["robot"]
                if [robots[rid][0], robots[rid][1]] != list(e["node"]):
                    return ReplayResult(False, f"event {i + 1}: robot {rid} is not on {e['node']}", i)
                dest = look(rid, e["frame"], config)
                if list(dest) != list(e["destination"]):
                    return ReplayResult(False, f"event {i + 1}: the model now computes {dest}, the trace says {e['destination']}", i)
                if dest == (robots[rid][0], robots[rid][1]):
                    done = [rid]
                else:
                    robots[rid][2], robots[rid][3] = dest[0] - robots[rid][0], dest[1] - robots[rid][1]
                    done = []
            elif kind == "move":
                rid = e["robot"]
                r = robots[rid]
                if not (r[2] or r[3]):
                    return ReplayResult(False, f"event {i + 1}: robot {rid} has no pending move", i)
                if [r[0] + r[2], r[1] + r[3]] != list(e["destination"]):
                    return ReplayResult(False, f"event {i + 1}: robot {rid}'s pending move is not to {e['destination']}", i)
                r[0], r[1], r[2], r[3], r[4] = r[0] + r[2], r[1] + r[3], 0, 0, r[4] + 1
                done = [rid]
            elif kind == "round":
                plan = []
                acts = e.get("activations", [])
                if scheduler == "fsync" and len(acts) != len(robots):
                    return ReplayResult(False, f"event {i + 1}: an FSYNC round must activate every robot", i)
                if not acts:
                    return ReplayResult(False, f"event {i + 1}: a round activates no robot", i)
                for a in acts:
                    rid = a["robot"]
                    if [robots[rid][0], robots[rid][1]] != list(a["node"]):
                        return ReplayResult(False, f"event {i + 1}: robot {rid} is not on {a['node']}", i)
                    dest = look(rid, a["frame"], config)
                    if list(dest) != list(a["destination"]):
                        return ReplayResult(False, f"event {i + 1}: robot {rid} now computes {dest}, the trace says {a['destination']}", i)
                    plan.append((rid, dest))
                for rid, dest in plan:
                    r = robots[rid]
                    if dest != (r[0], r[1]):
                        r[4] += 1
                    r[0], r[1] = dest
                done = [rid for rid, _ in plan]
            else:
                return ReplayResult(False, f"event {i + 1}: unknown kind {kind!r}", i)
        except (KeyError, IndexError, TypeError):
            return ReplayResult(False, f"event {i + 1} is malformed", i)
        after = sorted(tuple(p) for p in e.get("configuration", []))
        now = sorted((r[0], r[1]) for r in robots)
        if after != now:
            return ReplayResult(False, f"event {i + 1}: the configuration after it differs from the trace", i)
        if loop_start is not None and i >= loop_start:
            completed_from_loop.update(done)
        states.append([r[:] for r in robots])

    n = len(events)
    prop, kind = trace["property"], trace["kind"]
    config = Configuration(multiplicities(robots))
    if kind == "dead-end":
        if any(r[2] or r[3] for r in robots):
            return ReplayResult(False, "not a dead end: a robot holds a pending move", n)
        for v in config.nodes:
            if not _stays_everywhere(model, config, v):
                return ReplayResult(False, f"not a dead end: the robot on {v} moves in some frame", n)
        if len(config) == 1:
            return ReplayResult(False, "not a dead end: the configuration is final", n)
        return ReplayResult(True, "dead end confirmed: no robot can move and the robots are not gathered", n)
    if kind == "fair-cycle":
        if loop_start is None or not (0 <= loop_start < n):
            return ReplayResult(False, "a fair-cycle trace needs a loop_start inside the events", n)
        if not _congruent(states[loop_start], states[n]):
            return ReplayResult(False, "the loop does not return to its first state up to a grid symmetry", n)
        missing = sorted(set(range(len(robots))) - completed_from_loop)
        if missing:
            return ReplayResult(False, f"unfair loop: robot {missing[0]} completes no cycle in it", n)
        for s in states[loop_start:]:
            if _is_final(model, s):
                return ReplayResult(False, "the loop passes through a final configuration", n)
        return ReplayResult(True, "fair cycle confirmed: every robot completes a cycle in the loop, which returns to "
                                  "its first state up to a grid symmetry and never reaches a final configuration", n)
    # state properties: rebuild a view of the last state and run the plain check
    ctx = initial_context(initial, scheduler, trace.get("options_checker") or {})
    prop_obj = _property(prop, trace.get("claim"), claim_properties)
    anchor = tuple(sorted(prop_obj.anchor(initial))) if prop_obj.anchor else ()
    view = _plain_view(model, robots, ctx, scheduler)
    msg = prop_obj.check(view, anchor)
    if msg:
        return ReplayResult(True, f"{prop} violation confirmed: {msg}", n)
    return ReplayResult(False, f"the last state does not violate {prop}", n)


def _property(name: str, claim: str | None, claim_properties: Mapping[str, StateProperty] | None = None):
    for p in builtin_properties():
        if p.name == name:
            return p
    if claim and claim_properties and claim in claim_properties:
        return claim_properties[claim]
    raise TraceError(f"unknown property {name!r}")


def _plain_view(model, robots, ctx: RunContext, scheduler: str, oracle: Oracle | None = None) -> StateView:
    oracle = oracle or Oracle(model)
    recs = tuple(tuple(r[:5]) + (0,) for r in robots)
    counts = multiplicities(recs)
    infos = {v: oracle.info(relative_view(counts, v)) for v in counts}
    idle = frozenset((r[0], r[1]) for r in recs if not (r[2] or r[3])) if scheduler == "async" else frozenset(counts)
    return StateView((recs, ()), recs, (), counts, infos, idle, ctx)
