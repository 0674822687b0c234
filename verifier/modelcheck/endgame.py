"""Does ANY algorithm gather from a given state?  An exact game solver (issue 17).

The question
------------
A *state* is a multiset of robots, each a node and a remaining travel budget (how many more
edges it may walk: k minus what it has walked, k the radius of C(0), the optimality of
Theorem 3), and a target node m.  The question: is there an algorithm such that every
execution from this state ends with every robot on m and no robot over its budget?

The class of algorithms quantified over (the paper's model, Section 2)
---------------------------------------------------------------------
Every algorithm whose robots are oblivious, anonymous, deterministic and disoriented (no
common axes, no common chirality), see the whole configuration with global-weak
multiplicity detection (each occupied node labelled "one robot" or "a multiplicity", lambda of
Section 2, never the count, never a budget), and in Compute either stay or move to one
adjacent node.  The decision is a function of the robot's snapshot in its local frame.

*Equivariance is no loss.*  The adversary chooses a robot's local frame at each activation
(the paper gives each robot "its own local coordinate system" and nothing more; we read it as
a frame the adversary may pick at every Look).  For any algorithm f, fix one frame per orbit
of (weak configuration, robot node) under the grid's automorphisms (translations and the 8
point symmetries) and let f' answer every member of the orbit with the image of f's answer
there.  At every (W, v) the destinations f' offers the adversary are the images of one move
under the stabiliser of v in Aut(W) (Section 2's automorphisms, respecting lambda), a subset
of what f offers.  So if no algorithm of the form "one decision per orbit, executed as any of
its images under the stabiliser" wins, no algorithm wins; that is the class searched.  Its
decisions are the *observations*: :func:`observation` (the weak configuration seen from the
robot, up to the 8 symmetries), mapped to a *decision class* (:func:`decision_classes`: the
local moves up to the observation's own symmetries).  Two states with the same observation
get the same decision, whatever the hidden counts and budgets.

Nothing else is restricted: a robot may step away from m if its budget allows it (it must then
come back, parity); robots on m may leave it; multiplicities may form anywhere, unless the
question demands otherwise (``multiplicity_on_target``: never a multiplicity off the targets
nor on two of them, the demand of the frozen-axis certificate, :mod:`verifier.paper.frozen`).
The budgets make every move cost one unit of a finite resource, so every execution makes
finitely many moves and the game graph is a DAG (rounds in which no robot moves change nothing
and are skipped).

The adversary
-------------
``ssync`` (default): each round a non-empty set of robots is activated; each activated robot
whose observation has a non-trivial stabiliser executes any of the images of its decision
(robots on one node resolved independently).  Fairness: a robot whose decision is a move is
activated eventually, so a fair execution stops only in a state where every robot's decision
is "stay": it wins iff that state is gathered on m.  Two sub-schedulers, whose executions are
SSYNC executions, so that their "no" is stronger and their "yes" weaker: ``fsync`` (every
robot every round), ``centralized`` (one robot a round) and ``pairs`` (one or two robots a
round: the smallest adversary that still moves two mirror images together, so its game has
few transitions per state and its "no" is an SSYNC "no"; a fair ``pairs`` execution stops
where an SSYNC one does, every robot deciding "stay").  SSYNC executions are ASYNC
executions (a Look followed at once by its Move), so **"no algorithm under SSYNC" implies "no
algorithm under ASYNC"; a "yes" under SSYNC says nothing about ASYNC.**

Method (encoding, solving, decoding kept apart)
-----------------------------------------------
* :func:`encode` explores every state reachable under *some* algorithm (every decision class
  that no robot of the state would pay beyond its budget) and writes the game as CNF over
  ``reach[s]`` (state s is reached) and ``x[o, c]`` (observation o takes decision class c):
  exactly one class per observation; a reached state forbids the classes that some of its
  robots cannot afford; a reached state that is not gathered needs a mover; a reached state
  and the decisions of the robots the adversary activates imply the successor is reached; a
  gathered state makes its observation stay.  States are taken up to the symmetries of the
  grid fixing m (the class is equivariant, so symmetric states have the same value).
* :func:`solve` asks z3 (as a SAT problem, DIMACS) for a model: UNSAT is an exhaustive "no"
  over the whole class; SAT gives a strategy; a time or state bound gives "unknown", never
  "no".
* :func:`decode` reads the strategy (observation -> move) back, restricted to the
  observations its own executions meet, and :func:`recheck` explores every adversary play of
  it directly (plain states in the given coordinates, no quotient, its own successor loop),
  and :func:`recheck_with_engine` runs it through the model checker of :mod:`.engine` as a
  tiny model (:class:`StrategyModel`).
* :func:`search_lazy` is a second solver without SAT, for small games (the tests compare the
  two): a depth-first search over strategies fixing a decision when a play first meets it.
"""

from __future__ import annotations

import json
import time
from collections import Counter
from dataclasses import dataclass, field
from functools import lru_cache
from itertools import combinations_with_replacement, product
from pathlib import Path

from models.base import MOVES, STAY, Decision, Snapshot
from ..paper.configuration import Configuration, render_ascii, to_pairs_string
from ..paper.grid import SYMMETRIES, Node, manhattan, translate
from ..paper.impossibility import admits_certificate
from ..paper.symmetry import admits_partitive_automorphism, automorphisms

SCHEDULERS = ("ssync", "fsync", "centralized", "pairs", "async")
SUB_SSYNC = ("fsync", "centralized", "pairs")  # sub-schedulers of SSYNC: their "no" is an SSYNC "no"

CLASS_TEXT = (
    "every algorithm whose robots are oblivious, anonymous, deterministic and disoriented (no common "
    "axes, no chirality), see the whole configuration with global-weak multiplicity detection, and in "
    "each Compute stay or move to one adjacent node, deciding from the configuration up to the grid's "
    "8 symmetries and translations (a symmetric view executes any symmetric image of its move, chosen "
    "by the adversary at each activation); no further restriction (robots may detour or leave m "
    "within their budgets)"
)

Robot = tuple[int, int, int]  # (x, y, remaining budget)
State = tuple[Robot, ...]  # sorted multiset


# ---------------------------------------------------------------------------------------
# The question
# ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Question:
    """Robots ``(x, y, budget)`` and the target ``m`` (every robot must end on m), or, with
    ``others``, a set of targets: every robot must end on one common node of ``m`` and
    ``others`` (e.g. every min-max node of C(0), where a configuration's symmetry swaps its
    candidates and no single one can be demanded).  ``pending`` (ASYNC only): robots
    ``(x, y, budget, dx, dy)`` that have looked and will step by (dx, dy), whatever happens
    meanwhile (a state in the middle of an ASYNC execution, e.g. of a counterexample trace).
    ``multiplicity_on_target``: also demand that no reached state has a multiplicity off the
    targets or multiplicities on two targets (:func:`spoils_multiplicity`)."""

    robots: tuple[Robot, ...]
    target: Node
    scheduler: str = "ssync"
    others: tuple[Node, ...] = ()
    pending: tuple[tuple[int, int, int, int, int], ...] = ()
    multiplicity_on_target: bool = False

    def __post_init__(self):
        if self.scheduler not in SCHEDULERS:
            raise ValueError(f"unknown scheduler {self.scheduler!r}; choose from {', '.join(SCHEDULERS)}")
        if not self.robots and not self.pending:
            raise ValueError("no robot")
        for x, y, b in self.robots:
            if b < 0:
                raise ValueError(f"the robot on {(x, y)} has a negative budget")
        if self.pending and self.scheduler != "async":
            raise ValueError("pending moves exist only under the async scheduler")
        for x, y, b, dx, dy in self.pending:
            if abs(dx) + abs(dy) != 1 or b < 1:
                raise ValueError(f"the pending robot on {(x, y)} must step to a neighbour and have a budget for it")
        object.__setattr__(self, "pending", tuple(sorted(map(tuple, self.pending))))
        object.__setattr__(self, "others", tuple(sorted(set(map(tuple, self.others)) - {tuple(self.target)})))

    @property
    def targets(self) -> tuple[Node, ...]:
        """m, then the other nodes the robots may gather on."""
        return (tuple(self.target),) + self.others

    def relative_targets(self) -> tuple[Node, ...]:
        """The targets with m moved to the origin."""
        mx, my = self.target
        return tuple((x - mx, y - my) for x, y in self.targets)

    def symmetries(self) -> list:
        """The point symmetries (about m) that map the target set onto itself: those the
        game's states are taken up to (all 8 for a single target)."""
        ts = set(self.relative_targets())
        return [g for g in SYMMETRIES if {g(t) for t in ts} == ts]

    @staticmethod
    def of(config: Configuration, target: Node, budget: int | None = None, budgets: dict | None = None,
           scheduler: str = "ssync", others: tuple = (), multiplicity_on_target: bool = False) -> "Question":
        """Every robot of ``config`` (multiplicities counted) with budget ``budget``, or when
        None its distance to the nearest target (no slack: robots on m stay); ``budgets``
        overrides per node."""
        robots = []
        for v in config.robots():
            b = distance_to_targets(v, (tuple(target),) + tuple(others)) if budget is None else budget
            if budgets and v in budgets:
                b = budgets[v]
            robots.append((v[0], v[1], b))
        return Question(tuple(sorted(robots)), tuple(target), scheduler, tuple(others),
                        multiplicity_on_target=multiplicity_on_target)

    def config(self) -> Configuration:
        return Configuration([(x, y) for x, y, _ in self.robots] + [(x, y) for x, y, *_ in self.pending])

    def relative(self) -> State:
        """The robots with m moved to the origin."""
        mx, my = self.target
        return tuple(sorted((x - mx, y - my, b) for x, y, b in self.robots))


