"""Tests of the Gathering() model (models/gathering.py) against Section 4 of the paper.

Each hand-built configuration is drawn in its test (top row first, ``o`` a robot, ``*`` an
empty min-max node, ``O`` an occupied one) and the expected moves are derived from the
paper's text in the comment.  Where the paper says "the one with minimum view", the test
computes the candidates from the plain definitions (boundaries, co-boundary sides,
:func:`verifier.paper.symmetry.view`) rather than from the model.
"""

from __future__ import annotations

import random

import pytest

from verifier.paper.configuration import Configuration, parse_config
from verifier.paper.definitions import Diamond, boundary, boundary_names_of, co_boundary_side, minmax_nodes, radius
from verifier.paper.grid import IDENTITY, SYMMETRIES, manhattan, unrotated
from verifier.paper.symmetry import canonical_form, equivalence_classes, is_asymmetric, view
from models.base import Snapshot, to_global
from models.gathering import OPTIONS, RULES, GatheringModel, canonical_cells, resolve_options

MODEL = GatheringModel()


def C(text: str) -> Configuration:
    return parse_config(text)


def UW(pairs) -> Configuration:
    """A configuration given in rotated coordinates (u, w) = (x + y, x - y)."""
    return Configuration([unrotated(u, w) for u, w in pairs])


def decisions(R: Configuration, model=MODEL, frame=IDENTITY) -> dict:
    return {v: model.compute(Snapshot.take(R, v, frame)) for v in R.nodes}


def moves(R: Configuration, model=MODEL, frame=IDENTITY) -> dict:
    """robot position -> global destination, for the robots that move."""
    out = {}
    for v, d in decisions(R, model, frame).items():
        dst = to_global(v, frame, d.move)
        if dst != v:
            out[v] = dst
    return out


def one_decision(R: Configuration, model=MODEL):
    return model.compute(Snapshot.take(R, R.nodes[0], IDENTITY))


def closer(v, dst, t) -> bool:
    return manhattan(v, dst) == 1 and manhattan(dst, t) == manhattan(v, t) - 1


# =============================================================================================
# Options and rule names
# =============================================================================================
def test_options_defaults_and_errors():
    opts = resolve_options(None)
    assert opts == {k: v[0] for k, v in OPTIONS.items()}
    assert resolve_options({"stop_distance": "0"})["stop_distance"] == 0
    with pytest.raises(ValueError, match="unknown option"):
        resolve_options({"nope": 1})
    with pytest.raises(ValueError, match="takes one of"):
        resolve_options({"step": "diagonal"})
    for name, (default, allowed, desc) in OPTIONS.items():
        assert default in allowed and desc


# =============================================================================================
# I1, asymmetric, Case 1 (C1)
# =============================================================================================
def test_i1_c1_subcase1_closest_interior_robot_moves():
    """Subcase 1 (>= 2 interior robots): m = (0,0) holds a robot; the interior robots not on
    m are (1,1) at distance 2, (2,-1), (-1,2) at 3, (3,1), (-2,-2) at 4.  Only the closest,
    (1,1), moves, one step towards m.  Every boundary robot waits."""
    R = C("0,0 4,0 0,4 -4,0 0,-4 1,1 2,-1 -1,2 3,1 -2,-2")
    assert minmax_nodes(R) == [(0, 0)] and is_asymmetric(R)
    mv = moves(R)
    assert list(mv) == [(1, 1)] and closer((1, 1), mv[(1, 1)], (0, 0))
    d = one_decision(R)
    assert d.rule == "I1-C1-sub1" and d.cls == "I1" and d.phase == "creating-multiplicity"


C1_BOUNDARY_ONLY = "3,0 2,1 0,3 -1,2 -2,1 -3,0 -1,-2 0,-3 2,-1"
#  ....o....      9 robots, all on the perimeter of the MED (centre (0,0), k = 3);
#  ...o.....      every boundary holds robots: condition C1, no interior robot.
#  ..o...o..
#  .o..*..o.
#  ......o..
#  ...o.....
#  ....o....


