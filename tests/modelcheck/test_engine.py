"""The explicit-state model checker (verifier/modelcheck/engine.py) and its traces (verifier/modelcheck/trace.py).

State counts are compared with hand counts; the failing reference yields its known
counterexample; Theorem 2's impossibility shows up whatever the algorithm; every trace the
tool writes replays, and a tampered one does not.
"""

from __future__ import annotations

import copy

import pytest

from models.base import STAY, Decision
from models.reference import LineGatherModel, MinViewStepModel, StayModel
from verifier.modelcheck.engine import Checker, canonical
from verifier.paper.configuration import Configuration, parse_config
from verifier.paper.grid import SYMMETRIES
from verifier.paper.symmetry import admits_partitive_automorphism, canonical_transform
from verifier.modelcheck.trace import build_trace, render_trace, replay

SCHEDS = ("async", "ssync", "fsync")


def run(model, config, scheduler="async", **kw):
    R = parse_config(config) if isinstance(config, str) else config
    ch = Checker(model, scheduler, **kw)
    res = ch.run(R)
    traces = [build_trace(v, R, model, scheduler, {}, model.name, anchors=res.anchors, oracle=ch.oracle)
              for v in res.violations]
    return res, traces


class TowardOther:
    """Two-robot test model: step towards the other robot along x first (local frame) when it
    is at distance >= 2; stay otherwise.  On a line the step is along the line whatever the
    frame, so each robot has exactly one possible destination."""

    name = "toward-other"
    rules = ["toward", "stay"]

    def compute(self, snap):
        others = [(x, y) for x, y, _ in snap.cells if (x, y) != (0, 0)]
        if len(others) != 1:
            return Decision(STAY, rule="stay")
        x, y = others[0]
        if abs(x) + abs(y) < 2:
            return Decision(STAY, rule="stay")
        step = ((x > 0) - (x < 0), 0) if x else (0, (y > 0) - (y < 0))
        return Decision(step, rule="toward")


# ---------------------------------------------------------------------------------------
# Hand counts
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("sched", SCHEDS)
def test_stay_two_robots_one_state_dead_end(sched):
    # Nothing ever moves, so the initial state is the only state, with no transition (null
    # Looks are not edges), and it is a dead end: two nodes, not final.
    res, traces = run(StayModel(), "0,0 1,0", sched)
    assert res.states == 1 and res.transitions == 0
    assert [(v.property, v.kind) for v in res.violations] == [("gathering", "dead-end")]
    assert replay(traces[0]).confirmed


def test_stay_gathered_is_final():
    # A single node with every robot staying is final: verified, one state.
    res, _ = run(StayModel(), Configuration({(0, 0): 3}))
    assert res.verdict == "verified" and res.states == 1 and res.final_states == 1


def test_toward_other_async_count():
    # Robots A on 0 and B on 2 (one line).  Up to the mirror symmetry x -> 2 - x:
    #   S0 both idle; S1 one holds a pending step to 1 (A's and B's Looks are mirror images);
    #   S2 the pending one moved: robots on 1, 2, adjacent, both stay: a dead end;
    #   S3 both hold pending steps to 1; S4 one of them moved (robot on 1, the other pending
    #   to 1); S5 both on 1: final.  6 states.  Transitions are counted per acting robot
    #   record: S0 two Looks (A or B, both -> S1), S1 two (the Move -> S2, the other's Look
    #   -> S3), S3 two Moves (both -> S4), S4 one Move (-> S5): 7.
    res, traces = run(TowardOther(), "0,0 2,0", "async")
    assert res.states == 6
    assert res.transitions == 7
    assert res.final_states == 1
    assert [(v.property, v.kind) for v in res.violations] == [("gathering", "dead-end")]
    # the shortest dead end: one Look and one Move
    assert [e["kind"] for e in traces[0]["events"]] == ["look", "move"]
    assert replay(traces[0], TowardOther()).confirmed


def test_toward_other_ssync_count():
    # SSYNC: from S0 either one robot moves (-> adjacent robots on 1, 2: dead end; the two
    # choices are mirror images) or both move (-> gathered on 1, final): 3 states and 3
    # transitions (A alone, B alone, both).
    res, _ = run(TowardOther(), "0,0 2,0", "ssync")
    assert (res.states, res.transitions, res.final_states, res.dead_ends) == (3, 3, 1, 1)


def test_toward_other_fsync_count():
    # FSYNC: both robots step to 1 at once: 2 states, verified.
    res, _ = run(TowardOther(), "0,0 2,0", "fsync")
    assert (res.states, res.transitions, res.verdict) == (2, 1, "verified")


