"""A repaired Gathering(): the paper's model (:mod:`models.gathering`) with a few named changes.

Everything is the paper's model except the changes listed in :data:`REPAIRS`, in the order in
which the sweeps motivated them (``specs/repairs.md`` says each one in the paper's terms, with
the paragraph of Section 4 it amends, the smallest configuration that motivates it and why the
paragraph's lemma survives).  A change is either

* a reading the paper's model already offers as an option, made the default here
  (``option``: name and value), or
* a replacement of one step of the algorithm (``hook``: the name of a hook point of
  :func:`models.gathering.rule_of`, and the function defined below; ``also``: further hook
  points the same change replaces).

Option ``repairs=N`` applies only the first N changes (default: :data:`DEFAULT_REPAIRS`, the
changes every committed sweep has been re-checked with), so the sweeps can show what each
change does; the other options are those of the paper's model, with the changed
defaults.  Compute stays a pure function of the snapshot and the options.

Domain (issue 17): initial configurations of at least nine robots without an impossibility
certificate (:func:`verifier.paper.impossibility.admits_certificate`); a configuration with
one is ungatherable by any algorithm and is excluded from the claims about this model.
"""

from __future__ import annotations

from verifier.paper.classes import algorithm_class
from verifier.paper.configuration import Configuration
from verifier.paper.definitions import central_nodes, minmax_graph, weber_nodes
from verifier.paper.grid import Node, bounding_box, box_nodes, manhattan, neighbours

from .gathering import OPTIONS as PAPER_OPTIONS
from .gathering import RULES as PAPER_RULES
from .gathering import (
    GatheringModel,
    final_select,
    i1_line_rank,
    i1_rotational_movers,
    i3_no_target,
    interior_movers,
    line_robot_may_step_off,
    no_final_target,
    plan_configuration,
    step_off_lands,
    unique_interior_approaches,
)
from .gathering_core import Ctx, Plan, axis_penalty, i1_guard_sets, ranked_steps, steps_towards


# ---------------------------------------------------------------------------------------------
# The replaced steps (each reads ``repairs`` and falls back on the paper's rule below its number)
# ---------------------------------------------------------------------------------------------
def target_robot_stays_on_line(ctx: Ctx, v: Node, m: Node) -> bool:
    """Change R2 (symmetric-cases preamble of I1): a robot standing on the target m does not
    take the symmetry-breaking step; every other robot on l may, as in the paper
    (:func:`models.gathering.line_robot_may_step_off`)."""
    if ctx.opts["repairs"] < 2:
        return line_robot_may_step_off(ctx, v, m)
    return v != m


def neighbours_of_occupied_target(ctx: Ctx, t: Node, interior: list[Node]):
    """Change R3 (I2 and I3, creating multiplicity, Case 1: the interior robot closest to the
    target moves): when the target t holds a robot, the robots next to t may move too, in the
    paper's order (distance to t, then view), so they come first; such a robot steps onto t and
    creates the multiplicity there (which side of IR it leaves no longer matters).  Otherwise
    the paper's rule (:func:`models.gathering.interior_movers`)."""
    cands, rank = interior_movers(ctx, t, interior)
    if ctx.opts["repairs"] >= 3 and t in ctx.occupied:
        cands = sorted(set(cands) | {v for v in neighbours(t) if v in ctx.occupied})
    return cands, rank


def blocked_case1_last(ctx: Ctx, t: Node, interior: list[Node]):
    """Change R9 (I2 and I3, creating multiplicity, Case 1): among the robots that may move
    (:func:`neighbours_of_occupied_target`, change R3), a robot whose every step towards t lands
    on a robot other than on t goes after those with a free step (the rule of change R5, in the
    creating-multiplicity phase); then the paper's order.  If every candidate is blocked, the
    order is the paper's.  Change R18: blocked or :func:`mirror_blocked` (:func:`held_back`),
    and :func:`mirror_case1_candidates` when every candidate is held back (change R23: in an
    asymmetric configuration too)."""
    cands, rank = neighbours_of_occupied_target(ctx, t, interior)
    if ctx.opts["repairs"] >= 9:
        if ctx.opts["repairs"] >= 18:
            cands = mirror_case1_candidates(ctx, t, cands)
        return cands, lambda v: (held_back(ctx, v, t),) + tuple(rank(v))
    return cands, rank


def mirror_case1_candidates(ctx: Ctx, t: Node, cands: list[Node]) -> list[Node]:
    """Change R18 (I3, creating multiplicity, Case 1): in a configuration with a single line of
    symmetry, if every candidate is held back (:func:`held_back`: each of its steps lands on a
    robot or on the line), the robots off t that are not held back may move too, closest first
    (as R5 lets the other robots go in the finalisation).  Otherwise the candidates of R3/R9.
    Change R23 (I2, creating multiplicity, Case 1): the same in an asymmetric configuration
    (every candidate :func:`blocked`: the other robots with a free step may move, closest
    first)."""
    sym_ok = ctx.symmetry == "reflection" or (ctx.opts["repairs"] >= 23 and ctx.symmetry == "asymmetric")
    if not sym_ok or algorithm_class(ctx.R) == "I1" or not cands:
        return cands
    if not all(held_back(ctx, v, t) for v in cands):
        return cands
    return sorted(set(cands) | {v for v in ctx.nodes if v != t and not held_back(ctx, v, t)})


def blocked_robot_does_not_approach(ctx: Ctx, r: Node, t: Node, cls: str) -> bool:
    """Change R9, Case 2 (the unique interior robot approaches the target): a unique interior
    robot whose every step towards t lands on a robot other than on t does not move; a movable
    boundary robot enters instead (the paragraph's next stage).  Otherwise the paper's rule
    (:func:`models.gathering.unique_interior_approaches`)."""
    if ctx.opts["repairs"] >= 9 and blocked(ctx, r, t):
        return False
    return unique_interior_approaches(ctx, r, t, cls)


def contested_step(ctx: Ctx, v: Node, w: Node, t: Node) -> int:
    """Change R10 (the step rule, "moves towards the target"): 1 if the free node w lies on a
    shortest path from another robot u (not on t) to t, so that u, on this look or on an
    earlier one, may be moving through w; such a step comes after an uncontested one.  The
    target itself is never contested.  Change R13: between two contested steps, the one whose
    nearest rival is farther comes first (the key is a pair: contested, minus that distance)."""
    if ctx.opts["repairs"] < 10 or w == t or w in ctx.occupied:
        return (0, 0)
    dw = manhattan(w, t)
    rivals = [u for u in ctx.nodes if u != v and u != t and manhattan(u, w) + dw == manhattan(u, t)]
    if not rivals:
        return (0, 0)
    if ctx.opts["repairs"] < 13:
        return (1, 0)
    # change R13: between two contested steps, the one whose nearest rival is farther
    return (1, -min(manhattan(u, w) for u in rivals))


def line_robots_last(ctx: Ctx, m: Node, final: bool = False):
    """Change R11 (amends R1, I1 symmetric cases and their finalisation): in the state of
    :func:`square_orbit_left`, R1's ranking (the movable robots closest to m) takes the paper's
    first key back, robots *on* l after every pair off l (:func:`models.gathering.i1_line_rank`,
    ``i1_sym_rank=line``); then the distance to m, then the view.  Applies only where R1 does
    (``i1_sym_rank=target``); otherwise the ranking of the option in force.  Only the rules
    :data:`R11_RULES` call it.

    Change R22 (amends R13's order in the symmetric I1 finalisation): among the robots closest
    to m (after R13's square-orbit test and the robots on l last), a pair whose every free step
    towards m is next to another robot as far from m (:func:`level_contested`, R15's test: that
    robot may be moving onto it, on this Look or on an earlier one) goes after a pair with a step
    of its own; then the paper's distance to l and the view."""
    rank = i1_line_rank(ctx, m, final)
    if ctx.opts["repairs"] < 11 or ctx.opts["i1_sym_rank"] != "target":
        return rank
    if square_orbit_left(ctx, m):
        return lambda v: (ctx.on_axis(v), manhattan(v, m), ctx.view(v))
    if ctx.opts["repairs"] >= 22 and final:
        # change R22: among the robots closest to m, a pair whose every free step a level rival
        # may take goes after a pair with a step of its own, before the distance to l
        return lambda v: (manhattan(v, m), leaves_square_orbit(ctx, v, m), ctx.on_axis(v),
                          level_contested(ctx, v, m), ctx.dist_to_axis(v), ctx.view(v))
    if ctx.opts["repairs"] >= 13 and final:
        # change R13: among the robots closest to m, the paper's order (pairs off l by distance
        # to l, robots on l last), and no pair whose departure leaves a square orbit first
        return lambda v: (manhattan(v, m), leaves_square_orbit(ctx, v, m), ctx.on_axis(v),
                          ctx.dist_to_axis(v), ctx.view(v))
    return rank


