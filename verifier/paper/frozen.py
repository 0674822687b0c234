"""The frozen-axis certificate: a symmetry whose fixed robots can never leave it (issue 17).

The min-max certificate (:mod:`.impossibility`, issue 11) is an automorphism of C(0) that fixes
no robot and no min-max node: the adversary keeps every configuration invariant, so the robots
never meet on a min-max node.  An automorphism that fixes a robot is no certificate by
itself, since that robot (alone on a node the automorphism fixes) can step off the axis or the
centre and break the symmetry.  This module decides, for one involution sigma of C(0), whether
it can ever do so *without spoiling min-max gathering*.

The property demanded of an execution (the strict reading of Property 5)
-----------------------------------------------------------------------
*Min-max gathering with multiplicities only at the meeting node*: every robot ends on one
node g, a min-max node of C(0); no robot walks more than k edges (k the radius of C(0), so g
is within every robot's remaining budget at every time); and every multiplicity that ever
forms is on g.  Property 5 of the checker (a multiplicity only on a node some robot reports
as its target) is this property for an algorithm that reports g from the moment the first
multiplicity forms, as Section 4's Gathering() does (it creates the multiplicity at the
target, then finalises there); for an arbitrary algorithm there is no "reported target", so
the certificate speaks of the meeting node.  Multiplicities allowed anywhere: no certificate
here (see :func:`frozen_axis_certificate`'s last paragraph).

The adversary (a sub-scheduler of SSYNC, so also an ASYNC adversary)
--------------------------------------------------------------------
sigma is an automorphism of C(0) of order 2 that fixes some node (a reflection whose axis
passes through nodes, or a half-turn about a node) and fixes no min-max node.  While the
configuration is sigma-invariant, the adversary activates, in turn, the robots of one
occupied node v together with those of sigma(v), giving the robots on sigma(v) the mirror
images of the frames of those on v: they see the same snapshot, decide the same move, and
move to mirror images; every robot is activated once per cycle, so the schedule is fair.
The configuration stays sigma-invariant until a robot on a fixed node moves to a node sigma
does not fix (its snapshot is sigma-invariant; whichever image of its move the adversary
executes breaks the symmetry).  While it is invariant:

* a multiplicity spoils the property: on a fixed node it is off every min-max node (none is
  fixed), and on a node v != sigma(v) it has a twin on sigma(v), and g is at most one of them;
* so no fixed node ever holds two robots, and gathering (one node, hence fixed) cannot happen;
* every robot stays within its budget of a common min-max node g, and then also of sigma(g)
  (:func:`common_targets` is sigma-invariant).

*The certificate.*  Explore every sigma-invariant state reachable by such paired moves that
spoil nothing (:func:`invariant_successors`: no multiplicity, a common target left).  If in no
explored state a robot on a fixed node has an *escape* (:func:`escapes`: a step off the fixed
set onto a free node, or onto an occupied min-max node, with a common target left), then under
this adversary every execution of every algorithm stays invariant and either spoils the
property or ends (budgets are finite) in an invariant state, which is not gathered on a
min-max node: **no algorithm achieves min-max gathering with multiplicities only at the
meeting node, under SSYNC or ASYNC**.  The exploration over-approximates what any algorithm
can reach under this adversary (every paired move is allowed), so a certificate is sound; a
state with an escape only means the argument does not apply (no claim either way).
"""

from __future__ import annotations

from dataclasses import dataclass

from .configuration import Configuration
from .definitions import centers_box, minmax_nodes, radius
from .grid import Node, manhattan, neighbours
from .impossibility import fixes_a_node_of
from .symmetry import Automorphism, automorphisms

Robot = tuple[int, int, int]  # (x, y, edges walked)
State = tuple[Robot, ...]  # sorted


def fixing_involutions(R: Configuration) -> list[Automorphism]:
    """The automorphisms sigma of R of order 2 that fix some grid node and no min-max node of
    R, preserving the true numbers of robots: reflections through nodes whose axis misses
    every min-max node, and half-turns about a node that is not a min-max node (the
    candidates of :func:`frozen_axis_certificate`).  In the order of
    :func:`verifier.paper.symmetry.automorphisms`."""
    box = centers_box(R)
    out = []
    for phi in automorphisms(R):
        if phi.order != 2 or not phi.fixes_a_node():
            continue
        if fixes_a_node_of(phi, box):  # some min-max node is fixed (Lemma 2: V_M is that box's nodes)
            continue
        if all(R.multiplicity(phi(v)) == c for v, c in R.items()):
            out.append(phi)
    return out


def common_targets(state: State, targets: tuple[Node, ...], k: int) -> tuple[Node, ...]:
    """The min-max nodes g of C(0) that every robot can still reach within its budget: the
    distance from the robot to g is at most k minus the edges it has walked."""
    return tuple(g for g in targets if all(manhattan((x, y), g) <= k - w for x, y, w in state))