def c1_movable_boundary_robots(R, m, k):
    """Movable robots of C1 (the definition, item 2), straight from the text: a boundary robot
    that is not the robot of maximum view on any boundary it lies on."""
    M = Diamond(m, k)
    out = []
    for v in R.nodes:
        names = boundary_names_of(M, v)
        if not names:
            continue
        ok = True
        for nm in names:
            on_b = [w for w in R.nodes if w in boundary(M, nm)]
            if view(R, v) == max(view(R, w) for w in on_b):
                ok = False
        if ok:
            out.append(v)
    return out


def test_i1_c1_subcase3_movable_boundary_robot_of_minimum_view_enters():
    """Subcase 3 (no interior robot): the movable boundary robot of minimum view steps inside
    (distance k-1); nobody else moves."""
    R = C(C1_BOUNDARY_ONLY)
    m, k = (0, 0), radius(R)
    cands = c1_movable_boundary_robots(R, m, k)
    expected = min(cands, key=lambda v: view(R, v))
    mv = moves(R)
    assert list(mv) == [expected]
    assert manhattan(mv[expected], m) == k - 1
    assert one_decision(R).rule == "I1-C1-sub3"


def test_i1_c1_subcase2_unique_interior_robot_approaches_then_stops_at_distance_one():
    """Subcase 2: the unique interior robot moves towards m ...  (1,1) is at distance 2."""
    R = C(C1_BOUNDARY_ONLY + " 1,1")
    mv = moves(R)
    assert list(mv) == [(1, 1)] and closer((1, 1), mv[(1, 1)], (0, 0))
    # ... and "when it is at distance one from m it stops": with the interior robot on (1,0)
    # a movable boundary robot (minimum view) enters instead, and (1,0) waits.
    R1 = C(C1_BOUNDARY_ONLY + " 1,0")
    mv1 = moves(R1)
    expected = min(c1_movable_boundary_robots(R1, (0, 0), 3), key=lambda v: view(R1, v))
    assert list(mv1) == [expected] and (1, 0) not in mv1
    assert one_decision(R1).rule == "I1-C1-sub2"
    # With option stop_distance=0 the interior robot goes on to m instead.
    model0 = GatheringModel({"stop_distance": 0})
    assert moves(R1, model0) == {(1, 0): (0, 0)}


def run_sequential(R, model=MODEL, limit=60, stop_on_multiplicity=True):
    """Apply all moves of each decision until a multiplicity exists (or nothing moves).
    Returns the list of (configuration, moves) visited."""
    trace = []
    for _ in range(limit):
        mv = moves(R, model)
        trace.append((R, mv))
        if not mv:
            break
        for s, d in mv.items():
            R = R.move(s, d)
        if stop_on_multiplicity and R.has_multiplicity():
            trace.append((R, None))
            break
    return trace


# =============================================================================================
# I1, asymmetric, Case 2 (C2) and Case 3 (C3)
# =============================================================================================
C2_SUB2 = "1,3 3,1 0,4 -2,2 -3,1 -4,0 -1,-3 -2,-2 2,-1"
#  .....o....     MED centre (0,0), k = 4.  Boundaries UR, UL, DL hold robots, DR is empty;
#  ......o...     (2,-1) is on the co-boundary side of DR (distance 3, next to DR): C2.
#  ...o......     (2,-1) is the only interior robot: Subcase 2.
#  ..o.....o.
#  .o...*....
#  .......o..
#  ...o......
#  ....o.....