def leaves_square_orbit(ctx: Ctx, v: Node, m: Node) -> bool:
    """Whether, once v and its mirror image have left, exactly four robots are left off m and
    the half-turn about m maps them onto themselves (the state of :func:`square_orbit_left`)."""
    left = {u for u in ctx.nodes if u != m} - {v, ctx.axis(v)}
    return len(left) == 4 and {(2 * m[0] - x, 2 * m[1] - y) for x, y in left} == left


def square_orbit_left(ctx: Ctx, m: Node) -> bool:
    """Whether moving first the robots on l that are closer to m than every robot off l (what
    R1's ranking does) leaves exactly four robots off m, mapped onto themselves by the half-turn
    about m: one orbit, the corners of a box around m (the square mechanism)."""
    off = [v for v in ctx.nodes if v != m and not ctx.on_axis(v)]
    if not off:
        return False
    near = min(manhattan(v, m) for v in off)
    ahead = {v for v in ctx.nodes if v != m and ctx.on_axis(v) and manhattan(v, m) < near}
    left = {v for v in ctx.nodes if v != m} - ahead
    half_turn = {(2 * m[0] - x, 2 * m[1] - y) for x, y in left}
    return bool(ahead) and len(left) == 4 and half_turn == left


def i3_candidates(ctx: Ctx, shape: str) -> list[Node]:
    """The nodes the I3 target selection chooses among (:func:`models.gathering.i3_target_selection`):
    the central nodes of a disconnected step-graph, else the min-max nodes on l."""
    if shape == "disconnected-step":
        return central_nodes(minmax_graph(ctx.R))
    return [c for c in ctx.vm if ctx.axis(c) == c]


def onto_candidate(ctx: Ctx, shape: str, how: str) -> Plan:
    """Change R4 (I3 when no target can be chosen, finding F1): a robot on l next to one of the
    candidate targets moves onto it, the one of minimum view if several can; the two
    candidates are mirror images, so the robot's frame picks one (both are min-max nodes), and
    the multiplicity there ends the symmetry.  If no robot on l is next to a candidate, the
    paper's rule (:func:`models.gathering.i3_no_target`: everybody stays)."""
    if ctx.opts["repairs"] >= 4:
        cands = set(i3_candidates(ctx, shape))
        phi = ctx.axis
        near = {v: sorted(w for w in neighbours(v) if w in cands)
                for v in ctx.nodes if phi(v) == v and v not in cands}
        near = {v: ws for v, ws in near.items() if ws}
        if near:
            v = min(near, key=ctx.view)
            return Plan("I3", "symmetry-breaking", "I3-line-onto-candidate", None, {v: [near[v]]},
                        extra={"target_by": how, "shape": shape, "axis": phi.axis})
    return i3_no_target(ctx, shape, how)


def pending_partners(ctx: Ctx, t: Node, near: list[Node]) -> list[Node]:
    """Change R12 (amends R8, the I2 and I3 finalisation): of the robots next to the
    multiplicity t, only those that may be the pending partner of a mirror pair stepping onto
    t (R3's pair, one of which has arrived) go first: the configuration is of class I2 or I3
    (R8's paragraph; in the I1 and I4 finalisations R8 no longer applies), and v is the only
    robot breaking a mirror symmetry through t (:func:`lone_mirror_breaker`).  Otherwise
    nobody is ahead of the paragraph's own order."""
    if algorithm_class(ctx.R) not in ("I2", "I3"):
        return []
    return [v for v in near if lone_mirror_breaker(ctx, v, t)]


def reflections_through(t: Node) -> tuple:
    """The reflections of the grid in the vertical, the horizontal and the two diagonal lines
    through t, as maps (x, y) -> image."""
    tx, ty = t
    return (lambda x, y: (2 * tx - x, y), lambda x, y: (x, 2 * ty - y),
            lambda x, y: (tx + y - ty, ty + x - tx), lambda x, y: (tx - y + ty, ty - x + tx))


def lone_mirror_breaker(ctx: Ctx, v: Node, t: Node) -> bool:
    """Whether a reflection in the vertical, horizontal or a diagonal line through t maps the
    robots' nodes other than v onto themselves and v onto a free node: v is then the one robot
    that breaks that symmetry, as the pending partner of a mirror pair is once the other robot
    of the pair has joined t."""
    rest = set(ctx.nodes) - {v}
    for f in reflections_through(t):
        image = f(*v)
        if image != v and image not in rest and all(f(*u) in rest for u in rest):
            return True
    return False


def mirror_restorers(ctx: Ctx, t: Node, pool: list[Node]) -> list[Node]:
    """Change R18 (the I2 and I3 finalisation, amends R12): when no robot next to t is R12's
    pending partner, the robots that may be the pending robot of a mirror pair one of whose
    robots has moved go first, among those no farther from t than the paragraph's closest
    (``pool``): a robot v with a free step w off the line of a reflection through t (vertical,
    horizontal or diagonal) that maps the robots' nodes, v on w, onto themselves (the pair is
    restored by v's step: the other robot of the pair stands on the image of w), or a robot
    that may be the lone pending robot of R13 (:func:`lone_pending_robot`: the other robot of the
    pair has joined t).  None outside the I2 and I3 classes.  Change R26: in an asymmetric
    configuration, also any robot that alone breaks a mirror symmetry or the half-turn through t
    (:func:`lone_breaker_pending`), though a robot as far shares its step (unless that robot is
    on the line of a reflection it breaks)."""
    if algorithm_class(ctx.R) not in ("I2", "I3"):
        return []
    refl = reflections_through(t)
    reach = min((manhattan(u, t) for u in pool if u != t), default=0)
    out = []
    for v in ctx.nodes:
        if v == t or manhattan(v, t) > reach:
            continue
        # change R26: in an asymmetric configuration, also a lone breaker of a mirror symmetry or
        # of the half-turn through t whose step a robot as far shares (R16's exception waived)
        if lone_pending_robot(ctx, v, t) or lone_breaker_pending(ctx, v, t):
            out.append(v)
            continue
        for w in steps_towards(v, t):
            if w == t or w in ctx.occupied:
                continue
            after = (set(ctx.nodes) - {v}) | {w}
            if any(f(*w) != w and all(f(*u) in after for u in after) for f in refl):
                out.append(v)
                break
    return out


def lone_breaker_pending(ctx: Ctx, v: Node, t: Node) -> bool:
    """Change R26 (the I2 and I3 finalisation, amends R18's use of R13/R16's lone pending robot):
    in an asymmetric configuration, whether v alone breaks a mirror symmetry through t
    (:func:`lone_mirror_breaker`) or the half-turn about t (:func:`lone_half_turn_breaker`) --
    the partner of a pair (an I2/I3 Case 1 pair, an I4 orbit pair) whose other robot has joined
    t, which may still be pending onto its step since the pair's Look -- and no robot as far
    from t with one of v's free steps on its shortest path (a rival) lies on the line of a
    reflection that v breaks.  Unlike R16's lone pending robot, v stays a candidate when a rival
    off those lines shares its step: that rival waits while v goes (:func:`mirror_restorers`
    puts v first).  A rival on such a line has two steps that are images of each other and may
    have been the paragraph's robot on the Looks just before v stepped into place (the
    configurations a version without the exception broke: `0,0 0,3 0,4 1,0 2,0 3,0 4,0 4,3
    4,4`, `0,0 0,1 0,2 1,0 2,0 2,4 3,4 4,2 4,3`).  Below 25, or in a symmetric configuration
    (where a lone breaker of one reflection may lie on the line of another), never."""
    if ctx.opts["repairs"] < 26 or ctx.symmetry != "asymmetric":
        return False
    rest = set(ctx.nodes) - {v}
    broken = [f for f in reflections_through(t)
              if f(*v) != v and f(*v) not in rest and all(f(*u) in rest for u in rest)]
    if not broken and not lone_half_turn_breaker(ctx, v, t):
        return False
    d = manhattan(v, t)
    steps = [w for w in steps_towards(v, t) if w != t and w not in ctx.occupied]
    rivals = [u for u in rest if u != t and manhattan(u, t) == d
              and any(manhattan(u, w) + manhattan(w, t) == d for w in steps)]
    # a rival on the line of a reflection v breaks: its two steps are images of each other, it
    # may have been sent on a Look before v stepped into place
    return not any(f(*u) == u for u in rivals for f in broken)


