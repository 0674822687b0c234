"""The fast engine: same semantics, same properties, same traces as the reference checker
(:mod:`verifier.modelcheck.engine`), built for speed (issue 10).

What is the same
----------------
Schedulers (ASYNC with pending moves and frame-choosing adversary, SSYNC, FSYNC), the events
and their order, the quotient by translations and the 8 grid symmetries, the canonical form
of a state (bit for bit the reference's :func:`~verifier.modelcheck.engine.canonical`, so the
traces are rebuilt and re-checked by the reference's :func:`~verifier.modelcheck.trace.build_trace`
and replayed by ``verify replay``), dead ends, final states, the fair-cycle search (the
reference's product construction, run only inside the non-trivial components found here), the
state properties and the claims of Lemmas 25-41.

What differs: the travel counters
---------------------------------
The reference keeps, per robot, the number of edges travelled (saturated at k + 1) in the
state.  Compute never sees it, so it is pure bookkeeping for the ``optimality`` property, and
it multiplies the states: on a configuration whose executions cycle, every robot's counter
climbs independently to k + 1 (one nine-robot 5x5 configuration of the issue's sample: about
2,000 states without counters, more than 200,000 with them).  Here the state has no counter
and ``optimality`` ("no robot travels more than k edges in some execution") is decided on the
counter-free graph G, exactly:

1. *G has a reachable cycle* (a non-trivial strongly connected component or a self-loop):
   violated.  Every edge of a cycle is a transition that changes the state; under ASYNC a
   Look only turns an idle robot into a pending one, so a cycle contains a Move, and under
   SSYNC/FSYNC an edge exists only when some robot moves.  Going round the cycle forever
   (composed with the symmetry that maps its end onto its start) makes infinitely many moves
   among finitely many robots, so some robot travels more than k edges.
2. *G is acyclic*: a longest-path computation in topological order.  For each state s and each
   robot record value r of s, M[s][r] is the largest number of edges travelled, over the paths
   from C(0) to s, by a robot whose record in s is r.  Robots with equal records are
   interchangeable for the future (the reference merges them into one event too), so keeping
   the largest value per record is exact for the question "does some robot exceed k": each
   value is reached by some labelled execution.  Violated iff some value exceeds k.

   On a complete ASYNC exploration the same longest paths are computed from the other end
   (:meth:`FastChecker._further`): the most edges a robot with a given record travels from a
   state on, a function of the state alone, so it is remembered per state for the next
   initial configurations; the largest value at C(0), where every robot starts at 0, is the
   largest value of the forward computation (values only grow along a path).

When optimality is violated the trace is found by the reference's breadth-first search over
states *with* counters, stopped at the first state where a counter exceeds k: it is the
shortest such trace, as in the reference (only configurations that violate optimality pay for
it).  Under ASYNC that search runs on integer records with the counter inside
(:meth:`FastChecker._counter_search`), numbering the same states in the same order.

States and caches
-----------------
A robot record is one integer ``((X * W + Y) * 9 + dir) * 2 + bit`` (``dir`` codes the pending
direction, 4 = idle); its order is the order of the reference's record tuples, so a sorted
tuple of them decodes to the reference's canonical key.  Cached, and shared by every initial
configuration one worker checks (the caches hang off the :class:`~verifier.modelcheck.engine.Oracle`,
which belongs to one model instance, so two option sets never share an entry; all bounded):

* per translated multiset of positions: the symmetries that map it to its least image (its
  canonical positions), so a successor costs one pass over nine integers and a sort;
* per configuration up to symmetry: each node's Look outcomes over the 8 frames (from the
  memoised Compute of the oracle), the rules fired, targets, ``in U`` and the multiplicity
  property.  When the model declares ``frame_equivariant()`` (Compute commutes with the grid
  symmetries on snapshots without symmetry; tests/models/test_equivariance.py checks every
  declaration) and the lambda-labelled configuration has no symmetry, one Compute call gives
  a node's outcome in all 8 frames (:class:`EquivariantInfo`); otherwise all 8 are asked.  A Look leaves the positions unchanged: when the configuration has no symmetry the
  successor's canonical form is the parent's with one record replaced; when it has, the
  symmetries to its canonical positions are precomputed (:meth:`ConfigInfo.fixed_entry`), as
  they are for each Move (:meth:`ConfigInfo.move_entry`);
* per ASYNC state: its successors in search order (key, image list, event), its rules and
  whether it is an idle loop (:meth:`FastChecker._async_out`, :meth:`FastCache.remember`).
  They are a function of the state alone, and consecutive initial configurations of a sweep
  reach mostly the same states, so the search from the next initial configuration only
  numbers what it reaches.  The state properties and the fair-cycle search still run per
  initial configuration (they depend on the paths from C(0)); the backward optimality values
  are kept per state (above).

Memos that are full forget their oldest half (:func:`verifier.paper.memo.trim_oldest`).

Traces on demand
----------------
With ``defer_traces`` (set by a sweep's worker that keeps no trace of this configuration),
an optimality violation is a :class:`~verifier.modelcheck.engine.DeferredViolation`: the
verdict is decided on the counter-free graph as above, and the search with counters that only
rebuilds the shortest trace runs if the trace is read.
"""

from __future__ import annotations

import gc
import time
from collections import Counter
from itertools import combinations_with_replacement, product
from typing import Iterable

from ...paper.configuration import Configuration
from ...paper.classes import in_U_of_key
from ...paper.memo import trim_oldest
from ..engine import (
    MATS,
    PROPERTY_NAMES,
    Checker,
    DeferredViolation,
    LazyInfos,
    Oracle,
    Result,
    StateView,
    Transitions,
    Violation,
    _product_lasso,
    add_liveness,
    dead_end,
    fair_cycle_candidates,
    verdict_of,
    explore_product,
    lasso_in_product,
    builtin_properties,
    canonical,
    initial_context,
    initial_records,
    multiplicity_check,
    relative_view,
    tarjan_scc,
)

W = 1 << 10  # radix of the Y coordinate: 0 <= Y < W
IDLE = 4  # direction code of (0, 0)
DIRS = tuple((dx, dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1))
DIR_CODE = {d: i for i, d in enumerate(DIRS)}
DIRMAP = tuple(tuple(DIR_CODE[(a * dx + b * dy, c * dx + d * dy)] for dx, dy in DIRS) for a, b, c, d in MATS)

_CANON: dict = {}  # translated sorted position codes -> (canonical position codes, candidates)
_CANON_MAX = 400_000


def encode(rec: tuple) -> int:
    """A reference record ``(x, y, dx, dy, moves, bit)`` (``moves`` ignored) as one integer."""
    x, y, dx, dy, _, bit = rec
    return ((x * W + y) * 9 + DIR_CODE[(dx, dy)]) * 2 + bit


def decode(r: int) -> tuple:
    """The reference record (travel counter 0) of an encoded record."""
    pos, rest = divmod(r, 18)
    x, y = divmod(pos, W)
    dx, dy = DIRS[rest >> 1]
    return (x, y, dx, dy, 0, rest & 1)


def ref_key(key: tuple) -> tuple:
    """The reference engine's key (counter-free records) of a fast key."""
    return (tuple(decode(r) for r in key[0]), key[1])


