"""The model's decisions, whose extra fields are built on first access, against decisions
built eagerly as the plain definition does (every field, the extras included), and a lazy
decision behaves as a plain :class:`models.base.Decision` (equality, hashing, replace)."""

from __future__ import annotations

import dataclasses
import random

from models.base import MOVES, STAY, Decision, LazyDecision, Snapshot
from models.gathering import GatheringModel, canonical_cells
from verifier.paper.configuration import Configuration
from verifier.paper.grid import SYMMETRIES


def eager_decision(plan, g, t) -> Decision:
    """The decision of the robot that g followed by t maps onto the plan's configuration,
    every field computed at once (the plain reading of the plan)."""
    ginv = g.inverse()

    def local(c):
        return ginv((c[0] - t[0], c[1] - t[1]))

    move, alternatives = STAY, []
    if t in plan.movers:
        groups = [[local(w) for w in grp] for grp in plan.movers[t]]
        move = min(groups[0], key=MOVES.index)
        alternatives = [w for grp in groups for w in grp]
    extra = dict(plan.extra)
    extra["selected"] = sorted(local(v) for v in plan.movers)
    extra["alternatives"] = alternatives
    extra["tied"] = len(plan.movers.get(t, [[None]])[0]) > 1
    return Decision(move=move, cls=plan.cls, phase=plan.phase,
                    target=local(plan.target) if plan.target is not None else None,
                    rule=plan.rule, note=plan.note, extra=extra)


def _configurations():
    rng = random.Random(11)
    cells = [(x, y) for x in range(5) for y in range(5)]
    out = [Configuration({(0, 0): 1, (2, 0): 1, (1, 1): 1, (0, 2): 1, (2, 2): 1})]  # symmetric
    for n in (5, 7, 9, 9, 9):
        for _ in range(6):
            counts: dict = {}
            for v in rng.sample(cells, n):
                counts[v] = 1
            if rng.random() < 0.3:
                v = rng.choice(list(counts))
                counts[v] = 2
            out.append(Configuration(counts))
    return out


def test_lazy_decisions_equal_eager_ones():
    model = GatheringModel()
    for R in _configurations():
        for v in R.nodes:
            for g in SYMMETRIES:
                snap = Snapshot.take(R, v, g)
                d = model.compute(snap)
                gg, t, key = canonical_cells(snap.cells)
                e = eager_decision(model._canonical_plan(key), gg, t)
                assert isinstance(d, LazyDecision)
                assert d == e and e == d and hash(d) == hash(e)
                assert d.extra == e.extra
                assert (d.move, d.cls, d.phase, d.target, d.rule, d.note) == (e.move, e.cls, e.phase, e.target,
                                                                             e.rule, e.note)


def test_lazy_decision_behaves_as_a_decision():
    model = GatheringModel()
    R = Configuration({(0, 0): 1, (1, 0): 1, (3, 0): 1, (0, 2): 1, (4, 1): 1})
    d = model.compute(Snapshot.take(R, (0, 0), SYMMETRIES[0]))
    plain = Decision(d.move, d.cls, d.phase, d.target, d.rule, d.note, {"other": 1})
    assert d == plain and plain == d and {d: 1}[plain] == 1
    assert d != dataclasses.replace(plain, rule="something else")
    r = dataclasses.replace(d, note="changed")
    assert r.note == "changed" and r.extra == d.extra and r != d
    assert "extra=" in repr(d)


def test_lazy_decision_pickles():
    import pickle

    model = GatheringModel()
    R = Configuration({(0, 0): 1, (1, 0): 1, (3, 0): 1, (0, 2): 1, (4, 1): 1})
    for v in R.nodes:
        d = model.compute(Snapshot.take(R, v, SYMMETRIES[3]))
        e = pickle.loads(pickle.dumps(d))
        assert e == d and e.extra == d.extra