def checked_question(config: Configuration, scheduler: str = "ssync") -> Question:
    """The question the model checker's properties put to EVERY algorithm from C(0) = ``config``
    (one robot per node): gather (property 1) on a node no robot walks more than the radius k
    to (property 2), so on a min-max node of C(0) (the targets: all of them, any one will do),
    every robot with budget k; and, unless C(0) has a rotational symmetry (property 5 is exempt
    there, as Lemma 27's rotational case and the I4 finalisation allow), no multiplicity off
    the meeting node.

    Reading: property 5 asks that a multiplicity lie on a node the algorithm itself reports as
    its target, which only names something for an algorithm that reports targets; for every
    algorithm we read it as the frozen-axis certificate does (:mod:`verifier.paper.frozen`):
    multiplicities only where the robots gather.  The game demands less (a multiplicity on any
    min-max node, never on two at once, :func:`spoils_multiplicity`), so its "no" holds for that
    reading.  Lemma 41 (never-U) is not demanded: a "no" holds without it."""
    from ..paper.classes import rotations
    from ..paper.definitions import minmax_nodes, radius

    if any(config.multiplicity(v) > 1 for v in config.nodes):
        raise ValueError("the checker's question is asked of an initial configuration (one robot per node)")
    targets = sorted(minmax_nodes(config))
    return Question.of(config, targets[0], radius(config), None, scheduler, tuple(targets[1:]),
                       multiplicity_on_target=not rotations(config))


# ---------------------------------------------------------------------------------------
# Observations and decisions (Section 2: snapshot, lambda, automorphisms)
# ---------------------------------------------------------------------------------------
def weak_configuration(state: State) -> Configuration:
    """What every robot sees of ``state``: the occupied nodes with lambda (Section 2)."""
    return Configuration(Counter((x, y) for x, y, _ in state)).weak()


def observation(W: Configuration, v: Node):
    """(key, g0): the snapshot of a robot on v, ``(x, y, lambda)`` cells with the robot at
    the origin, least over the 8 frames (the key), and a frame g0 giving it.  Robots whose
    snapshots are images of each other under a grid automorphism get the same key."""
    best = None
    for g in SYMMETRIES:
        cells = tuple(sorted((*g((u[0] - v[0], u[1] - v[1])), W.lam(u)) for u in W.nodes))
        if best is None or cells < best[0]:
            best = (cells, g)
    return best


def key_stabiliser(key) -> list:
    """The point symmetries mapping the observation ``key`` onto itself."""
    cells = set(key)
    return [g for g in SYMMETRIES if {(*g((x, y)), lam) for x, y, lam in key} == cells]


@lru_cache(maxsize=200_000)
def decision_classes(key) -> tuple[Node, ...]:
    """The decisions open to a robot with this observation: the 5 local moves (stay and
    the 4 neighbours) up to the observation's own symmetries, one representative each
    (a move and its symmetric image give the adversary the same choices)."""
    stab = key_stabiliser(key)
    reps, seen = [], set()
    for d in MOVES:
        if d in seen:
            continue
        seen.update(g(d) for g in stab)
        reps.append(d)
    return tuple(reps)


def images(W: Configuration, v: Node, g0, d: Node) -> tuple[Node, ...]:
    """The global destinations of a robot on v deciding the local move d in the key frame
    g0: v + g0^-1(d) and its images under the automorphisms of W fixing v (Section 2;
    :func:`verifier.paper.symmetry.automorphisms`), any of which the adversary may pick."""
    w = translate(g0.inverse()(d), v)
    return tuple(sorted({phi(w) for phi in automorphisms(W, include_identity=True) if phi(v) == v}))


def _as_targets(m) -> tuple[Node, ...]:
    """A target ``(x, y)`` or a collection of targets, as a tuple of nodes."""
    return (tuple(m),) if isinstance(m[0], int) else tuple(tuple(t) for t in m)


def distance_to_targets(w: Node, m) -> int:
    """The distance from w to the nearest target (``m``: one node or several)."""
    return min(manhattan(w, t) for t in _as_targets(m))


def affordable(robot: Robot, w: Node, m) -> bool:
    """A robot with budget b on v may step to w iff it can still reach a target (``m``: one
    node or several): b - 1 >= d(w, m) (a stay is always affordable)."""
    x, y, b = robot
    if (x, y) == w:
        return True
    return b - 1 >= distance_to_targets(w, m)


def gathered(state: State, m) -> bool:
    """Every robot on one node, and that node a target (``m``: one node or several)."""
    nodes = {(x, y) for x, y, _ in state}
    return len(nodes) == 1 and nodes.pop() in _as_targets(m)


def spoils_multiplicity(state, m) -> bool:
    """A multiplicity on a node that is not a target, or multiplicities on two targets (the
    robots can then not gather on every node holding one): what ``multiplicity_on_target``
    forbids.  Its "no" is a "no" for the stricter demand that every multiplicity ever formed is
    on the node where the robots gather (:mod:`verifier.paper.frozen`), which also excludes
    multiplicities on two targets one after the other."""
    ts = _as_targets(m)
    counts = Counter((r[0], r[1]) for r in state)
    mult = [v for v, c in counts.items() if c > 1]
    return any(v not in ts for v in mult) or len(mult) > 1


def canonical_state(state: State, syms=SYMMETRIES) -> State:
    """``state`` (m at the origin) up to the symmetries ``syms`` fixing the origin (all 8,
    or those keeping the target set, :meth:`Question.symmetries`): the least sorted image.
    Exact: the class of algorithms is equivariant, so a state and its image have the same
    executions up to that image."""
    return min(tuple(sorted((g.a * x + g.b * y, g.c * x + g.d * y, b) for x, y, b in state)) for g in syms)


class CanonicalCache:
    """:func:`canonical_state` memoised for one game (a state is met again from many
    predecessors; the encoding spent most of its time re-canonicalising them)."""

    def __init__(self, syms):
        self.syms = list(syms)
        self._memo: dict = {}

    def __call__(self, state: State) -> State:
        out = self._memo.get(state)
        if out is None:
            out = self._memo[state] = canonical_state(state, self.syms)
        return out