def test_state_count_invariant_under_symmetries():
    # The reduction is exact: any image of C(0) under a grid automorphism has the same
    # state count and the same violated properties.
    base = parse_config("0,0 3,0 4,0")
    ref, _ = run(MinViewStepModel(), base)
    for g in SYMMETRIES:
        img = base.map(g, (5, -2))
        res, _ = run(MinViewStepModel(), img)
        assert res.states == ref.states
        assert {v.property for v in res.violations} == {v.property for v in ref.violations}


def test_canonical_is_invariant():
    recs = [(0, 0, 1, 0, 0, 0), (2, 1, 0, 0, 1, 0), (0, 3, 0, -1, 0, 1)]
    key = canonical(recs)
    for g in SYMMETRIES:
        img = []
        for x, y, dx, dy, m, b in recs:
            px, py = g((x, y))
            qx, qy = g((dx, dy))
            img.append((px + 7, py - 3, qx, qy, m, b))
        assert canonical(img) == key
    # a different pending direction is a different state
    assert canonical([(0, 0, 0, 1, 0, 0)] + recs[1:]) != key


# ---------------------------------------------------------------------------------------
# The reference models
# ---------------------------------------------------------------------------------------
def line_configs():
    out = []
    for span in (2, 4, 6):
        inner = list(range(1, span))
        from itertools import combinations

        for k in range(2, len(inner) + 1):
            for sub in combinations(inner, k):
                out.append(Configuration([(0, 0), (span, 0)] + [(x, 0) for x in sub]))
    return out


@pytest.mark.parametrize("sched", SCHEDS)
def test_line_gather_correct_on_its_class(sched):
    # Every configuration of the class in LineGatherModel's docstring (one line, even span,
    # >= 2 robots strictly between the ends; spans up to 6) is verified: it gathers under
    # every fair schedule, no robot travels more than k, multiplicities only at the target.
    configs = [c for c in line_configs() if c.n <= 5]
    assert len(configs) > 10
    for c in configs:
        res, _ = run(LineGatherModel(), c, sched)
        assert res.verdict == "verified", (c, [v.message for v in res.violations])


def test_line_gather_dead_end_outside_class():
    # 0,0 3,0 4,0: the single interior robot walks to m = (2,0) and then nothing moves.
    res, traces = run(LineGatherModel(), "0,0 3,0 4,0")
    v = res.violations[0]
    assert (v.property, v.kind) == ("gathering", "dead-end")
    assert traces[0]["events"][-1]["configuration"] == [[0, 0], [2, 0], [4, 0]]
    assert replay(traces[0]).confirmed


def test_min_view_step_known_counterexample():
    # The docstring's counterexample: on 0,0 2,0 a robot steps to (1,0), then on to the other
    # robot's node, gathering at distance 2 > k = 1 from its start: optimality fails in 4
    # events (look, move, look, move), and the trace replays.
    res, traces = run(MinViewStepModel(), "0,0 2,0")
    props = {v.property: (v, t) for v, t in zip(res.violations, traces)}
    assert "optimality" in props
    _, tr = props["optimality"]
    assert [e["kind"] for e in tr["events"]] == ["look", "move", "look", "move"]
    last = tr["events"][-1]["configuration"]
    assert len({tuple(p) for p in last}) == 1 and tuple(last[0]) in {(0, 0), (2, 0)}
    assert replay(tr).confirmed
    # and the tie lets the adversary avoid gathering forever: a fair cycle
    v, tr = props["gathering"]
    assert v.kind == "fair-cycle" and tr["loop_start"] is not None
    assert replay(tr).confirmed


def test_min_view_step_multiplicity_off_target():
    res, traces = run(MinViewStepModel(), "0,0 3,0 4,0")
    by = {v.property: t for v, t in zip(res.violations, traces)}
    assert "multiplicity" in by
    assert replay(by["multiplicity"]).confirmed


# ---------------------------------------------------------------------------------------
# Theorem 2: a partitive automorphism defeats every algorithm
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("sched", SCHEDS)
@pytest.mark.parametrize("model", [StayModel(), LineGatherModel(), MinViewStepModel(), TowardOther()])
def test_partitive_never_gathers(model, sched):
    # (0,0),(1,0) is symmetric under the reflection x -> 1 - x, whose axis crosses an edge:
    # no node is fixed, so it is partitive (Definition 14).  Whatever the algorithm, the
    # adversary activates both robots together (FSYNC; SSYNC and ASYNC can do the same) and
    # gives the second the mirror image of the first one's frame: both take the same
    # snapshot and compute mirrored destinations d and phi(d).  They can never be equal,
    # since phi fixes no node, so the robots are never gathered.  The checker explores every
    # frame choice, so it must report that gathering fails (a dead end or a fair cycle).
    R = parse_config("0,0 1,0")
    assert admits_partitive_automorphism(R)
    res, traces = run(model, R, sched)
    gv = [(v, t) for v, t in zip(res.violations, traces) if v.property == "gathering"]
    assert gv, f"{model.name} under {sched}: gathering was not refuted"
    for v, t in gv:
        assert replay(t, model).confirmed