def lone_half_turn_breaker(ctx: Ctx, v: Node, t: Node) -> bool:
    """Whether the half-turn about t maps the robots' nodes other than v onto themselves and v
    onto a free node (as :func:`lone_mirror_breaker`, for the half-turn)."""
    rest = set(ctx.nodes) - {v}
    image = (2 * t[0] - v[0], 2 * t[1] - v[1])
    return image != v and image not in rest and all((2 * t[0] - x, 2 * t[1] - y) in rest for x, y in rest)


def free_steps(ctx: Ctx, v: Node, t: Node) -> list[Node]:
    """The steps of v towards t (Definition 3's neighbours on a shortest path) that land on t or
    on a free node: the steps the finalisation's changes (R5, R15, R25, R27) call free."""
    return [w for w in steps_towards(v, t) if w == t or w not in ctx.occupied]


def blocked(ctx: Ctx, v: Node, t: Node) -> bool:
    """Whether every step of v towards t lands on a robot other than on t."""
    return not free_steps(ctx, v, t)


def mirror_blocked(ctx: Ctx, v: Node, t: Node) -> bool:
    """Change R18 (I3, a single line of symmetry): whether v, off the line, has no step towards t
    but onto a robot or onto the line, t excepted.  Its mirror image is selected with it and
    steps onto the same node of the line, so either step makes a multiplicity off t."""
    if ctx.opts["repairs"] < 18 or ctx.symmetry != "reflection" or ctx.on_axis(v):
        return False
    if algorithm_class(ctx.R) == "I1":
        return False
    return all(w != t and (w in ctx.occupied or axis_penalty(ctx, w, t) == 1) for w in steps_towards(v, t))


def held_back(ctx: Ctx, v: Node, t: Node) -> bool:
    """The robots R5 and R9 order last: :func:`blocked`, and from change R18 on
    :func:`mirror_blocked`."""
    return blocked(ctx, v, t) or mirror_blocked(ctx, v, t)


def free_step_final(ctx: Ctx, t: Node, pool: list[Node], rank) -> list[Node]:
    """Change R5 (the finalisation paragraphs: the robots closest to the multiplicity move
    towards it): a robot whose every step towards t lands on a robot (not on t) goes after
    those with a free step; if every robot of the paragraph's first group (the interior robots
    of I2, I3) is in that case, the other robots may go.  Then the paragraph's own order
    (:func:`models.gathering.final_select`).  Changes R8, R12 and R13 refine the pool and the
    order (see there); change R14: the robots of :func:`box_corners` go first; change R18: the
    pool of :func:`mirror_restorers` when R12's is empty, and :func:`held_back` for R5's test;
    change R24: :func:`level_lone_breaker` instead of a selection that is all level-contested;
    change R26: :func:`mirror_restorers` takes any lone breaker of a mirror symmetry or of the
    half-turn through t in an asymmetric configuration (:func:`lone_breaker_pending`); change
    R27: :func:`pair_before_line_robot` instead of a selection of line robots between a pair."""
    if ctx.opts["repairs"] < 5:
        return final_select(ctx, t, pool, rank)
    if ctx.opts["repairs"] >= 8:
        # change R8: the robots next to the multiplicity step onto it before the paragraph's pool
        near = [v for v in ctx.nodes if manhattan(v, t) == 1]
        if ctx.opts["repairs"] >= 12:
            near = pending_partners(ctx, t, near)
        if ctx.opts["repairs"] >= 18 and not near:
            near = mirror_restorers(ctx, t, pool)
        if near:
            pool = near
    if all(held_back(ctx, v, t) for v in pool):
        pool = [v for v in ctx.nodes if v != t]
    if ctx.opts["repairs"] >= 13 and ctx.symmetry == "asymmetric" and algorithm_class(ctx.R) == "I1":
        # change R13: among the closest, a robot that may be the pending partner of a pair first
        base = rank
        rank = lambda v: (manhattan(v, t), not lone_pending_robot(ctx, v, t)) + tuple(base(v))  # noqa: E731
    if ctx.opts["repairs"] >= 14:
        # change R14: the robots at the corners of a box centred at t, while one of them can be
        # selected without the other three, go before the others
        box = corners_first(ctx, t, pool)
        if box:
            base14 = rank
            rank = lambda v: (v not in box,) + tuple(base14(v))  # noqa: E731
    if ctx.opts["repairs"] >= 15:
        # change R15: between robots the paragraph's order ties up to the view, one whose every
        # free step may be a level rival's next node goes after one with a step nobody contests
        base15 = rank
        rank = lambda v: (lambda k: k[:-1] + (level_contested(ctx, v, t), k[-1]))(tuple(base15(v)))  # noqa: E731
    key = lambda v: (held_back(ctx, v, t),) + tuple(rank(v))  # noqa: E731
    sel = final_select(ctx, t, pool, key)
    if ctx.opts["repairs"] >= 24:
        sel = level_lone_breaker(ctx, t, sel)
    if ctx.opts["repairs"] >= 27:
        sel = pair_before_line_robot(ctx, t, sel)
    return sel


def pair_before_line_robot(ctx: Ctx, t: Node, sel: list[Node]) -> list[Node]:
    """Change R27 (the I3 finalisation, a single line of symmetry l: the robots closest to the
    multiplicity t move towards it): if every robot the paragraph selects (``sel``) is on l and
    each free step w of each of them is next to exactly one other robot as far from t, a robot
    off l whose only free step towards t is w, then those robots and their mirror images (a
    mirror pair) go instead.  One robot of such a pair may be pending onto its step since an
    earlier Look (the rest of an I3 Case 1 pair or of an I4 orbit whose other robots have
    joined t; the snapshot is symmetric, so nothing shows which one): the line robot's step
    would meet it, while the fresh step of its mirror image lands on the image of w.  Otherwise
    the paragraph's choice.  The pair is as far from t as the line robot and steps along a
    shortest path to t, so only who moves changes."""
    if not sel or ctx.symmetry != "reflection" or algorithm_class(ctx.R) != "I3":
        return sel
    if not all(ctx.on_axis(v) for v in sel):
        return sel

    pair: set = set()
    for v in sel:
        d = manhattan(v, t)
        steps = free_steps(ctx, v, t)
        if not steps or t in steps:
            return sel
        for w in steps:
            level = [u for u in ctx.nodes if u not in (v, t) and manhattan(u, t) == d and manhattan(u, w) == 1]
            if len(level) != 1 or ctx.on_axis(level[0]) or free_steps(ctx, level[0], t) != [w]:
                return sel
            pair.add(level[0])
    return sorted(pair | {ctx.axis(u) for u in pair})


def level_lone_breaker(ctx: Ctx, t: Node, sel: list[Node]) -> list[Node]:
    """Change R24 (the finalisation paragraphs: the robots closest to the multiplicity t move
    towards it; amends R15's tie-break and, for this case, R14's corners first): if every robot
    the paragraph selects (``sel``) is level-contested (:func:`level_contested`: each of its free
    steps is next to another robot as far from t, which may have looked already and be pending
    onto it), so is every robot as far from t (held back ones excepted), the configuration is
    asymmetric, and exactly one of those robots alone breaks a mirror symmetry through t
    (:func:`lone_mirror_breaker`, R12's test: the pending partner of a mirror pair whose other
    robot has joined t), that robot goes instead.  (Where a robot as far has a step of its own,
    the lone breaker may be a robot that has just stepped into place, with the paragraph's robot
    pending onto its step: ``0,0 0,1 0,2 1,0 1,3 2,0 3,1 3,4 4,3``.)  Otherwise the paragraph's
    choice.  It is as far from t as the paragraph's robots and moves along a shortest path to t,
    so only who moves changes."""
    if not sel or ctx.symmetry != "asymmetric" or not all(level_contested(ctx, v, t) for v in sel):
        return sel
    d = min(manhattan(v, t) for v in sel)
    level = [v for v in ctx.nodes if v != t and manhattan(v, t) == d and not held_back(ctx, v, t)]
    if not all(level_contested(ctx, v, t) for v in level):
        return sel
    lone = [v for v in level if lone_mirror_breaker(ctx, v, t)]
    return lone if len(lone) == 1 else sel