def invariant_successors(state: State, sigma: Automorphism, targets: tuple[Node, ...], k: int):
    """The sigma-invariant states one paired activation leads to without spoiling the
    property: the robot on an occupied node v steps by d and, when sigma(v) != v, the one on
    sigma(v) steps to the mirror image (sigma(v + d)); a robot on a fixed node moves alone
    only along the fixed set (sigma(v + d) = v + d).  A successor with a multiplicity or with
    no common target left is dropped (it spoils the property).  No fixed node of an invariant
    state without multiplicity holds two robots, so each node holds one robot."""
    pos = {(x, y): w for x, y, w in state}
    done = set()
    for v in sorted(pos):
        if v in done:
            continue
        u = sigma(v)
        done.update((v, u))
        for a in neighbours(v):
            b = sigma(a)
            if u == v and b != a:
                continue  # a fixed robot stepping off the fixed set: an escape, not an invariant move
            new = dict(pos)
            del new[v]
            if u != v:
                del new[u]
            if a in new or (u != v and (b in new or a == b)):
                continue  # a multiplicity
            new[a] = pos[v] + 1
            if u != v:
                new[b] = pos[u] + 1
            s = tuple(sorted((x, y, w) for (x, y), w in new.items()))
            if common_targets(s, targets, k):
                yield s


def escapes(state: State, sigma: Automorphism, targets: tuple[Node, ...], k: int) -> list[tuple[Node, Node]]:
    """The steps (v, v + d) that break the symmetry without spoiling the property: v a fixed
    node of sigma holding a robot, v + d not fixed, free or an occupied min-max node of C(0)
    (the multiplicity then may be on the meeting node), and a common target left."""
    pos = {(x, y): w for x, y, w in state}
    out = []
    for v in sorted(pos):
        if sigma(v) != v:
            continue
        for a in neighbours(v):
            if sigma(a) == a or (a in pos and a not in targets):
                continue
            new = [r for r in state if (r[0], r[1]) != v] + [(a[0], a[1], pos[v] + 1)]
            if common_targets(tuple(new), targets, k):
                out.append((v, a))
    return out


@dataclass(frozen=True)
class FrozenAxis:
    """The outcome of the exploration for one involution: ``certified`` when no explored
    state has an escape; otherwise ``escape`` is one (the state and the step), the first
    found in a breadth-first order (deterministic)."""

    sigma: Automorphism
    states: int
    certified: bool
    fixed_robots: tuple[Node, ...]
    escape: tuple[State, tuple[Node, Node]] | None = None

    def describe(self) -> dict:
        d = {"automorphism": self.sigma.sentence(), "states": self.states, "certified": self.certified,
             "fixed_robots": [list(v) for v in self.fixed_robots]}
        if self.escape is not None:
            s, (v, a) = self.escape
            d["escape"] = {"state": " ".join(f"{x},{y}" for x, y, _ in s), "step": [list(v), list(a)]}
        return d


def explore_frozen_axis(R: Configuration, sigma: Automorphism, max_states: int = 200_000) -> FrozenAxis:
    """Breadth-first exploration of the sigma-invariant states of :func:`invariant_successors`
    from C(0) = R (every robot has walked 0), stopping at the first state with an escape.
    Raises ValueError when ``max_states`` invariant states do not suffice (never a guess)."""
    if R.has_multiplicity():
        raise ValueError("the certificate is defined for initial configurations (one robot per node)")
    targets = tuple(minmax_nodes(R))
    k = radius(R)
    start: State = tuple(sorted((x, y, 0) for x, y in R.nodes))
    fixed = tuple(v for v in sorted(R.nodes) if sigma(v) == v)
    seen = {start}
    frontier = [start]
    while frontier:
        nxt = []
        for s in frontier:
            esc = escapes(s, sigma, targets, k)
            if esc:
                return FrozenAxis(sigma, len(seen), False, fixed, (s, esc[0]))
            for t in invariant_successors(s, sigma, targets, k):
                if t not in seen:
                    seen.add(t)
                    if len(seen) > max_states:
                        raise ValueError(f"more than {max_states} invariant states: the exploration was stopped")
                    nxt.append(t)
        frontier = sorted(nxt)
    return FrozenAxis(sigma, len(seen), True, fixed)


def frozen_axis_certificate(R: Configuration, max_states: int = 200_000) -> FrozenAxis | None:
    """The first involution of :func:`fixing_involutions` whose exploration certifies R, or
    None.  A certificate means that no algorithm achieves min-max gathering of R with
    multiplicities only at the meeting node, under SSYNC or ASYNC (module docstring).

    Why the multiplicity condition is needed: without it a fixed robot may step onto an
    occupied neighbour, off the fixed set, and break the symmetry at once (e.g. the robot on
    (0, 0) of ``0,0 0,1 0,2 1,0 1,2 2,0 2,1 2,4 4,2`` onto (0, 1)); whether some algorithm
    then gathers is a question for the exact game (:mod:`verifier.modelcheck.endgame`)."""
    for sigma in fixing_involutions(R):
        res = explore_frozen_axis(R, sigma, max_states)
        if res.certified:
            return res
    return None


def frozen_axis_certificate_found(R: Configuration, max_states: int = 200_000) -> FrozenAxis | None:
    """:func:`frozen_axis_certificate` where a stopped exploration must not stop the caller:
    None also when R has a multiplicity (the certificate is for initial configurations) or
    when ``max_states`` invariant states do not suffice -- "no certificate found", which a
    verdict must not read as "none exists" (the sweep categories and failure records say so)."""
    if R.has_multiplicity():
        return None
    try:
        return frozen_axis_certificate(R, max_states)
    except ValueError:  # the exploration reached its state bound
        return None
