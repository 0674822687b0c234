"""Explicit-state model checker for a robot algorithm (issue 6).

Semantics (Section 2 of the paper, "Look-Compute-Move" with instantaneous moves)
-------------------------------------------------------------------------------
* **ASYNC.**  Every robot is either *idle* or holds a *pending move* (a neighbour of its
  node) that it computed from an earlier snapshot.  Two kinds of transition:

  - *Look+Compute* of an idle robot.  The adversary picks the robot's local frame (one of the
    8 grid symmetries), so there is one successor for every distinct *global* destination
    over the 8 frames.  A null move (stay) leaves the robot idle; it changes nothing in the
    configuration but it does complete a Look-Compute-Move cycle (this matters for fairness).
  - *Move* of a robot with a pending move: it steps to the destination it computed earlier,
    whatever has happened since, and becomes idle.  That completes its cycle.

* **SSYNC.**  Any non-empty set of robots looks, computes and moves at once; each activated
  robot gets its own frame.  **FSYNC.**  All robots, every round.

State
-----
Robots are anonymous, so a state is the *multiset* of robot records
``(x, y, dx, dy, moves, bit)``: the node, the pending direction ``(dx, dy)`` ((0, 0) when
idle), the number of edges the robot has travelled (saturated at k + 1, for the optimality
property) and a fairness bit used only by the fair-cycle search (always 0 elsewhere).  True
multiplicities are kept (several records on one node); robots only ever see lambda.  States
are reduced modulo translations and the 8 grid symmetries: the whole state is canonicalised,
pending directions (and any anchor nodes of a claim) transformed with it.  This quotient is
exact because the transition relation commutes with grid automorphisms: the adversary may
choose any frame, so the set of destinations of a robot is carried along by any symmetry.

Properties, each reported on its own
------------------------------------
1. ``gathering`` (Theorem 3, liveness): a reachable *dead end* (no transition changes the
   state and the configuration is not final) or a reachable *fair cycle* avoiding final
   states.  Final (Section 3): all robots on one node, none pending, and Compute says stay
   for every robot in every frame.  See :func:`fair_cycle_search` for how fairness is decided
   with anonymous robots.
2. ``optimality``: no robot travels further than the radius k of C(0).  Reading: the literal
   one, with a per-robot travelled-distance counter (saturated at k + 1 so the state space stays
   finite).  It forces the gathering node g to be a min-max node of C(0), since each robot
   ends on g with d(start, g) <= travelled <= k, so ecc(g) <= k.  Alternative (stronger):
   "g is a min-max node of C(0) and every robot walks a shortest path to g"; it also forbids
   detours that stay within the budget k.  We check the paper's wording (the counter).
3. ``never-U`` (Lemma 41): no reachable configuration at t > 0 is in U
   (:func:`verifier.paper.classes.in_U_literal`), checked only when C(0) is not in U (the lemma's
   hypothesis).  Reading (``u_scope``): ``all`` (default) applies it to every reachable
   configuration, multiplicities included (automorphisms respect lambda, Section 2), whether or
   not robots hold pending moves, since Lemma 41 speaks of C(t) at every time t.  Alternatives:
   ``distinct`` (only configurations without a multiplicity, as U is defined for initial
   configurations) and ``quiescent`` (only states with no pending move).
4. claims of the algorithm (Lemmas 25-41), see :mod:`specs.claims_algorithm`.
5. ``multiplicity``: every multiplicity lies on a node that some robot, in some frame, reports
   as its target in that configuration.  Exempt when C(0) has a rotational symmetry (I4, or
   I1 with a rotation): Section 4 (I4, finalisation) and the proof of Lemma 27 (I1, rotational
   case) allow multiplicities away from the target there.  Skipped in a state where
   the model reports no target at all (for example a reference model without targets).

Traces
------
Breadth-first search with parent pointers, so the first violating state of each property is
at minimum depth; the trace is rebuilt in the coordinates of C(0) (:mod:`verifier.modelcheck.trace`).
"""

from __future__ import annotations

import time
from collections import Counter
from dataclasses import dataclass, field
from itertools import combinations_with_replacement, product
from typing import Callable, Iterable

from models.base import Snapshot
from ..paper.configuration import Configuration
from ..paper.grid import SYMMETRIES, Node
from ..paper.memo import trim_oldest
from ..paper.symmetry import weak_canonical  # the canonical weak form from counts (fast)

SCHEDULERS = ("async", "ssync", "fsync")

MATS: tuple[tuple[int, int, int, int], ...] = tuple((g.a, g.b, g.c, g.d) for g in SYMMETRIES)
FRAME_NAMES: tuple[str, ...] = tuple(g.name for g in SYMMETRIES)
INV_MATS: tuple[tuple[int, int, int, int], ...] = tuple((a, c, b, d) for a, b, c, d in MATS)

Record = tuple  # (x, y, dx, dy, moves, bit)
Key = tuple  # (records tuple, anchor tuple)