def test_i1_c2_subcase2_guard_on_co_boundary_never_moves_and_multiplicity_at_m():
    """Case 2 Subcase 2: the interior robot lies on the co-boundary and is not movable; a
    movable boundary robot moves towards m until distance one, then another boundary robot
    enters and the multiplicity is created at m.  Along the whole sequence the co-boundary
    side of the empty boundary DR keeps a robot (first the guard (2,-1); once the robot that
    entered through (3,0) stands on that side too, the max-view one of the two guards it),
    V_M stays {m} and exactly one robot moves at a time."""
    R = C(C2_SUB2)
    assert minmax_nodes(R) == [(0, 0)]
    d = one_decision(R)
    assert d.rule == "I1-C2-sub2" and d.extra["condition"] == "C2"
    trace = run_sequential(R)
    final, _ = trace[-1]
    assert final.has_multiplicity() and final.multiplicity_nodes() == [(0, 0)]
    stages = []
    for cfg, mv in trace[:-1]:
        assert len(mv) == 1
        assert minmax_nodes(cfg) == [(0, 0)]
        side = co_boundary_side(Diamond((0, 0), 4), "DR")
        assert any(v in side for v in cfg.nodes)
        after = cfg.move(*next(iter(mv.items())))
        assert any(v in side for v in after.nodes)
        stages.append(one_decision(cfg).extra["stage"])
    # enter, approach (until distance one), enter, then the two ready robots go to m
    assert stages[0] == "enter" and "approach" in stages and stages[-1] == "two-ready"


def test_i1_c2_subcase1_and_c3_subcase1_closest_movable_interior_robot():
    """Case 2/3 Subcase 1: the movable interior robot closest to m (minimum view) moves."""
    for text, rule in (("0,4 1,0 1,4 2,3 2,4 3,0 4,0 4,1 4,4", "I1-C2-sub1"),
                       ("0,0 0,4 1,5 1,6 2,1 2,4 3,2 4,3 5,3 6,1", "I1-C3-sub1")):
        R = C(text)
        (m,) = minmax_nodes(R)
        d = one_decision(R)
        assert d.rule == rule
        mv = moves(R)
        assert len(mv) == 1
        ((v, dst),) = mv.items()
        assert manhattan(v, m) < radius(R) and closer(v, dst, m)


def test_i1_c3_union_reading_of_sides_can_empty_a_side():
    """Case 3 (C3): MED centre (0,0), k = 4; UR and DL hold robots, UL and DR are empty;
    (-2,1), (-1,2) lie on the co-boundary side of UL and (1,-2) alone on that of DR.
        ..o..o.      Default (one guard per side): (1,-2) guards its side and waits; the
        .o....o      chosen robot is (-1,2) (its side keeps (-2,1)).
        ...O...      Option c3_sides=union (literal "the maximum view among all such robots
        o......      on the sides"): a single guard for both sides, (1,-2) is movable and
        .o..o..      moves; its side empties and m stops being the unique min-max node.
        ..o....
    """
    R = C("-3,-1 -2,-2 -2,1 -1,-3 -1,2 0,0 1,-2 2,2 3,1")
    assert minmax_nodes(R) == [(0, 0)] and one_decision(R).rule == "I1-C3-sub1"
    mv = moves(R)
    assert list(mv) == [(-1, 2)]
    assert minmax_nodes(R.move((-1, 2), mv[(-1, 2)])) == [(0, 0)]
    union = GatheringModel({"c3_sides": "union"})
    mu = moves(R, union)
    assert list(mu) == [(1, -2)]
    assert len(minmax_nodes(R.move((1, -2), mu[(1, -2)]))) > 1


# =============================================================================================
# I1, symmetric
# =============================================================================================
def test_i1_single_horizontal_line_pair_closest_to_line_moves_aligned():
    """Case 1 (horizontal l: y = 2 through m = (2,2)).  The robot (3,2) on l cannot step off
    l (its vertical neighbours are occupied), so the movable robots closest to l move: the
    pairs (1,1)/(1,3) and (3,1)/(3,3) are at distance 1; the minimum view picks one pair.
    They move "aligned": along the direction parallel to l first, to the vertical line
    through m, so they never meet before m.
        ..o.o.
        .oo.o.
        ...*o.
        .oo.o.
        ..o.o.
    """
    R = C("0,1 0,3 1,0 1,1 1,3 1,4 3,0 3,1 3,2 3,3 3,4")
    assert minmax_nodes(R) == [(2, 2)]
    mv = moves(R)
    assert mv in ({(3, 1): (2, 1), (3, 3): (2, 3)}, {(1, 1): (2, 1), (1, 3): (2, 3)})
    assert one_decision(R).rule == "I1-sym-HV"