class WeakCache:
    """What depends only on the weak configuration of a state (the nodes and lambda, not the
    budgets or pending moves): each node's observation and each decision's images, computed
    once per weak configuration met (game states that differ only in budgets share it)."""

    def __init__(self):
        self._obs: dict = {}
        self._dests: dict = {}

    def weak(self, state: State) -> tuple[Configuration, dict]:
        cells = tuple(sorted(Counter((x, y) for x, y, _ in state).items()))
        hit = self._obs.get(cells)
        if hit is None:
            W = weak_configuration(state)
            hit = self._obs[cells] = (W, {v: observation(W, v) for v in W.nodes}, cells)
        return hit

    def dests(self, W: Configuration, cells, v: Node, g0, d: Node) -> tuple[Node, ...]:
        k = (cells, v, d)
        out = self._dests.get(k)
        if out is None:
            out = self._dests[k] = images(W, v, g0, d)
        return out


@dataclass
class StateInfo:
    """One state's robots by node and each node's observation."""

    state: State
    W: Configuration
    groups: dict  # (x, y, b) -> count
    node_obs: dict  # node -> (key, g0)
    cache: "WeakCache | None" = None
    cells: tuple = ()

    @staticmethod
    def of(state: State, cache: "WeakCache | None" = None) -> "StateInfo":
        if cache is None:
            W = weak_configuration(state)
            return StateInfo(state, W, dict(Counter(state)), {v: observation(W, v) for v in W.nodes})
        W, node_obs, cells = cache.weak(state)
        return StateInfo(state, W, dict(Counter(state)), node_obs, cache, cells)

    def observations(self) -> list:
        return sorted({k for k, _ in self.node_obs.values()})

    def dests(self, v: Node, d: Node) -> tuple[Node, ...]:
        key, g0 = self.node_obs[v]
        if self.cache is not None:
            return self.cache.dests(self.W, self.cells, v, g0, d)
        return images(self.W, v, g0, d)

    def affordable_class(self, key, d: Node, m: Node) -> bool:
        """Every robot of this observation can afford every image of d (:func:`affordable`)."""
        ts = _as_targets(m)
        for (x, y, b), _ in self.groups.items():
            if self.node_obs[(x, y)][0] != key:
                continue
            if not all(affordable((x, y, b), w, ts) for w in self.dests((x, y), d)):
                return False
        return True


def apply_moves(state: State, moved: list) -> State:
    """The state after each robot ``(x, y, b)`` of ``moved`` steps to its destination."""
    rest = Counter(state)
    for r, w in moved:
        rest[r] -= 1
    out = [r for r, c in rest.items() for _ in range(c)]
    out += [(w[0], w[1], r[2] - (0 if (r[0], r[1]) == w else 1)) for r, w in moved]
    return tuple(sorted(out))


def activations(info: StateInfo, decided: dict, scheduler: str):
    """Every way the adversary may activate robots of ``info`` whose observation is in
    ``decided`` (key -> decision, never stay), yielding (keys of the activated robots,
    [(robot, destination), ...]).  ``ssync``: any non-empty set, each robot any image of its
    decision (robots on one node independently); ``centralized``: one robot; ``fsync``:
    every robot of ``decided`` (the caller passes every observation)."""
    movers = []  # (robot, how many share it, its key, the images of its decision)
    for r, c in info.groups.items():
        key = info.node_obs[(r[0], r[1])][0]
        if key in decided:
            movers.append((r, c, key, info.dests((r[0], r[1]), decided[key])))
    if scheduler == "centralized":
        for r, _c, key, dests in movers:
            for w in dests:
                yield frozenset([key]), [(r, w)]
        return
    if scheduler == "pairs":
        yield from _pair_rounds(movers)
        return
    per = [(r, key, list(combinations_with_replacement(dests if scheduler == "fsync" else (None,) + dests, c)))
           for r, c, key, dests in movers]
    for combo in product(*[p[2] for p in per]):
        moved, keys = [], set()
        for (r, key, _), choice in zip(per, combo):
            for w in choice:
                if w is not None:
                    moved.append((r, w))
                    keys.add(key)
        if moved:
            yield frozenset(keys), moved


def _pair_rounds(movers):
    """The rounds of the ``pairs`` adversary: one robot, or two (of one node or of two), each
    stepping to any image of its decision.  ``movers``: (robot, how many robots share it, its
    key, its destinations).  Yields (keys of the activated robots, [(robot, destination), ...])."""
    for i, (r, c, key, dests) in enumerate(movers):
        for w in dests:
            yield frozenset([key]), [(r, w)]
        if c >= 2:
            for w1, w2 in combinations_with_replacement(dests, 2):
                yield frozenset([key]), [(r, w1), (r, w2)]
        for r2, _c2, key2, dests2 in movers[i + 1:]:
            for w1 in dests:
                for w2 in dests2:
                    yield frozenset([key, key2]), [(r, w1), (r2, w2)]


# ---------------------------------------------------------------------------------------
# Encoding
# ---------------------------------------------------------------------------------------
@dataclass
class Encoding:
    question: Question
    states: dict = field(default_factory=dict)  # canonical state -> reach variable
    xvars: dict = field(default_factory=dict)  # (key, decision) -> variable
    classes: dict = field(default_factory=dict)  # key -> decision classes
    clauses: set = field(default_factory=set)
    complete: bool = True
    nvars: int = 0

    def var(self) -> int:
        self.nvars += 1
        return self.nvars

    def reach(self, s: State) -> tuple[int, bool]:
        v = self.states.get(s)
        if v is not None:
            return v, False
        v = self.states[s] = self.var()
        return v, True

    def x(self, key, d: Node) -> int:
        if key not in self.classes:
            self.classes[key] = decision_classes(key)
            vs = [self.xvars.setdefault((key, c), self.var()) for c in self.classes[key]]
            self.clauses.add(tuple(vs))  # at least one decision
            for i in range(len(vs)):
                for j in range(i + 1, len(vs)):
                    self.clauses.add((-vs[i], -vs[j]))  # at most one
        return self.xvars[(key, d)]

    def dimacs(self) -> str:
        lines = [f"p cnf {self.nvars} {len(self.clauses)}"]
        lines += [" ".join(map(str, c)) + " 0" for c in sorted(self.clauses)]
        return "\n".join(lines) + "\n"


PROGRESS_EVERY = 10_000  # expanded states between two progress reports


def encode(q: Question, max_states: int = 200_000, progress=None) -> Encoding:
    """The game from ``q`` as CNF (see the module docstring).  States beyond ``max_states``
    are not expanded and the encoding is marked incomplete.  ``progress(msg)``, if given, hears
    the number of states expanded and found every :data:`PROGRESS_EVERY` expansions."""
    if q.scheduler == "async":
        return encode_async(q, max_states, progress)
    m0, syms = q.relative_targets(), q.symmetries()
    cache = WeakCache()
    canon = CanonicalCache(syms)
    enc = Encoding(q)
    start = canon(q.relative())
    r0, _ = enc.reach(start)
    enc.clauses.add((r0,))
    strict = q.multiplicity_on_target
    if strict and spoils_multiplicity(start, m0):
        enc.clauses.add((-r0,))
    queue = [start]
    expanded = 0
    while queue:
        s = queue.pop()
        expanded += 1
        if progress and expanded % PROGRESS_EVERY == 0:
            progress(f"{expanded} states expanded, {len(enc.states)} found (bound {max_states})")
        rs = enc.states[s]
        info = StateInfo.of(s, cache)
        keys = info.observations()
        if gathered(s, m0):
            enc.clauses.add((-rs, enc.x(keys[0], STAY)))
            continue
        feasible = {}
        movers_lits = []
        for key in keys:
            ok = []
            for d in decision_classes(key):
                if d == STAY:
                    enc.x(key, d)
                    continue
                if info.affordable_class(key, d, m0):
                    ok.append(d)
                    movers_lits.append(enc.x(key, d))
                else:
                    enc.clauses.add((-rs, -enc.x(key, d)))
            feasible[key] = ok
        enc.clauses.add(tuple([-rs] + movers_lits))  # not gathered: someone must move
        for choice in _choices(keys, feasible, q.scheduler):
            decided = {k: d for k, d in choice.items() if d != STAY}
            if not decided:
                continue
            for used, moved in activations(info, decided, q.scheduler):
                if q.scheduler != "fsync" and used != decided.keys():
                    continue  # the same clause comes from the choice of the activated alone
                s2 = canon(apply_moves(s, moved))
                ante = used if q.scheduler != "fsync" else choice.keys()
                if strict and spoils_multiplicity(s2, m0):
                    # the adversary may reach a spoiled state: these decisions are forbidden here
                    enc.clauses.add(tuple(sorted([-rs] + [-enc.x(k, choice[k]) for k in ante])))
                    continue
                if s2 not in enc.states and len(enc.states) >= max_states:
                    enc.complete = False
                    continue
                r2, new = enc.reach(s2)
                if new:
                    queue.append(s2)
                enc.clauses.add(tuple(sorted([-rs, r2] + [-enc.x(k, choice[k]) for k in ante])))
    return enc