def middle_robot_final(ctx: Ctx, t: Node, pool: list[Node], rank) -> list[Node]:
    """Change R25 (the asymmetric I1 finalisation: the robot closest to the multiplicity t moves,
    one at a time; amends R15's tie-break and R24 there).  After R5-R24 (:func:`free_step_final`):
    if every robot selected is level-contested (:func:`level_contested`), so is every robot as
    far from t (held back ones excepted), R24 found no lone breaker, and the level is what is
    left of mirror pairs through t (:func:`half_pairs_level`: one reflection through t maps every
    farther robot onto a robot and every robot of the level onto a free node), then the one
    robot of the level next to a free step of the most other robots of the level, at least two
    (:func:`middle_of_level`), goes instead.  Each of their steps is next to it: it is the robot
    that, pending since an earlier Look as the half of a pair, every other choice would walk
    into; and while it is pending, a Look that selects it moves nobody.  Otherwise the
    paragraph's choice.  Only the asymmetric finalisation outside I2 (rule ``final-I1-asym``).
    The robot is as far from t as the paragraph's and moves along a shortest path to t, so only
    who moves changes."""
    sel = free_step_final(ctx, t, pool, rank)
    if (ctx.opts["repairs"] < 25 or not sel or ctx.symmetry != "asymmetric"
            or algorithm_class(ctx.R) == "I2" or not all(level_contested(ctx, v, t) for v in sel)):
        return sel
    d = min(manhattan(v, t) for v in sel)
    level = [v for v in ctx.nodes if v != t and manhattan(v, t) == d and not held_back(ctx, v, t)]
    if not all(level_contested(ctx, v, t) for v in level):
        return sel
    if sum(1 for v in level if lone_mirror_breaker(ctx, v, t)) == 1:
        return sel  # R24's lone breaker
    if not half_pairs_level(ctx, t, d):
        return sel
    mid = middle_of_level(ctx, t, level)
    return [mid] if mid is not None else sel


def half_pairs_level(ctx: Ctx, t: Node, d: int) -> bool:
    """Change R25: whether a reflection through t (vertical, horizontal or diagonal) maps every
    robot farther than d from t onto a robot and every robot at distance d onto a free node:
    the level is what is left of mirror pairs whose other robots have joined t."""
    occ = set(ctx.nodes)
    for f in reflections_through(t):
        if all((f(*u) in occ) if manhattan(u, t) > d else (f(*u) not in occ and f(*u) != u)
               for u in ctx.nodes if u != t):
            return True
    return False


def middle_of_level(ctx: Ctx, t: Node, level: list[Node]) -> Node | None:
    """Change R25: the robot of ``level`` next to a free step (towards t) of the most other robots
    of ``level``, if that number is at least two and one robot alone has it; else None."""
    score = {v: sum(1 for u in level if u != v and any(manhattan(v, w) == 1 for w in free_steps(ctx, u, t)))
             for v in level}
    best = max(score.values(), default=0)
    top = [v for v in level if score[v] == best]
    return top[0] if best >= 2 and len(top) == 1 else None


def level_contested(ctx: Ctx, v: Node, t: Node) -> bool:
    """Change R15 (the finalisation's tie-break): whether every free step w of v towards t is
    next to another robot as far from t as v (not on t), which may then be moving onto w too,
    on this look or on an earlier one.  A robot with a step onto t, or with no free step at
    all (:func:`blocked`, ordered by R5), is not level-contested."""
    d = manhattan(v, t)
    free = free_steps(ctx, v, t)
    if not free or t in free:
        return False
    return all(any(u != v and u != t and manhattan(u, t) == d and manhattan(u, w) == 1 for u in ctx.nodes)
               for w in free)


def corners_first(ctx: Ctx, t: Node, pool: list[Node]) -> set:
    """Change R14: the robots that go first in the finalisation towards t: those of
    :func:`box_corners` that have a :func:`safe_step`; none if the configuration is
    asymmetric and a robot of ``pool`` off the box may be the pending partner of a pair (it
    alone breaks a mirror symmetry or the half-turn through t: :func:`lone_mirror_breaker`,
    :func:`lone_half_turn_breaker`), since that robot may be moving already."""
    box = {v for v in box_corners(ctx, t) if safe_step(ctx, v, t)}
    if box and ctx.symmetry == "asymmetric" and any(
            lone_mirror_breaker(ctx, u, t) or lone_half_turn_breaker(ctx, u, t) for u in pool if u not in box):
        return set()
    return box


def safe_step(ctx: Ctx, v: Node, t: Node) -> bool:
    """Whether v has a step towards t that is free (or t) and on no line of symmetry."""
    return any((w == t or w not in ctx.occupied) and axis_penalty(ctx, w, t) == 0 for w in steps_towards(v, t))


def box_corners(ctx: Ctx, t: Node) -> set:
    """The robots at the corners of a box centred at t, t + (+-a, +-b) with a, b >= 1, all four
    occupied, when some other robot is off t and the configuration does not map the four onto
    each other (so that one of them can be selected alone, or with fewer than all four)."""
    off = [u for u in ctx.nodes if u != t]
    out: set = set()
    if len(off) <= 4:
        return out
    for (x, y) in off:
        a, b = x - t[0], y - t[1]
        if a > 0 and b > 0:
            c = {(t[0] + sa * a, t[1] + sb * b) for sa in (1, -1) for sb in (1, -1)}
            if c <= ctx.occupied and not c <= {(x, y)} | {phi((x, y)) for phi in ctx.auts}:
                out |= c
    return out


def lone_pending_robot(ctx: Ctx, v: Node, t: Node) -> bool:
    """Change R13 (the asymmetric I1 finalisation): whether v may be the pending robot of a
    mirror pair whose other robot has joined t: v alone breaks a mirror symmetry through t
    (:func:`lone_mirror_breaker`), and none of its steps towards t lies on a shortest path of
    another robot as far from t as v (a robot that may be moving too)."""
    if not lone_mirror_breaker(ctx, v, t):
        return False
    d = manhattan(v, t)
    shared = [any(u != v and u != t and manhattan(u, t) == d and manhattan(u, w) + manhattan(w, t) == d
                  for u in ctx.nodes) for w in steps_towards(v, t) if w != t]
    if ctx.opts["repairs"] >= 16:
        # change R16: v stays a candidate while one of its steps is nobody else's
        return not shared or not all(shared)
    return not any(shared)


def step_off_within_budget(ctx: Ctx, w: Node, m: Node, literal: bool) -> bool:
    """Change R17 (I1, symmetric-cases preamble: a robot on l steps off l): the step lands on w
    only if the robot's whole walk, that step and then a shortest path from w to m, stays within
    k, i.e. w is at most k - 1 from m (Theorem 3's bound for that robot); and the paper's test
    (:func:`models.gathering.step_off_lands`) as well."""
    if ctx.opts["repairs"] >= 17 and manhattan(w, m) > ctx.k - 1:
        return False
    return step_off_lands(ctx, w, m, literal)


def unblocked_robot_enters(ctx: Ctx, t: Node, rank_v):
    """Change R19 (I2 and I3, Cases 2 and 3: a movable boundary robot enters IR): a boundary
    robot whose every step towards t lands on a robot other than on t (:func:`blocked`, R5's
    and R9's test) goes after those with a free step; among them the paper's order (minimum
    view, :func:`models.gathering.boundary_enter_rank`).  A blocked robot's step would make a
    multiplicity off the target (in Case 2, on the interior robot waiting one move from it)."""
    if ctx.opts["repairs"] < 19:
        return rank_v
    return lambda v: (blocked(ctx, v, t),) + tuple(rank_v(v))