# ---------------------------------------------------------------------------------------
# Canonical forms of states
# ---------------------------------------------------------------------------------------
def _image(records, anchor, m):
    a, b, c, d = m
    xs = [a * r[0] + b * r[1] for r in records]
    ys = [c * r[0] + d * r[1] for r in records]
    mx = min(xs)
    my = min(ys)
    recs = [
        (X - mx, Y - my, a * r[2] + b * r[3], c * r[2] + d * r[3], r[4], r[5]) for X, Y, r in zip(xs, ys, records)
    ]
    recs.sort()
    if anchor:
        anc = tuple(
            tuple(sorted((a * x + b * y - mx, c * x + d * y - my) for x, y in group)) for group in anchor
        )
    else:
        anc = anchor
    return (tuple(recs), anc), (mx, my)


def canonical(records: Iterable[Record], anchor: tuple = ()) -> Key:
    """The canonical image of the state over the 8 symmetries, translated so that the robots'
    bounding box has its lower-left corner at the origin.

    The order used: first the sorted robot positions of the image, then the full sorted
    records (then the anchors).  Any fixed order over the orbit gives a canonical form; this
    one lets us build the full records only for the images whose positions are least
    (usually one, unless the configuration is symmetric)."""
    records = tuple(records)
    best_pos = None
    cands = []
    for m in MATS:
        a, b, c, d = m
        xs = [a * r[0] + b * r[1] for r in records]
        ys = [c * r[0] + d * r[1] for r in records]
        mx = min(xs)
        my = min(ys)
        pos = sorted(zip([x - mx for x in xs], [y - my for y in ys]))
        if best_pos is None or pos < best_pos:
            best_pos = pos
            cands = [m]
        elif pos == best_pos:
            cands.append(m)
    if len(cands) == 1:
        return _image(records, anchor, cands[0])[0]
    return min(_image(records, anchor, m)[0] for m in cands)


def canonical_with_transform(records: Iterable[Record], anchor: tuple = ()) -> tuple[Key, int, Node]:
    """(key, g index, t) with key = g(state) - t equal to :func:`canonical` (first such g)."""
    records = tuple(records)
    key = canonical(records, anchor)
    for i, m in enumerate(MATS):
        k2, t = _image(records, anchor, m)
        if k2 == key:
            return key, i, t
    raise AssertionError("canonical form not among the images")  # pragma: no cover


# ---------------------------------------------------------------------------------------
# Compute, memoised
# ---------------------------------------------------------------------------------------
@dataclass
class NodeInfo:
    """What an idle robot on one node may do: for each of the 8 frames, the model's decision
    and its move and target in global *relative* coordinates (origin = the robot)."""

    decisions: tuple  # 8 Decisions, frame order of SYMMETRIES
    moves_rel: tuple  # 8 relative moves (dx, dy)
    targets_rel: tuple  # 8 relative targets or None
    options: tuple  # distinct relative moves, each with the first frame giving it: ((dx, dy), f)

    @property
    def stays_always(self) -> bool:
        return len(self.options) == 1 and self.options[0][0] == (0, 0)

    @property
    def can_stay(self) -> bool:
        return any(mv == (0, 0) for mv, _ in self.options)


_NODES: dict = {}
"""Interned relative moves and targets of :meth:`Oracle.info` (a few hundred distinct ones)."""