def _choices(keys, feasible: dict, scheduler: str):
    """The joint decisions whose activations :func:`encode` enumerates.  Under SSYNC and
    the centralized scheduler a successor depends only on the activated robots' decisions,
    so each observation is taken on its own (one move decided at a time, the others staying,
    and every combination of moves for the sets of several); under FSYNC every robot is
    activated and the joint decision (stays included) is enumerated."""
    if scheduler == "fsync":
        for combo in product(*[[STAY] + feasible[k] for k in keys]):
            yield dict(zip(keys, combo))
        return
    if scheduler == "pairs":  # at most two robots move, so at most two observations decide
        for i, k in enumerate(keys):
            for d in feasible[k]:
                yield {k: d}
                for k2 in keys[i + 1:]:
                    for d2 in feasible[k2]:
                        yield {k: d, k2: d2}
        return
    opts = [[None] + feasible[k] for k in keys]
    for combo in product(*opts):
        yield {k: d for k, d in zip(keys, combo) if d is not None}


# ---------------------------------------------------------------------------------------
# ASYNC: robots with pending moves
# ---------------------------------------------------------------------------------------
# A record is (x, y, budget, dx, dy): (dx, dy) the pending move a robot computed at its last
# Look, (0, 0) when idle.  Transitions: the Look of an idle robot whose decision is a move
# (the adversary picks the image; the robot becomes pending), or the Move of a pending robot
# (it steps, whatever happened since, pays one unit of budget, and is idle).  A Look deciding
# "stay" changes nothing.  Every transition lowers 2 * (sum of budgets) + (idle robots), so
# the graph is a DAG, and a fair execution stops exactly in a state with no pending robot
# where every robot's decision is "stay".
AsyncRecord = tuple[int, int, int, int, int]


def canonical_async(state, syms=SYMMETRIES) -> tuple:
    """An ASYNC state (m at the origin) up to the symmetries ``syms`` fixing the origin
    (:func:`canonical_state`), pending directions carried along."""
    return min(tuple(sorted((*g((x, y)), b, *g((dx, dy))) for x, y, b, dx, dy in state)) for g in syms)


def async_start(q: Question) -> tuple:
    """The question's ASYNC state with m at the origin: idle robots and pending ones."""
    mx, my = q.target
    return tuple(sorted([(x, y, b, 0, 0) for x, y, b in q.relative()]
                        + [(x - mx, y - my, b, dx, dy) for x, y, b, dx, dy in q.pending]))


def _positions(state) -> tuple[Robot, ...]:
    return tuple(sorted((r[0], r[1], r[2]) for r in state))


def async_successors(state, decide_node):
    """(look key or None, successor) for every transition; ``decide_node(v)`` gives the
    (key, images of the decision) of an idle robot on v, or None when it stays."""
    seen = set()
    for i, r in enumerate(state):
        if r in seen:
            continue
        seen.add(r)
        x, y, b, dx, dy = r
        rest = state[:i] + state[i + 1:]
        if dx or dy:
            yield None, tuple(sorted(rest + ((x + dx, y + dy, b - 1, 0, 0),)))
            continue
        dec = decide_node((x, y))
        if dec is None:
            continue
        key, dests = dec
        for w in dests:
            yield key, tuple(sorted(rest + ((x, y, b, w[0] - x, w[1] - y),)))


def encode_async(q: Question, max_states: int = 200_000, progress=None) -> Encoding:
    """The ASYNC game as CNF: as :func:`encode`, with Looks and Moves as transitions."""
    m0, syms = q.relative_targets(), q.symmetries()
    cache = WeakCache()
    enc = Encoding(q)
    start = canonical_async(async_start(q), syms)
    r0, _ = enc.reach(start)
    enc.clauses.add((r0,))
    strict = q.multiplicity_on_target
    if strict and spoils_multiplicity(start, m0):
        enc.clauses.add((-r0,))
    queue = [start]
    expanded = 0
    while queue:
        s = queue.pop()
        expanded += 1
        if progress and expanded % PROGRESS_EVERY == 0:
            progress(f"{expanded} states expanded, {len(enc.states)} found (bound {max_states})")
        rs = enc.states[s]
        info = StateInfo.of(_positions(s), cache)
        idle = {(x, y) for x, y, _, dx, dy in s if not (dx or dy)}
        pending = any(r[3] or r[4] for r in s)
        if not pending and gathered(_positions(s), m0):
            enc.clauses.add((-rs, enc.x(info.observations()[0], STAY)))
            continue
        idle_info = StateInfo(info.state, info.W,
                              dict(Counter((x, y, b) for x, y, b, dx, dy in s if not (dx or dy))), info.node_obs,
                              info.cache, info.cells)
        movers_lits = []
        feasible: dict = {}
        for key in sorted({info.node_obs[v][0] for v in idle}):
            for d in decision_classes(key):
                if d == STAY:
                    enc.x(key, d)
                elif idle_info.affordable_class(key, d, m0):
                    feasible.setdefault(key, []).append(d)
                    movers_lits.append(enc.x(key, d))
                else:
                    enc.clauses.add((-rs, -enc.x(key, d)))
        if not pending:
            enc.clauses.add(tuple([-rs] + movers_lits))
        succ = []
        for i, r in enumerate(sorted(set(s))):
            x, y, b, dx, dy = r
            rest = list(s)
            rest.remove(r)
            if dx or dy:
                succ.append(((), tuple(sorted(rest + [(x + dx, y + dy, b - 1, 0, 0)]))))
                continue
            key = info.node_obs[(x, y)][0]
            for d in feasible.get(key, []):
                for w in info.dests((x, y), d):
                    succ.append((((key, d),), tuple(sorted(rest + [(x, y, b, w[0] - x, w[1] - y)]))))
        for ante, s2 in succ:
            s2 = canonical_async(s2, syms)
            if strict and spoils_multiplicity(s2, m0):
                # a Move (no antecedent) or a Look into a spoiled state: the state, or the
                # decision taken in it, is forbidden
                enc.clauses.add(tuple(sorted([-rs] + [-enc.x(k, d) for k, d in ante])))
                continue
            if s2 not in enc.states and len(enc.states) >= max_states:
                enc.complete = False
                continue
            r2, new = enc.reach(s2)
            if new:
                queue.append(s2)
            enc.clauses.add(tuple(sorted([-rs, r2] + [-enc.x(k, d) for k, d in ante])))
    return enc