def multiplicity_on_minmax_node(ctx: Ctx, cls: str, how: str) -> Plan:
    """Change R21 (the finalisation with several multiplicities, none of them the unique Weber
    node, where the paper's finalisation has no target): if exactly one multiplicity stands on
    a node that is both a min-max node and a (tied) Weber node of the current configuration, it
    is the target t, and the robots on the multiplicities next to t step onto it; every other
    robot, the singles included, waits.
    Every step lands on t, so no multiplicity is made off t.  If no other multiplicity is next
    to t, or none or several multiplicities are on such nodes, the paper's rule
    (:func:`models.gathering.no_final_target`: everybody stays)."""
    if ctx.opts["repairs"] < 21:
        return no_final_target(ctx, cls, how)
    mults = [v for v in ctx.nodes if ctx.R.lam(v) == 2]
    both = set(ctx.vm) & set(weber_nodes(ctx.R))
    on_vm = [v for v in mults if v in both]
    if len(on_vm) != 1:
        return no_final_target(ctx, cls, how)
    t = on_vm[0]
    sel = sorted(v for v in mults if manhattan(v, t) == 1)
    if not sel:
        return no_final_target(ctx, cls, how)
    return Plan(cls, "finalisation", "final-multi-minmax", t, {v: [[t]] for v in sel},
                extra={"target_by": "minmax-multiplicity"})


# ---------------------------------------------------------------------------------------------
# The changes, in order
# ---------------------------------------------------------------------------------------------
#: the finalisation rules whose plans go through ``final_select`` (every finalisation that
#: selects robots): what a change of that hook can alter (R12, R14, R15)
FINAL_SELECT_RULES = ["final-I1-asym", "final-I1-sym-line", "final-I1-rot", "final-I2", "final-I3", "final-I4-closest"]

def pending_corner_first(ctx: Ctx, t: Node, pool: list[Node], rank) -> list[Node]:
    """Change R28 (the I2 and I3 finalisations, amends R14's corners first and R18's pending
    partner): in an asymmetric configuration of class I2 or I3, if exactly one robot off the
    paragraph's selection may be the pending corner of a half-moved corner pair
    (:func:`half_moved_corner`: the finalisation sent a pair of corners of a box centred at t,
    one has left its corner, the other may still be on its way) and a robot of the selection
    would step (its first choice) onto that corner's way to t (a node other than t on a shortest
    path from its restoring step to t), the corner goes instead, whatever its distance to t,
    by its restoring step (:func:`restoring_step_first`); otherwise the choice of R5-R24
    (:func:`free_step_final`).  R14 moves corners before robots closer to t, so the pending one
    of the pair is farther than the paragraph's closest robots and R12/R13/R18's pending-partner
    rules (no farther than the closest) do not see it.  Not in I1: there the same test fires on
    corners that face a corner no robot ever stood on (specs/repairs.md, R28, version 3)."""
    sel = middle_robot_final(ctx, t, pool, rank)
    if ctx.opts["repairs"] < 28 or ctx.symmetry != "asymmetric" or algorithm_class(ctx.R) == "I1":
        return sel
    corners = [v for v in ctx.nodes if v not in sel and half_moved_corner(ctx, v, t)]
    if len(corners) != 1:
        return sel
    (v,) = corners
    # only if a robot of the paragraph's selection would step onto the corner's way to t: a node
    # (t excepted) on a shortest path from the corner's restoring step to t
    way = {x for w in restoring_corner_steps(ctx, v, t) for x in box_nodes(*bounding_box((w, t)))}
    way.discard(t)
    for s in sel:
        groups = ranked_steps(ctx, s, t, "none")
        if groups and any(x in way for x in groups[0]):
            return corners
    return sel


def half_moved_corner(ctx: Ctx, v: Node, t: Node) -> bool:
    """Whether v stands on a corner t + (a, b) (a, b != 0, |a| != |b|) of a box centred at t and a symmetry
    through t (a reflection in the vertical, horizontal or a diagonal line through t, or the
    half-turn about t) maps v onto another corner u of that box, u is free, the other two corners
    hold robots, one of v's free steps towards t, w (not fixed by the symmetry), makes the
    robots' nodes, v on w, symmetric, and the finalisation would send v and u from the state
    with the robot on the image of w back on u (:func:`sent_as_corner_pair`): v's partner of a
    corner pair has left u for the image of w, and v may still be pending onto w."""
    return bool(restoring_corner_steps(ctx, v, t))


def restoring_corner_steps(ctx: Ctx, v: Node, t: Node, half_turn_only: bool = False) -> set:
    """The steps w of :func:`half_moved_corner` (empty if v is not such a corner); with
    ``half_turn_only`` (change R29), those that restore the half-turn about t."""
    out: set = set()
    if v == t:
        return out
    a, b = v[0] - t[0], v[1] - t[1]
    if a == 0 or b == 0 or abs(a) == abs(b):
        # a corner of a square box lies on a diagonal through t: restoring its pair would give
        # the configuration both diagonals and the half-turn (R11/R14's square orbits)
        return out
    box = {(t[0] + sa * a, t[1] + sb * b) for sa in (1, -1) for sb in (1, -1)}
    tx, ty = t
    maps = reflections_through(t) + (lambda x, y: (2 * tx - x, 2 * ty - y),)
    if half_turn_only:
        maps = maps[-1:]
    rest = set(ctx.nodes) - {v}
    for f in maps:
        u = f(*v)
        if u == v or u not in box or u in ctx.occupied:
            continue
        if not (box - {u, v}) <= ctx.occupied:
            continue
        for w in steps_towards(v, t):
            if w == t or w in ctx.occupied or f(*w) == w:
                continue
            after = rest | {w}
            if all(f(*x) in after for x in after) and sent_as_corner_pair(ctx, v, u, f(*w), t):
                out.add(w)
    return out


def restoring_step_first(ctx: Ctx, v: Node, w: Node, t: Node):
    """Change R28, the step (amends R10/R13's step rule in the state of
    :func:`pending_corner_first`): in an asymmetric I2 or I3 finalisation state, a half-moved
    corner v takes the step that restores the symmetry (:func:`restoring_corner_steps`) before
    the other; otherwise R10/R13's key (:func:`contested_step`)."""
    key = contested_step(ctx, v, w, t)
    if (ctx.opts["repairs"] < 28 or ctx.symmetry != "asymmetric" or not ctx.R.has_multiplicity()
            or t not in ctx.occupied or ctx.R.lam(t) < 2 or algorithm_class(ctx.R) == "I1"):
        return key
    if w in restoring_corner_steps(ctx, v, t):
        return (-1, 0)
    return key


def half_turn_corner_way_last(ctx: Ctx, v: Node, w: Node, t: Node):
    """Change R29 (the asymmetric I1 finalisation, the step; amends R10/R13's step rule): in an
    asymmetric I1 state whose target t holds a multiplicity, if exactly one robot c may be the
    pending corner of a half-moved corner orbit of the half-turn about t
    (:func:`restoring_corner_steps` with ``half_turn_only``: R28's test, which R28 applies in I2
    and I3 only, for the half-turn), a step w of another robot v onto c's way to t (a node other
    than t on a shortest path from c's restoring step to t) comes after a step off it; otherwise
    R28's key (:func:`restoring_step_first`).  Who moves is unchanged: the robot the paragraph
    selects goes round the corner's way instead of into it, where it has a choice.  In I1 the
    snapshot does not tell a corner whose partner moved from one facing a corner nobody stood on
    (R28's version 3), so the corner is not sent ahead (R29's version 1); the mirror pairs of
    R28's test are left out (version 3: two 10-robot lines broke)."""
    key = restoring_step_first(ctx, v, w, t)
    if (ctx.opts["repairs"] < 29 or ctx.symmetry != "asymmetric" or not ctx.R.has_multiplicity()
            or t not in ctx.occupied or ctx.R.lam(t) < 2 or algorithm_class(ctx.R) != "I1"):
        return key
    corners = {c: restoring_corner_steps(ctx, c, t, half_turn_only=True) for c in ctx.nodes if c != t}
    corners = {c: ws for c, ws in corners.items() if ws}
    if len(corners) != 1 or v in corners:
        return key
    (ws,) = corners.values()
    way = {x for u in ws for x in box_nodes(*bounding_box((u, t)))} - {t}
    if w in way:
        return (2, 0)
    return key


