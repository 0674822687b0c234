"""Reference algorithms with known behaviour, to test the model checker (issue 6).

Each one is a Compute step in the sense of :mod:`models.base`: it sees only a lambda-labelled
snapshot in its own local frame (robot at the origin) and returns stay or a neighbour.

* :class:`StayModel` (``stay``): never moves.  Correct exactly on configurations that are
  already gathered; everywhere else every execution ends in a dead end.
* :class:`LineGatherModel` (``line-gather``): correct on a small class (argued in its
  docstring): robots on one grid line, distinct nodes, an even span and at least two robots
  strictly between the two end robots.
* :class:`MinViewStepModel` (``min-view-step``): "every robot moves one step towards the
  min-max node of minimum view"; it fails, for the reason in its docstring.
"""

from __future__ import annotations

from models.base import STAY, Decision, Snapshot


def _sign(z: int) -> int:
    return (z > 0) - (z < 0)


def step_towards(target) -> tuple[int, int]:
    """One step from the origin towards ``target`` along a shortest path, x first."""
    tx, ty = target
    if tx:
        return (_sign(tx), 0)
    if ty:
        return (0, _sign(ty))
    return STAY


class StayModel:
    """The trivial algorithm: every robot stays, always.

    Known behaviour: the configuration never changes, so from a configuration on two or more
    nodes the only reachable state is a dead end; a gathered configuration is final.
    """

    name = "stay"
    rules = ["stay"]

    def __init__(self, options: dict | None = None):
        self.options = dict(options or {})

    def compute(self, snapshot: Snapshot) -> Decision:
        return Decision(STAY, rule="stay")


class LineGatherModel:
    """Gathering for robots on one grid line (horizontal or vertical), a correct reference.

    Rules, decided from the snapshot alone (``rules`` lists their names):

    * ``gathered``: one occupied node: stay (this makes the configuration final).
    * with exactly one multiplicity node w and every robot on one grid line through w:
      ``finalise``: a robot not on w with no occupied node strictly between itself and w
      steps towards w; ``wait-finalise``: any other robot not on w stays; ``on-target``: a
      robot on w stays.
    * no multiplicity, every robot on one grid line, the span L (distance between the two end
      robots) even, m the middle node: ``endpoint-waits``: the two end robots stay;
      ``approach``: a robot strictly between them, not on m, with no occupied node strictly
      between itself and m steps towards m; ``wait-approach``: the other such robots stay;
      ``on-target``: a robot on m stays.
    * anything else (not on one line, odd span, two or more multiplicities): ``outside``, stay.

    Why it is correct on the class "one grid line, distinct nodes, L even, at least two robots
    strictly between the end robots" under ASYNC (and a fortiori SSYNC/FSYNC):

    1. Before a multiplicity exists the end robots never move, so L and m never change; a
       moving robot walks along the line towards m and is the nearest robot to m on its side;
       no robot can pass it or join it before m, because a robot farther out only moves when
       nothing lies between it and m.  So a pending move computed earlier is still the move
       the rule would choose, no multiplicity appears off m, and robots stay on the line.
    2. There are at least two robots strictly between the ends, so by fairness one of them
       reaches m and a second one follows (each side's nearest robot keeps moving), creating
       the multiplicity at m; until then the configuration keeps its ends.
    3. Then the unique multiplicity w = m tells every robot the target; robots walk to it
       nearest first on each side, so no second multiplicity appears and the line is kept;
       by fairness every robot arrives, and the gathered configuration is final.
    4. Every robot walks a shortest path to m, and m is the unique min-max node of C(0)
       (distance L/2 = k to both ends), so no robot travels more than k.

    Outside the class it may fail: on ``0,0 3,0 4,0`` the single interior robot reaches m = (2,0)
    and then nothing moves (a dead end), which the tests use.
    """

    name = "line-gather"
    rules = ["gathered", "finalise", "wait-finalise", "on-target", "endpoint-waits", "approach", "wait-approach", "outside"]

    def __init__(self, options: dict | None = None):
        self.options = dict(options or {})

    def compute(self, snapshot: Snapshot) -> Decision:
        cells = {(x, y): lam for x, y, lam in snapshot.cells}
        if len(cells) == 1:
            return Decision(STAY, cls="line", phase="final", target=(0, 0), rule="gathered")
        ys = {y for _, y in cells}
        xs = {x for x, _ in cells}
        if len(ys) == 1:
            along = lambda v: v[0]  # noqa: E731
            unit = (1, 0)
            base = next(iter(ys))
        elif len(xs) == 1:
            along = lambda v: v[1]  # noqa: E731
            unit = (0, 1)
            base = next(iter(xs))
        else:
            return Decision(STAY, rule="outside", note="not on one grid line")
        pos = sorted(along(v) for v in cells)
        mult = [along(v) for v, lam in cells.items() if lam == 2]

        def node(p):
            return (p, base) if unit == (1, 0) else (base, p)

        def clear_between(target: int) -> bool:
            lo, hi = sorted((0, target))
            return not any(lo < p < hi for p in pos)

        def step(target: int):
            s = _sign(target)
            return (s * unit[0], s * unit[1])

        if len(mult) == 1:
            w = mult[0]
            t = node(w)
            if w == 0:
                return Decision(STAY, cls="line", phase="finalisation", target=t, rule="on-target")
            if clear_between(w):
                return Decision(step(w), cls="line", phase="finalisation", target=t, rule="finalise")
            return Decision(STAY, cls="line", phase="finalisation", target=t, rule="wait-finalise")
        if mult:
            return Decision(STAY, rule="outside", note="several multiplicities")
        lo, hi = pos[0], pos[-1]
        if (hi - lo) % 2:
            return Decision(STAY, rule="outside", note="odd span: two middle nodes")
        m = (lo + hi) // 2
        t = node(m)
        if m == 0:
            return Decision(STAY, cls="line", phase="creating-multiplicity", target=t, rule="on-target")
        if 0 in (lo, hi):
            return Decision(STAY, cls="line", phase="creating-multiplicity", target=t, rule="endpoint-waits")
        if clear_between(m):
            return Decision(step(m), cls="line", phase="creating-multiplicity", target=t, rule="approach")
        return Decision(STAY, cls="line", phase="creating-multiplicity", target=t, rule="wait-approach")