def recheck_async(q: Question, strategy: dict, max_states: int = 2_000_000) -> "Recheck":
    """:func:`recheck` for ASYNC: every interleaving of Looks and Moves of ``strategy``."""
    m = q.targets
    start = tuple(sorted([(x, y, b, 0, 0) for x, y, b in q.robots] + list(q.pending)))
    seen = {start}
    stack = [start]
    used: dict = {}
    while stack:
        s = stack.pop()
        pos = _positions(s)
        if q.multiplicity_on_target and spoils_multiplicity(pos, m):
            return Recheck(False, len(seen), f"a multiplicity off the targets (or on two) in {_show(pos)}", used)
        W = weak_configuration(pos)
        obs = {v: observation(W, v) for v in W.nodes}
        idle_nodes = {(r[0], r[1]) for r in s if not (r[3] or r[4])}
        for v, (key, _) in obs.items():
            if v not in idle_nodes:
                continue  # only an idle robot looks (a pending one moves whatever it would now decide)
            if key not in strategy:
                return Recheck(False, len(seen), f"no decision for the observation of {v} in {_show(pos)}", used, key)
            used[key] = strategy[key]
        pending = any(r[3] or r[4] for r in s)
        movers = {v for v, (key, _) in obs.items() if v in idle_nodes and strategy[key] != STAY}
        if not pending and gathered(pos, m):
            if movers:
                return Recheck(False, len(seen), f"the gathered state {_show(pos)} does not stay", used)
            continue
        idle_movers = {x_y for x_y in movers if any((r[0], r[1]) == x_y and not (r[3] or r[4]) for r in s)}
        if not pending and not idle_movers:
            return Recheck(False, len(seen), f"dead end: nobody moves in {_show(pos)}", used)
        for r in s:
            if not (r[3] or r[4]) and (r[0], r[1]) in movers:
                key, g0 = obs[(r[0], r[1])]
                for w in images(W, (r[0], r[1]), g0, strategy[key]):
                    if not affordable(r[:3], w, m):
                        return Recheck(False, len(seen), f"the robot on {(r[0], r[1])} (budget {r[2]}) cannot afford {w} "
                                                         f"in {_show(pos)}", used)

        def node_decision(v):
            if v not in movers:
                return None
            key, g0 = obs[v]
            return key, images(W, v, g0, strategy[key])

        for _, s2 in async_successors(s, node_decision):
            if s2 not in seen:
                if len(seen) >= max_states:
                    return Recheck(False, len(seen), f"state bound {max_states} reached", used)
                seen.add(s2)
                stack.append(s2)
    return Recheck(True, len(seen), "every play gathers on m within the budgets", used)


# ---------------------------------------------------------------------------------------
# Solving
# ---------------------------------------------------------------------------------------
def solve(enc: Encoding, timeout_s: float = 600.0) -> tuple[str, set | None]:
    """z3 on the DIMACS of ``enc``: ("sat", the true variables), ("unsat", None) or
    ("unknown", None) when the solver gives up or runs out of time."""
    import z3

    s = z3.SolverFor("QF_FD")
    s.set("timeout", int(timeout_s * 1000))
    s.from_string(enc.dimacs())
    r = s.check()
    if r == z3.unsat:
        return "unsat", None
    if r != z3.sat:
        return "unknown", None
    model = s.model()
    true = set()
    for dcl in model.decls():
        name = dcl.name()
        if name.startswith("k!") and z3.is_true(model[dcl]):
            true.add(int(name[2:]))
    return "sat", true


# ---------------------------------------------------------------------------------------
# Decoding and re-checking
# ---------------------------------------------------------------------------------------
def decode(enc: Encoding, true: set) -> dict:
    """The strategy of a model: observation key -> local move (in the key's frame)."""
    return {key: d for (key, d), v in enc.xvars.items() if v in true}


def _decided(strategy: dict, key) -> Node:
    if key not in strategy:
        raise KeyError(key)
    return strategy[key]


@dataclass
class Recheck:
    ok: bool
    states: int
    message: str
    used: dict  # the observations met -> move
    missing: tuple | None = None  # the first observation met without a decision


def recheck(q: Question, strategy: dict, max_states: int = 500_000) -> Recheck:
    """Every adversary play of ``strategy`` from ``q``, explored state by state in the
    question's own coordinates (no quotient): every reached state that is not gathered on m
    has a robot whose decision is a move, every image of every decided move is within the
    robot's budget, every observation met has a decision, and the gathered state stays
    (with several targets: gathered on one of them)."""
    m = q.targets
    start = tuple(sorted(q.robots))
    seen = {start}
    stack = [start]
    used: dict = {}
    while stack:
        s = stack.pop()
        if q.multiplicity_on_target and spoils_multiplicity(s, m):
            return Recheck(False, len(seen), f"a multiplicity off the targets (or on two) in {_show(s)}", used)
        W = weak_configuration(s)
        obs = {v: observation(W, v) for v in W.nodes}
        decided = {}
        for v, (key, g0) in obs.items():
            if key not in strategy:
                return Recheck(False, len(seen), f"no decision for the observation of {v} in {_show(s)}", used, key)
            used[key] = strategy[key]
            d = strategy[key]
            if d != STAY:
                decided[v] = images(W, v, g0, d)
        if gathered(s, m):
            if decided:
                return Recheck(False, len(seen), f"the gathered state {_show(s)} does not stay", used)
            continue
        if not decided:
            return Recheck(False, len(seen), f"dead end: nobody moves in {_show(s)}", used)
        robots = sorted(Counter(s).items())
        per = []
        for r, c in robots:
            v = (r[0], r[1])
            if v not in decided:
                continue
            for w in decided[v]:
                if not affordable(r, w, m):
                    return Recheck(False, len(seen), f"the robot on {v} (budget {r[2]}) cannot afford {w} in {_show(s)}", used)
            if q.scheduler == "fsync":
                per.append([[(r, w) for w in ch] for ch in combinations_with_replacement(decided[v], c)])
            else:
                per.append([[(r, w) for w in ch if w is not None]
                            for ch in combinations_with_replacement((None,) + decided[v], c)])
        if q.scheduler == "centralized":
            rounds = [[(r, w)] for r, c in robots if (r[0], r[1]) in decided for w in decided[(r[0], r[1])]]
        elif q.scheduler == "pairs":
            rounds = [moved for _, moved in _pair_rounds([(r, c, None, decided[(r[0], r[1])]) for r, c in robots
                                                          if (r[0], r[1]) in decided])]
        else:
            rounds = [sum(ch, []) for ch in product(*per)]
        for moved in rounds:
            if not moved:
                continue
            s2 = apply_moves(s, moved)
            if s2 not in seen:
                if len(seen) >= max_states:
                    return Recheck(False, len(seen), f"state bound {max_states} reached", used)
                seen.add(s2)
                stack.append(s2)
    return Recheck(True, len(seen), "every play gathers on m within the budgets", used)


def search_lazy(q: Question, max_nodes: int = 100_000, seed: dict | None = None) -> tuple[str, dict | None]:
    """A second, independent solver for small games: a depth-first search over strategies
    that fixes an observation's decision only when :func:`recheck` (or
    :func:`recheck_async`) first meets it, trying every decision class.  Exhaustive: every
    strategy agrees with one branch on the observations its plays meet, and a failure found
    by the re-check involves decided observations only, so it refutes every extension.
    ("yes", strategy), ("no", None), or ("unknown", None) after ``max_nodes`` re-checks.
    ``seed``: decisions fixed in advance (e.g. a strategy found under another scheduler); the
    search is then exhaustive only over its extensions, so its "no" is reported "unknown"."""
    check = recheck_async if q.scheduler == "async" else recheck
    budget = [max_nodes]

    def dfs(strategy: dict):
        if budget[0] <= 0:
            return "unknown", None
        budget[0] -= 1
        rc = check(q, strategy)
        if rc.ok:
            return "yes", rc.used
        if rc.missing is None:
            return "no", None
        unknown = False
        for d in decision_classes(rc.missing):
            res, found = dfs({**strategy, rc.missing: d})
            if res == "yes":
                return res, found
            unknown |= res == "unknown"
        return ("unknown" if unknown else "no"), None

    res, found = dfs(dict(seed or {}))
    return ("unknown" if seed and res == "no" else res), found


class StrategyModel:
    """A strategy as a model of :mod:`models.base`: Compute looks the snapshot's
    observation up and returns its move in the robot's local frame; an observation with no
    decision is an error (the strategy was not closed)."""

    name = "endgame-strategy"
    rules = ["table"]

    def __init__(self, strategy: dict):
        self.strategy = strategy

    def compute(self, snapshot: Snapshot) -> Decision:
        best = None
        for g in SYMMETRIES:
            cells = tuple(sorted((*g((x, y)), lam) for x, y, lam in snapshot.cells))
            if best is None or cells < best[0]:
                best = (cells, g)
        key, g = best
        d = _decided(self.strategy, key)
        return Decision(move=g.inverse()(d), rule="table")