def test_i1_single_line_robot_on_line_steps_off_and_frame_breaks_the_tie():
    """A robot on l with an empty neighbour off l steps off l.  Here l is the diagonal
    y = x through m = (2,2); the robot chosen is (1,1), whose two free neighbours (1,2) and
    (2,1) are mirror images: nothing in the configuration separates them, so the robot's own
    frame decides -- both occur among the 8 frames (an honest adversary choice)."""
    R = C("0,1 0,2 0,3 0,4 1,0 1,1 2,0 2,2 2,4 3,0 3,3 3,4 4,0 4,2 4,3")
    dests = set()
    for f in SYMMETRIES:
        d = MODEL.compute(Snapshot.take(R, (1, 1), f))
        assert d.rule == "I1-sym-robot-on-line" and d.phase == "symmetry-breaking"
        assert d.extra["tied"]
        dests.add(to_global((1, 1), f, d.move))
        # nobody else moves
        assert set(moves(R, frame=f)) == {(1, 1)}
    assert dests == {(1, 2), (2, 1)}


def test_i1_diagonal_line_boundary_pair_enters():
    """Case 2 (diagonal l: y = x).  The robots on l, (2,2) and (-2,-2), are on the MED
    boundary and their off-l neighbours leave the MED, so they do not step off (reading
    i1_sym_online=inside).  No interior robot: a movable boundary robot and its image enter."""
    R = UW([(-4, 0), (-4, 2), (-4, -2), (4, 2), (4, -2), (-2, 4), (-2, -4), (2, 4), (2, -4), (0, 4), (0, -4)])
    assert minmax_nodes(R) == [(0, 0)]
    mv = moves(R)
    assert len(mv) == 2
    (a, da), (b, db) = sorted(mv.items())
    assert (b, db) == ((a[1], a[0]), (da[1], da[0]))  # mirror images in y = x
    assert all(manhattan(v, (0, 0)) == 4 and manhattan(w, (0, 0)) == 3 for v, w in mv.items())
    assert one_decision(R).rule == "I1-sym-diagonal"
    # literal reading: a robot on l steps off l even out of the MED
    lit = GatheringModel({"i1_sym_online": "literal"})
    assert one_decision(R, lit).rule == "I1-sym-robot-on-line"


def test_i1_rotational_closest_orbit_moves_to_centre():
    """Rotational symmetry (180 degrees about m = (2,2)): the movable robots closest to m,
    (2,1) and (2,3) at distance 1, move onto m together."""
    R = C("0,1 0,2 1,0 1,1 1,3 1,4 2,0 2,1 2,3 2,4 3,0 3,1 3,3 3,4 4,2 4,3")
    assert moves(R) == {(2, 1): (2, 2), (2, 3): (2, 2)}
    assert one_decision(R).rule == "I1-sym-rotation"


# =============================================================================================
# I2
# =============================================================================================
DS_BOUNDARY = [(-4, 0), (-4, 2), (4, -2), (4, 2), (-2, -2), (0, -2), (2, 4), (-2, 4), (0, 4)]
# In rotated coordinates u in [-4, 4], w in [-2, 4], k = 4: V_M = {(0,0), (1,-1)}, a
# disconnected step-graph of two nodes; IR is that box and every robot is on its sides.