def close_mirror_corner_steps(ctx: Ctx, v: Node, t: Node) -> set:
    """Change R31: the steps of :func:`restoring_corner_steps` that restore a reflection in the
    vertical or the horizontal line through t across which v's corner pair lies close to that line
    (v = t + (a, b); for the vertical line |a| < |b|, for the horizontal |b| < |a|: the pair's two
    corners are nearer each other than either is to its other corner across the other line)."""
    out: set = set()
    if v == t:
        return out
    a, b = v[0] - t[0], v[1] - t[1]
    if a == 0 or b == 0 or abs(a) == abs(b):
        return out
    tx, ty = t
    # the pair lies across the vertical line if |a| < |b|, across the horizontal one otherwise
    f = (lambda x, y: (2 * tx - x, y)) if abs(a) < abs(b) else (lambda x, y: (x, 2 * ty - y))
    u = f(*v)
    box = {(t[0] + sa * a, t[1] + sb * b) for sa in (1, -1) for sb in (1, -1)}
    if u in ctx.occupied or not (box - {u, v}) <= ctx.occupied:
        return out
    rest = set(ctx.nodes) - {v}
    for w in steps_towards(v, t):
        if w == t or w in ctx.occupied or f(*w) == w:
            continue
        after = rest | {w}
        if all(f(*x) in after for x in after) and sent_as_corner_pair(ctx, v, u, f(*w), t):
            out.add(w)
    return out


def close_mirror_corner_way_last(ctx: Ctx, v: Node, w: Node, t: Node):
    """Change R31 (the asymmetric I1 finalisation, the step; amends R10/R13's step rule, extends
    R29 to mirror pairs): in an asymmetric I1 state whose target t holds a multiplicity, if
    exactly one robot c may be the pending corner of a half-moved corner pair (R29's half-turn
    orbits, or a mirror pair across the vertical or horizontal line through t that lies close to
    that line, :func:`close_mirror_corner_steps`), and the configuration with c on its restoring
    step is still of class I1 (the symmetric I1 finalisation that sent the pair would go on
    there), a step w of another robot v onto c's way to t (a node other than t on a shortest path
    from c's restoring step to t) comes after a step off it; otherwise R29's key
    (:func:`half_turn_corner_way_last`).  Who moves is unchanged.  Without the class test the
    mirror pairs broke two 10-robot lines (R29's version 3): there the corner's arrival makes the
    configuration I3, and the I3 finalisation's order, not I1's, follows."""
    key = half_turn_corner_way_last(ctx, v, w, t)
    if (ctx.opts["repairs"] < 31 or ctx.symmetry != "asymmetric" or not ctx.R.has_multiplicity()
            or t not in ctx.occupied or ctx.R.lam(t) < 2 or algorithm_class(ctx.R) != "I1"):
        return key
    if key != restoring_step_first(ctx, v, w, t):
        return key  # R29 has ranked this step already
    corners = {c: restoring_corner_steps(ctx, c, t, half_turn_only=True) | close_mirror_corner_steps(ctx, c, t)
               for c in ctx.nodes if c != t}
    corners = {c: ws for c, ws in corners.items() if ws}
    if len(corners) != 1 or v in corners:
        return key
    ((c, ws),) = corners.items()
    # the symmetric state the corner's arrival restores must be an I1 one (where the symmetric
    # finalisation that sent the pair goes on); if the class changes there, the paragraph's order
    # is left alone (the two 10-robot lines R29's version 3 broke)
    if not all(algorithm_class(_moved(ctx, c, u)) == "I1" for u in ws):
        return key
    way = {x for u in ws for x in box_nodes(*bounding_box((u, t)))} - {t}
    if w in way:
        return (2, 0)
    return key


def _moved(ctx: Ctx, c: Node, u: Node) -> Configuration:
    """The configuration of ``ctx`` with the robot on c moved to the free node u."""
    cells = {y: ctx.R.lam(y) for y in ctx.nodes if y != c}
    cells[u] = 1
    return Configuration(cells)


def pending_mirror_partner_first(ctx: Ctx, t: Node, pool: list[Node], rank) -> list[Node]:
    """Change R30 (the asymmetric I1 finalisation, amends R13/R16's lone pending robot): in an
    asymmetric configuration of class I1, if exactly one robot no farther from t than the
    paragraph's selection is the half of a mirror pair the symmetric finalisation sent
    (:func:`sent_mirror_partner`: it alone breaks a reflection through t, and with its image put
    back the finalisation sends exactly it and its image) and it is not of the selection, it
    goes instead, though robots as far share its steps (R16's exception); otherwise R28's choice
    (:func:`pending_corner_first`).  Its partner has joined t; it may still be pending since the
    pair's Look.  (Two such robots, or one the paragraph moves already: the paragraph's choice.)"""
    sel = pending_corner_first(ctx, t, pool, rank)
    if ctx.opts["repairs"] < 30 or not sel or ctx.symmetry != "asymmetric" or algorithm_class(ctx.R) != "I1":
        return sel
    d = min(manhattan(v, t) for v in sel)
    # the paragraph's robots count too: if one of them may be such a half, it is left to go
    cands = [v for v in ctx.nodes if v != t and manhattan(v, t) <= d and sent_mirror_partner(ctx, v, t)]
    return cands if len(cands) == 1 and cands[0] not in sel else sel


def sent_mirror_partner(ctx: Ctx, v: Node, t: Node) -> bool:
    """Change R30: whether a reflection f through t (vertical, horizontal or diagonal) maps the
    robots' nodes other than v onto themselves and v onto a free node u (v alone breaks it,
    :func:`lone_mirror_breaker`), and in the state with a robot on u as well (t keeps its
    multiplicity: u's robot is one of those on t) the finalisation sends exactly v and u: the
    snapshot is one the model reaches by sending that pair and letting u's robot reach t first.
    (Not when it sends more: a robot that alone breaks one reflection of an orbit of four, the
    others still out, is not the rest of a pair.)"""
    rest = set(ctx.nodes) - {v}
    for f in reflections_through(t):
        u = f(*v)
        if u == v or u in ctx.occupied or not all(f(*x) in rest for x in rest):
            continue
        cells = {y: ctx.R.lam(y) for y in ctx.nodes}
        cells[u] = 1
        plan = plan_configuration(Configuration(cells), ctx.opts, ctx.overrides)
        movers = plan.movers or {}
        if plan.rule in FINAL_SELECT_RULES and set(movers) == {v, u}:
            return True
    return False


def sent_as_corner_pair(ctx: Ctx, v: Node, u: Node, x: Node, t: Node) -> bool:
    """Whether, with the robot on x back on the corner u (the state before the partner's move,
    symmetric by construction), the finalisation itself would send the pair v, u, u onto x: the
    snapshot is then one the model reaches by sending that pair and moving u first (a corner
    that merely faces a free corner, with no such pair behind it, does not count)."""
    cells = {y: ctx.R.lam(y) for y in ctx.nodes if y != x}
    cells[u] = 1
    plan = plan_configuration(Configuration(cells), ctx.opts, ctx.overrides)
    movers = plan.movers or {}
    return plan.rule in FINAL_SELECT_RULES and v in movers and any(x in path for path in movers.get(u, []))


def lone_guards_only(ctx: Ctx, m: Node, M) -> list[Node]:
    """Change R20 (I1, rotational symmetry, which robots may move): when no robot off m is
    movable because every guard set's robots are images of each other (a guard is a robot of
    maximum view in its set, and an orbit shares its view, so a whole orbit guards), only a
    robot that is alone in one of its guard sets stays (the ``guard=unique`` reading of the
    definition, used only here): the others may move, the paper's order (closest to m, then the
    view) choosing among them.  Otherwise the paper's movable robots
    (:func:`models.gathering.i1_rotational_movers`)."""
    cands = i1_rotational_movers(ctx, m, M)
    if ctx.opts["repairs"] < 20 or cands:
        return cands
    gs = i1_guard_sets(ctx, M)
    return [v for v in ctx.nodes if v != m and all(len(S) > 1 for S in gs if v in S)]