def recheck_with_engine(q: Question, strategy: dict, scheduler: str = "ssync", max_states: int = 200_000) -> dict:
    """The strategy through :class:`verifier.modelcheck.engine.Checker` from the question's
    configuration (gathering and optimality).  The engine's optimality allows every robot
    the radius k of that configuration, so it checks the budgets only when every robot has
    budget k; :func:`recheck` checks them exactly."""
    from ..paper.definitions import radius
    from .engine import Checker

    if q.pending:
        return {"verdict": "not run", "states": None,
                "message": "the model checker starts from a configuration, not from pending moves"}
    k = radius(q.config())
    if max(b for _, _, b in q.robots) > k:
        return {"verdict": "not run", "states": None,
                "message": f"a budget exceeds the radius k = {k}, which the engine's optimality allows every robot"}
    chk = Checker(StrategyModel(strategy), scheduler=scheduler, properties=["gathering", "optimality"],
                  max_states=max_states)
    try:
        res = chk.run(q.config())
    except KeyError:
        return {"verdict": "violation", "message": "an observation with no decision was reached", "states": None}
    msgs = [v.message for v in res.violations]
    return {"verdict": res.verdict, "states": res.states, "message": "; ".join(msgs)}


# ---------------------------------------------------------------------------------------
# The whole decision
# ---------------------------------------------------------------------------------------
@dataclass
class Verdict:
    question: Question
    answer: str  # "yes", "no", "unknown"
    reason: str
    states: int
    observations: int
    clauses: int
    seconds: float
    strategy: dict | None = None
    recheck: Recheck | None = None
    engine: dict | None = None

    def to_json(self) -> dict:
        q = self.question
        d = {
            "robots": [list(r) for r in q.robots],
            "configuration": to_pairs_string(q.config()),
            "target": list(q.target),
            "scheduler": q.scheduler,
            **({"other_targets": [list(t) for t in q.others]} if q.others else {}),
            **({"pending": [list(r) for r in q.pending]} if q.pending else {}),
            **({"multiplicity_on_target": True} if q.multiplicity_on_target else {}),
            "answer": self.answer,
            "reason": self.reason,
            "class": CLASS_TEXT,
            "states": self.states,
            "observations": self.observations,
            "clauses": self.clauses,
            "seconds": round(self.seconds, 2),
        }
        if self.strategy is not None:
            d["strategy"] = [{"observation": [list(c) for c in key], "move": list(mv)}
                             for key, mv in sorted(self.strategy.items())]
            d["recheck"] = {"ok": self.recheck.ok, "states": self.recheck.states, "message": self.recheck.message}
            if self.engine is not None:
                d["engine_recheck"] = self.engine
        return d


def decide(q: Question, max_states: int = 200_000, timeout_s: float = 600.0, engine: bool = True,
           progress=None) -> Verdict:
    """Encode, solve, decode, re-check.  "no" only from UNSAT of a complete encoding;
    "yes" only with a strategy that :func:`recheck` confirms; otherwise "unknown"."""
    t0 = time.perf_counter()
    enc = encode(q, max_states, progress)
    stats = dict(states=len(enc.states), observations=len(enc.classes), clauses=len(enc.clauses))
    if progress:
        progress(f"encoded: {stats['states']} states, {stats['clauses']} clauses; solving")
    if not enc.complete:
        return Verdict(q, "unknown", f"state bound {max_states} reached", seconds=time.perf_counter() - t0, **stats)
    res, true = solve(enc, timeout_s)
    if res == "unsat":
        return Verdict(q, "no", "no algorithm of the class: the game's CNF over every reachable state is unsatisfiable",
                       seconds=time.perf_counter() - t0, **stats)
    if res == "unknown":
        return Verdict(q, "unknown", f"the SAT solver gave up (timeout {timeout_s} s)",
                       seconds=time.perf_counter() - t0, **stats)
    strategy = decode(enc, true)
    rc = recheck_async(q, strategy) if q.scheduler == "async" else recheck(q, strategy)
    if not rc.ok:
        raise AssertionError(f"ENCODING BUG: the strategy found fails its re-check: {rc.message}")
    eng = None
    if engine and q.scheduler in ("ssync", "fsync", "async"):  # the engine has no centralized scheduler
        eng = recheck_with_engine(q, rc.used, q.scheduler)
        if eng["verdict"] not in ("verified", "not run"):
            raise AssertionError(f"ENCODING BUG: the model checker rejects the strategy: {eng['message']}")
    return Verdict(q, "yes", "a strategy found and re-checked on every adversary play",
                   seconds=time.perf_counter() - t0, strategy=rc.used, recheck=rc, engine=eng, **stats)


# ---------------------------------------------------------------------------------------
# A counterexample trace, state by state: where does the model lose?
# ---------------------------------------------------------------------------------------
def trace_questions(trace: dict, multiplicity_on_target: bool = False) -> list[tuple[int, "Question | None"]]:
    """Every state of an ASYNC counterexample trace (:mod:`verifier.modelcheck.trace`
    format: robot i starts on ``initial[i]``) as a question: (number of events before it,
    question), C(0) first.  A robot's budget is k (the radius of C(0), the optimality of
    Theorem 3) minus the edges it has walked; a robot that has looked and not moved is
    pending; the targets are the min-max nodes of C(0) (a robot walking at most k can end
    nowhere else, :func:`verifier.paper.definitions.minmax_nodes`).  None instead of a
    question where a robot has walked more than k, or will by its pending step: no algorithm
    gathers within the budgets from there, nor from any later state.  With
    ``multiplicity_on_target`` every question makes that demand, and a state that already
    breaks it (:func:`spoils_multiplicity`) is None too."""
    from ..paper.definitions import minmax_nodes, radius

    if trace.get("scheduler") != "async":
        raise ValueError("only ASYNC traces are read state by state (Looks and Moves)")
    initial = [tuple(v) for v in trace["initial"]]
    C0 = Configuration(initial)
    k = radius(C0)
    m, *others = sorted(minmax_nodes(C0))
    pos = dict(enumerate(initial))
    walked = {i: 0 for i in pos}
    pending: dict = {}

    def question() -> Question | None:
        if any(k - walked[i] < (1 if i in pending else 0) for i in pos):
            return None  # a robot has walked more than k, or its pending step will make it
        if multiplicity_on_target and spoils_multiplicity(list(pos.values()), (m, *others)):
            return None  # the demand is already broken
        idle = tuple(sorted((*pos[i], k - walked[i]) for i in pos if i not in pending))
        pend = tuple((*pos[i], k - walked[i], pending[i][0] - pos[i][0], pending[i][1] - pos[i][1]) for i in pending)
        return Question(idle, m, "async", tuple(others), pend, multiplicity_on_target)

    out = [(0, question())]
    for n, e in enumerate(trace["events"], start=1):
        r = e["robot"]
        if e["kind"] == "look":
            if tuple(e["destination"]) != pos[r]:
                pending[r] = tuple(e["destination"])
        elif e["kind"] == "move":
            dest = pending.pop(r)
            walked[r] += manhattan(pos[r], dest)
            pos[r] = dest
        else:
            raise ValueError(f"event {n}: only look and move events are read (not {e['kind']!r})")
        out.append((n, question()))
    return out


@dataclass
class TurningPoint:
    """Where a trace loses: the states decided (events before each, answer, game states,
    seconds), last first; ``last_yes`` / ``first_no``: the events before the last state from
    which some algorithm gathers and before the first state after it from which none does
    (None if not found); ``event``: the event between them (the model's losing decision)."""

    decided: list
    last_yes: int | None
    first_no: int | None
    event: dict | None

    def to_json(self) -> dict:
        return {"decided": self.decided, "last_yes": self.last_yes, "first_no": self.first_no, "event": self.event}