def test_i2_disconnected_step_case3_case2_sequence_finding_blocked_entry():
    """Target: two central nodes (0,0) and (1,-1); the Weber min-max node (1,-1) wins.
    Case 3 (no interior robot): a movable boundary robot of minimum view, (-1,-3), enters;
    Case 2: it approaches the target and stops one move away, at (1,-2); a second boundary
    robot enters: the one of minimum view is (1,-3), right below it, whose only step towards
    (1,-1) is (1,-2).  Finding: the paper's rule creates the multiplicity at (1,-2), which is
    not a min-max node.  With option stop_distance=0 (the first robot goes on to the target)
    the multiplicity appears at the target.  The target itself never changes.
        ....o...
        ........
        ..o...o.
        .o.*....
        ....*.o.
        .o...o..
        ..o.o...
    """
    R = UW(DS_BOUNDARY)
    assert minmax_nodes(R) == [(0, 0), (1, -1)] and is_asymmetric(R)
    d = one_decision(R)
    assert d.cls == "I2" and d.rule == "I2-ds-case3" and d.extra["target_by"] == "weber"
    target = (1, -1)
    assert to_global(R.nodes[0], IDENTITY, d.target) == target
    trace = run_sequential(R)
    final, _ = trace[-1]
    rules = []
    for cfg, mv in trace[:-1]:
        dd = one_decision(cfg)
        rules.append(dd.rule)
        assert to_global(cfg.nodes[0], IDENTITY, dd.target) == target
        assert len(mv) == 1
    assert rules[0] == "I2-ds-case3" and "I2-ds-case2" in rules
    assert trace[-2][1] == {(1, -3): (1, -2)}
    assert final.multiplicity_nodes() == [(1, -2)] and (1, -2) not in minmax_nodes(R)
    final0 = run_sequential(R, GatheringModel({"stop_distance": 0}))[-1][0]
    assert final0.multiplicity_nodes() == [target]


def test_i2_ds_case2_interior_robot_at_distance_one_waits():
    """Case 2 with the interior robot (1,0) already at distance one from the target (1,-1):
    it waits and a boundary robot enters."""
    R = UW(DS_BOUNDARY + [(1, 1)])
    mv = moves(R)
    assert len(mv) == 1 and (1, 0) not in mv
    assert one_decision(R).rule == "I2-ds-case2"


FC_BOUNDARY = [(-2, 0), (-2, 2), (4, -2), (4, 2), (-1, -3), (3, -3), (1, 3), (-1, 3), (3, 3)]
# u in [-2, 4], w in [-3, 3], k = 4: V_M is the unit square (0,0), (1,0), (0,1), (1,1).


def test_i2_four_cycle_case3_then_case2_boundary_robots_enter():
    """Four-cycle, Case 3 then Case 2: a movable robot of a boundary of IR holding several
    robots enters; in Case 2 the unique interior robot does *not* move (unlike the
    disconnected step-graph), a second boundary robot enters instead."""
    R = UW(FC_BOUNDARY)
    assert len(minmax_nodes(R)) == 4 and is_asymmetric(R)
    d = one_decision(R)
    assert d.rule == "I2-fc-case3"
    mv = moves(R)
    assert len(mv) == 1
    ((v, w),) = mv.items()
    R2 = R.move(v, w)
    d2 = one_decision(R2)
    assert d2.rule == "I2-fc-case2"
    mv2 = moves(R2)
    assert len(mv2) == 1 and w not in mv2


def test_i2_step_graph_case1_closest_interior():
    R = C("0,1 0,2 0,3 0,7 1,3 1,5 6,1 6,6 7,2 7,6 8,6")
    d = one_decision(R)
    assert d.rule == "I2-step-case1" and d.extra["shape"] == "step"
    mv = moves(R)
    assert len(mv) == 1


# =============================================================================================
# I3
# =============================================================================================
def test_i3_four_cycle_case3_robot_and_image_enter():
    """I3, four-cycle symmetric in y = x: the two min-max nodes on l are (0,0) and (1,1);
    the target is the Weber one.  No robot inside IR: a movable boundary robot and its
    symmetric image move towards the target together."""
    R = UW([(-2, 0), (-2, 2), (-2, -2), (4, 2), (4, -2), (-1, 3), (-1, -3), (3, 3), (3, -3), (1, 3), (1, -3)])
    d = one_decision(R)
    assert d.cls == "I3" and d.rule == "I3-fc-case3"
    t = to_global(R.nodes[0], IDENTITY, d.target)
    assert t in ((0, 0), (1, 1))
    mv = moves(R)
    assert len(mv) == 2
    (a, da), (b, db) = sorted(mv.items())
    assert b == (a[1], a[0]) and db == (da[1], da[0])
    assert all(closer(v, w, t) for v, w in mv.items())