# ---------------------------------------------------------------------------------------
# Fairness: an unfair cycle is not a violation, a fair one is
# ---------------------------------------------------------------------------------------
class Shuttle:
    """Three asymmetric robots.  In P = {(0,0), (2,0), (0,3)} the robot on (0,0) steps to
    (1,0) (giving Q); in Q the robot on (1,0) steps back.  The robot on (2,0) always stays.
    The robot on (0,3) steps up to (0,4) when ``leave`` (after which nobody moves: a dead
    end) and stays otherwise.  Decisions are made in canonical coordinates, so they do not
    depend on the frame."""

    rules = ["shuttle", "leave", "stay"]

    def __init__(self, leave: bool):
        self.name = f"shuttle-{leave}"
        self.leave = leave
        self.table = {}
        P = [(0, 0), (2, 0), (0, 3)]
        Q = [(1, 0), (2, 0), (0, 3)]
        for conf, moves in ((P, {(0, 0): (1, 0)}), (Q, {(1, 0): (0, 0)})):
            if leave:
                moves = {**moves, (0, 3): (0, 4)}
            R = Configuration(conf)
            g, t = canonical_transform(R)
            key = R.map(g, t)
            self.table[key] = {
                (g(v)[0] + t[0], g(v)[1] + t[1]): (g(w)[0] + t[0], g(w)[1] + t[1]) for v, w in moves.items()
            }

    def compute(self, snap):
        R = snap.configuration()
        g, t = canonical_transform(R)
        key = R.map(g, t)
        moves = self.table.get(key, {})
        me = t  # the robot is at the local origin
        if me not in moves:
            return Decision(STAY, rule="stay")
        dest = moves[me]
        d = g.inverse()((dest[0] - t[0], dest[1] - t[1]))
        return Decision(d, rule="shuttle")


def test_unfair_cycle_is_not_reported():
    # With leave=True the P <-> Q shuttle starves the robot on (0,3): in every state of the
    # cycle it has a non-null move (or a pending one) that it never executes.  A fair
    # execution must let it move, which leaves the cycle for a dead end.  So: a dead end,
    # and no fair cycle.
    res, traces = run(Shuttle(True), "0,0 2,0 0,3")
    kinds = [(v.property, v.kind) for v in res.violations]
    assert ("gathering", "dead-end") in kinds
    assert ("gathering", "fair-cycle") not in kinds
    assert all(replay(t, Shuttle(True)).confirmed for t in traces)


def test_fair_cycle_is_reported():
    # With leave=False the other two robots only ever make null moves, which complete their
    # cycles: the shuttle is a fair cycle that never gathers.
    res, traces = run(Shuttle(False), "0,0 2,0 0,3")
    lasso = [(v, t) for v, t in zip(res.violations, traces) if v.kind == "fair-cycle"]
    assert lasso
    v, t = lasso[0]
    assert replay(t, Shuttle(False)).confirmed
    loop = t["events"][t["loop_start"]:]
    assert {e["robot"] for e in loop if e["kind"] in ("look", "move")} == {0, 1, 2}


# ---------------------------------------------------------------------------------------
# Replay rejects what is not a violation
# ---------------------------------------------------------------------------------------
def test_tampered_trace_does_not_replay():
    _, traces = run(MinViewStepModel(), "0,0 2,0")
    tr = next(t for t in traces if t["property"] == "optimality")
    bad = copy.deepcopy(tr)
    bad["events"][0]["frame"] = "rot270" if tr["events"][0]["frame"] != "rot270" else "rot90"
    # in the other frame the robot may compute the same step; flip the destination instead
    bad["events"][0]["destination"] = [tr["events"][0]["node"][0], tr["events"][0]["node"][1] + 1]
    assert not replay(bad).confirmed
    short = copy.deepcopy(tr)
    short["events"] = short["events"][:2]  # the robot has not over-travelled yet
    assert not replay(short).confirmed


def test_dead_end_claim_rejected_when_a_robot_can_move():
    _, traces = run(LineGatherModel(), "0,0 3,0 4,0")
    tr = copy.deepcopy(traces[0])
    tr["events"] = []  # C(0) itself is not a dead end: the interior robot can move
    assert not replay(tr).confirmed