REPAIRS: list[dict] = [
    {"id": "R1", "option": ("i1_sym_rank", "target"),
     "paragraph": "I1, symmetric cases, Case 1 and Case 2, and the symmetric finalisation",
     "change": "the robots that move are the movable ones closest to the target m, not to the line l"},
    {"id": "R2", "hook": ("line_robot_may_step_off", target_robot_stays_on_line),
     "paragraph": "I1, symmetric cases, the preamble: a robot on l steps off l",
     "change": "a robot standing on the target m never steps off l"},
    {"id": "R3", "hook": ("interior_movers", neighbours_of_occupied_target),
     "paragraph": "I2 and I3, creating multiplicity, Case 1: the interior robot closest to the target moves",
     "change": "when the target holds a robot, the robots next to it step onto it first"},
    {"id": "R4", "hook": ("i3_no_target", onto_candidate),
     "paragraph": "I3, target selection: two mirror-image candidates, finding F1",
     "change": "a robot on l next to a candidate moves onto it and creates the multiplicity there"},
    {"id": "R5", "hook": ("final_select", free_step_final),
     "paragraph": "the finalisation paragraphs: the robots closest to the multiplicity move towards it",
     "change": "a robot whose every step towards the multiplicity lands on a robot goes last"},
    {"id": "R6", "option": ("i4_final", "closest"),
     "paragraph": "I4, finalisation: every robot not on the centre moves",
     "change": "only the robots closest to the centre move (their orbit), as in the I1 rotational rule"},
    {"id": "R7", "option": ("i1_line_interior", "along"),
     "paragraph": "I1, symmetric cases, the preamble and Case 1: an interior robot on a horizontal or vertical l",
     "change": "an interior robot on l moves along l towards m instead of stepping off l"},
    {"id": "R8", "hook": ("final_select", free_step_final),
     "paragraph": "I2 and I3, finalisation: the interior robots of IR first",
     "change": "a robot next to the multiplicity steps onto it first, interior or not (R3 in the finalisation)"},
    {"id": "R9", "hook": ("interior_movers", blocked_case1_last),
     "also": [("unique_interior_approaches", blocked_robot_does_not_approach)],
     "paragraph": "I2 and I3, creating multiplicity, Cases 1 and 2: the interior robot(s) closest to the target move",
     "change": "a robot whose every step towards the target lands on a robot goes last (Case 1) or does not "
               "approach (Case 2: a boundary robot enters), as R5 in the finalisation"},
    {"id": "R10", "hook": ("step_contest", contested_step),
     "paragraph": "moving towards the target (every phase): which of the two steps",
     "change": "a free step that is also another robot's step towards the target comes after an uncontested one"},
    {"id": "R11", "hook": ("i1_sym_rank", line_robots_last),
     "paragraph": "I1, symmetric cases, Case 1 and Case 2, and the symmetric finalisation (amends R1)",
     "change": "when moving the robots on l first would leave four robots forming a half-turn orbit about m, "
               "the pairs off l move before the robots on l, so that no square orbit is left",
     # the only rules whose plans the change can alter (R11_RULES; the incremental re-check of a
     # committed sweep re-runs only the configurations whose exploration fired one of them)
     "rules": ["I1-sym-HV", "I1-sym-diagonal", "final-I1-sym-line"]},
    {"id": "R12", "hook": ("final_select", free_step_final),
     "paragraph": "I2 and I3, finalisation: a robot next to the multiplicity steps onto it first (amends R8)",
     "change": "R8 applies only in the I2 and I3 finalisations, and only to a robot next to the multiplicity "
               "that alone breaks a mirror symmetry through it (the pending partner of a pair)",
     # the rules whose plans go through final_select (every finalisation that selects robots)
     "rules": FINAL_SELECT_RULES},
    {"id": "R13", "hook": ("step_contest", contested_step),
     "also": [("i1_sym_rank", line_robots_last), ("final_select", free_step_final)],
     "paragraph": "moving towards the target (amends R10), and the I1 finalisation (amends R1/R11)",
     "change": "between two contested steps, the one whose nearest rival is farther; in the symmetric I1 "
               "finalisation, ties at one distance from m in the paper's order, no pair that leaves a square "
               "orbit first; in the asymmetric one, among the closest, the robot that may be a pair's pending partner",
     # the step rule serves every rule that moves a robot: every exploration is re-run
     "rules": "all"},
    {"id": "R14", "hook": ("final_select", free_step_final),
     "paragraph": "the finalisation paragraphs: the robots closest to the multiplicity move first",
     "change": "while four robots stand on the corners of a box centred at the multiplicity, some other robot "
               "is off it and the configuration does not map the four corners onto each other, those corners "
               "move first (before the robots closer to the multiplicity), so that they are never the last four",
     "rules": FINAL_SELECT_RULES},
    {"id": "R15", "hook": ("final_select", free_step_final),
     "paragraph": "the finalisation paragraphs: ties between the robots closest to the multiplicity",
     "change": "between robots the paragraph's order ties up to the view, a robot whose every free step is next "
               "to another robot as far from the multiplicity goes after one with an uncontested step",
     "rules": FINAL_SELECT_RULES},
    {"id": "R16", "hook": ("final_select", free_step_final),
     "paragraph": "the asymmetric I1 finalisation: the lone pending robot first (amends R13)",
     "change": "a robot that alone breaks a mirror symmetry through the multiplicity is the pending robot unless "
               "every one of its steps is on a shortest path of another robot as far from the multiplicity",
     "rules": ["final-I1-asym"]},
    {"id": "R17", "hook": ("step_off_lands", step_off_within_budget),
     "paragraph": "I1, symmetric cases, the preamble: a robot on l steps off l",
     "change": "the step off l lands at most k - 1 from m, so that the robot's walk (that step, then a "
               "shortest path to m) stays within k",
     "rules": ["I1-sym-robot-on-line"]},
    {"id": "R18", "hook": ("final_select", free_step_final),
     "also": [("interior_movers", blocked_case1_last)],
     "paragraph": "I2 and I3, creating multiplicity (Case 1) and finalisation: which robots move towards the "
                  "target (amends R5, R9 and R12)",
     "change": "in a configuration with a line of symmetry a robot off the line whose every step lands on a robot "
               "or on the line (where its mirror image steps too) is blocked as in R5 and R9, and in Case 1 the other "
               "robots may go when every candidate is; in the finalisation, the robot that may be the pending partner "
               "of a mirror pair half-way to the target (its step restores the symmetry, or it is R13's lone pending "
               "robot) goes first if no farther than the paragraph's closest",
     "rules": ["final-I2", "final-I3", "I3-ds-case1", "I3-step-case1", "I3-fc-case1"]},
    {"id": "R19", "hook": ("boundary_enter_rank", unblocked_robot_enters),
     "paragraph": "I2 and I3, creating multiplicity, Cases 2 and 3: a movable boundary robot enters IR",
     "change": "a boundary robot whose every step towards the target lands on a robot goes after those with a "
               "free step (R5 and R9's rule for the entering robot)",
     "rules": [f"{c}-{s}-case{n}" for c in ("I2", "I3") for s in ("ds", "step", "fc") for n in (2, 3)]},
    {"id": "R20", "hook": ("i1_rotational_movers", lone_guards_only),
     "paragraph": "I1, rotational symmetry: the movable robots closest to m move towards it",
     "change": "when no robot is movable because every guard set is one orbit (all its robots of maximum view), "
               "a robot is held only if it is alone in a guard set; the others may move",
     "rules": ["I1-sym-rotation"]},
    {"id": "R21", "hook": ("no_final_target", multiplicity_on_minmax_node),
     "paragraph": "the finalisation with several multiplicities (Lemma 27: m the unique Weber node)",
     "change": "when no multiplicity is the unique Weber node but exactly one stands on a node that is a min-max "
               "node and a Weber node of the current configuration, it is the target and the robots on the "
               "multiplicities next to it step onto it, every other robot waiting",
     # only the states where the paper's finalisation finds no target (final-no-target) change
     "rules": ["final-no-target"]},
    {"id": "R22", "hook": ("i1_sym_rank", line_robots_last),
     "paragraph": "I1, the symmetric finalisation: the pairs closest to m, the pair closer to l first (amends R13)",
     "change": "among the robots closest to m, a pair whose every free step is next to another robot as far from m "
               "(which may be moving onto it) goes after a pair with a step of its own, before the distance to l",
     "rules": ["final-I1-sym-line"]},
    {"id": "R23", "hook": ("interior_movers", blocked_case1_last),
     "paragraph": "I2, creating multiplicity, Case 1: the interior robot closest to the target moves (amends R9 and R18)",
     "change": "in an asymmetric configuration too, when every candidate's every step lands on a robot, the other "
               "robots with a free step towards the target may move, closest first (R18's rule for I3)",
     "rules": ["I2-ds-case1", "I2-step-case1", "I2-fc-case1"]},
    {"id": "R24", "hook": ("final_select", free_step_final),
     "paragraph": "the finalisation paragraphs: the robots closest to the multiplicity move towards it (amends R15, "
                  "and R14's corners first in this case)",
     "change": "when every robot the paragraph selects, and every robot as far from the multiplicity, has each "
               "free step next to another robot as far (which may be pending onto it) and the configuration is "
               "asymmetric, the only robot as far that alone breaks a mirror symmetry through the multiplicity "
               "(R12's pending partner) goes instead",
     "rules": FINAL_SELECT_RULES},
    {"id": "R25", "hook": ("final_select", middle_robot_final),
     "paragraph": "the asymmetric I1 finalisation: the robot closest to m moves, one at a time (amends R15's "
                  "tie-break and R24)",
     "change": "when every robot the paragraph selects, and every robot as far from the multiplicity, has each free "
               "step next to another robot as far, R24 finds no lone breaker, and one reflection through the "
               "multiplicity maps the farther robots onto robots and each robot as far onto a free node (halves of "
               "pairs), the only robot as far that is next to a free step of the most others (at least two), the "
               "robot between them, goes instead",
     "rules": ["final-I1-asym"]},
    # R26 and R27 change free_step_final itself, which R25's middle_robot_final (the hook) calls
    {"id": "R26", "hook": ("final_select", middle_robot_final),
     "paragraph": "I2 and I3, finalisation: the robots closest to the multiplicity move towards it (amends R18's "
                  "pending partner, which took R13/R16's lone pending robot)",
     "change": "in an asymmetric configuration, a robot no farther than the paragraph's closest that alone breaks a "
               "mirror symmetry through the multiplicity or the half-turn about it (the partner of a pair whose other "
               "robot has joined it, possibly pending since the pair's Look) goes first, even when a robot as far has "
               "its step on a shortest path, unless that robot lies on the line of a reflection it breaks",
     # mirror_restorers returns nobody outside the I2 and I3 classes
     "rules": ["final-I2", "final-I3"]},
    {"id": "R27", "hook": ("final_select", middle_robot_final),
     "paragraph": "I3, finalisation: the robots closest to the multiplicity move towards it (the interior robots "
                  "of IR first)",
     "change": "when the paragraph selects only robots on the line of symmetry and each free step of each of them is "
               "next to exactly one other robot as far from the multiplicity, a robot off the line whose only free "
               "step it is, that mirror pair goes instead (one of its robots may be pending onto the step)",
     # a single line of symmetry with I2/I3 robots is class I3
     "rules": ["final-I3"]},
    {"id": "R28", "hook": ("final_select", pending_corner_first),
     "also": [("step_contest", restoring_step_first)],
     "paragraph": "I2 and I3, finalisation: the robots closest to the multiplicity move towards it (amends R14: the "
                  "corners of a box centred at it go first, and R18: the pending partner, no farther than the closest)",
     "change": "in an asymmetric I2/I3 configuration, the one robot that may be the pending corner of a corner pair "
               "the finalisation sent (its partner has left its corner of a box centred at the multiplicity, not a "
               "square one, the other two corners still hold robots, its free step restores the symmetry, and the "
               "state with the partner back is one where the pair is sent) goes, at whatever distance, by that step, "
               "instead of a selected robot whose step is on its way to the multiplicity",
     "rules": FINAL_SELECT_RULES},
    {"id": "R29", "hook": ("step_contest", half_turn_corner_way_last),
     "paragraph": "I1, the asymmetric finalisation: the robot closest to m moves towards it, by which step "
                  "(amends R10/R13's step rule; R28's pending corner, which R28 sends only in I2 and I3)",
     "change": "in an asymmetric I1 finalisation state with exactly one robot that may be the pending corner of a "
               "corner orbit of the half-turn about m that the finalisation sent (R28's test for the half-turn: "
               "its partner has left the opposite corner of a box centred at m, not a square one, the other two "
               "corners still hold robots, its free step restores the half-turn, and the state with the partner "
               "back is one where the pair is sent), another robot's step onto that corner's way to m comes after "
               "a step off it; who moves is unchanged",
     "rules": ["final-I1-asym"]},
    {"id": "R30", "hook": ("final_select", pending_mirror_partner_first),
     "paragraph": "I1, the asymmetric finalisation: the robot closest to m moves towards it (amends R13/R16's "
                  "lone pending robot)",
     "change": "in an asymmetric I1 configuration, the one robot no farther from m than the paragraph's closest "
               "that alone breaks a reflection through m and, with its image put back, would be sent with it by "
               "the finalisation (the half of a pair whose other robot has joined m, possibly pending since the "
               "pair's Look) goes first, though a robot as far shares its step",
     "rules": ["final-I1-asym"]},
    {"id": "R31", "hook": ("step_contest", close_mirror_corner_way_last),
     "paragraph": "I1, the asymmetric finalisation: the robot closest to m moves towards it, by which step "
                  "(amends R29: the pending corner of a half-turn corner orbit)",
     "change": "as R29, with the pending corner of a mirror corner pair counted too when the pair lies across the "
               "vertical or horizontal line through m and close to it (the box m + (a, b) with the pair's offset "
               "across the line smaller than along it), provided the configuration with the corner on its "
               "restoring step is still of class I1: another robot's step onto that corner's way to m comes "
               "after a step off it; who moves is unchanged",
     "rules": ["final-I1-asym"]},
]