def test_i3_equivalent_central_nodes_cannot_be_chosen():
    """Finding: I3 with a disconnected step-graph of two min-max nodes (2,3) and (3,2) that
    are mirror images in the axis y = x.  The configuration is not in U (the axis passes
    through nodes, so it is not partitive), yet Weber value, distance to the closest robot
    and view are equal for both: no snapshot rule picks one.  The model stays."""
    R = C("0,0 0,1 0,2 1,0 2,0 2,3 2,4 3,2 3,5 3,6 4,2 4,6 5,3 6,3 6,4")
    assert minmax_nodes(R) == [(2, 3), (3, 2)]
    d = one_decision(R)
    assert d.cls == "I3" and d.rule == "I3-no-target" and d.note == "equivalent"
    assert moves(R) == {}


# =============================================================================================
# I4 and U
# =============================================================================================
def test_i4_closest_orbit_to_centre():
    """I4: rotational symmetry (180 degrees about (3,3)), V_M = (2,2), (3,3), (4,4) (odd
    disconnected step-graph).  Target = centre (3,3); the closest robots (3,2), (3,4) move."""
    R = C("0,5 0,6 1,2 1,4 1,6 2,3 3,0 3,2 3,4 3,6 4,3 5,0 5,2 5,4 6,0 6,1")
    d = one_decision(R)
    assert d.cls == "I4" and d.rule == "I4-create"
    assert moves(R) == {(3, 2): (3, 3), (3, 4): (3, 3)}


def test_u_configuration_everyone_stays():
    """A four-cycle with vertical and horizontal lines of symmetry is in U (Corollary 2)."""
    R = UW([(-2, 0), (-2, 2), (-2, -2), (4, -2), (4, 2), (4, 0), (-1, -3), (-1, 3), (3, -3), (3, 3), (1, -3), (1, 3)])
    assert moves(R) == {}
    assert one_decision(R).rule == "U-stay"


# =============================================================================================
# Finalisation
# =============================================================================================
def test_finalisation_asymmetric_closest_robot_only():
    """A multiplicity at (0,0): only the robot closest to it moves (one at a time)."""
    R = Configuration({(0, 0): 2, (3, 0): 1, (0, 5): 1, (-2, -3): 1, (4, 4): 1, (1, 2): 1})
    assert is_asymmetric(R)
    assert moves(R) == {(1, 2): (1, 1)} or moves(R) == {(1, 2): (0, 2)}
    d = one_decision(R)
    assert d.phase == "finalisation"


def test_finalisation_symmetric_pairs_never_meet_off_target():
    """Symmetric finalisation: the equivalent robots move together and never step onto the
    axis except at the target (paper: "first aligned along the grid-line through m").  Run
    FSYNC on a configuration symmetric in y = x with a multiplicity at (0,0) until gathered:
    the only multiplicity ever is at (0,0)."""
    R = Configuration({(0, 0): 2, (1, 3): 1, (3, 1): 1, (2, 4): 1, (4, 2): 1, (-2, 1): 1, (1, -2): 1,
                       (3, 3): 1})
    for _ in range(60):
        if len(R) == 1:
            break
        mv = moves(R)
        assert mv
        for s, d in mv.items():
            R = R.move(s, d)
        assert R.multiplicity_nodes() == [(0, 0)]
    assert R.nodes == [(0, 0)]
    d = one_decision(R)
    assert d.rule == "gathered" and d.move == (0, 0)