class Oracle:
    """A model's Compute, memoised per snapshot and per relative weak configuration.

    The memo is keyed by the exact snapshot (cells in the robot's local frame).  The 8
    snapshots of one relative configuration are images of each other, and two robots whose
    relative configurations are images of each other produce the same 8 snapshots, so each
    canonical snapshot class costs at most 8 calls and never more, while a model whose
    decision depends on the frame (ties broken in local coordinates) is still asked about
    every frame.  (Memoising one decision per *canonical* snapshot and mapping it back would
    be wrong for such a model: it would assume the decision is frame-equivariant.)

    A robot on v in configuration C sees, in frame f, the cells f(p - v) with lambda(p).  The
    decision's local move and target are mapped back with f^-1 (frames are orthogonal, the
    inverse is the transpose); adding v gives global coordinates.
    """

    def __init__(self, model, max_memo: int = 300_000):
        self.model = model
        self.snap_memo: dict = {}
        self.rel_memo: dict = {}
        self.max_memo = max_memo
        self.calls = 0
        # A model may answer the 8 frames of one view at once (``compute_frames(rel, MATS)``,
        # element f equal to Compute of the snapshot in frame f), e.g. with one
        # canonicalisation; the decisions are the same, only faster (tests/models).
        self.frames_hook = callable(getattr(model, "compute_frames", None))

    def decide(self, cells: frozenset):
        dec = self.snap_memo.get(cells)
        if dec is None:
            if len(self.snap_memo) > self.max_memo:
                trim_oldest(self.snap_memo, self.max_memo // 2)
            self.calls += 1
            dec = self.model.compute(Snapshot(cells))
            self.snap_memo[cells] = dec
        return dec

    def info(self, rel: tuple) -> NodeInfo:
        """``rel``: sorted tuple of (x - vx, y - vy, lambda) over the occupied nodes."""
        ni = self.rel_memo.get(rel)
        if ni is not None:
            return ni
        decisions, moves, targets, options, seen = [], [], [], [], set()
        frames = self.model.compute_frames(rel, MATS) if self.frames_hook else None
        if frames is not None:
            self.calls += len(MATS)
        for f, (m, im) in enumerate(zip(MATS, INV_MATS)):
            if frames is not None:
                dec = frames[f]
            else:
                a, b, c, d = m
                dec = self.decide(frozenset((a * x + b * y, c * x + d * y, lam) for x, y, lam in rel))
            ia, ib, ic, id_ = im
            mx, my = dec.move
            mv = (ia * mx + ib * my, ic * mx + id_ * my)
            mv = _NODES.setdefault(mv, mv)  # shared tuples: millions of NodeInfo are kept
            tg = None
            if dec.target is not None:
                tx, ty = dec.target
                tg = (ia * tx + ib * ty, ic * tx + id_ * ty)
                tg = _NODES.setdefault(tg, tg)
            decisions.append(dec)
            moves.append(mv)
            targets.append(tg)
            if mv not in seen:
                seen.add(mv)
                options.append((mv, f))
        ni = NodeInfo(tuple(decisions), tuple(moves), tuple(targets), tuple(options))
        if len(self.rel_memo) > self.max_memo:
            trim_oldest(self.rel_memo, self.max_memo // 2)
        self.rel_memo[rel] = ni
        return ni


def multiplicities(records) -> dict:
    cnt: dict = {}
    for r in records:
        v = (r[0], r[1])
        cnt[v] = cnt.get(v, 0) + 1
    return cnt


def relative_view(counts: dict, v: Node) -> tuple:
    vx, vy = v
    return tuple(sorted((x - vx, y - vy, 1 if c == 1 else 2) for (x, y), c in counts.items()))


def state_config(records) -> Configuration:
    return Configuration(multiplicities(records))


# ---------------------------------------------------------------------------------------
# A state with everything the properties need
# ---------------------------------------------------------------------------------------
@dataclass
class StateView:
    key: Key
    records: tuple
    anchor: tuple
    counts: dict
    infos: dict  # node -> NodeInfo (every occupied node)
    idle_nodes: frozenset
    ctx: "RunContext"

    def config(self) -> Configuration:
        return Configuration(self.counts)

    def has_pending(self) -> bool:
        return any(r[2] or r[3] for r in self.records)

    def targets(self, idle_only: bool = False, phase: Callable | None = None) -> set:
        """Global targets reported by robots (idle ones only if asked), over all frames."""
        out = set()
        nodes = self.idle_nodes if idle_only else self.counts
        for v in nodes:
            ni = self.infos[v]
            for dec, tg in zip(ni.decisions, ni.targets_rel):
                if tg is not None and (phase is None or phase(dec)):
                    out.add((v[0] + tg[0], v[1] + tg[1]))
        return out

    def is_gathered(self) -> bool:
        return len(self.counts) == 1


@dataclass
class RunContext:
    """Facts about C(0) that properties use."""

    initial: Configuration
    k: int
    initial_class: str
    initial_in_U: bool
    scheduler: str
    options: dict = field(default_factory=dict)
    initial_rotational: bool = False


# ---------------------------------------------------------------------------------------
# Safety properties (state invariants)
# ---------------------------------------------------------------------------------------
@dataclass
class StateProperty:
    """A state invariant: ``check(view, anchor_nodes) -> message`` (None when it holds).
    ``anchor(C0)`` gives the nodes of C(0) the check refers to (carried along through the
    symmetry reduction); ``applies(ctx)`` says whether the property is meant for this C(0)."""

    name: str
    check: Callable
    anchor: Callable | None = None
    applies: Callable | None = None
    description: str = ""


def optimality_check(view: StateView, _anchor) -> str | None:
    """Property 2: a robot that has travelled more than k edges (k = radius of C(0))."""
    k = view.ctx.k
    for r in view.records:
        if r[4] > k:
            return f"a robot on {(r[0], r[1])} has travelled more than k = {k} edges"
    return None


def in_U_cached(config: Configuration, counts: dict | None = None) -> bool:
    """:func:`verifier.paper.classes.in_U_literal` of the weak configuration, memoised per
    canonical form (U is invariant under grid automorphisms); the memo is
    :func:`verifier.paper.classes.in_U_of_key`'s, which the model's plans share."""
    from ..paper.classes import in_U_of_key

    return in_U_of_key(weak_canonical(counts if counts is not None else dict(config.items())), "literal")


_IN_U_OF_COUNTS: dict = {}
_IN_U_OF_COUNTS_MAX = 200_000


def in_U_of_counts(counts: dict) -> bool:
    """:func:`in_U_cached` of a weak configuration given by its node counts, memoised on the
    counts themselves (a bounded memo, emptied when full), so that a property evaluated in
    every state of an exploration (Lemma 41's) pays for the canonical form once per
    configuration, not once per state."""
    key = frozenset(counts.items())
    hit = _IN_U_OF_COUNTS.get(key)
    if hit is None:
        if len(_IN_U_OF_COUNTS) >= _IN_U_OF_COUNTS_MAX:
            _IN_U_OF_COUNTS.clear()
        hit = _IN_U_OF_COUNTS[key] = in_U_cached(None, counts)
    return hit


def never_u_check(view: StateView, _anchor) -> str | None:
    """Property 3 (Lemma 41), with the scope reading of the module docstring."""
    scope = view.ctx.options.get("u_scope", "all")
    if scope == "distinct" and any(c > 1 for c in view.counts.values()):
        return None
    if scope == "quiescent" and view.has_pending():
        return None
    if in_U_of_counts(view.counts):
        return "the configuration is in U (Corollaries 2-4, literal reading)"
    return None


def multiplicity_check(view: StateView, _anchor) -> str | None:
    """Property 5: every multiplicity is on a node some robot reports as its target."""
    mult = [v for v, c in view.counts.items() if c > 1]
    if not mult:
        return None
    targets = view.targets()
    if not targets:
        return None
    bad = sorted(v for v in mult if v not in targets)
    if bad:
        return f"multiplicity on {bad[0]}, which no robot reports as its target (targets {sorted(targets)})"
    return None


def builtin_properties() -> list[StateProperty]:
    return [
        StateProperty("optimality", optimality_check, description="no robot travels further than k"),
        StateProperty(
            "never-U",
            never_u_check,
            applies=lambda ctx: not ctx.initial_in_U,
            description="no reachable configuration is in U (Lemma 41)",
        ),
        StateProperty(
            "multiplicity",
            multiplicity_check,
            applies=lambda ctx: not ctx.initial_rotational,
            description="multiplicities only at a target",
        ),
    ]


PROPERTY_NAMES = ("gathering", "optimality", "never-U", "multiplicity")


# ---------------------------------------------------------------------------------------
# Transitions
# ---------------------------------------------------------------------------------------
class LazyInfos(dict):
    """node -> NodeInfo, computed on first access (only for occupied nodes)."""

    def __init__(self, counts: dict, oracle: Oracle):
        super().__init__()
        self.counts = counts
        self.oracle = oracle

    def __missing__(self, v):
        if v not in self.counts:
            raise KeyError(v)
        ni = self.oracle.info(relative_view(self.counts, v))
        self[v] = ni
        return ni


class Transitions:
    """Successor generation for one scheduler.  ``bits``: track the fairness bits (the
    fair-cycle product); otherwise bits stay 0 and null activations are not edges."""

    def __init__(self, oracle: Oracle, scheduler: str, cap: int):
        if scheduler not in SCHEDULERS:
            raise ValueError(f"unknown scheduler {scheduler!r}")
        self.oracle = oracle
        self.scheduler = scheduler
        self.cap = cap  # moves counter saturates here (k + 1)

    def infos(self, records) -> tuple[dict, dict]:
        """The multiplicities and a lazy node -> NodeInfo map (Compute runs only for the
        nodes someone asks about: nodes holding only pending robots often are not)."""
        counts = multiplicities(records)
        return counts, LazyInfos(counts, self.oracle)

    @staticmethod
    def _reset(recs: list) -> tuple[list, bool]:
        if all(r[5] for r in recs):
            return [r[:5] + (0,) for r in recs], True
        return recs, False

    def successors(self, key: Key, bits: bool = False, infos: dict | None = None):
        """Yield (event, new records (unsorted), anchor, reset flag).

        Events refer to robots by their index in ``key[0]``: ``("look", i, f)``,
        ``("move", i)`` or ``("round", ((i, f or None), ...))``.
        """
        records, anchor = key
        if infos is None:
            _, infos = self.infos(records)
        cap = self.cap
        if self.scheduler == "async":
            seen = set()
            for i, r in enumerate(records):
                if r in seen:
                    continue  # identical records are interchangeable
                seen.add(r)
                x, y, dx, dy, mv, bt = r
                rest = records[:i] + records[i + 1:]
                if dx or dy:
                    nr = (x + dx, y + dy, 0, 0, min(mv + 1, cap), 1 if bits else 0)
                    recs = list(rest) + [nr]
                    reset = False
                    if bits:
                        recs, reset = self._reset(recs)
                    yield ("move", i), recs, anchor, reset
                    continue
                ni = infos[(x, y)]
                for move, f in ni.options:
                    if move == (0, 0):
                        if not bits:
                            continue
                        nr = (x, y, 0, 0, mv, 1)
                    else:
                        nr = (x, y, move[0], move[1], mv, bt)
                    recs = list(rest) + [nr]
                    reset = False
                    if bits:
                        recs, reset = self._reset(recs)
                    yield ("look", i, f), recs, anchor, reset
            return
        # SSYNC / FSYNC: group identical records, choose a multiset of options per group
        groups: dict = {}
        for i, r in enumerate(records):
            groups.setdefault(r, []).append(i)
        per_group = []
        for r, idxs in groups.items():
            ni = infos[(r[0], r[1])]
            opts = [(mv, f) for mv, f in ni.options]
            if self.scheduler == "ssync":
                if bits:
                    opts = [None] + opts  # None: not activated
                elif not ni.can_stay:
                    opts = [None] + opts  # inactive behaves as a stay
            if not bits and self.scheduler == "ssync":
                # a stay and an inactive robot give the same state when bits are not tracked
                norm = []
                for o in opts:
                    oo = None if (o is None or o[0] == (0, 0)) else o
                    if oo not in norm:
                        norm.append(oo)
                opts = norm
            choices = list(combinations_with_replacement(range(len(opts)), len(idxs)))
            per_group.append((r, idxs, opts, choices))
        for combo in product(*[pg[3] for pg in per_group]):
            recs, acts, changed, active_any = [], [], False, False
            for (r, idxs, opts, _), choice in zip(per_group, combo):
                x, y, _, _, mv, bt = r
                for i, oi in zip(idxs, choice):
                    o = opts[oi]
                    if o is None:
                        recs.append(r)
                        acts.append((i, None))
                        continue
                    active_any = True
                    (mx, my), f = o
                    if mx or my:
                        changed = True
                        recs.append((x + mx, y + my, 0, 0, min(mv + 1, cap), 1 if bits else 0))
                    else:
                        recs.append((x, y, 0, 0, mv, 1 if bits else 0))
                    acts.append((i, f))
            if not active_any:
                continue  # SSYNC needs a non-empty set of activated robots
            if not bits and not changed:
                continue
            reset = False
            if bits:
                recs, reset = self._reset(recs)
            yield ("round", tuple(sorted(acts))), recs, anchor, reset


# ---------------------------------------------------------------------------------------
# The search
# ---------------------------------------------------------------------------------------
@dataclass
class Violation:
    property: str
    kind: str  # "state", "dead-end", "fair-cycle"
    message: str
    path: list  # [(key before, event), ...] in canonical coordinates
    loop_start: int | None = None  # index in path where the cycle starts
    bits_from: int | None = None  # index in path from which fairness bits are tracked
    final_key: Key | None = None
    trace: dict | None = None
    counters: bool = True  # the path's keys carry travel counters (the fast engine's keys do not)


_DEFERRED_FIELDS = frozenset({"message", "path", "loop_start", "bits_from", "final_key", "counters"})


class DeferredViolation(Violation):
    """A violation whose property and kind are decided, and whose trace (path, message, final
    state, ...) is searched for only when one of those is first read (or :meth:`resolve` is
    called): ``make()`` returns the eager :class:`Violation`.  An engine hands these out when
    asked to (the fast engine's ``defer_traces``), so that a sweep that keeps no trace of a
    configuration does not pay for the search that only rebuilds one.  ``make`` may raise (no
    trace within the state bound): the error surfaces at the first read."""

    def __init__(self, property: str, kind: str, make: Callable[[], Violation]):  # noqa: A002
        object.__setattr__(self, "property", property)
        object.__setattr__(self, "kind", kind)
        object.__setattr__(self, "trace", None)
        object.__setattr__(self, "_make", make)

    def __getattribute__(self, name):
        if name in _DEFERRED_FIELDS and object.__getattribute__(self, "_make") is not None:
            object.__getattribute__(self, "resolve")()
        return object.__getattribute__(self, name)

    def resolve(self) -> "DeferredViolation":
        make = object.__getattribute__(self, "_make")
        if make is not None:
            v = make()
            for name in _DEFERRED_FIELDS:
                object.__setattr__(self, name, getattr(v, name))
            if v.property != self.property or v.kind != self.kind:  # pragma: no cover - a bug
                raise AssertionError(f"deferred {self.property}/{self.kind} resolved as {v.property}/{v.kind}")
            object.__setattr__(self, "_make", None)
        return self


@dataclass
class Result:
    verdict: str  # "verified", "violation", "unknown"
    scheduler: str
    states: int
    transitions: int
    seconds: float
    complete: bool
    violations: list
    rule_counts: dict
    rules_never: list
    final_states: int
    dead_ends: int
    compute_calls: int
    notes: list = field(default_factory=list)
    anchors: tuple = ()  # the anchor node sets of C(0) (claims), in C(0)'s coordinates

    def to_json(self, with_traces: bool = True) -> dict:
        return {
            "verdict": self.verdict,
            "scheduler": self.scheduler,
            "states": self.states,
            "transitions": self.transitions,
            "seconds": round(self.seconds, 3),
            "complete": self.complete,
            "final_states": self.final_states,
            "violations": [
                {"property": v.property, "kind": v.kind, "message": v.message, **({"trace": v.trace} if with_traces else {})}
                for v in self.violations
            ],
            "rule_coverage": {"counts": dict(sorted(self.rule_counts.items())), "never": self.rules_never},
            "notes": self.notes,
        }


def initial_context(initial: Configuration, scheduler: str, options: dict) -> RunContext:
    from ..paper.classes import configuration_class, rotations
    from ..paper.definitions import radius

    cls = configuration_class(initial)
    rot = bool(rotations(initial))
    return RunContext(initial, radius(initial), cls, cls == "U", scheduler, dict(options), rot)


def initial_records(initial: Configuration) -> list:
    return [(x, y, 0, 0, 0, 0) for (x, y) in initial.robots()]


class Checker:
    """Exhaustive exploration of every execution of ``model`` from one initial configuration.

    ``properties``: which of :data:`PROPERTY_NAMES` to check (default all); ``claims``: extra
    :class:`StateProperty` objects (the algorithm's lemmas).  ``max_states`` bounds the search;
    beyond it the verdict is ``unknown`` unless a violation was already found.
    """

    def __init__(
        self,
        model,
        scheduler: str = "async",
        properties: Iterable[str] | None = None,
        claims: Iterable[StateProperty] = (),
        max_states: int = 200_000,
        options: dict | None = None,
        oracle: Oracle | None = None,
    ):
        self.model = model
        self.scheduler = scheduler
        self.props = list(PROPERTY_NAMES if properties is None else properties)
        unknown = [p for p in self.props if p not in PROPERTY_NAMES]
        if unknown:
            raise ValueError(f"unknown property {unknown[0]!r}; choose from {', '.join(PROPERTY_NAMES)}")
        self.claims = list(claims)
        self.max_states = max_states
        self.options = dict(options or {})
        self.oracle = oracle or Oracle(model)

    # -- helpers ------------------------------------------------------------------------
    def _view(self, key: Key, tr: Transitions, ctx: RunContext) -> StateView:
        records, anchor = key
        counts, infos = tr.infos(records)
        idle = frozenset((r[0], r[1]) for r in records if not (r[2] or r[3])) if self.scheduler == "async" else frozenset(counts)
        return StateView(key, records, anchor, counts, infos, idle, ctx)

    def run(self, initial: Configuration) -> Result:
        t0 = time.perf_counter()
        calls0 = self.oracle.calls
        ctx = initial_context(initial, self.scheduler, self.options)
        tr = Transitions(self.oracle, self.scheduler, ctx.k + 1)
        state_props = [p for p in builtin_properties() if p.name in self.props] + self.claims
        state_props = [p for p in state_props if p.applies is None or p.applies(ctx)]
        anchors = tuple(tuple(sorted(p.anchor(initial))) if p.anchor else () for p in state_props)
        if not any(anchors):
            anchors = ()  # nothing to carry: keep the keys small
        start = canonical(initial_records(initial), anchors)

        ids = {start: 0}
        keys = [start]
        parent: list = [None]
        depth = [0]
        succ_lists: list = []
        stuck = []
        final = []
        idle_loop: set = set()
        found: dict = {}
        rule_counts: Counter = Counter()
        transitions = 0
        complete = True
        sid = 0
        while sid < len(keys):
            key = keys[sid]
            view = self._view(key, tr, ctx)
            rules = set()
            for v in view.idle_nodes:
                for dec in view.infos[v].decisions:
                    rules.add(dec.rule)
            rule_counts.update(rules)
            for pi, p in enumerate(state_props):
                if p.name in found:
                    continue
                msg = p.check(view, key[1][pi] if key[1] else ())
                if msg:
                    found[p.name] = Violation(p.name, "state", msg, self._path(sid, keys, parent), final_key=key)
            succ = []
            for event, recs, anchor, _ in tr.successors(key, infos=view.infos):
                nk = canonical(recs, anchor)
                transitions += 1
                nid = ids.get(nk)
                if nid is None:
                    if len(keys) >= self.max_states:
                        complete = False
                        continue
                    nid = len(keys)
                    ids[nk] = nid
                    keys.append(nk)
                    parent.append((sid, event))
                    depth.append(depth[sid] + 1)
                succ.append(nid)
            succ_lists.append(succ)
            if not view.has_pending() and all(view.infos[v].can_stay for v in view.counts):
                idle_loop.add(sid)  # every robot may complete a null cycle here
            if not succ and complete:
                if view.is_gathered():
                    final.append(sid)
                else:
                    stuck.append(sid)
            sid += 1

        self.last_keys = keys  # the canonical states, in BFS order (tests compare them)
        violations = [found[p.name] for p in state_props if p.name in found]
        notes = []
        if "gathering" in self.props:
            dead = dead_end(self._path(stuck[0], keys, parent), keys[stuck[0]]) if stuck else None
            complete = add_liveness(violations, notes, dead, complete, self.max_states,
                                    lambda: fair_cycle_search(keys, succ_lists, set(final) | set(stuck), depth, parent,
                                                              tr, self.max_states, idle_loop))
        rules_all = list(getattr(self.model, "rules", []) or [])
        never = [r for r in rules_all if r not in rule_counts]
        verdict = verdict_of(violations, complete)
        return Result(
            verdict,
            self.scheduler,
            len(keys),
            transitions,
            time.perf_counter() - t0,
            complete,
            violations,
            dict(rule_counts),
            never,
            len(final),
            len(stuck),
            self.oracle.calls - calls0,
            notes,
            anchors,
        )

    @staticmethod
    def _path(sid: int, keys: list, parent: list) -> list:
        out = []
        while parent[sid] is not None:
            pid, ev = parent[sid]
            out.append((keys[pid], ev))
            sid = pid
        out.reverse()
        return out


# ---------------------------------------------------------------------------------------
# Fair cycles
# ---------------------------------------------------------------------------------------
def tarjan_scc(n: int, succ: Callable[[int], Iterable[int]], allowed: Callable[[int], bool]) -> list[int]:
    """Iterative Tarjan: comp[v] for every allowed vertex (-1 otherwise)."""
    index = [-1] * n
    low = [0] * n
    onstack = [False] * n
    comp = [-1] * n
    stack: list = []
    counter = 0
    ncomp = 0
    for root in range(n):
        if index[root] != -1 or not allowed(root):
            continue
        work = [(root, iter(succ(root)))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        onstack[root] = True
        while work:
            v, it = work[-1]
            advanced = False
            for w in it:
                if not allowed(w):
                    continue
                if index[w] == -1:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    onstack[w] = True
                    work.append((w, iter(succ(w))))
                    advanced = True
                    break
                if onstack[w] and index[w] < low[v]:
                    low[v] = index[w]
            if advanced:
                continue
            work.pop()
            if work:
                u = work[-1][0]
                if low[v] < low[u]:
                    low[u] = low[v]
            if low[v] == index[v]:
                while True:
                    w = stack.pop()
                    onstack[w] = False
                    comp[w] = ncomp
                    if w == v:
                        break
                ncomp += 1
    return comp


def fair_cycle_candidates(n: int, comp: list, depth: list, idle_loop, succ_lists) -> list:
    """The strongly connected components that may hold a fair cycle (see
    :func:`fair_cycle_search`): those of more than one state, or of one state in ``idle_loop``
    or with a self-loop; each as (depth of its shallowest state, component number, its states),
    states with ``comp[v] < 0`` (absorbing) left out.  Shared by both engines."""
    members: dict = {}
    for v in range(n):
        if comp[v] >= 0:
            members.setdefault(comp[v], []).append(v)
    candidates = []
    for c, vs in members.items():
        if len(vs) > 1 or vs[0] in idle_loop or any(w == vs[0] for w in succ_lists[vs[0]]):
            candidates.append((min(depth[v] for v in vs), c, vs))
    return candidates


def fair_cycle_search(keys, succ_lists, absorbing: set, depth, parent, tr: Transitions, max_states: int,
                      idle_loop: set = frozenset()):
    """A reachable fair cycle that avoids final (and dead-end) states, as a lasso, or None.

    Fairness with anonymous robots.  A cycle is fair when every robot completes a
    Look-Compute-Move cycle in it.  Identities are not in the state, so we decide it with one
    fairness bit per robot record: a robot's bit is set when it completes a cycle (a Move, or
    a Look whose move is null) and all bits are cleared at once when every bit is set (a
    *reset*).  Robots with equal records (node, pending move, travelled, bit) are
    interchangeable, so any path of this product can be lifted to labelled robots, and on the
    lifted path each robot's bit goes 0 -> 1 between two resets: a cycle through a reset edge
    is a cycle in which every robot completes a cycle, i.e. fair, and repeating it (composed
    with the grid automorphism that maps its end to its start) is an infinite fair execution
    that never reaches a final configuration.  Conversely an infinite fair execution sets all
    bits infinitely often, so in the finite product it goes round a cycle through a reset.

    Cost control: a fair cycle lies inside one strongly connected component of the bit-free
    graph (restricted to non-absorbing states), and it can be found from any state of that
    component with all bits clear (all states of an SCC reach each other), so the product is
    built only for the non-trivial SCCs, from their shallowest state.  A single state with
    only real self-loops (a move mapping the state onto a symmetric image) is non-trivial too,
    and so is a single state in ``idle_loop``: no robot pending and every robot has a frame in
    which it stays, so the adversary can let every robot complete null cycles there forever
    (null Looks are not edges of the bit-free graph, so Tarjan alone would not see this loop).

    Shortness: components are tried from the shallowest, the prefix to its shallowest state is
    a BFS shortest path and the paths inside the product are BFS paths, so the lasso is short,
    but (unlike the safety traces) it is not guaranteed to be the shortest lasso overall.
    """
    n = len(keys)
    allowed = lambda v: v not in absorbing  # noqa: E731
    comp = tarjan_scc(n, lambda v: succ_lists[v], allowed)
    candidates = fair_cycle_candidates(n, comp, depth, idle_loop, succ_lists)
    candidates.sort()
    id_of = {k: i for i, k in enumerate(keys)}
    for _, c, vs in candidates:
        res = _product_lasso(keys, id_of, set(vs), min(vs, key=lambda v: (depth[v], v)), parent, tr, max_states)
        if res == "unknown":
            return "unknown"
        if res is not None:
            return res
    return None


def dead_end(path: list, final_key, counters: bool = True) -> Violation:
    """The gathering violation of a dead end: a reachable non-final state without successors."""
    return Violation("gathering", "dead-end",
                     "a reachable configuration that is not final and from which no robot ever moves",
                     path, final_key=final_key, counters=counters)


def add_liveness(violations: list, notes: list, dead: Violation | None, complete: bool, max_states: int,
                 lasso_of) -> bool:
    """The gathering property's liveness part, shared by both engines: the dead end first (if
    any), then, when the exploration is complete, the fair cycle ``lasso_of()`` finds (a
    Violation, None, or ``"unknown"`` past the state bound).  Returns whether liveness was
    decided; says in ``notes`` why not."""
    if dead is not None:
        violations.insert(0, dead)
    if complete:
        lasso = lasso_of()
        if lasso == "unknown":
            complete = False
            notes.append("fair-cycle search exceeded the state bound")
        elif lasso is not None:
            violations.insert(1 if dead is not None else 0, lasso)
    if not complete:
        notes.append(f"state bound {max_states} reached: liveness not decided")
    return complete


def verdict_of(violations: list, complete: bool) -> str:
    """``violation`` if some property is violated, else ``unknown`` if the state bound cut the
    exploration short, else ``verified``."""
    return "violation" if violations else ("unknown" if not complete else "verified")


def _project(key: Key) -> Key:
    recs, anc = key
    return canonical([r[:5] + (0,) for r in recs], anc)


def _product_lasso(keys, id_of, scc: set, s0: int, parent, tr: Transitions, max_states: int):
    def successors(key):
        for event, recs, anchor, reset in tr.successors(key, bits=True):
            yield event, canonical(recs, anchor), reset

    product = explore_product(keys[s0], successors, lambda nk: id_of.get(_project(nk)) in scc, max_states)
    if product == "unknown":
        return product
    return lasso_in_product(*product, Checker._path(s0, keys, parent))


def explore_product(start, successors, inside, max_states: int):
    """Breadth-first exploration of the fairness product from ``start`` (bits clear), kept to the
    states for which ``inside(key)`` holds (their projection is in the component searched);
    ``successors(key)`` yields ``(event, key, reset)``.  Returns ``(pkeys, psucc, ppar, resets)``
    as :func:`lasso_in_product` takes them, or ``"unknown"`` past ``max_states`` states."""
    pid = {start: 0}
    pkeys = [start]
    ppar: list = [None]
    psucc: list = []
    resets: list = []
    i = 0
    while i < len(pkeys):
        out = []
        for event, nk, reset in successors(pkeys[i]):
            if not inside(nk):
                continue
            j = pid.get(nk)
            if j is None:
                if len(pkeys) >= max_states:
                    return "unknown"
                j = len(pkeys)
                pid[nk] = j
                pkeys.append(nk)
                ppar.append((i, event))
            out.append((j, event))
            if reset:
                resets.append((i, j, event))
        psucc.append(out)
        i += 1
    return pkeys, psucc, ppar, resets


def lasso_in_product(pkeys, psucc: list, ppar: list, resets: list, prefix: list, counters: bool = True):
    """The fair-cycle violation of an explored fairness product, or None (shared by both engines).

    ``pkeys[i]``: the product state i (the bit-free start is 0), ``psucc[i]``: its successors
    ``(j, event)`` in exploration order, ``ppar[i]``: its breadth-first parent ``(i', event)``,
    ``resets``: the edges ``(i, j, event)`` that clear the fairness bits, ``prefix``: the path from
    C(0) to the start.  A reset edge u -> v inside one strongly connected component closes a fair
    cycle: the one of least depth of u (then least u) is taken; the lasso runs start -> u (the
    breadth-first tree), the reset u -> v, the breadth-first path v -> u inside the component and
    the reset again, so every robot completes a cycle within one lap."""
    if not resets:
        return None
    comp = tarjan_scc(len(pkeys), lambda v: [w for w, _ in psucc[v]], lambda v: True)
    good = [(u, v, ev) for u, v, ev in resets if comp[u] == comp[v]]
    if not good:
        return None
    pdepth = [0] * len(pkeys)
    for w in range(1, len(pkeys)):
        pdepth[w] = pdepth[ppar[w][0]] + 1
    u, v, ev = min(good, key=lambda e: (pdepth[e[0]], e[0]))
    seg = Checker._path(u, pkeys, ppar)
    back = []
    if v != u:  # breadth-first from v to u inside v's component
        c = comp[v]
        prev = {v: None}
        queue = [v]
        qi = 0
        while qi < len(queue):
            a = queue[qi]
            qi += 1
            if a == u:
                break
            for b, e in psucc[a]:
                if comp[b] != c or b in prev:
                    continue
                prev[b] = (a, e)
                queue.append(b)
        w = u
        while prev[w] is not None:
            a, e = prev[w]
            back.append((pkeys[a], e))
            w = a
        back.reverse()
    path = prefix + seg + [(pkeys[u], ev)] + back + [(pkeys[u], ev)]
    return Violation(
        "gathering",
        "fair-cycle",
        "a fair cycle (every robot completes a Look-Compute-Move cycle in it) that never reaches a final configuration",
        path,
        loop_start=len(prefix) + len(seg) + 1,
        bits_from=len(prefix),
        final_key=pkeys[v],
        counters=counters,
    )