def test_render_trace_mentions_every_event():
    _, traces = run(MinViewStepModel(), "0,0 2,0")
    text = render_trace(traces[0])
    assert text.count("\n") > len(traces[0]["events"])
    assert "loop starts here" in text or traces[0]["kind"] != "fair-cycle"


def test_rule_coverage():
    res, _ = run(LineGatherModel(), "0,0 1,0 3,0 4,0")
    assert res.rule_counts["approach"] >= 1 and res.rule_counts["finalise"] >= 1
    assert "outside" in res.rules_never  # this configuration never leaves the line class
    assert set(res.rules_never) | set(res.rule_counts) == set(LineGatherModel.rules)


class TowardIfRight:
    """Two robots: step towards the other robot when, in the local frame, it lies on the
    positive x half-axis at distance >= 2; stay otherwise.  So each robot can stay (in the
    frames where the other is elsewhere) or move (in the others)."""

    name = "toward-if-right"
    rules = ["toward", "stay"]

    def compute(self, snap):
        others = [(x, y) for x, y, _ in snap.cells if (x, y) != (0, 0)]
        if len(others) == 1 and others[0][1] == 0 and others[0][0] >= 2:
            return Decision((1, 0), rule="toward")
        return Decision(STAY, rule="stay")


def test_null_move_loop_is_a_fair_cycle():
    # On 0,0 2,0 both robots may stay (the adversary picks frames where the other robot is
    # not on the local +x axis) forever: each completes null cycles, nothing changes, and the
    # robots are not gathered.  The state is no dead end (other frames move a robot), and it
    # has no real transition back to itself, so only the null-cycle rule finds this loop.
    res, traces = run(TowardIfRight(), "0,0 2,0")
    kinds = {(v.property, v.kind) for v in res.violations}
    assert ("gathering", "fair-cycle") in kinds
    tr = next(t for t in traces if t["kind"] == "fair-cycle")
    assert all(e["kind"] == "look" and e["node"] == e["destination"] for e in tr["events"])
    assert replay(tr, TowardIfRight()).confirmed


# ---------------------------------------------------------------------------------------
# Independent brute force: concrete states, no symmetry reduction
# ---------------------------------------------------------------------------------------
def brute_force_states(model, config, scheduler):
    """Every reachable concrete state (robot records (x, y, dx, dy, moves) in C(0)'s
    coordinates), by a plain search that tries every frame of every robot and, for SSYNC,
    every non-empty subset; no anonymity or symmetry reduction."""
    from itertools import product as iproduct

    from models.base import Snapshot, to_global
    from verifier.paper.definitions import radius

    cap = radius(config) + 1
    start = tuple(sorted((x, y, 0, 0, 0) for x, y in config.robots()))
    seen = {start}
    todo = [start]
    while todo:
        st = todo.pop()
        conf = Configuration([(r[0], r[1]) for r in st])

        def dests(r):
            return {to_global((r[0], r[1]), g, model.compute(Snapshot.take(conf, (r[0], r[1]), g)).move) for g in SYMMETRIES}

        nxt = []
        if scheduler == "async":
            for i, r in enumerate(st):
                rest = st[:i] + st[i + 1:]
                if r[2] or r[3]:
                    nxt.append(rest + ((r[0] + r[2], r[1] + r[3], 0, 0, min(r[4] + 1, cap)),))
                else:
                    for d in dests(r):
                        if d != (r[0], r[1]):
                            nxt.append(rest + ((r[0], r[1], d[0] - r[0], d[1] - r[1], r[4]),))
        else:
            opts = []
            for r in st:
                o = [(d[0], d[1], 0, 0, min(r[4] + (d != (r[0], r[1])), cap)) for d in dests(r)]
                if scheduler == "ssync":
                    o.append(r)  # not activated
                opts.append(o)
            for combo in iproduct(*opts):
                nxt.append(combo)
        for n in nxt:
            n = tuple(sorted(n))
            if n not in seen:
                seen.add(n)
                todo.append(n)
    return seen


@pytest.mark.parametrize("sched", SCHEDS)
@pytest.mark.parametrize("model,config", [
    (MinViewStepModel(), "0,0 2,0 1,2"),
    (MinViewStepModel(), "0,0 3,0 1,1"),
    (LineGatherModel(), "0,0 1,0 3,0 4,0"),
    (TowardOther(), "0,0 3,0"),
])
def test_reduced_state_space_matches_brute_force(model, config, sched):
    # The checker's canonical states are exactly the canonical images of the concrete
    # states a plain search reaches (so the reduction loses and invents nothing).
    R = parse_config(config)
    ch = Checker(model, sched)
    ch.run(R)
    concrete = brute_force_states(model, R, sched)
    images = {canonical([r + (0,) for r in st]) for st in concrete}
    assert images == set(ch.last_keys)