# =============================================================================================
# Properties over random configurations
# =============================================================================================
def random_config(rng, nmin, nmax, span, mult_prob=0.0):
    span = max(span, 2)
    n = rng.randint(nmin, min(nmax, (span + 1) ** 2))
    nodes = set()
    while len(nodes) < n:
        nodes.add((rng.randint(0, span), rng.randint(0, span)))
    m = {v: 1 for v in nodes}
    if rng.random() < mult_prob:
        m[rng.choice(sorted(nodes))] = 2
    dx, dy = rng.randint(-5, 5), rng.randint(-5, 5)
    return Configuration({(x + dx, y + dy): c for (x, y), c in m.items()})


def test_frame_independence_on_random_asymmetric_configurations():
    """For a robot of an asymmetric configuration the global destination is the same in all
    8 local frames (the model uses only frame-independent quantities)."""
    rng = random.Random(11)
    checked = 0
    while checked < 120:
        R = random_config(rng, 3, 12, rng.randint(3, 7), mult_prob=0.3)
        if not is_asymmetric(R):
            continue
        checked += 1
        for v in R.nodes:
            dests = {to_global(v, f, MODEL.compute(Snapshot.take(R, v, f)).move) for f in SYMMETRIES}
            assert len(dests) == 1, (R, v, dests)


def test_frame_option_is_not_frame_independent():
    """step=frame (the robot's own frame picks the step) is not frame-independent: on some
    asymmetric configuration a robot with two steps towards the target goes different ways."""
    rng = random.Random(3)
    model = GatheringModel({"step": "frame"})
    for _ in range(300):
        R = random_config(rng, 9, 12, 6)
        if not is_asymmetric(R):
            continue
        for v in R.nodes:
            dests = {to_global(v, f, model.compute(Snapshot.take(R, v, f)).move) for f in SYMMETRIES}
            if len(dests) > 1:
                return
    pytest.fail("no frame-dependent step found")


def test_only_selected_robots_move_and_rules_are_declared():
    """Every decision names the robots it selects; exactly those move.  Asymmetric
    configurations: at most one robot moves (the paper's "one robot at a time").  Symmetric
    ones: the movers are one class of equivalent robots (except the I4 finalisation, where
    everybody moves).  Every rule fired is in GatheringModel.rules; every target is a node
    of the configuration's MER."""
    rng = random.Random(23)
    for _ in range(150):
        R = random_config(rng, 4, 13, rng.randint(3, 7), mult_prob=0.3)
        decs = decisions(R)
        mv = moves(R)
        sel_sets = {frozenset(to_global(v, IDENTITY, s) for s in d.extra["selected"]) for v, d in decs.items()}
        assert len(sel_sets) == 1
        (sel,) = sel_sets
        assert set(mv) <= sel
        assert set(mv) == {v for v in sel if decs[v].extra["alternatives"]}
        rules = {d.rule for d in decs.values()}
        assert len(rules) == 1 and rules <= set(RULES)
        if is_asymmetric(R):
            assert len(mv) <= 1
        elif mv and rules != {"final-I4"}:
            classes = [set(c) for c in equivalence_classes(R)]
            assert any(set(mv) <= c for c in classes)
        for v, d in decs.items():
            assert d.move == (0, 0) or manhattan(d.move, (0, 0)) == 1
            if mv.get(v) is not None and d.target is not None and d.phase != "symmetry-breaking":
                t = to_global(v, IDENTITY, d.target)
                assert manhattan(mv[v], t) == manhattan(v, t) - 1


def test_i1_single_moves_keep_m():
    """Lemma 25's mechanism, for the model's reading of "movable": in an asymmetric I1
    configuration without multiplicity, the robot the model moves never changes V_M = {m}
    (every boundary and guarded co-boundary side keeps a robot)."""
    rng = random.Random(8)
    checked = 0
    for _ in range(3000):
        R = random_config(rng, 9, 13, rng.randint(4, 7))
        vm = minmax_nodes(R)
        if len(vm) != 1 or not is_asymmetric(R):
            continue
        d = one_decision(R)
        if d.phase != "creating-multiplicity":
            continue
        checked += 1
        for s, t in moves(R).items():
            assert minmax_nodes(R.move(s, t)) == vm, (R, s, t)
        if checked >= 150:
            break
    assert checked >= 100