def turning_point(trace: dict, max_states: int = 200_000, timeout_s: float = 600.0, progress=None,
                  multiplicity_on_target: bool = False) -> TurningPoint:
    """Decide the states of ``trace`` (:func:`trace_questions`) from the last one backwards
    until one is gatherable by some algorithm ("yes", its strategy re-checked) or undecided.

    Why the event after the last "yes" is the model's own losing decision: if some strategy
    wins from a state, it wins from every state the adversary can reach from it under that
    strategy, so a Move (the adversary's timing) never goes from "yes" to "no", and neither
    does a Look whose decision the winning strategy shares (the adversary's choice among a
    symmetric view's images is part of every play).  A "yes" followed by a "no" is therefore
    a Look at which the model decides as no winning strategy from that state does.
    ``multiplicity_on_target``: every state's question also demands no multiplicity off the
    targets (:func:`trace_questions`); the same argument holds for that game."""
    qs = trace_questions(trace, multiplicity_on_target)
    decided, first_no = [], None
    for n, q in reversed(qs):
        if q is None:
            decided.append({"events": n, "answer": "no", "states": 0, "seconds": 0.0,
                            "reason": "a robot has walked more than k, or its pending step will make it"
                                      + (", or a multiplicity is off the targets" if multiplicity_on_target else "")})
            first_no = n
            continue
        v = decide(q, max_states=max_states, timeout_s=timeout_s, engine=False)
        decided.append({"events": n, "answer": v.answer, "states": v.states, "seconds": round(v.seconds, 2)})
        if progress:
            progress(f"after {n} events: {v.answer} ({v.states} states, {v.seconds:.1f} s)")
        if v.answer == "no":
            first_no = n
            continue
        if v.answer == "yes" and first_no is not None:
            return TurningPoint(decided, n, first_no, trace["events"][first_no - 1])
        return TurningPoint(decided, n if v.answer == "yes" else None, first_no, None)
    return TurningPoint(decided, None, first_no, None)


def _show(s: State) -> str:
    return " ".join(f"{x},{y}(b{b})" for x, y, b in s)


# ---------------------------------------------------------------------------------------
# The named states (specs/repairs.md, "What resists") and the committed results
# ---------------------------------------------------------------------------------------
def _robots(pairs: str, budget_of) -> tuple[Robot, ...]:
    from ..paper.configuration import parse_config

    return tuple(sorted((x, y, budget_of(i, (x, y))) for i, (x, y) in enumerate(parse_config(pairs).robots())))


def _no_slack(m: Node):
    return lambda _i, v: manhattan(v, m)


SQUARE = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2"
FROZEN_FIVE = "0,0 0,1 1,0 2,4 4,2"
TRACE_5X3 = "0,0 0,1 0,2 1,0 1,2 2,0 3,2 4,0 4,2"
_M_5X3 = [(2, 1, 2), (2, 1, 1), (2, 1, 1)]  # (2,0) walked 1 edge, (0,1) and (1,2) walked 2
_CORNERS_5X3 = [(0, 0, 3), (4, 0, 3), (0, 2, 3), (4, 2, 3)]
ALL = ("ssync", "async", "fsync", "centralized")
NAMED: tuple[tuple, ...] = (
    ("square-end", "F7's end state: the 3x3 square's five inner robots on m = (1,1), the four corners left; "
     "budgets = distances (robots on m stay)",
     _robots("1,1 1,1 1,1 1,1 1,1 0,0 0,2 2,0 2,2", _no_slack((1, 1))), (1, 1), ALL + ("pairs",)),
    ("square-end-trace", "the same with the budgets of the trace: the centre robot never moved (budget 2), "
     "the four edge robots walked one edge (budget 1)",
     tuple(sorted([(1, 1, 2)] + [(1, 1, 1)] * 4 + [(0, 0, 2), (0, 2, 2), (2, 0, 2), (2, 2, 2)])), (1, 1),
     ("ssync", "async")),
    ("orbit-5x3", "the corners of the 5x3 box around m = (2,1), five robots on m; budgets = distances (3)",
     _robots("2,1 2,1 2,1 2,1 2,1 0,0 4,0 0,2 4,2", _no_slack((2, 1))), (2, 1), ALL),
    ("orbit-5x5", "the corners of the 5x5 box around m = (2,2), five robots on m; budgets = distances (4)",
     _robots("2,2 2,2 2,2 2,2 2,2 0,0 0,4 4,0 4,4", _no_slack((2, 2))), (2, 2), ("ssync", "fsync", "centralized")),
    ("orbit-5x3-two-inner", f"an earlier state of the trace of `{TRACE_5X3}` (repaired model, ASYNC, "
     "after event 14): three robots on m = (2,1) (budgets 2, 1, 1), two on (1,1) and (3,1) (budget 2, "
     "a half-turn about m), the four corners (budget 3)",
     tuple(sorted(_M_5X3 + [(1, 1, 2), (3, 1, 2)] + _CORNERS_5X3)), (2, 1), ("ssync", "fsync", "centralized", "async")),
    ("orbit-5x3-four-out", f"an earlier state of the same trace (after event 10): three robots on m, "
     "(1,0) and (3,2) not moved yet (budget 3), the four corners (budget 3)",
     tuple(sorted(_M_5X3 + [(1, 0, 3), (3, 2, 3)] + _CORNERS_5X3)), (2, 1), ("ssync",)),
    ("square-c0", "C(0) of the 3x3 square (Theorem 3's counterexample, finding F7): every robot budget k = 2",
     _robots(SQUARE, lambda _i, _v: 2), (1, 1), ("ssync", "fsync", "centralized", "async")),
    ("square-c0-on-target", "C(0) of the 3x3 square, every robot budget k = 2, and no multiplicity off m: "
     "the demand the checker's multiplicity property makes of a configuration without a rotation (the "
     "square has one, so the checker exempts it, as Lemma 27's rotational case allows)",
     _robots(SQUARE, lambda _i, _v: 2), (1, 1), ("ssync", "pairs"), {"multiplicity_on_target": True}),
    ("frozen-five", f"C(0) = `{FROZEN_FIVE}`, the smallest configuration with a frozen-axis certificate "
     "(verifier/paper/frozen.py): targets both min-max nodes (1,2) and (2,1), every budget k = 3, and no "
     "multiplicity off the targets (never on two at once); the certificate says no",
     _robots(FROZEN_FIVE, lambda _i, _v: 3), (1, 2), ("ssync", "async"),
     {"others": ((2, 1),), "multiplicity_on_target": True}),
    ("frozen-five-escape", "the same C(0) after the robot on (0,0) steps onto (0,1), off the axis: a multiplicity "
     "off V_M, which the certificate's demand forbids; without that demand (budgets 2 on (0,1), 3 elsewhere)",
     ((0, 1, 2), (0, 1, 2), (1, 0, 3), (2, 4, 3), (4, 2, 3)), (1, 2), ("ssync",), {"others": ((2, 1),)}),
)
"""(name, description, robots (x, y, budget), target, schedulers run by ``--all-named``[, the
other fields of :class:`Question`: ``others``, ``multiplicity_on_target``])."""


def _named(entry, scheduler: str) -> Question:
    _, _, robots, m, _, *extra = entry
    return Question(robots, m, scheduler, **(extra[0] if extra else {}))


def named_question(name: str, scheduler: str = "ssync") -> Question:
    for entry in NAMED:
        if entry[0] == name:
            return _named(entry, scheduler)
    raise KeyError(name)


def _strategy_rows(v: Verdict, limit: int | None = None) -> list[str]:
    """The strategy in words: for each observation (drawn with the observer as ``O`` or,
    on a multiplicity, ``#``), the move in the observation's frame."""
    rows = []
    names = {(1, 0): "+x", (-1, 0): "-x", (0, 1): "+y", (0, -1): "-y", (0, 0): "stay"}
    for key, mv in sorted(v.strategy.items(), key=lambda kv: (len(kv[0]), kv[0])):
        if mv == STAY:
            continue
        conf = Configuration({(x, y): lam for x, y, lam in key})
        marks = {(0, 0): "@"}
        pic = render_ascii(conf, marks=marks, marked_multiplicity="#").replace("\n", "/")
        rows.append(f"`{pic}` -> {names[mv]}")
    return rows if limit is None else rows[:limit]