class MinViewStepModel:
    """Every robot not on it steps towards the min-max node of minimum view (known to fail).

    Compute: V_M of the snapshot, the node of minimum configuration view among them
    (:func:`verifier.paper.symmetry.min_view`, ties broken in the robot's local coordinates, so by the
    adversary in a symmetric configuration), and one step towards it along a shortest path
    (x first, in local coordinates: again the adversary's choice).  A robot on that node stays.

    Why it fails: the target is not invariant, and ties between equivalent min-max nodes are
    left to the adversary.  The known counterexample, found by the checker and used by the
    tests, has two robots on ``0,0 2,0`` (k = 1, V_M = {(1,0)}) under ASYNC:

    1. the robot on (0,0) looks and steps to (1,0);
    2. now the robots are on (1,0) and (2,0): both nodes are min-max nodes, the configuration
       is symmetric, the views tie, and in the frame the adversary picks the robot on (1,0)
       sees the other node as "first", so it steps on to (2,0);
    3. the robots are gathered on (2,0) (a final configuration: Compute says stay), but the
       first robot has travelled 2 > k = 1 edges and (2,0) is not a min-max node of C(0):
       **optimality** fails, with a shortest trace of 4 events.

    The same tie also lets the adversary keep the robots on (1,0), (2,0) forever (each Look
    returns a null move in the frame it picks, or they swap), a fair cycle that never gathers.
    With more robots, moves computed for an old target land on nodes that are no target, so
    the **multiplicity** property fails too (e.g. ``0,0 3,0 4,0``).
    """

    name = "min-view-step"
    rules = ["on-target", "step"]

    def __init__(self, options: dict | None = None):
        self.options = dict(options or {})

    def compute(self, snapshot: Snapshot) -> Decision:
        from verifier.paper.definitions import minmax_nodes
        from verifier.paper.symmetry import min_view

        R = snapshot.configuration()
        vm = minmax_nodes(R)
        m = min_view(R, vm)
        if m == (0, 0):
            return Decision(STAY, target=m, phase="gathering", rule="on-target")
        return Decision(step_towards(m), target=m, phase="gathering", rule="step")