DEFAULT_REPAIRS = 31
"""How many of :data:`REPAIRS` the model applies by default (``--option repairs=N`` for another
number): the changes after it are checked on the sets of ``specs/repairs.md`` but not on every
committed sweep yet."""


R11_RULES = next(r["rules"] for r in REPAIRS if r["id"] == "R11")


def _options_table() -> dict:
    table = dict(PAPER_OPTIONS)
    for r in REPAIRS:
        if "option" in r:
            name, value = r["option"]
            default, allowed, meaning = table[name]
            table[name] = (value, [value] + [a for a in allowed if a != value],
                           f"{meaning} [repaired default {value!r}, change {r['id']}; paper {default!r}]")
    n = len(REPAIRS)
    table["repairs"] = (DEFAULT_REPAIRS, [DEFAULT_REPAIRS] + [i for i in range(n, -1, -1) if i != DEFAULT_REPAIRS],
                        f"apply only the first N changes of specs/repairs.md ({', '.join(r['id'] for r in REPAIRS)}); "
                        f"0 is the paper's model with the paper's defaults; default {DEFAULT_REPAIRS}")
    return table


OPTIONS: dict[str, tuple] = _options_table()


class GatheringRepairedModel(GatheringModel):
    """The paper's model with the changes of :data:`REPAIRS` (see the module docstring)."""

    name = "gathering-repaired"
    rules = PAPER_RULES + ["I3-line-onto-candidate", "final-multi-minmax"]
    OPTIONS = OPTIONS
    # a later change may replace a hook an earlier one replaced; its function calls the earlier
    # one below its own number (R9 wraps R3's interior_movers)
    OVERRIDES = {name: fn for r in REPAIRS if "hook" in r for name, fn in [r["hook"], *r.get("also", [])]}

    def __init__(self, options: dict | None = None):
        options = dict(options or {})
        super().__init__(options)
        # a change that is an option's value applies only with repairs >= its number; below
        # it the paper's default is back unless the option was given explicitly
        n = self.options["repairs"]
        for i, r in enumerate(REPAIRS, start=1):
            if "option" in r and i > n and r["option"][0] not in options:
                name = r["option"][0]
                dict.__setitem__(self.options, name, PAPER_OPTIONS[name][0])
        self.options.consulted.clear()