# =============================================================================================
# Findings: executions of the rules as written that do not gather at a min-max node
# =============================================================================================
def test_finding_i1_livelock_between_symmetric_and_asymmetric_rules():
    """Vertical axis x = 2, m = (2,2), n = 9:
        oo.oo
        ..o..       (2,3) on l steps off l; (2,1) reaches m; the closest robot (3,3)
        ..*..       steps back to (2,3) (minimum view), which restores the symmetry, and
        ..o..       the robot on l steps off again.  Exactly one robot moves in each
        o.o.o       configuration, so every fair scheduler repeats the cycle.
    """
    R = C("0,0 0,4 1,4 2,0 2,1 2,3 3,4 4,0 4,4")
    seen = []
    for _ in range(10):
        mv = moves(R)
        assert len(mv) == 1 and not R.has_multiplicity()
        if R in seen:
            break
        seen.append(R)
        R = R.move(*next(iter(mv.items())))
    assert R in seen
    rules = {one_decision(c).rule for c in seen}
    assert {"I1-sym-robot-on-line", "I1-C1-sub1"} <= rules


def test_finding_i1_symmetric_pair_creates_two_multiplicities():
    """Vertical axis x = 2, m = (2,2):
        oo.oo       With i1_sym_rank=line the pair (1,0), (3,0) is chosen; each has one
        .....       step onto the axis, (2,0), and one onto an occupied node, (1,1) /
        ..*..       (3,1).  Two symmetric multiplicities appear off m and no target can
        .o.o.       be chosen any more (final-no-target).  Ranking by the distance to m
        oo.oo       (Lemma 26-27 wording) avoids it here.
    """
    R = C("0,0 0,4 1,0 1,1 1,4 3,0 3,1 3,4 4,0 4,4")
    mv = moves(R)
    assert mv == {(1, 0): (1, 1), (3, 0): (3, 1)}
    for s, d in mv.items():
        R = R.move(s, d)
    assert R.multiplicity_nodes() == [(1, 1), (3, 1)]
    assert one_decision(R).rule == "final-no-target" and moves(R) == {}


def test_canonical_cells_matches_the_foundation_canonical_form():
    """The fast canonicalisation used by compute() gives the foundations' canonical form
    (lambda labels), and its (g, t) maps the snapshot onto it."""
    rng = random.Random(2)
    for _ in range(200):
        R = random_config(rng, 1, 10, 5, mult_prob=0.5)
        v = rng.choice(R.nodes)
        f = rng.choice(SYMMETRIES)
        snap = Snapshot.take(R, v, f)
        g, t, key = canonical_cells(snap.cells)
        assert key == canonical_form(snap.configuration(), weak=True)
        assert tuple((x, y, c) for (x, y), c in snap.configuration().map(g, t).items()) == key


def test_plans_are_invariant_under_grid_symmetries_without_canonicalisation():
    """compute() evaluates the plan on a canonical copy, so the frame test alone would not
    catch a plan that used coordinates.  Here the plan is computed directly on R and on an
    image g(R) + t: the movers, their first-choice steps (as sets of equivalent steps) and the
    target correspond under the map."""
    rng = random.Random(17)
    checked = 0
    while checked < 80:
        R = random_config(rng, 3, 12, rng.randint(3, 7), mult_prob=0.3)
        if not is_asymmetric(R):
            continue
        checked += 1
        g = rng.choice(SYMMETRIES)
        t = (rng.randint(-9, 9), rng.randint(-9, 9))
        phi = lambda v: (g(v)[0] + t[0], g(v)[1] + t[1])  # noqa: E731
        p, q = MODEL.plan(R), MODEL.plan(R.map(g, t))
        assert (p.rule, p.cls, p.phase) == (q.rule, q.cls, q.phase)
        assert (p.target is None and q.target is None) or phi(p.target) == q.target
        assert {phi(v) for v in p.movers} == set(q.movers)
        for v, groups in p.movers.items():
            assert {phi(w) for w in groups[0]} == set(q.movers[phi(v)][0])