def canon_entry(pk: tuple) -> tuple:
    """For sorted translated position codes ``pk`` (least X and least Y both 0): the least image
    (over the 8 symmetries, as sorted translated positions, the reference's first criterion)
    and every symmetry reaching it, as ``(m, a, b, c, d, ox, oy)``: the image of (X, Y) is
    (aX + bY - ox, cX + dY - oy)."""
    ent = _CANON.get(pk)
    if ent is not None:
        return ent
    xs = [p // W for p in pk]
    ys = [p % W for p in pk]
    mx, my = max(xs), max(ys)
    best = None
    cands = []
    for mi, (a, b, c, d) in enumerate(MATS):
        # translated to the origin: aX + bY - ox with ox = min(aX + bY) = (a or b) * extent if negative
        ox = (a * mx if a < 0 else 0) + (b * my if b < 0 else 0)
        oy = (c * mx if c < 0 else 0) + (d * my if d < 0 else 0)
        if mi == 0:
            img = list(pk)
        else:
            u = xs if a else ys  # the image's first coordinate is +-X or +-Y
            v = xs if c else ys
            sa = a or b
            sc = c or d
            if sa > 0:
                if sc > 0:
                    img = sorted([p * W + q for p, q in zip(u, v)])
                else:
                    img = sorted([p * W - q - oy for p, q in zip(u, v)])
            elif sc > 0:
                img = sorted([(-p - ox) * W + q for p, q in zip(u, v)])
            else:
                img = sorted([(-p - ox) * W - q - oy for p, q in zip(u, v)])
        if best is None or img < best:
            best, cands = img, [(mi, a, b, c, d, ox, oy)]
        elif img == best:
            cands.append((mi, a, b, c, d, ox, oy))
    if len(_CANON) > _CANON_MAX:
        trim_oldest(_CANON, _CANON_MAX // 2)
    ent = (tuple(best), tuple(cands))
    _CANON[pk] = ent
    return ent


def canon_entry_plain(pk: tuple) -> tuple:
    """:func:`canon_entry` computed image by image (kept to test it against)."""
    pts = [divmod(p, W) for p in pk]
    best = None
    cands = []
    for mi, (a, b, c, d) in enumerate(MATS):
        xs = [a * x + b * y for x, y in pts]
        ys = [c * x + d * y for x, y in pts]
        ox, oy = min(xs), min(ys)
        img = sorted((X - ox) * W + (Y - oy) for X, Y in zip(xs, ys))
        if best is None or img < best:
            best, cands = img, [(mi, a, b, c, d, ox, oy)]
        elif img == best:
            cands.append((mi, a, b, c, d, ox, oy))
    return (tuple(best), tuple(cands))


def canonicalise(items: list, anchor: tuple) -> tuple:
    """Canonical key ``(sorted encoded records, anchors)`` of records ``(x, y, dir, bit)`` in any
    integer coordinates, and the unsorted image list (element j is the image of items[j])."""
    mx = min(it[0] for it in items)
    my = min(it[1] for it in items)
    pk = tuple(sorted((it[0] - mx) * W + it[1] - my for it in items))
    _, cands = canon_entry(pk)
    best = None
    for mi, a, b, c, d, ox, oy in cands:
        dm = DIRMAP[mi]
        img = []
        for x, y, dr, bt in items:
            x -= mx
            y -= my
            img.append((((a * x + b * y - ox) * W + c * x + d * y - oy) * 9 + dm[dr]) * 2 + bt)
        recs = tuple(sorted(img))
        if anchor:
            anc = tuple(
                tuple(sorted((a * (x - mx) + b * (y - my) - ox, c * (x - mx) + d * (y - my) - oy) for x, y in g))
                for g in anchor
            )
        else:
            anc = anchor
        cand = (recs, anc)
        if best is None or cand < best[0]:
            best = (cand, img)
    return best


def tarjan_lists(succ_lists: list, absorbing: set) -> list:
    """:func:`verifier.modelcheck.engine.tarjan_scc` over successor lists, the ``absorbing``
    states left out: the same iterative algorithm step for step (so the same component
    numbers), without a function call per state and edge.  An acyclic graph (most explored
    graphs) is numbered by :func:`_acyclic_numbers` instead."""
    comp = _acyclic_numbers(succ_lists, absorbing)
    if comp is not None:
        return comp
    n = len(succ_lists)
    index = [-1] * n
    low = [0] * n
    onstack = [False] * n
    comp = [-1] * n
    allowed = [True] * n
    for v in absorbing:
        allowed[v] = False
    stack: list = []
    counter = 0
    ncomp = 0
    for root in range(n):
        if index[root] != -1 or not allowed[root]:
            continue
        work = [(root, iter(succ_lists[root]))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        onstack[root] = True
        while work:
            v, it = work[-1]
            advanced = False
            for w in it:
                if not allowed[w]:
                    continue
                if index[w] == -1:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    onstack[w] = True
                    work.append((w, iter(succ_lists[w])))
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


def _acyclic_numbers(succ_lists: list, absorbing: set) -> list | None:
    """Tarjan's component numbers of an acyclic graph, or None when the graph has a cycle.

    Tarjan's search is a depth-first search (roots in order, successors in order, absorbing
    states skipped); without a cycle every state is a component of its own, numbered when its
    search finishes.  So the same depth-first search, numbering states as they finish, gives
    the same numbers, unless it meets a state still on its path (a cycle, a self-loop
    included), where it gives up."""
    n = len(succ_lists)
    state = [0] * n  # 0 new, 1 on the search path, 2 finished
    for v in absorbing:
        state[v] = 3
    comp = [-1] * n
    counter = 0
    for root in range(n):
        if state[root]:
            continue
        state[root] = 1
        work = [(root, iter(succ_lists[root]))]
        while work:
            v, it = work[-1]
            for w in it:
                st = state[w]
                if st == 0:
                    state[w] = 1
                    work.append((w, iter(succ_lists[w])))
                    break
                if st == 1:
                    return None
            else:
                work.pop()
                state[v] = 2
                comp[v] = counter
                counter += 1
    return comp


def graph_is_cyclic(comp: list, succ_lists: list, members: int) -> bool:
    """Whether the explored graph (its non-absorbing states, ``members`` of them, numbered into
    components by :func:`tarjan_lists`) has a cycle: a component of two states or more (fewer
    components than states) or a state among its own successors."""
    ncomp = max(comp) + 1 if comp else 0
    return ncomp < members or any(map(list.__contains__, succ_lists, range(len(succ_lists))))


def image_min(entries: tuple, rest, last: int, anc: tuple) -> tuple:
    """:func:`canonicalise` of the encoded records ``rest`` and one more, on positions whose
    symmetries to the canonical positions are known (``entries``: :meth:`ConfigInfo.fixed_entry`
    or :meth:`ConfigInfo.move_entry`): the key and the image list (``rest``'s images, then the
    last record's).  ``last``: the last record's position code times 18 plus its direction
    code times 2 plus its bit, the position and direction taken through each symmetry; with
    move entries, -1 stands for the moved robot (its destination, idle, bit 0) and -2 for the
    same with bit 1; None: no last record.  The same candidates in the same order, so the
    same key and image."""
    best = None
    img = None
    for ent in entries:
        posmap, dm = ent[0], ent[1]
        im = [posmap[q // 18] * 18 + dm[(q >> 1) % 9] * 2 + (q & 1) for q in rest]
        if last is None:
            pass
        elif last < 0:
            im.append(ent[2] * 18 + IDLE * 2 + (1 if last == -2 else 0))
        else:
            im.append(posmap[last // 18] * 18 + dm[(last >> 1) % 9] * 2 + (last & 1))
        cand = (tuple(sorted(im)), _anchor_image(anc, ent[-1]) if anc else anc)
        if best is None or cand < best:
            best, img = cand, im
    return best, img


def image_min_fixed(entries: tuple, rest, last, anc: tuple) -> tuple:
    """:func:`image_min` with :meth:`ConfigInfo.fixed_entry` (``last`` a record code or None),
    each record mapped by one look-up in the entry's table of record images."""
    best = None
    img = None
    for ent in entries:
        rm = ent[2]
        im = [rm[q] for q in rest]
        if last is not None:
            im.append(rm[last])
        cand = (tuple(sorted(im)), _anchor_image(anc, ent[-1]) if anc else anc)
        if best is None or cand < best:
            best, img = cand, im
    return best, img


def image_min_move(table: tuple, rest, bit: int, anc: tuple) -> tuple:
    """The key of :func:`image_min` with move entries and ``last`` = -1 - ``bit`` (the moved
    robot on its destination, idle, with that fairness bit), from :meth:`ConfigInfo.move_table`."""
    best = None
    for rm, dest, tf in table:
        im = [rm[q] for q in rest]
        im.append(dest + bit)
        cand = (tuple(sorted(im)), _anchor_image(anc, tf) if anc else anc)
        if best is None or cand < best:
            best = cand
    return best


def _anchor_image(anchor: tuple, tf: tuple) -> tuple:
    a, b, c, d, ox, oy, mx, my = tf
    return tuple(tuple(sorted((a * (x - mx) + b * (y - my) - ox, c * (x - mx) + d * (y - my) - oy) for x, y in g))
                 for g in anchor)


def _counter_ref_key(key: tuple, C2: int) -> tuple:
    """The reference key (with travel counters) of a key of :meth:`FastChecker._counter_search`."""
    out = []
    for q in key[0]:
        pos, rest = divmod(q, 9 * C2)
        x, y = divmod(pos, W)
        dr, low = divmod(rest, C2)
        dx, dy = DIRS[dr]
        out.append((x, y, dx, dy, low >> 1, low & 1))
    return (tuple(out), key[1])


class _CounterKeys:
    """The keys of :meth:`FastChecker._counter_search` seen as the reference's (decoded on access)."""

    def __init__(self, keys: list, C2: int):
        self.keys = keys
        self.C2 = C2

    def __getitem__(self, i):
        return _counter_ref_key(self.keys[i], self.C2)

    def __len__(self):
        return len(self.keys)


def weak_form(counts: dict) -> tuple:
    """``(key, symmetric)``: :func:`verifier.paper.symmetry.weak_canonical` of the configuration
    with these node counts (the least of the 8 images of its sorted ``(x, y, lambda)``,
    translated to the origin) and whether the lambda-labelled configuration is its own image
    under a non-trivial symmetry (the symmetries giving the least image are its automorphisms
    composed with one of them, so there is more than one exactly when it has a symmetry).

    The images are compared as sorted integers ``(x * W + y) * 4 + lambda``, whose order is the
    order of the triples, each symmetry's image built from one signed coordinate pair (as
    :func:`canon_entry`)."""
    x0 = min(v[0] for v in counts)
    y0 = min(v[1] for v in counts)
    xs = [x - x0 for x, _ in counts]
    ys = [y - y0 for _, y in counts]
    ls = [1 if k == 1 else 2 for k in counts.values()]
    mx, my = max(xs), max(ys)
    best = None
    ties = 0
    for a, b, c, d in MATS:
        u = xs if a else ys
        v = xs if c else ys
        ou = mx if (a or b) < 0 and a else (my if (a or b) < 0 else 0)
        ov = mx if (c or d) < 0 and c else (my if (c or d) < 0 else 0)
        if (a or b) > 0:
            if (c or d) > 0:
                img = sorted([(p * W + q) * 4 + lam for p, q, lam in zip(u, v, ls)])
            else:
                img = sorted([(p * W + ov - q) * 4 + lam for p, q, lam in zip(u, v, ls)])
        elif (c or d) > 0:
            img = sorted([((ou - p) * W + q) * 4 + lam for p, q, lam in zip(u, v, ls)])
        else:
            img = sorted([((ou - p) * W + ov - q) * 4 + lam for p, q, lam in zip(u, v, ls)])
        if best is None or img < best:
            best, ties = img, 1
        elif img == best:
            ties += 1
    return tuple(((k >> 2) // W, (k >> 2) % W, k & 3) for k in best), ties > 1


def lambda_symmetric(counts: dict) -> bool:
    """Whether the lambda-labelled configuration with these node counts is its own image under
    some non-trivial grid symmetry (up to translation)."""
    return weak_form(counts)[1]


def model_is_equivariant(model) -> bool:
    """Whether ``model`` declares (``frame_equivariant()``) that its Compute commutes with the
    grid symmetries on every snapshot without symmetry: for such a snapshot S and each of the
    8 symmetries g, Compute(g S) is g applied to Compute(S) (move and target mapped by g;
    class, phase, rule and note equal).  tests/models/test_equivariance.py checks the
    declaration of every registered model that makes it."""
    decl = getattr(model, "frame_equivariant", None)
    return bool(decl()) if callable(decl) else False


class EquivariantInfo:
    """The :class:`~verifier.modelcheck.engine.NodeInfo` of a node whose view has no symmetry,
    for a model that declares equivariance (:func:`model_is_equivariant`), from one Compute
    call instead of eight.  In frame F the robot sees F(rel); equivariance gives Compute(F(rel))
    = F(Compute(rel)), which maps back (F^-1) to the same global move and target in every frame:
    so every frame gives the move of frame 0 (the identity), the option list is that move with
    frame 0 (the first frame giving it), and every frame fires the same rule.  ``decisions``
    (the eight local decisions, which the engine does not read for these fields) are asked of
    the model when first read, frame by frame, as :meth:`Oracle.info` does."""

    __slots__ = ("rel", "oracle", "first", "moves_rel", "targets_rel", "options", "rules", "_decisions")

    def __init__(self, oracle: Oracle, rel: tuple):
        self.rel = rel
        self.oracle = oracle
        dec = self.first = oracle.decide(frozenset(rel))  # frame 0: MATS[0] is the identity
        self.moves_rel = (dec.move,) * len(MATS)
        self.targets_rel = (dec.target,) * len(MATS)
        self.options = ((dec.move, 0),)
        self.rules = frozenset((dec.rule,))
        self._decisions = None

    @property
    def decisions(self) -> tuple:
        if self._decisions is None:
            self._decisions = tuple(self.oracle.decide(frozenset((a * x + b * y, c * x + d * y, lam) for x, y, lam in self.rel))
                                    for a, b, c, d in MATS)
        return self._decisions

    @property
    def stays_always(self) -> bool:
        return self.options[0][0] == (0, 0)

    @property
    def can_stay(self) -> bool:
        return self.options[0][0] == (0, 0)


class FastInfos(LazyInfos):
    """node -> NodeInfo of one configuration, computed on first access; an
    :class:`EquivariantInfo` when ``equivariant`` (the model declares it and the
    lambda-labelled configuration has no symmetry, so no view of it has one)."""

    def __init__(self, counts: dict, oracle: Oracle, equivariant: bool):
        super().__init__(counts, oracle)
        self.equivariant = equivariant

    def __missing__(self, v):
        if v not in self.counts:
            raise KeyError(v)
        rel = relative_view(self.counts, v)
        ni = EquivariantInfo(self.oracle, rel) if self.equivariant else self.oracle.info(rel)
        self[v] = ni
        return ni


class ConfigInfo:
    """What the engine needs of one configuration (canonical positions ``pk``)."""

    __slots__ = ("pk", "counts", "nodes", "stab", "gathered", "in_u", "mult_msg", "rules", "infos", "moves",
                 "fixed", "_weak", "move_tables")

    def __init__(self, pk: tuple, oracle: Oracle, equivariant: bool = False):
        self.pk = pk
        self._weak = None
        counts: dict = {}
        for p in pk:
            v = divmod(p, W)
            counts[v] = counts.get(v, 0) + 1
        self.counts = counts
        self.stab = canon_entry(pk)[1]
        if equivariant:
            # a symmetry of the positions with their counts is one of the lambda-labelled
            # configuration; without a multiplicity the two are the same configuration
            if len(self.stab) > 1:
                equivariant = False
            elif len(counts) < len(pk):
                equivariant = not self.weak()[1]
        self.infos = FastInfos(counts, oracle, equivariant)  # Compute runs only for the nodes asked about
        self.nodes = {}
        self.gathered = len(counts) == 1
        self.in_u = None
        self.mult_msg = False  # not computed yet
        self.rules = {}
        self.moves = {}
        self.move_tables = {}
        self.fixed = None

    def weak(self) -> tuple:
        """:func:`weak_form` of the configuration (computed once)."""
        if self._weak is None:
            self._weak = weak_form(self.counts)
        return self._weak

    def node(self, pos: int) -> tuple:
        """(non-null Look options, can stay, NodeInfo, rules, every option) of one node."""
        nd = self.nodes.get(pos)
        if nd is None:
            ni = self.infos[divmod(pos, W)]
            looks = tuple((DIR_CODE[mv], f) for mv, f in ni.options if mv != (0, 0))
            rules = ni.rules if type(ni) is EquivariantInfo else frozenset(dec.rule for dec in ni.decisions)
            allopts = tuple((DIR_CODE[mv], f) for mv, f in ni.options)
            nd = self.nodes[pos] = (looks, ni.can_stay, ni, rules, allopts)
        return nd

    def fixed_entry(self) -> tuple:
        """For the states on these positions (canonical, so a state whose robots only changed
        their pending moves or bits): for each symmetry giving the canonical positions (in
        :func:`canon_entry`'s order, which :func:`canonicalise` tries), the image of every node,
        the direction table, the image of every record code (:func:`image_min_fixed`) and the
        transform (for anchors), as in :meth:`move_entry`."""
        ent = self.fixed
        if ent is None:
            out = []
            for mi, a, b, c, d, ox, oy in self.stab:
                posmap = {}
                for p in set(self.pk):
                    x, y = divmod(p, W)
                    posmap[p] = (a * x + b * y - ox) * W + c * x + d * y - oy
                dm = DIRMAP[mi]
                recmap = {p * 18 + dr * 2 + bt: q * 18 + dm[dr] * 2 + bt
                          for p, q in posmap.items() for dr in range(9) for bt in (0, 1)}
                out.append((posmap, dm, recmap, (a, b, c, d, ox, oy, 0, 0)))
            ent = self.fixed = tuple(out)
        return ent

    def move_table(self, pos: int, dr: int) -> tuple:
        """:meth:`move_entry` with each symmetry's table of record images (every record code
        on a node of this configuration, the robot's own included) and the image of the
        destination, for :func:`image_min_move` (kept for the fairness product, which moves the
        same robot under many bit patterns)."""
        ent = self.move_tables.get((pos, dr))
        if ent is None:
            out = []
            for posmap, dm, dest, tf in self.move_entry(pos, dr):
                recmap = {p * 18 + d * 2 + bt: q * 18 + dm[d] * 2 + bt
                          for p, q in posmap.items() for d in range(9) for bt in (0, 1)}
                out.append((recmap, dest * 18 + IDLE * 2, tf))
            ent = self.move_tables[(pos, dr)] = tuple(out)
        return ent

    def move_entry(self, pos: int, dr: int) -> tuple:
        """For one robot on ``pos`` moving in direction ``dr``: for each symmetry giving the
        canonical form of the new configuration, the image of every node (a dict of position
        codes), the direction table, the image of the destination and the transform (for anchors)."""
        ent = self.moves.get((pos, dr))
        if ent is not None:
            return ent
        x, y = divmod(pos, W)
        dx, dy = DIRS[dr]
        pts = [divmod(p, W) for p in self.pk]
        pts.remove((x, y))
        nx, ny = x + dx, y + dy  # may be -1: coordinates, not codes, until translated
        pts.append((nx, ny))
        mx = min([p[0] for p in pts])
        my = min([p[1] for p in pts])
        pk = tuple(sorted([(px - mx) * W + py - my for px, py in pts]))
        nodes = [(p, p // W - mx, p % W - my) for p in set(self.pk)]
        nx -= mx
        ny -= my
        out = []
        for mi, a, b, c, d, ox, oy in canon_entry(pk)[1]:
            posmap = {p: (a * u + b * v - ox) * W + c * u + d * v - oy for p, u, v in nodes}
            out.append((posmap, DIRMAP[mi], (a * nx + b * ny - ox) * W + c * nx + d * ny - oy,
                        (a, b, c, d, ox, oy, mx, my)))
        ent = tuple(out)
        self.moves[(pos, dr)] = ent
        return ent


class FastStateView(StateView):
    """:class:`~verifier.modelcheck.engine.StateView` whose ``targets()`` reads the decisions
    only for a phase filter (the targets themselves are in ``targets_rel``): the same set."""

    def targets(self, idle_only: bool = False, phase=None) -> set:
        if phase is not None:
            return super().targets(idle_only, phase)
        out = set()
        for v in (self.idle_nodes if idle_only else self.counts):
            vx, vy = v
            for tg in self.infos[v].targets_rel:
                if tg is not None:
                    out.add((vx + tg[0], vy + tg[1]))
        return out


class FastCache:
    """The caches of one model instance (see the module docstring), bounded."""

    def __init__(self, oracle: Oracle, max_configs: int = 60_000, max_states: int = 250_000):
        self.oracle = oracle
        self.configs: dict = {}
        self.max_configs = max_configs
        self.succ: dict = {}  # ASYNC state -> (ConfigInfo, rules, pending, idle loop, successors)
        self.further: dict = {}  # ASYNC state -> most edges each of its records travels from it on
        self.max_states = max_states
        # one Compute call per node of a configuration without symmetry (EquivariantInfo)
        self.equivariant = model_is_equivariant(oracle.model)

    def remember(self, key: tuple, entry: tuple) -> None:
        """Keep a state's ASYNC successors (``FastChecker._async_out``) for the next initial
        configurations: consecutive initial configurations of a sweep reach mostly the same
        states (measured: 81-87 % of the states of 2,000 consecutive nine-robot 5x5
        configurations had been explored from an earlier one)."""
        if len(self.succ) >= self.max_states:
            trim_oldest(self.succ, self.max_states // 2)
        self.succ[key] = entry

    def config(self, pk: tuple) -> ConfigInfo:
        ci = self.configs.get(pk)
        if ci is None:
            if len(self.configs) >= self.max_configs:
                trim_oldest(self.configs, self.max_configs // 2)
            ci = ConfigInfo(pk, self.oracle, self.equivariant)
            self.configs[pk] = ci
        return ci


def fast_cache(oracle: Oracle) -> FastCache:
    fc = getattr(oracle, "fast_cache", None)
    if fc is None:
        fc = FastCache(oracle)
        oracle.fast_cache = fc
    return fc


class _RefKeys:
    """The fast keys seen as the reference's keys (decoded on access)."""

    def __init__(self, keys: list):
        self.keys = keys

    def __getitem__(self, i):
        return ref_key(self.keys[i])

    def __len__(self):
        return len(self.keys)


class _RefIds:
    """State ids looked up by a reference key (encoded on access)."""

    def __init__(self, ids: dict):
        self.ids = ids

    def get(self, key, default=None):
        recs, anc = key
        return self.ids.get((tuple(encode(r) for r in recs), anc), default)


class FastChecker(Checker):
    """Drop-in for :class:`verifier.modelcheck.engine.Checker` (same constructor, same
    :class:`~verifier.modelcheck.engine.Result`); ``states`` counts counter-free states."""

    engine = "fast"

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.cache = fast_cache(self.oracle)
        # True: an optimality violation's trace (the search with travel counters) is searched
        # for only when the violation's path or message is first read (DeferredViolation); the
        # verdict and the violated properties are decided without it (module docstring)
        self.defer_traces = False
        # True: on a complete acyclic ASYNC graph, optimality is decided by the backward
        # longest-path computation, remembered per state (_further); False: the forward one
        self.backward_optimality = True

    @property
    def last_keys(self) -> list:
        """The canonical states in BFS order, as reference keys (travel counters 0)."""
        return [ref_key(k) for k in self._keys]

    @last_keys.setter
    def last_keys(self, value):  # the reference's run() is not used here; keep it assignable
        self._keys = value

    def _state_view(self, key, ci: ConfigInfo, ctx) -> StateView:
        key = ref_key(key)
        records = key[0]
        idle = frozenset((r[0], r[1]) for r in records if not (r[2] or r[3])) if self.scheduler == "async" \
            else frozenset(ci.counts)
        return FastStateView(key, records, key[1], ci.counts, ci.infos, idle, ctx)

    def run(self, initial: Configuration) -> Result:
        enabled = gc.isenabled()
        gc.disable()
        try:
            return self._run(initial)
        finally:
            if enabled:
                gc.enable()

    def _run(self, initial: Configuration) -> Result:
        t0 = time.perf_counter()
        calls0 = self.oracle.calls
        ctx = initial_context(initial, self.scheduler, self.options)
        k = ctx.k
        cache = self.cache
        async_ = self.scheduler == "async"
        ssync = self.scheduler == "ssync"
        state_props = [p for p in builtin_properties() if p.name in self.props] + self.claims
        state_props = [p for p in state_props if p.applies is None or p.applies(ctx)]
        anchors = tuple(tuple(sorted(p.anchor(initial))) if p.anchor else () for p in state_props)
        if not any(anchors):
            anchors = ()
        check_opt = any(p.name == "optimality" for p in state_props)
        check_u = any(p.name == "never-U" for p in state_props)
        check_mult = any(p.name == "multiplicity" for p in state_props)
        generic = [(pi, p) for pi, p in enumerate(state_props) if p.name not in ("optimality", "never-U", "multiplicity")]
        scope = ctx.options.get("u_scope", "all")

        start, _ = canonicalise([(x, y, IDLE, 0) for x, y, *_ in initial_records(initial)], anchors)
        ids = {start: 0}
        keys = [start]
        parent: list = [None]
        depth = [0]
        succ_lists: list = []
        edges: list = []  # per state: [(target, image list, changed index or moved set)]
        stuck: list = []
        final: list = []
        idle_loop: set = set()
        found: dict = {}
        rule_counts: Counter = Counter()
        rule_sets: dict = {}  # frozenset of rules -> states where it fired (first-seen order)
        transitions = 0
        complete = True
        max_states = self.max_states
        keep_edges = check_opt
        sid = 0
        succ_memo = cache.succ if async_ else None
        ids_get = ids.get
        keys_append = keys.append
        parent_append = parent.append
        depth_append = depth.append
        while sid < len(keys):
            key = keys[sid]
            recs, anc = key
            ent = succ_memo.get(key) if async_ else None
            if ent is None:
                pk = tuple([r // 18 for r in recs])
                ci = cache.config(pk)
                node = ci.node
                # rules fired by the robots that may Look here
                idle_recs = [r for r in recs if (r >> 1) % 9 == IDLE]
                pending = len(idle_recs) < len(recs)
                if async_:
                    idle_pos = tuple(sorted({r // 18 for r in idle_recs}))
                else:
                    idle_pos = pk
                rules = ci.rules.get(idle_pos)
                if rules is None:
                    rules = frozenset().union(*[node(p)[3] for p in idle_pos])
                    ci.rules[idle_pos] = rules
                if async_:
                    loops = not pending and all(node(p)[1] for p in idle_pos)
                    ent = (ci, rules, pending, loops, self._async_out(recs, anc, ci))
                    cache.remember(key, ent)
            else:
                ci, rules, pending, loops, _ = ent
            rule_sets[rules] = rule_sets.get(rules, 0) + 1  # counted per set, summed below
            # state properties
            if check_u and "never-U" not in found:
                if not ((scope == "distinct" and len(ci.counts) < len(recs)) or (scope == "quiescent" and pending)):
                    if ci.in_u is None:
                        ci.in_u = in_U_of_key(ci.weak()[0], "literal")  # = in_U_cached(None, ci.counts)
                    if ci.in_u:
                        found["never-U"] = Violation("never-U", "state",
                                                     "the configuration is in U (Corollaries 2-4, literal reading)",
                                                     self._path(sid, _RefKeys(keys), parent), final_key=ref_key(key))
            if check_mult and "multiplicity" not in found:
                if ci.mult_msg is False:
                    ci.mult_msg = multiplicity_check(self._state_view(key, ci, ctx), ())
                if ci.mult_msg:
                    found["multiplicity"] = Violation("multiplicity", "state", ci.mult_msg,
                                                      self._path(sid, _RefKeys(keys), parent), final_key=ref_key(key))
            if generic:
                view = None
                for pi, p in generic:
                    if p.name in found:
                        continue
                    if view is None:
                        view = self._state_view(key, ci, ctx)
                    msg = p.check(view, anc[pi] if anc else ())
                    if msg:
                        found[p.name] = Violation(p.name, "state", msg, self._path(sid, _RefKeys(keys), parent),
                                                  final_key=view.key)
            # successors
            succ = []
            out_edges = [] if keep_edges else None
            if async_:
                out = ent[4]
                transitions += len(out)
                d1 = depth[sid] + 1
                for nk, img, i, inc, event in out:
                    nid = ids_get(nk)
                    if nid is None:
                        nid = len(keys)
                        if nid >= max_states:
                            complete = False
                            continue
                        ids[nk] = nid
                        keys_append(nk)
                        parent_append((sid, event))
                        depth_append(d1)
                    succ.append(nid)
                    if keep_edges:
                        out_edges.append((nid, img, i, inc, event))
            else:
                for event, nk, img, moved in self._rounds(recs, anc, ci, ssync):
                    transitions += 1
                    nid = ids.get(nk)
                    if nid is None:
                        if len(keys) >= max_states:
                            complete = False
                            continue
                        nid = len(keys)
                        ids[nk] = nid
                        keys.append(nk)
                        parent.append((sid, event))
                        depth.append(depth[sid] + 1)
                    succ.append(nid)
                    if keep_edges:
                        out_edges.append((nid, img, None, moved, event))
            succ_lists.append(succ)
            if keep_edges:
                edges.append(out_edges)
            if (loops if async_ else not pending and all(node(p)[1] for p in idle_pos)):
                idle_loop.add(sid)
            if not succ and complete:
                if ci.gathered:
                    final.append(sid)
                else:
                    stuck.append(sid)
            sid += 1

        for rules, count in rule_sets.items():  # the same counts, keys in the same first-seen order
            for rule in rules:
                rule_counts[rule] += count
        self._keys = keys
        self._ids = ids
        self._parent = parent
        rkeys = _RefKeys(keys)
        notes: list = []
        absorbing = set(final) | set(stuck)
        comp = None
        cyclic = True
        if check_opt or "gathering" in self.props:
            comp = tarjan_lists(succ_lists, absorbing)
            cyclic = graph_is_cyclic(comp, succ_lists, len(keys) - len(absorbing))
        if check_opt:
            v = self._optimality(initial, anchors, keys, succ_lists, edges, comp, k, complete, cyclic)
            if v is not None:
                found["optimality"] = v
        for v in found.values():
            if v.property != "optimality":
                v.counters = False
        violations = [found[p.name] for p in state_props if p.name in found]
        if "gathering" in self.props:
            dead = dead_end(self._path(stuck[0], rkeys, parent), rkeys[stuck[0]], counters=False) if stuck else None
            complete = add_liveness(violations, notes, dead, complete, self.max_states,
                                    lambda: self._fair_cycle(keys, succ_lists, comp, depth, parent, idle_loop, ctx,
                                                             cyclic))
        rules_all = list(getattr(self.model, "rules", []) or [])
        never = [r for r in rules_all if r not in rule_counts]
        verdict = verdict_of(violations, complete)
        return Result(verdict, self.scheduler, len(keys), transitions, time.perf_counter() - t0, complete,
                      violations, dict(rule_counts), never, len(final), len(stuck), self.oracle.calls - calls0,
                      notes, anchors)

    # -- ASYNC successors -------------------------------------------------------------------
    def _async_out(self, recs: tuple, anc: tuple, ci: ConfigInfo) -> tuple:
        """The ASYNC successors of a state, in the order the search takes them: ``(key, image,
        i, inc, event)`` with ``i`` the index of the robot that acts (its first occurrence
        among equal records), ``image`` the images of the other records then of that robot's
        (None for a Look in a configuration without symmetry: every other record is its own
        image) and ``inc`` 1 for a Move, 0 for a Look (with ``image`` None: the robot's new
        record).  A function of the state alone (:meth:`FastCache.remember` keeps it for the
        next initial configurations that reach the state)."""
        out = []
        trivial = len(ci.stab) == 1
        node = ci.node
        prev = None
        for i in range(len(recs)):
            r = recs[i]
            if r == prev:
                continue  # identical records are interchangeable
            prev = r
            dr = (r >> 1) % 9
            pos = r // 18
            if dr != IDLE:
                nk, img = image_min(ci.move_entry(pos, dr), recs[:i] + recs[i + 1:], -1, anc)
                out.append((nk, tuple(img), i, 1, ("move", i)))
                continue
            looks = node(pos)[0]
            if not looks:
                continue
            rest = recs[:i] + recs[i + 1:]
            for dc, f in looks:
                nr = r + (dc - IDLE) * 2
                if trivial:
                    img = list(rest)
                    img.append(nr)
                    out.append(((tuple(sorted(img)), anc), None, i, nr, ("look", i, f)))
                else:
                    nk, img = image_min_fixed(ci.fixed_entry(), rest, nr, anc)
                    out.append((nk, tuple(img), i, 0, ("look", i, f)))
        return tuple(out)

    # -- SSYNC / FSYNC ------------------------------------------------------------------
    def _rounds(self, recs: tuple, anc: tuple, ci: ConfigInfo, ssync: bool):
        """The reference's rounds (bits not tracked): (event, key, image list, moved indices)."""
        groups: dict = {}
        for i, r in enumerate(recs):
            groups.setdefault(r, []).append(i)
        per_group = []
        for r, idxs in groups.items():
            v = divmod(r // 18, W)
            ni = ci.infos[v]
            opts = list(ni.options)
            if ssync and not ni.can_stay:
                opts = [None] + opts
            if ssync:
                norm = []
                for o in opts:
                    oo = None if (o is None or o[0] == (0, 0)) else o
                    if oo not in norm:
                        norm.append(oo)
                opts = norm
            per_group.append((r, idxs, opts, list(combinations_with_replacement(range(len(opts)), len(idxs)))))
        for combo in product(*[pg[3] for pg in per_group]):
            items, acts, moved, changed, active_any = [], [], set(), False, False
            for (r, idxs, opts, _), choice in zip(per_group, combo):
                pos = r // 18
                x, y = divmod(pos, W)
                for i, oi in zip(idxs, choice):
                    o = opts[oi]
                    if o is None:
                        items.append((x, y, (r >> 1) % 9, r & 1))
                        acts.append((i, None))
                        continue
                    active_any = True
                    (mx, my), f = o
                    if mx or my:
                        changed = True
                        moved.add(len(items))
                        items.append((x + mx, y + my, IDLE, 0))
                    else:
                        items.append((x, y, IDLE, 0))
                    acts.append((i, f))
            if not active_any or not changed:
                continue
            nk, img = canonicalise(items, anc)
            # items are in the order of the groups; map back to record indices
            order = [i for (_, idxs, _, _) in per_group for i in idxs]
            img_by_index = [0] * len(recs)
            moved_idx = set()
            for j, i in enumerate(order):
                img_by_index[i] = img[j]
                if j in moved:
                    moved_idx.add(i)
            yield ("round", tuple(sorted(acts))), nk, img_by_index, moved_idx

    # -- optimality -----------------------------------------------------------------------
    def _optimality(self, initial, anchors, keys, succ_lists, edges, comp, k, complete=False,
                    cyclic=None) -> Violation | None:
        """The ``optimality`` property on the counter-free graph (module docstring); ``cyclic``:
        :func:`graph_is_cyclic`, computed here when not given."""
        n = len(keys)
        if cyclic is None:
            cyclic = graph_is_cyclic(comp, succ_lists, sum(1 for c in comp if c >= 0))
        if not cyclic and complete and self.scheduler == "async" and self.backward_optimality:
            if self._further(keys, edges, comp) <= k:
                return None
        elif not cyclic:
            # topological order: Tarjan numbers components sinks first (absorbing states have no edges)
            order = sorted(range(n), key=lambda v: -comp[v] if comp[v] >= 0 else 1)
            M: list = [None] * n
            M[0] = dict.fromkeys(keys[0][0], 0)
            exceeded = False
            for s in order:
                Ms = M[s]
                if Ms is None:
                    continue
                recs = keys[s][0]
                for t, img, i, inc, _ in edges[s]:
                    Mt = M[t]
                    if Mt is None:
                        Mt = M[t] = {}
                    if img is None:
                        # a Look in a configuration without symmetry (inc: the new record of
                        # recs[i], the first occurrence of its record): every other record is
                        # its own image, nobody travels, so no value exceeds k here
                        r = recs[i]
                        if Mt:
                            get = Mt.get
                            for a in recs[:i] + recs[i + 1:]:
                                val = Ms[a]
                                if val > get(a, -1):
                                    Mt[a] = val
                        else:
                            Mt.update(Ms)
                            if i + 1 == len(recs) or recs[i + 1] != r:
                                del Mt[r]  # no other robot keeps that record
                        val = Ms[r]
                        if val > Mt.get(inc, -1):
                            Mt[inc] = val
                    elif i is not None:
                        # img[j] is the image of the j-th record of rest = recs without recs[i]
                        # (their values, already at most k, are carried over), img[-1] that of
                        # the robot that acted, whose value grows by inc
                        get = Mt.get
                        for a, b in zip(recs[:i] + recs[i + 1:], img):
                            val = Ms[a]
                            if val > get(b, -1):
                                Mt[b] = val
                        b = img[-1]
                        val = Ms[recs[i]] + inc
                        if val > get(b, -1):
                            Mt[b] = val
                            if val > k:
                                exceeded = True
                    else:
                        for j, (a, b) in enumerate(zip(recs, img)):
                            val = Ms[a] + (1 if j in inc else 0)
                            if val > Mt.get(b, -1):
                                Mt[b] = val
                                if val > k:
                                    exceeded = True
                    if exceeded:
                        break
                if exceeded:
                    break
            if not exceeded:
                return None

        parent = self._parent  # this run's (the checker may run again before a deferred trace is read)

        def make() -> Violation:
            found = self._optimality_trace(initial, anchors, k)
            if found is None and cyclic:
                found = self._optimality_laps(keys, edges, comp, succ_lists, k, parent)
            if found is None:
                raise RuntimeError(f"optimality is violated but no trace within {self.max_states} states with counters")
            return found

        if self.defer_traces:
            return DeferredViolation("optimality", "state", make)
        return make()

    def _further(self, keys, edges, comp) -> int:
        """On a complete acyclic ASYNC graph: the most edges a robot travels in an execution
        from C(0), from the other end of the longest-path computation of the module docstring.

        F[s][r] is the most edges that a robot whose record in s is r travels from s on, over
        the paths from s: 0 in a state without successors, otherwise the largest, over the edges
        s -> t, of F[t] at the robot's image (plus 1 when it is the robot that moves); robots
        with equal records are interchangeable (as there), so a record's value is the largest
        over its copies, the acting one and the others.  Every robot starts at 0, so the largest
        F[C(0)][r] is the largest number of edges any robot travels in any execution: the same
        number as the largest value of the forward computation, whose values only grow along a
        path.  F[s] depends on the states reachable from s alone (the successors are a function
        of the state), so it is kept for the next initial configurations (bounded, like the
        successor memo): on a sweep, most states of a configuration were reached before, and
        only the new ones are computed, in reverse topological order (Tarjan numbers the
        components sinks first; the states without successors have no component)."""
        memo = self.cache.further
        hit = memo.get(keys[0])
        if hit is not None:
            return max(hit)
        n = len(keys)
        F: list = [None] * n  # tuple of values, aligned with the state's records
        D: list = [None] * n  # the same as a dict, built when a predecessor reads it
        limit = self.cache.max_states
        for s in sorted(range(n), key=comp.__getitem__):
            key = keys[s]
            f = memo.get(key)
            if f is None:
                recs = key[0]
                best = dict.fromkeys(recs, 0)
                for t, img, i, inc, _ in edges[s]:
                    dt = D[t]
                    if dt is None:
                        dt = D[t] = dict(zip(keys[t][0], F[t]))
                    a = recs[i]
                    if img is None:  # a Look without symmetry: the others keep their records
                        for b in recs[:i] + recs[i + 1:]:
                            v = dt[b]
                            if v > best[b]:
                                best[b] = v
                        v = dt[inc]  # the robot's new record; a Look travels no edge
                    else:  # img: the images of the other records, then the acting robot's
                        for b, c in zip(recs[:i] + recs[i + 1:], img):
                            v = dt[c]
                            if v > best[b]:
                                best[b] = v
                        v = dt[img[-1]] + inc
                    if v > best[a]:
                        best[a] = v
                f = tuple([best[r] for r in recs])
                if len(memo) >= limit:
                    trim_oldest(memo, limit // 2)
                memo[key] = f
            F[s] = f
        return max(F[0])

    def _optimality_laps(self, keys, edges, comp, succ_lists, k, parent) -> Violation:
        """When the search with counters stops at the state bound on a cyclic graph: a trace
        that goes round a cycle n (k + 1) times.  Every lap moves some robot (module
        docstring), so some robot has travelled more than k edges at the end (not shortest)."""
        size = Counter(c for c in comp if c >= 0)
        v = min(w for w in range(len(keys)) if comp[w] >= 0 and (size[comp[w]] > 1 or w in succ_lists[w]))
        c = comp[v]
        prev = {}
        queue = []
        for t, _, _, _, ev in edges[v]:
            if comp[t] == c and t not in prev:
                prev[t] = (v, ev)
                queue.append(t)
        qi = 0
        while v not in prev:
            a = queue[qi]
            qi += 1
            for t, _, _, _, ev in edges[a]:
                if comp[t] == c and t not in prev:
                    prev[t] = (a, ev)
                    queue.append(t)
        lap = []
        w = v
        while True:
            a, ev = prev[w]
            lap.append((ref_key(keys[a]), ev))
            w = a
            if w == v:
                break
        lap.reverse()
        n = len(keys[0][0])
        path = self._path(v, _RefKeys(keys), parent) + lap * (n * (k + 1))
        return Violation("optimality", "state", f"a robot has travelled more than k = {k} edges (round a cycle)",
                         path, final_key=ref_key(keys[v]), counters=False)

    def _optimality_trace(self, initial, anchors, k) -> Violation | None:
        """The reference's search (states with travel counters), stopped at the first state
        in which a robot has travelled more than k edges: a shortest violating trace.

        Under ASYNC it runs on integer records with the counter inside
        (:func:`_counter_search`); the other schedulers use the reference's own search."""
        if self.scheduler == "async":
            return self._counter_search(initial, anchors, k)
        return self._reference_counter_search(initial, anchors, k)

    def _reference_counter_search(self, initial, anchors, k) -> Violation | None:
        """:meth:`_optimality_trace` through the reference's own transitions and canonical form."""
        tr = Transitions(self.oracle, self.scheduler, k + 1)
        start = canonical(initial_records(initial), anchors)
        ids = {start: 0}
        keys = [start]
        parent: list = [None]
        sid = 0
        while sid < len(keys):
            key = keys[sid]
            for r in key[0]:
                if r[4] > k:
                    return Violation("optimality", "state",
                                     f"a robot on {(r[0], r[1])} has travelled more than k = {k} edges",
                                     Checker._path(sid, keys, parent), final_key=key, counters=True)
            for event, recs, anchor, _ in tr.successors(key):
                nk = canonical(recs, anchor)
                if nk not in ids:
                    if len(keys) >= self.max_states:
                        continue
                    ids[nk] = len(keys)
                    keys.append(nk)
                    parent.append((sid, event))
            sid += 1
        return None

    def _counter_search(self, initial, anchors, k) -> Violation | None:
        """The reference's ASYNC search with travel counters, step for step, on records coded
        ``(pos * 9 + dir) * C2 + counter * 2`` (``C2 = 2 (k + 2)``, bit 0): the order of the
        codes is the order of the reference's record tuples ``(x, y, dx, dy, moves, 0)`` (the
        counter lies in 0..k+1), so a sorted tuple of codes decodes to the reference's
        canonical key, successors come in the reference's order (records in key order, equal
        ones once, a Move, or the non-null Look options in frame order) and the canonical form
        takes the least image among the same candidate symmetries (those giving the least
        positions, :meth:`ConfigInfo.fixed_entry` / :meth:`ConfigInfo.move_entry`).  The same
        states are numbered in the same order, so the first state with a counter above k and
        its breadth-first path are the reference's."""
        C2 = 2 * (k + 2)
        M9 = 9 * C2
        cap = k + 1
        cache = self.cache
        max_states = self.max_states
        start18, _ = canonicalise([(x, y, IDLE, 0) for x, y, *_ in initial_records(initial)], anchors)
        start = (tuple((r // 18) * M9 + ((r >> 1) % 9) * C2 for r in start18[0]), start18[1])
        ids = {start: 0}
        keys = [start]
        parent: list = [None]
        sid = 0
        while sid < len(keys):
            recs, anc = keys[sid]
            for q in recs:
                if (q % C2) >> 1 > k:
                    key = _counter_ref_key(keys[sid], C2)
                    r = next(r for r in key[0] if r[4] > k)
                    return Violation("optimality", "state",
                                     f"a robot on {(r[0], r[1])} has travelled more than k = {k} edges",
                                     Checker._path(sid, _CounterKeys(keys, C2), parent), final_key=key,
                                     counters=True)
            ci = cache.config(tuple([q // M9 for q in recs]))
            trivial = len(ci.stab) == 1
            prev = None
            for i in range(len(recs)):
                q = recs[i]
                if q == prev:
                    continue  # identical records are interchangeable
                prev = q
                dr = (q // C2) % 9
                pos = q // M9
                rest = recs[:i] + recs[i + 1:]
                if dr != IDLE:
                    low = min((q % C2 >> 1) + 1, cap) * 2 + IDLE * C2  # idle, counter + 1, bit 0
                    best = None
                    for ent in ci.move_entry(pos, dr):
                        posmap, dm = ent[0], ent[1]
                        im = [posmap[p // M9] * M9 + dm[(p // C2) % 9] * C2 + p % C2 for p in rest]
                        im.append(ent[2] * M9 + low)
                        cand = (tuple(sorted(im)), _anchor_image(anc, ent[-1]) if anc else anc)
                        if best is None or cand < best:
                            best = cand
                    succ = ((best, ("move", i)),)
                else:
                    succ = []
                    for dc, f in ci.node(pos)[0]:
                        nq = q + (dc - IDLE) * C2
                        if trivial:
                            im = list(rest)
                            im.append(nq)
                            best = (tuple(sorted(im)), anc)
                        else:
                            best = None
                            for ent in ci.fixed_entry():
                                posmap, dm = ent[0], ent[1]
                                im = [posmap[p // M9] * M9 + dm[(p // C2) % 9] * C2 + p % C2 for p in rest]
                                im.append(posmap[pos] * M9 + dm[dc] * C2 + nq % C2)
                                cand = (tuple(sorted(im)), _anchor_image(anc, ent[-1]) if anc else anc)
                                if best is None or cand < best:
                                    best = cand
                        succ.append((best, ("look", i, f)))
                for nk, event in succ:
                    if nk not in ids:
                        if len(keys) >= max_states:
                            continue
                        ids[nk] = len(keys)
                        keys.append(nk)
                        parent.append((sid, event))
            sid += 1
        return None

    # -- fair cycles ----------------------------------------------------------------------
    def _fair_cycle(self, keys, succ_lists, comp, depth, parent, idle_loop, ctx, cyclic=True):
        """:func:`verifier.modelcheck.engine.fair_cycle_search` on the components found here.
        Without a cycle (``cyclic`` False: every component is one state without a self-loop)
        the candidates are the idle-loop states alone, each its own component."""
        n = len(keys)
        if not cyclic:
            candidates = [(depth[v], comp[v], [v]) for v in idle_loop if comp[v] >= 0]
        else:
            candidates = fair_cycle_candidates(n, comp, depth, idle_loop, succ_lists)
        if not candidates:
            return None
        candidates.sort()
        rkeys = _RefKeys(keys)
        if self.scheduler != "async":
            tr = Transitions(self.oracle, self.scheduler, 0)
            id_of = _RefIds({kk: i for i, kk in enumerate(keys)})
        for _, c, vs in candidates:
            s0 = min(vs, key=lambda v: (depth[v], v))
            if self.scheduler == "async":
                res = self._lasso_async(keys, rkeys, set(vs), s0, parent)
            else:
                res = _product_lasso(rkeys, id_of, set(vs), s0, parent, tr, self.max_states)
            if res == "unknown":
                return "unknown"
            if res is not None:
                res.counters = False
                return res
        return None

    def _bit_successors(self, key) -> list:
        """ASYNC successors with fairness bits, as the reference's ``successors(key, bits=True)``:
        (event, key, reset), in its order."""
        recs, anc = key
        ci = self.cache.config(tuple([r // 18 for r in recs]))
        trivial = len(ci.stab) == 1
        node = ci.node
        zeros = len(recs) - sum([r & 1 for r in recs])  # robots whose bit is clear
        out = []
        prev = None
        for i in range(len(recs)):
            r = recs[i]
            if r == prev:
                continue
            prev = r
            dr = (r >> 1) % 9
            pos = r // 18
            rest = recs[:i] + recs[i + 1:]
            # the acting robot's new record: its bit is set when it completes a cycle (a Move,
            # or a Look whose move is null); all bits clear when every bit is then set
            all_set = zeros == 1 - (r & 1)  # every other robot's bit is set
            if dr != IDLE:
                if all_set:
                    nk = image_min_move(ci.move_table(pos, dr), tuple([q & ~1 for q in rest]), 0, anc)
                else:
                    nk = image_min_move(ci.move_table(pos, dr), rest, 1, anc)
                out.append((("move", i), nk, all_set))
                continue
            for dc, f in node(pos)[4]:
                bit = 1 if dc == IDLE else r & 1
                reset = bit == 1 and all_set
                if reset:
                    rr = tuple([q & ~1 for q in rest])
                    bit = 0
                else:
                    rr = rest
                last = pos * 18 + dc * 2 + bit
                if trivial:
                    nk = (tuple(sorted(rr + (last,))), anc)
                else:
                    nk = image_min_fixed(ci.fixed_entry(), rr, last, anc)[0]
                out.append((("look", i, f), nk, reset))
        return out

    def _project(self, key):
        """The bit-free state of a state with bits (the reference's ``_project``)."""
        recs, anc = key
        if not any(r & 1 for r in recs):
            return key
        ci = self.cache.config(tuple(r // 18 for r in recs))
        if len(ci.stab) == 1:
            return (tuple(r & ~1 for r in recs), anc)
        return image_min_fixed(ci.fixed_entry(), [r & ~1 for r in recs], None, anc)[0]

    def _lasso_async(self, keys, rkeys, scc: set, s0: int, parent):
        """The reference's ``_product_lasso`` (same product, same choices) on fast keys."""
        ids = self._ids
        project = self._project
        seen: dict = {}

        seen_key: dict = {}

        def inside(nk) -> bool:
            # the bit-free projection depends only on the records with their bits cleared (and
            # the anchors); the product has up to 2^n bit patterns per state, so remember it,
            # and each product state is reached from several others, so remember it per state
            v = seen_key.get(nk)
            if v is None:
                recs, anc = nk
                bare = (tuple([r & ~1 for r in recs]), anc)
                v = seen.get(bare)
                if v is None:
                    v = seen[bare] = ids.get(project(nk)) in scc
                seen_key[nk] = v
            return v

        product = explore_product(keys[s0], self._bit_successors, inside, self.max_states)
        if product == "unknown":
            return product
        pkeys, psucc, ppar, resets = product
        return lasso_in_product(_RefKeys(pkeys), psucc, ppar, resets, Checker._path(s0, rkeys, parent), counters=False)


__all__ = ["FastChecker", "PROPERTY_NAMES", "encode", "decode", "ref_key", "canonicalise"]