def main_line(q: Question, strategy: dict, rounds: int = 20) -> list[str]:
    """One play of ``strategy`` in the question's coordinates, for reading: each round, the
    state (ASCII, top row first, rows separated by ``/``) and every robot whose decision is a
    move with its destinations (the adversary picks one when there are several); the round
    shown activates every mover (one robot, the first, under the centralized scheduler), each
    on its first destination."""
    s = tuple(sorted(q.robots))
    xs = [x for x, _, _ in s] + [t[0] for t in q.targets]
    ys = [y for _, y, _ in s] + [t[1] for t in q.targets]
    extent = (min(xs), min(ys), max(xs), max(ys))
    out = []
    for _ in range(rounds):
        W = weak_configuration(s)
        moves = {}
        for v in W.nodes:
            key, g0 = observation(W, v)
            if strategy.get(key, STAY) != STAY:
                moves[v] = images(W, v, g0, strategy[key])
        pic = render_ascii(Configuration(Counter((x, y) for x, y, _ in s)), extent=extent).replace("\n", "/")
        desc = "; ".join(f"{v[0]},{v[1]} -> " + " or ".join(f"{w[0]},{w[1]}" for w in ws) for v, ws in sorted(moves.items()))
        out.append(f"`{pic}`: " + (desc or ("gathered" if gathered(s, q.targets) else "nobody moves")))
        if not moves:
            break
        moved = [(r, moves[(r[0], r[1])][0]) for r in s if (r[0], r[1]) in moves]
        s = apply_moves(s, moved[:1] if q.scheduler == "centralized" else moved)
    return out


def _main_line_of_record(r: dict) -> list[str]:
    """:func:`main_line` from a JSON record (robots, target, strategy)."""
    q = Question(tuple(tuple(x) for x in r["robots"]), tuple(r["target"]), r["scheduler"],
                 tuple(tuple(t) for t in r.get("other_targets", ())),
                 multiplicity_on_target=r.get("multiplicity_on_target", False))
    strategy = {tuple(tuple(c) for c in e["observation"]): tuple(e["move"]) for e in r["strategy"]}
    return main_line(q, strategy)


def run_named(names=None, max_states: int = 400_000, timeout_s: float = 900.0, progress=None) -> list[dict]:
    """Decide every named state under its schedulers; one JSON record each."""
    out = []
    for entry in NAMED:
        name, desc, _, _, schedulers = entry[:5]
        if names and name not in names:
            continue
        for sch in schedulers:
            q = _named(entry, sch)
            if progress:
                progress(f"{name} {sch}")
            v = decide(q, max_states=max_states, timeout_s=timeout_s)
            rec = {"name": name, "description": desc, **v.to_json()}
            W = q.config()
            rec["partitive"] = admits_partitive_automorphism(W)
            rec["certificate"] = admits_certificate(W)
            if v.strategy is not None:
                rec["strategy_moves"] = _strategy_rows(v)
                rec["main_line"] = main_line(q, v.strategy)
            out.append(rec)
    return out


def render_named(records: list[dict], command: str) -> str:
    """results/checker/endgame.md from the records of :func:`run_named`."""
    lines = [
        "# Can any algorithm gather from the states where the repaired model fails? (issue 17)",
        "",
        f"Made by `{command}` (`verifier/modelcheck/endgame.py`; the JSON next to this file has every "
        "record and every strategy found).",
        "",
        f"**The class of algorithms:** {CLASS_TEXT}.",
        "",
        "**The question:** does some algorithm of the class make every execution from the state end with "
        "every robot on m, no robot walking more than its budget (the optimality of Theorem 3: k minus what "
        "it has walked)?  `no`: the CNF of the game over every state reachable under any algorithm of the "
        "class is unsatisfiable (exhaustive over the class); `yes`: a strategy was found and re-checked on "
        "every adversary play, by a plain exploration and by the model checker as a tiny model; `unknown`: "
        "a bound was hit.",
        "",
        "**Schedulers.** `ssync`: any non-empty set of robots each round; `async`: Looks and Moves "
        "interleaved, a robot moving on an old snapshot; `fsync`, `centralized` (one robot a round) and "
        "`pairs` (one or two robots a round): sub-schedulers of SSYNC.  Every SSYNC execution is an ASYNC "
        "one, and every FSYNC, centralized or pairs execution an SSYNC one, so a `no` carries over to every "
        "larger scheduler (centralized/pairs/fsync -> ssync -> async) and a `yes` to every smaller one; "
        "nothing else follows.",
        "",
        "**Demand** `on m`: also no multiplicity off the targets, never multiplicities on two targets at "
        "once (what the checker's multiplicity property asks of a configuration without a rotation, read "
        "for every algorithm: multiplicities only where the robots gather).",
        "",
        "| state | robots (x,y,budget) | m | demand | scheduler | answer | states | observations | clauses | "
        "strategy: observations with a move | re-check: states | model checker | seconds |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in records:
        robots = " ".join(f"{x},{y},{b}" for x, y, b in r["robots"])
        moves = len(r.get("strategy_moves", [])) if r["answer"] == "yes" else ""
        rc = r["recheck"]["states"] if "recheck" in r else ""
        eng = r.get("engine_recheck", {}).get("verdict", "") if r["answer"] == "yes" else ""
        m = " or ".join(str(tuple(t)) for t in [r["target"], *r.get("other_targets", [])])
        demand = "on m" if r.get("multiplicity_on_target") else ""
        lines.append(f"| {r['name']} | {robots} | {m} | {demand} | {r['scheduler']} | **{r['answer']}** | "
                     f"{r['states']} | {r['observations']} | {r['clauses']} | {moves} | {rc} | {eng} | {r['seconds']} |")
    lines += ["", "## The states", ""]
    seen = set()
    for r in records:
        if r["name"] in seen:
            continue
        seen.add(r["name"])
        lines.append(f"* **{r['name']}**: {r['description']}.")
    for r in records:
        if r["answer"] == "yes" and r["scheduler"] in ("ssync", "async"):
            lines += ["", f"## The strategy found for {r['name']} under {r['scheduler'].upper()}", "",
                      "Each observation with a move, drawn top row first in the observation's own frame "
                      "(`O` the observing robot, `#` the observing robot on a multiplicity, `2` "
                      "multiplicities, `o` single robots, rows separated by `/`), and the move in that frame; every other observation "
                      "met stays.  Under a symmetric view the adversary picks any symmetric image of the move.",
                      ""]
            lines += ["One play (every robot whose decision is a move moves, each to the first of its "
                      "destinations; the pictures cover the state's box, top row first, rows separated by `/`; "
                      "the moves are in the state's coordinates):", ""]
            lines += [f"{i + 1}. {row}" for i, row in enumerate(r.get("main_line") or _main_line_of_record(r))]
            lines += ["", "The whole strategy:", ""]
            lines += [f"* {row}" for row in r["strategy_moves"]]
    return "\n".join(lines) + "\n"


def write_named(directory: str, command: str, names=None, **kw) -> tuple[str, str]:
    """Run the named states (``names``: only those, keeping the other records of an existing
    ``endgame.json``) and write ``endgame.json`` and ``endgame.md``."""
    recs = run_named(names=names, **kw)
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    js, md = d / "endgame.json", d / "endgame.md"
    if names and js.exists():
        old = [r for r in json.loads(js.read_text(encoding="utf-8"))["records"] if r["name"] not in names]
        order = {(e[0], sch): (i, j) for i, e in enumerate(NAMED) for j, sch in enumerate(e[4])}
        recs = sorted(old + recs, key=lambda r: order.get((r["name"], r["scheduler"]), (len(NAMED), 0)))
    js.write_text(json.dumps({"command": command, "class": CLASS_TEXT, "records": recs}, indent=1, sort_keys=True) + "\n",
                  encoding="utf-8")
    md.write_text(render_named(recs, command), encoding="utf-8")
    return str(js), str(md)
