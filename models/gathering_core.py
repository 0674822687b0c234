"""Shared machinery of the Gathering() model (Section 4 of the paper).

Everything here works on one configuration ``R`` (the robot's snapshot, already moved to a
canonical position by :mod:`models.gathering`), never on robot identities, memory or true
counts: a node's label is lambda (1 single robot, 2 multiplicity).

* :class:`Ctx` bundles the quantities of the definitions that every rule needs (min-max nodes,
  radius, IR, automorphisms, views) and the model options.
* :func:`select` is the paper's universal selection: "the robot closest to ..., the one with
  the minimum view in case of ties".  Its key always ends with the view, so in an asymmetric
  configuration it returns one robot and in a symmetric one an orbit of equivalent robots
  (equivalent nodes have equal views, :func:`verifier.paper.symmetry.view`).
* :func:`is_movable` implements the three definitions of a movable robot (Section 4, the
  definition after the co-boundary) as *guard sets*: sets of robots that must never become
  empty, each guarded by its member(s) of maximum view.
* :func:`ranked_steps` turns "moves towards m" into the one or two grid steps that shorten
  the distance to m, ranked by the option ``step`` (see its docstring).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from verifier.paper.configuration import Configuration
from verifier.paper.definitions import (
    BOUNDARY_NAMES,
    Diamond,
    boundary,
    co_boundary_side,
    intersection_rectangle,
    mer,
    minmax_nodes,
    occupied_boundaries,
    radius,
)
from verifier.paper.grid import Node, manhattan, neighbours, rotated
from verifier.paper.symmetry import Automorphism, automorphisms, key_frames

FAR = 10**9


@dataclass
class Plan:
    """What every robot of one configuration does: the decision of the whole configuration.

    ``movers`` maps each selected robot position to its ranked destination groups (a list of
    lists of nodes; the first group is preferred, nodes inside a group are tied and the robot
    breaks the tie in its own frame).  Every robot not in ``movers`` stays.
    """

    cls: str
    phase: str
    rule: str
    target: Node | None = None
    movers: dict = field(default_factory=dict)
    note: str = ""
    extra: dict = field(default_factory=dict)


class Ctx:
    """The definitions of Sections 2-4 evaluated once on configuration ``R``."""

    def __init__(self, R: Configuration, opts: dict):
        self.R = R
        self.opts = opts
        self.nodes: list[Node] = list(R.nodes)
        self.occupied = set(self.nodes)
        self.auts: list[Automorphism] = automorphisms(R)
        self.reflections = [a for a in self.auts if a.kind == "reflection"]
        self.rotations = [a for a in self.auts if a.kind == "rotation"]
        self.vm: list[Node] = minmax_nodes(R)
        self.k: int = radius(R)
        self.ir = intersection_rectangle(R)
        self._mer = mer(R)
        self._frames = key_frames(R)
        self._views: dict[Node, tuple] = {}
        self.overrides: dict = {}  # steps replaced by a model built on Gathering() (gathering.rule_of)

    # -- symmetry ------------------------------------------------------------------------
    @property
    def symmetry(self) -> str:
        """``asymmetric``, ``reflection`` (exactly one non-trivial automorphism, a reflection:
        "a single line of symmetry") or ``rotation`` (some rotation; this includes the
        configurations with two or more reflection axes, whose composition is a rotation)."""
        if not self.auts:
            return "asymmetric"
        if self.rotations:
            return "rotation"
        return "reflection"

    @property
    def axis(self) -> Automorphism | None:
        return self.reflections[0] if self.symmetry == "reflection" else None

    def on_axis(self, v: Node) -> bool:
        phi = self.axis
        return phi is not None and phi(v) == v

    def dist_to_axis(self, v: Node) -> int:
        """Twice the Euclidean distance from v to the line of symmetry, up to a constant
        factor that depends only on the axis: d_M(v, phi(v)) (0 exactly on the axis)."""
        phi = self.axis
        return manhattan(v, phi(v)) if phi is not None else 0

    def rotation_centre_node(self) -> Node | None:
        """The centre of rotational symmetry when it is a grid node (else None)."""
        for a in self.rotations:
            if a.center_kind == "node":
                cx, cy = a.center
                return (int(cx), int(cy))
        return None

    # -- views -----------------------------------------------------------------------------
    def view(self, v: Node) -> tuple:
        """The configuration view of node v (Section 2, :func:`verifier.paper.symmetry.view`);
        smaller = "minimum view".  Nodes outside the MER (only sideways symmetry-breaking
        destinations can be) get a view after every node of the MER."""
        out = self._views.get(v)
        if out is None:
            if self._mer.contains(v):
                out = (min(f.index(v) for f in self._frames), self.R.lam(v))
            else:
                out = (FAR, 0)
            self._views[v] = out
        return out

    # -- IR --------------------------------------------------------------------------------
    def ir_interior(self) -> list[Node]:
        """Robots strictly inside IR(R) ("interior robots" of I2/I3, Section 4)."""
        return [v for v in self.nodes if self.ir.strictly_inside(v)]

    def ir_boundary(self) -> list[Node]:
        return [v for v in self.nodes if self.ir.on_boundary(v)]

    def ir_side_sets(self) -> list[set[Node]]:
        """The robots on each of the four sides of IR(R) (the guard sets of I2-I4)."""
        out = []
        for name in ("u_lo", "u_hi", "w_lo", "w_hi"):
            coord = 0 if name[0] == "u" else 1
            val = getattr(self.ir, name)
            out.append({v for v in self.nodes if rotated(v)[coord] == val and self.ir.contains(v)})
        return out


# ---------------------------------------------------------------------------------------------
# Selection
# ---------------------------------------------------------------------------------------------
def select(cands, key) -> list[Node]:
    """The candidates minimising ``key`` (whose last component is the view).

    Asymmetric configuration: one robot.  Symmetric one: the orbit of equivalent robots that
    share the best key ("the robot and its symmetric image", "the four robots")."""
    cands = list(cands)
    if not cands:
        return []
    keys = {v: key(v) for v in cands}
    best = min(keys.values())
    return sorted(v for v in cands if keys[v] == best)


# ---------------------------------------------------------------------------------------------
# Movable robots (the definition of Section 4 after Definition 17), as guard sets
# ---------------------------------------------------------------------------------------------
def i1_guard_sets(ctx: Ctx, M: Diamond) -> list[set[Node]]:
    """Guard sets for I1 with MED M (Section 4, definition of a movable robot).

    * every boundary of M that holds robots (C1: all four; C2: three; C3: two opposite):
      its robots (definition items C1.2, C2.4, C3.4);
    * every boundary B of M without robots: the robots on the co-boundary side S_CB(B)
      (items C2.3 and C3.3).  With option ``c3_sides=union`` the two sides of C3 form a single
      set (the literal "among all such robots on the sides").

    Interior robots in no guard set (C2.1/C2.2, C3.1/C3.2) are movable.  Reading: a robot on
    a co-boundary side of an *occupied* boundary that is also on the side of an empty one (a
    corner of the co-boundary) is guarded by the latter.
    """
    occ = occupied_boundaries(ctx.R, M)
    sets: list[set[Node]] = []
    for name in BOUNDARY_NAMES:
        if name in occ:
            B = boundary(M, name)
            sets.append({v for v in ctx.nodes if v in B})
    empties = [name for name in BOUNDARY_NAMES if name not in occ]
    side_sets = []
    for name in empties:
        S = co_boundary_side(M, name)
        side_sets.append({v for v in ctx.nodes if v in S})
    if ctx.opts["c3_sides"] == "union" and len(side_sets) == 2:
        side_sets = [side_sets[0] | side_sets[1]]
    sets.extend(s for s in side_sets if s)
    return sets


def is_guard(ctx: Ctx, v: Node, S: set[Node]) -> bool:
    """Whether v must stay to keep guard set S non-empty.

    ``guard=max-view`` (the definitions: "does not have the maximum view among the robots on
    that boundary/side"): v has the largest view in S (equivalent robots share it).
    ``guard=unique`` (the wording of I1 Case 2 Subcase 1, "whether it is the only robot on
    that co-boundary"): v is the only robot of S."""
    if ctx.opts["guard"] == "unique":
        return len(S) == 1
    return ctx.view(v) == max(ctx.view(w) for w in S)


def is_movable(ctx: Ctx, v: Node, guard_sets: list[set[Node]]) -> bool:
    """A robot is movable unless it guards a set it belongs to.  A robot in two sets (a corner
    of a diamond lies on two boundaries): ``corner=all`` (default) needs it to be free in every
    set it belongs to; ``corner=any`` in at least one (the literal "within a boundary")."""
    mine = [S for S in guard_sets if v in S]
    if not mine:
        return True
    free = [not is_guard(ctx, v, S) for S in mine]
    return all(free) if ctx.opts["corner"] == "all" else any(free)


# ---------------------------------------------------------------------------------------------
# Steps towards a node
# ---------------------------------------------------------------------------------------------
def steps_towards(v: Node, t: Node) -> list[Node]:
    """The neighbours of v strictly closer to t: one if v and t share a grid line, two
    otherwise, none when v = t ("moves towards t" = one such step)."""
    d = manhattan(v, t)
    return [w for w in neighbours(v) if manhattan(w, t) < d]


def axis_penalty(ctx: Ctx, w: Node, t: Node) -> int:
    """1 if destination w lies on a line of symmetry and is not the target, else 0.

    In a configuration with a line of symmetry a robot and its image are selected together
    and move as mirror images; they can only meet on the axis.  So stepping onto
    the axis anywhere but at the target would create a multiplicity off the target.  This is
    the reason behind the paper's "aligned first along the grid-line containing m"."""
    if w == t:
        return 0
    return 1 if any(phi(w) == w for phi in ctx.reflections) else 0


def alignment_penalty(ctx: Ctx, v: Node, w: Node, t: Node) -> int:
    """0 for the step the paper's symmetric finalisation prescribes, 1 otherwise.

    "The equivalent robots are first aligned along the grid-line containing m" (Section 4,
    I1 symmetric and I3 finalisation).  Read as: equivalent robots must not meet before m, so
    a robot never steps onto the axis before it is on a grid line through m.
    * reflection in a vertical (horizontal) axis: reduce the component parallel to the axis
      first (the robot and its image reach the same horizontal (vertical) line through m);
    * diagonal reflection or rotation: reduce the smaller of |dx|, |dy| first (each robot
      reaches a grid line through m, the images reach other lines).
    Asymmetric configurations: no preference (0).
    """
    sym = ctx.symmetry
    if sym == "asymmetric":
        return 0
    dx, dy = v[0] - t[0], v[1] - t[1]
    horizontal_step = w[1] == v[1]
    if sym == "reflection" and ctx.axis.axis in ("vertical", "horizontal"):
        want_horizontal = ctx.axis.axis == "horizontal"
        if (dx == 0) or (dy == 0):
            return 0
        return 0 if horizontal_step == want_horizontal else 1
    if abs(dx) == abs(dy) or dx == 0 or dy == 0:
        return 0
    want_horizontal = abs(dx) < abs(dy)
    return 0 if horizontal_step == want_horizontal else 1


def no_step_contest(ctx: Ctx, v: Node, w: Node, t: Node) -> int:
    """The paper's step rule has no preference here (0); the repaired model's hook point
    ``step_contest`` (:func:`models.gathering.rule_of`) ranks the steps of ``step=safe`` after
    the collision test and before the IR test."""
    return 0


def ranked_steps(ctx: Ctx, v: Node, t: Node, structure: str = "ir") -> list[list[Node]]:
    """The steps of v towards t, grouped by preference (first group best).

    Option ``step``:
    * ``safe`` (default): prefer (0) a destination off the line of symmetry
      (:func:`axis_penalty`), (1) a free destination or t itself (no multiplicity off the
      target), (2) a destination inside the closed IR (``structure='ir'``) so that the robots'
      rotated extent, hence V_M, is kept, (3) the symmetric alignment of
      :func:`alignment_penalty`, (4) the destination of minimum view.
    * ``view``: the paper's alignment (axis, then :func:`alignment_penalty`), then minimum view.
    * ``frame``: no preference; the robot takes the first step in its own frame (+x, +y, -x,
      -y).  This is what a disoriented robot would do without the configuration's help; it is
      not frame-independent, by design.
    Whatever remains tied (only equivalent destinations can be) is broken by the robot's
    frame in :mod:`models.gathering`.
    """
    cands = steps_towards(v, t)
    if not cands:
        return []
    mode = ctx.opts["step"]
    contest = ctx.overrides.get("step_contest", no_step_contest)
    if mode == "frame":
        return [cands]

    def key(w: Node):
        align = alignment_penalty(ctx, v, w, t)
        axis = axis_penalty(ctx, w, t)
        if mode == "view":
            return (axis, align, ctx.view(w))
        collide = 0 if (w == t or w not in ctx.occupied) else 1
        outside = 0
        if structure == "ir" and not ctx.ir.contains(w):
            outside = 1
        return (axis, collide, contest(ctx, v, w, t), outside, align, ctx.view(w))

    return group_by(cands, key)


def group_by(cands, key) -> list[list[Node]]:
    keyed = sorted(((key(w), w) for w in cands))
    groups: list[list[Node]] = []
    last = object()
    for k, w in keyed:
        if k != last:
            groups.append([])
            last = k
        groups[-1].append(w)
    return groups


def move_towards(ctx: Ctx, movers: list[Node], t: Node, structure: str = "ir") -> dict:
    """``movers`` -> ranked steps towards t (robots already on t are dropped)."""
    out = {}
    for v in movers:
        groups = ranked_steps(ctx, v, t, structure)
        if groups:
            out[v] = groups
    return out


def closest_robot_distance(ctx: Ctx, c: Node) -> int:
    """Distance from node c to its closest robot (I2 target selection).  ``closest_robot=any``
    counts a robot standing on c (distance 0); ``off-node`` ignores it."""
    ds = [manhattan(v, c) for v in ctx.nodes if ctx.opts["closest_robot"] == "any" or v != c]
    return min(ds) if ds else FAR
