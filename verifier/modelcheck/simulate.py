"""``verify simulate``: random fair schedules, for sizes beyond exhaustive search.

Like TLC's simulation mode: each run follows one random execution, with the adversary's
choices (which robot acts, its frame, how long a pending move is held back) drawn from a
seeded random generator, so a run is reproducible from ``--seed``.

Fairness by construction: the schedule is cut into *rounds*; within a round the scheduler
mostly activates robots that have not yet completed a Look-Compute-Move cycle in it (and now
and then any robot, to mix in adversarial interleavings); a round ends when every robot has
completed a cycle.  Pending moves are held back: an owed robot holding one is picked with a
lower weight than an idle one.

Checked on every state of the run: the safety properties of the checker (optimality,
never-U, multiplicity); at every round end: a dead end (nothing can move, not final) and a
*lasso*: a state seen at an earlier round end, up to a grid symmetry (positions and pending
moves).  Between two round ends every robot has completed a cycle, so the loop is a fair
cycle and repeating it is an infinite fair execution; since it avoids final states (the run
would have stopped), gathering fails.  A run that reaches ``--max-steps`` without any of
these is ``undecided``, never a pass.  Violations come with traces in the format of
:mod:`verifier.modelcheck.trace`, which replay.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

from models.base import Snapshot, to_global
from .engine import FRAME_NAMES, Oracle, builtin_properties, canonical, initial_context, multiplicities
from ..paper.configuration import Configuration
from ..paper.grid import SYMMETRIES
from .trace import FORMAT, _plain_view


@dataclass
class RunOutcome:
    run: int
    seed: int
    initial: list
    outcome: str  # "gathered", "violation", "undecided"
    steps: int
    rounds: int
    property: str | None = None
    kind: str | None = None
    message: str | None = None
    trace: dict | None = None

    def to_json(self) -> dict:
        d = {"run": self.run, "seed": self.seed, "initial": self.initial, "outcome": self.outcome, "steps": self.steps,
             "rounds": self.rounds}
        if self.outcome == "violation":
            d.update(property=self.property, kind=self.kind, message=self.message, trace=self.trace)
        return d


def random_configuration(rng: random.Random, robots: int, box: int) -> Configuration:
    cells = [(x, y) for y in range(box) for x in range(box)]
    if robots > len(cells):
        raise ValueError(f"{robots} robots do not fit on distinct nodes of a {box} x {box} box")
    return Configuration(rng.sample(cells, robots))


def simulate_one(model, initial: Configuration, scheduler: str, seed: int, max_steps: int = 2000,
                 model_name: str = "model", options: dict | None = None, oracle: Oracle | None = None,
                 run: int = 0) -> RunOutcome:
    rng = random.Random(seed)
    options = dict(options or {})
    oracle = oracle or Oracle(model)
    ctx = initial_context(initial, scheduler, options)
    props = [p for p in builtin_properties() if p.applies is None or p.applies(ctx)]
    robots = [[x, y, 0, 0, 0, 0] for x, y in initial.robots()]
    n = len(robots)
    events: list = []
    seen: dict = {}
    owed = set(range(n))
    rounds = 0

    def config():
        return Configuration(multiplicities(robots))

    def decide(cfg, rid, f):
        x, y = robots[rid][0], robots[rid][1]
        dec = oracle.decide(Snapshot.take(cfg, (x, y), SYMMETRIES[f]).cells)
        return to_global((x, y), SYMMETRIES[f], dec.move), dec.rule

    def snapshot_key():
        return canonical([(r[0], r[1], r[2], r[3], 0, 0) for r in robots])

    def pending():
        return [{"robot": i, "node": [r[0], r[1]], "destination": [r[0] + r[2], r[1] + r[3]]}
                for i, r in enumerate(robots) if r[2] or r[3]]

    def trace(prop, kind, msg, loop_start=None):
        return {"format": FORMAT, "model": model_name, "options": options, "scheduler": scheduler, "property": prop,
                "kind": kind, "message": msg, "claim": None, "initial": [[x, y] for x, y in initial.robots()],
                "k": ctx.k, "events": list(events), "loop_start": loop_start, "seed": seed}

    def outcome(result, **kw):
        return RunOutcome(run, seed, [[x, y] for x, y in initial.robots()], result, len(events), rounds, **kw)

    def stuck(cfg):
        if any(r[2] or r[3] for r in robots):
            return False
        return all(all(decide(cfg, rid, f)[0] == (robots[rid][0], robots[rid][1]) for f in range(8))
                   for rid in {(r[0], r[1]): i for i, r in enumerate(robots)}.values())

    seen[snapshot_key()] = 0
    for step in range(max_steps):
        cfg = config()
        if scheduler == "async":
            pool = list(owed) if owed and rng.random() < 0.8 else list(range(n))
            weights = [0.35 if (robots[i][2] or robots[i][3]) else 1.0 for i in pool]
            rid = rng.choices(pool, weights)[0]
            r = robots[rid]
            if r[2] or r[3]:
                src = (r[0], r[1])
                r[0], r[1], r[2], r[3], r[4] = r[0] + r[2], r[1] + r[3], 0, 0, r[4] + 1
                done = [rid]
                ev = {"kind": "move", "robot": rid, "node": list(src), "destination": [r[0], r[1]]}
            else:
                f = rng.randrange(8)
                dest, rule = decide(cfg, rid, f)
                if dest == (r[0], r[1]):
                    done = [rid]
                else:
                    r[2], r[3] = dest[0] - r[0], dest[1] - r[1]
                    done = []
                ev = {"kind": "look", "robot": rid, "node": [r[0], r[1]], "frame": FRAME_NAMES[f],
                      "destination": list(dest), "rule": rule}
        else:
            if scheduler == "fsync":
                act = list(range(n))
            else:
                act = [i for i in range(n) if rng.random() < (0.6 if i in owed else 0.25)]
                if not act:
                    act = [rng.choice(sorted(owed) or list(range(n)))]
            plan, acts = [], []
            for rid in act:
                f = rng.randrange(8)
                dest, rule = decide(cfg, rid, f)
                plan.append((rid, dest))
                acts.append({"robot": rid, "node": [robots[rid][0], robots[rid][1]], "frame": FRAME_NAMES[f],
                             "destination": list(dest), "rule": rule})
            for rid, dest in plan:
                r = robots[rid]
                if dest != (r[0], r[1]):
                    r[4] += 1
                r[0], r[1] = dest
            done = act
            ev = {"kind": "round", "activations": acts}
        ev["step"] = step + 1
        ev["configuration"] = [[x, y] for x, y in config().robots()]
        ev["pending"] = pending()
        events.append(ev)
        owed.difference_update(done)
        view = _plain_view(model, robots, ctx, scheduler, oracle)
        for p in props:
            msg = p.check(view, ())
            if msg:
                return outcome("violation", property=p.name, kind="state", message=msg, trace=trace(p.name, "state", msg))
        if owed:
            continue
        # end of a round: every robot has completed a cycle since the last round end
        rounds += 1
        owed = set(range(n))
        cfg = config()
        if stuck(cfg):
            if len(cfg) == 1:
                return outcome("gathered")
            msg = "a reachable configuration that is not final and from which no robot ever moves"
            return outcome("violation", property="gathering", kind="dead-end", message=msg,
                           trace=trace("gathering", "dead-end", msg))
        key = snapshot_key()
        if key in seen:
            msg = ("a fair cycle (every robot completes a Look-Compute-Move cycle in it) that never reaches a final "
                   "configuration")
            return outcome("violation", property="gathering", kind="fair-cycle", message=msg,
                           trace=trace("gathering", "fair-cycle", msg, loop_start=seen[key]))
        seen[key] = len(events)
    return outcome("undecided")


def simulate(model, scheduler: str, runs: int, seed: int, initial: Configuration | None = None,
             robots: int | None = None, box: int | None = None, max_steps: int = 2000, model_name: str = "model",
             options: dict | None = None, progress=None) -> list[RunOutcome]:
    """``runs`` runs; run i uses seed ``seed * 1_000_003 + i`` (and, without ``initial``, a
    random configuration of ``robots`` robots in the ``box`` drawn from the same seed)."""
    oracle = Oracle(model)
    out = []
    for i in range(runs):
        s = seed * 1_000_003 + i
        init = initial if initial is not None else random_configuration(random.Random(s), robots, box)
        out.append(simulate_one(model, init, scheduler, s, max_steps, model_name, options, oracle, run=i))
        if progress:
            progress()
    return out
