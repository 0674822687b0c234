"""The readings of Section 4 added for issue 16 and the record of consulted options (issue 11).

For every new option of the ``gathering`` model there is a configuration where its values give
different decisions; the expected decisions are derived by hand in each docstring (distances,
centralities, IR) and the intermediate numbers are re-checked with the plain definitions of
``verifier.paper.definitions``.  Drawings: top row first, ``o`` a robot, ``2`` a multiplicity.
"""

from __future__ import annotations

import random

import pytest
from click.testing import CliRunner

from models.base import Snapshot, to_global
from models.gathering import OPTIONS, GatheringModel, resolve_options
from verifier.modelcheck.engine import Checker
from verifier.paper.classes import algorithm_class
from verifier.cli import main
from verifier.paper.configuration import Configuration, parse_config
from verifier.paper.definitions import (
    centrality,
    central_nodes,
    gm_class,
    intersection_rectangle,
    minmax_graph,
    minmax_nodes,
    path_order,
    radius,
    weber_nodes,
)
from verifier.paper.grid import IDENTITY, SYMMETRIES, manhattan
from verifier.paper.symmetry import automorphisms, is_asymmetric, is_partitive, view

NEW_OPTIONS = {
    "multi_target": ["weber", "stay", "class-target"],
    "i1_sym_rank": ["line", "target", "line-literal"],
    "i1_line_interior": ["step-off", "along-unique", "along"],
    "i3_sym_break": ["none", "no-target"],
    "weber_set": ["candidates", "vm"],
    "stop_distance_i3": ["same", 1, 0],
}

SQUARE = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2"
F1_9 = "0,1 0,2 1,0 2,0 3,5 4,4 4,5 5,3 5,4"
F1_15 = "0,0 0,1 0,2 1,0 2,0 2,3 2,4 3,2 3,5 3,6 4,2 4,6 5,3 6,3 6,4"
F3 = "0,0 0,4 1,4 2,0 2,1 2,3 3,4 4,0 4,4"


def C(text: str) -> Configuration:
    return parse_config(text)


def moves(R: Configuration, model: GatheringModel, frame=IDENTITY) -> dict:
    """robot position -> global destination, for the robots that move."""
    out = {}
    for v in R.nodes:
        d = model.compute(Snapshot.take(R, v, frame))
        dst = to_global(v, frame, d.move)
        if dst != v:
            out[v] = dst
    return out


def decision(R: Configuration, model: GatheringModel, v=None):
    v = R.nodes[0] if v is None else v
    return model.compute(Snapshot.take(R, v, IDENTITY))


def global_target(R: Configuration, d, v=None):
    v = R.nodes[0] if v is None else v
    return None if d.target is None else to_global(v, IDENTITY, d.target)


def destinations_over_frames(R: Configuration, model: GatheringModel, v) -> set:
    return {to_global(v, f, model.compute(Snapshot.take(R, v, f)).move) for f in SYMMETRIES}


# =============================================================================================
# The options themselves
# =============================================================================================
def test_new_options_are_declared_with_their_values_and_defaults_unchanged():
    for name, values in NEW_OPTIONS.items():
        default, allowed, desc = OPTIONS[name]
        assert allowed == values and default == values[0] and desc
    opts = resolve_options({"stop_distance_i3": "0", "multi_target": "class-target"})
    assert opts["stop_distance_i3"] == 0 and opts["multi_target"] == "class-target"
    assert resolve_options({"stop_distance_i3": "same"})["stop_distance_i3"] == "same"
    for bad in ({"stop_distance_i3": 2}, {"stop_distance_i3": "far"}, {"stop_distance": True},
                {"i1_line_interior": "sideways"}, {"weber_set": "all"}, {"i3_sym_break": "first"}):
        with pytest.raises(ValueError, match="takes one of"):
            resolve_options(bad)


# =============================================================================================
# Item 1: several multiplicities, the current class's target
# =============================================================================================
S2 = Configuration({(0, 0): 1, (0, 2): 1, (1, 1): 2, (2, 1): 2})
#   o..      (0,2) single, (1,1) and (2,1) multiplicities, (0,0) single.
#   .22      This is the state where the SSYNC run of the 3x3 square stops.
#   o..


def test_lemma27_unique_weber_node_fails_with_weak_multiplicity_counting():
    """Lemma 27 / I4 finalisation: "m is the unique Weber node".  Counting a multiplicity once
    (Section 3, mu = 1) the centrality is a sum over the four occupied nodes x in {0,0,1,2},
    y in {0,2,1,1}: minimal for x in [0,1] and y = 1, so the Weber nodes are (0,1) and (1,1)
    (c = 5 each; (2,1) has 3+3+1+0 = 7).  With the true counts (5 robots on (1,1), 2 on (2,1), as in the
    SSYNC trace) the median is (1,1) alone."""
    assert [centrality(S2, v) for v in ((0, 1), (1, 1), (2, 1))] == [5, 5, 7]
    assert weber_nodes(S2) == [(0, 1), (1, 1)]
    true_counts = Configuration({(0, 0): 1, (0, 2): 1, (1, 1): 5, (2, 1): 2})
    assert weber_nodes(true_counts, weak=False) == [(1, 1)]


def test_multi_target_class_target_goes_to_the_current_class_target():
    """Default (multi_target=weber): two multiplicities and two Weber nodes (previous test):
    no target, nobody moves (final-no-target).

    class-target: the current configuration's class picks a target.  V_M: the only node within
    1 of both (0,0) and (0,2) is (0,1), which is 2 from (2,1), so the radius is 2; the nodes
    within 2 of all four occupied nodes are (0,1) and (1,1) (e.g. (1,0) is 3 from (0,2), (1,2)
    is 3 from (0,0), (2,1) is 3 from (0,0)).  So V_M = {(0,1), (1,1)}, a two-node step-graph; the only symmetry is the reflection in y = 1 (it swaps (0,0)
    and (0,2) and fixes the two multiplicities): class I3.  Both min-max nodes are on l; their
    weak centralities tie (5 = 5); distance to the closest robot: 0 for (1,1), 1 for (0,1), so
    the target is (1,1), which holds a multiplicity: the finalisation goes there (final-I3).
    IR is u in [0,3], w in [-2,1] (u = x+y, w = x-y): no robot other than the one on (1,1) is
    strictly inside, so the closest robots move: (2,1) at distance 1 (before (0,0), (0,2) at
    2), one step to (1,1)."""
    assert minmax_nodes(S2) == [(0, 1), (1, 1)] and algorithm_class(S2) == "I3"
    assert gm_class(S2) == "step"
    ir = intersection_rectangle(S2)
    assert (ir.u_lo, ir.u_hi, ir.w_lo, ir.w_hi) == (0, 3, -2, 1)
    default = GatheringModel()
    assert decision(S2, default).rule == "final-no-target" and moves(S2, default) == {}
    assert moves(S2, GatheringModel({"multi_target": "stay"})) == {}
    ct = GatheringModel({"multi_target": "class-target"})
    d = decision(S2, ct)
    assert d.rule == "final-I3" and d.extra["target_by"] == "class-target"
    assert global_target(S2, d) == (1, 1)
    assert moves(S2, ct) == {(2, 1): (1, 1)}


def test_multi_target_class_target_keeps_the_weber_rule_first():
    """Three multiplicities on a vertical line (1,0), (1,1), (1,2): the weak Weber node is
    the median (1,1) alone, so weber and class-target agree (go to (1,1)); stay stays."""
    R = Configuration({(1, 0): 2, (1, 1): 2, (1, 2): 2})
    assert weber_nodes(R) == [(1, 1)]
    for mode in ("weber", "class-target"):
        d = decision(R, GatheringModel({"multi_target": mode}))
        assert global_target(R, d) == (1, 1) and d.extra["target_by"] == "weber"
    assert decision(R, GatheringModel({"multi_target": "stay"})).rule == "final-no-target"


# =============================================================================================
# Item 2: "closest to l" taken literally
# =============================================================================================
def test_i1_sym_rank_line_literal_in_the_symmetric_finalisation():
    """The state of the ASYNC run of the 3x3 square after the robot from (1,0) has looked
    but before it has moved, drawn with the four corners, (1,0) and the multiplicity (1,1):
        o.o        Only symmetry: the vertical axis x = 1 ((1,0) is on it, (1,2) is empty,
        .2.        so y = 1 and the diagonals are not axes).  V_M = {(1,1)} (every corner
        ooo        is at 2 from it; any other node is 3 from a corner): I1, finalisation
                   towards the unique multiplicity (1,1), rule final-I1-sym-line.
    Default (i1_sym_rank=line): robots on l after every pair; the pairs (0,0)/(2,0) and
    (0,2)/(2,2) tie on distance to l (2) and to m (2), the view picks one pair: two mirror
    robots move.  line-literal: (1,0) is at distance 0 from l, it moves alone onto (1,1)."""
    R = Configuration({(0, 0): 1, (0, 2): 1, (2, 0): 1, (2, 2): 1, (1, 0): 1, (1, 1): 2})
    auts = automorphisms(R)
    assert [(a.kind, a.axis) for a in auts] == [("reflection", "vertical")]
    assert minmax_nodes(R) == [(1, 1)]
    mv = moves(R, GatheringModel())
    assert decision(R, GatheringModel()).rule == "final-I1-sym-line"
    assert len(mv) == 2 and (1, 0) not in mv
    (a, da), (b, db) = sorted(mv.items())
    assert (b, db) == ((2 - a[0], a[1]), (2 - da[0], da[1]))  # mirror images in x = 1
    assert moves(R, GatheringModel({"i1_sym_rank": "line-literal"})) == {(1, 0): (1, 1)}


def test_i1_sym_rank_line_literal_in_creating_multiplicity():
    """Horizontal axis y = 2 through m = (2,2), k = 3 (the six robots (1,0), (0,1), (3,0),
    (0,3), (1,4), (3,4) are at distance 3):
        .o.o.     (3,2) is on l and cannot step off it ((3,1), (3,3) are occupied).
        o..o.     Interior robots (distance < 3): (1,1), (1,3), (3,1), (3,3) at 2, (3,2) at 1,
        ...oo     all movable (no guard set holds an interior robot under C1).  Default
        o..o.     (line): the robot on l comes after the pairs, and of the two pairs at
        .o.o.     distance 1 from l the one of minimum view moves.  line-literal: (3,2) has
                  distance 0 to l: it moves alone, onto m.  target: (3,2) is also the
                  closest to m."""
    R = C("0,1 0,3 1,0 1,1 1,3 1,4 3,0 3,1 3,2 3,3 3,4")
    assert minmax_nodes(R) == [(2, 2)] and radius(R) == 3
    pairs = {(1, 1): (1, 3), (3, 1): (3, 3)}
    best = min(pairs, key=lambda v: view(R, v))
    mv = moves(R, GatheringModel())
    assert set(mv) == {best, pairs[best]}
    assert all(manhattan(w, (2, 2)) == 1 for w in mv.values())
    for mode in ("line-literal", "target"):
        assert moves(R, GatheringModel({"i1_sym_rank": mode})) == {(3, 2): (2, 2)}


# =============================================================================================
# Item 3: a robot on l moving along l
# =============================================================================================
ONE_ON_LINE = "-3,0 3,0 0,-3 0,3 -2,1 2,1 -2,-1 2,-1 0,2"
#  ...o...     m = (0,0), k = 3: the eight robots other than (0,2) are at distance 3, one
#  ...o...     on every boundary of the MED (condition C1); (0,2) is the only interior robot
#  .o...o.     and lies on the vertical axis x = 0 (the only symmetry: (0,2) has no image
#  o..*..o     under y -> -y, and (-2,1) none under the diagonals).
#  .o...o.
#  .......
#  ...o...


def test_i1_line_interior_unique_interior_robot_on_l():
    """step-off (default, the preamble): (0,2) is movable, its neighbours (-1,2), (1,2) are
    free, off l and at distance 3 = k from m (inside the MED), so it steps off l; the two
    steps are mirror images (the robot's frame picks).  (0,3) and (0,-3) are on l too, but
    their off-l neighbours are 4 from m (outside the MED).
    along-unique / along (Case 1: "this robot must lie on l ... moves along the line towards
    m"): it is the unique interior robot, at distance 2 > stop_distance = 1: it approaches
    m along l, to (0,1)."""
    R = C(ONE_ON_LINE)
    assert minmax_nodes(R) == [(0, 0)] and radius(R) == 3
    assert [(a.kind, a.axis) for a in automorphisms(R)] == [("reflection", "vertical")]
    assert [v for v in R.nodes if manhattan(v, (0, 0)) < 3] == [(0, 2)]
    m0 = GatheringModel()
    assert decision(R, m0).rule == "I1-sym-robot-on-line"
    assert set(moves(R, m0)) == {(0, 2)}
    assert destinations_over_frames(R, m0, (0, 2)) == {(-1, 2), (1, 2)}
    for mode in ("along-unique", "along"):
        m = GatheringModel({"i1_line_interior": mode})
        d = decision(R, m)
        assert d.rule == "I1-sym-HV" and d.extra["stage"] == "approach"
        assert moves(R, m) == {(0, 2): (0, 1)}


def test_i1_line_interior_along_versus_along_unique_with_two_robots_on_l():
    """The same configuration with a second interior robot on l, (0,-1).  step-off and
    along-unique (the Case 1 sentence is about a *unique* interior robot): the robot of minimum
    view among (0,2), (0,-1) (both have free off-l neighbours inside the MED) steps off l.
    along: neither steps off; both are ready (interior, movable), the rank puts robots on l
    after pairs but there is no pair, so the one of minimum view moves one step along l
    towards m."""
    R = C(ONE_ON_LINE + " 0,-1")
    assert [(a.kind, a.axis) for a in automorphisms(R)] == [("reflection", "vertical")]
    first = min([(0, 2), (0, -1)], key=lambda v: view(R, v))
    along_step = (0, 1) if first == (0, 2) else (0, 0)
    for mode in ("step-off", "along-unique"):
        m = GatheringModel({"i1_line_interior": mode})
        assert decision(R, m).rule == "I1-sym-robot-on-line"
        assert destinations_over_frames(R, m, first) == {(first[0] - 1, first[1]), (first[0] + 1, first[1])}
    m = GatheringModel({"i1_line_interior": "along"})
    assert decision(R, m).rule == "I1-sym-HV"
    assert moves(R, m) == {first: along_step}


def test_i1_line_interior_along_removes_the_f3_livelock_under_fsync_and_ssync():
    """Finding F3 (specs/algorithm.md): the default cycles (fair cycle) under every scheduler,
    and so does along-unique (three interior robots stand on l, the Case 1 sentence does not
    apply).  With along, the robots on l (2,0), (2,1), (2,3) never step off; FSYNC and SSYNC
    gather.  ASYNC still fails (a stale look pairs two robots off m; see specs/algorithm.md).
    (The SSYNC runs of the two cycling readings are left out: the checker's fair-cycle search
    takes minutes on them.)"""
    R = C(F3)
    for opts in ({}, {"i1_line_interior": "along-unique"}):
        res = Checker(GatheringModel(opts), "fsync").run(R)
        assert ("gathering", "fair-cycle") in {(v.property, v.kind) for v in res.violations}
    for sched in ("fsync", "ssync"):
        assert Checker(GatheringModel({"i1_line_interior": "along"}), sched).run(R).verdict == "verified"


# =============================================================================================
# Item 4: an I3 symmetry-breaking step
# =============================================================================================
def test_i3_sym_break_no_target_moves_the_robot_on_l_of_finding_f1():
    """F1, 9 robots: V_M = {(2,3), (3,2)}, mirror images in the axis y = x; no snapshot rule
    picks one, the text has no other move: I3-no-target, nobody moves.
    With i3_sym_break=no-target: the only robot on l is (4,4).  IR (u = x+y, w = x-y) is u in
    [1,9], w in [-3,3]; (4,4) has u = 8, w = 0: strictly inside, in no guard set, movable.
    Its free neighbours (3,4), (4,3) (u = 7, inside IR) are mirror images (equal views), so
    the robot's frame picks; (4,5), (5,4) are occupied.  After the step the configuration is
    asymmetric with the same V_M (class I2)."""
    R = C(F1_9)
    assert minmax_nodes(R) == [(2, 3), (3, 2)]
    ir = intersection_rectangle(R)
    assert (ir.u_lo, ir.u_hi, ir.w_lo, ir.w_hi) == (1, 9, -3, 3)
    d0 = decision(R, GatheringModel())
    assert d0.rule == "I3-no-target" and moves(R, GatheringModel()) == {}
    m = GatheringModel({"i3_sym_break": "no-target"})
    d = decision(R, m)
    assert d.rule == "I3-sym-robot-on-line" and d.phase == "symmetry-breaking"
    assert set(moves(R, m)) == {(4, 4)}
    dests = destinations_over_frames(R, m, (4, 4))
    assert dests == {(3, 4), (4, 3)}
    for w in dests:
        after = R.move((4, 4), w)
        assert is_asymmetric(after) and minmax_nodes(after) == [(2, 3), (3, 2)]


def test_i3_sym_break_cannot_help_the_15_robot_f1_example():
    """F1, 15 robots: the only robot on the axis y = x is (0,0), and both of its neighbours,
    (0,1) and (1,0), are occupied: no robot can step off l, so the step does not exist and the
    model stays under both values."""
    R = C(F1_15)
    assert [v for v in R.nodes if v[0] == v[1]] == [(0, 0)]
    for mode in ("none", "no-target"):
        m = GatheringModel({"i3_sym_break": mode})
        assert decision(R, m).rule == "I3-no-target" and moves(R, m) == {}


def test_i3_sym_break_gathers_f1_under_fsync_and_ssync():
    R = C(F1_9)
    for sched in ("fsync", "ssync"):
        assert Checker(GatheringModel(), sched).run(R).verdict == "violation"
        assert Checker(GatheringModel({"i3_sym_break": "no-target"}), sched).run(R).verdict == "verified"


# =============================================================================================
# Item 5: the Weber tie-break over the candidates or over V_M (Definition 15)
# =============================================================================================
WEBER_END = "0,1 0,2 0,3 1,0 2,4 2,6 3,1 4,1 5,0"


def test_weber_set_vm_when_the_weber_min_max_node_is_an_end_of_the_path():
    """Asymmetric, V_M is the step-graph path (2,1), (2,2), (3,2), (3,3) (k = 5), central
    nodes (2,2) and (3,2).  Weak centralities (sums of distances to the nine robots):
      (2,1): 2+3+4+2+3+5+1+2+4 = 26     (2,2): 3+2+3+3+2+4+2+3+5 = 27
      (3,2): 4+3+4+4+3+5+1+2+4 = 30     (3,3): 5+4+3+5+2+4+2+3+5 = 33
    candidates (default): between the central nodes (2,2) has the smaller value: target (2,2).
    vm (Definition 15): the Weber min-max node of V_M is the end (2,1), neither central node
    is one, so the text's "otherwise" branch compares the distance to the closest robot:
    (2,2) is 2 away from its closest robots, (3,2) is 1 away from (3,1): target (3,2).
    In both the closest interior robot (3,1) moves, but towards different targets: to (2,1)
    (first ranked step towards (2,2)) or onto (3,2)."""
    R = C(WEBER_END)
    assert is_asymmetric(R) and gm_class(R) == "step" and radius(R) == 5
    G = minmax_graph(R)
    assert path_order(G) == [(2, 1), (2, 2), (3, 2), (3, 3)]
    assert central_nodes(G) == [(2, 2), (3, 2)]
    assert [centrality(R, v) for v in path_order(G)] == [26, 27, 30, 33]
    d0 = decision(R, GatheringModel())
    assert global_target(R, d0) == (2, 2) and d0.extra["target_by"] == "weber"
    d1 = decision(R, GatheringModel({"weber_set": "vm"}))
    assert global_target(R, d1) == (3, 2) and d1.extra["target_by"] == "closest-robot"
    assert moves(R, GatheringModel()) == {(3, 1): (2, 1)}
    assert moves(R, GatheringModel({"weber_set": "vm"})) == {(3, 1): (3, 2)}


# =============================================================================================
# Item 6: the stop distance of I3
# =============================================================================================
I3_ONE_INSIDE = "-3,2 -3,3 -2,1 -1,0 0,1 1,0 2,1 3,2 3,3"
#  o.....o      Vertical axis x = 0; V_M = {(0,2), (0,3)} (k = 4), a two-node step-graph on
#  o..*..o      l (not in U: Corollary 4 needs more than two nodes for a vertical axis).
#  .o.*.o.      Weber: c(0,2) = 3+4+3+3+1+3+3+3+4 = 27 < c(0,3) = 32: target (0,2).
#  ..o.o..      IR: u in [-1,6], w in [-6,1]; only (0,1) (u = 1, w = -1) is strictly inside,
#  ...o...      on l, at distance 1 from the target: I3 Case 2.


def test_stop_distance_i3_overrides_stop_distance_in_i3_only():
    """same (default, = stop_distance = 1): the interior robot at distance 1 waits and a
    movable boundary robot of IR and its image enter.  stop_distance_i3=0 ("the robot moves
    towards the target", I3 Case 2): (0,1) moves onto (0,2).  stop_distance=0 with
    stop_distance_i3=1: the I3 value wins.  In I1 the I3 value changes nothing."""
    R = C(I3_ONE_INSIDE)
    assert minmax_nodes(R) == [(0, 2), (0, 3)] and algorithm_class(R) == "I3"
    assert [centrality(R, v) for v in ((0, 2), (0, 3))] == [27, 32]
    ir = intersection_rectangle(R)
    assert [v for v in R.nodes if ir.strictly_inside(v)] == [(0, 1)]
    for opts in ({}, {"stop_distance_i3": 1}, {"stop_distance": 0, "stop_distance_i3": 1}):
        m = GatheringModel(opts)
        mv = moves(R, m)
        assert decision(R, m).extra["stage"] == "enter" and (0, 1) not in mv
        ((a, da), (b, db)) = sorted(mv.items())
        assert b == (-a[0], a[1]) and db == (-da[0], da[1]) and ir.on_boundary(a)
        assert all(manhattan(w, (0, 2)) == manhattan(v, (0, 2)) - 1 for v, w in mv.items())
    for opts in ({"stop_distance_i3": 0}, {"stop_distance": 0}):
        assert moves(R, GatheringModel(opts)) == {(0, 1): (0, 2)}
    # I1 (Case 1 Subcase 2 of test_gathering): the interior robot at distance one waits
    R1 = C("3,0 2,1 0,3 -1,2 -2,1 -3,0 -1,-2 0,-3 2,-1 1,0")
    assert (1, 0) not in moves(R1, GatheringModel({"stop_distance_i3": 0}))


# =============================================================================================
# Theorem 3's counterexample, the 3x3 square, under the readings of items 1 and 2
# =============================================================================================
def test_square_corners_face_a_pure_frame_tie_under_the_rotational_rule():
    """After the four edge robots reach the centre, corners + a multiplicity on (1,1) have all
    eight symmetries; V_M = {(1,1)}: rule final-I1-rot, the closest orbit (the four corners)
    moves.  Each corner's two steps are mirror images in the diagonal through it and both lie
    on an axis (x = 1 or y = 1): the safe step's keys tie, the robot's frame picks (tied), so
    the adversary chooses; two corners can meet, e.g. (2,0) and (2,2) on (2,1)."""
    S1 = Configuration({(0, 0): 1, (0, 2): 1, (2, 0): 1, (2, 2): 1, (1, 1): 2})
    m = GatheringModel()
    d = decision(S1, m, (2, 0))
    assert d.rule == "final-I1-rot" and d.extra["tied"]
    assert destinations_over_frames(S1, m, (2, 0)) == {(1, 0), (2, 1)}
    assert destinations_over_frames(S1, m, (2, 2)) == {(1, 2), (2, 1)}


def test_square_under_items_1_and_2_fsync_gathers_ssync_and_async_dead_end():
    """Default: every scheduler dead-ends.  i1_sym_rank=line-literal (alone or with
    multi_target=class-target): FSYNC gathers; SSYNC and ASYNC still dead-end.  The SSYNC dead
    end under both readings is two adjacent multiplicities and nothing else, a configuration
    with a partitive automorphism (the half-turn about the midpoint of their edge)."""
    R = C(SQUARE)
    both = {"i1_sym_rank": "line-literal", "multi_target": "class-target"}
    for sched in ("fsync", "ssync", "async"):
        assert Checker(GatheringModel(), sched).run(R).verdict == "violation"
    assert Checker(GatheringModel({"i1_sym_rank": "line-literal"}), "fsync").run(R).verdict == "verified"
    assert Checker(GatheringModel(both), "fsync").run(R).verdict == "verified"
    for sched in ("ssync", "async"):
        res = Checker(GatheringModel(both), sched).run(R)
        assert res.verdict == "violation"
        assert ("gathering", "dead-end") in {(v.property, v.kind) for v in res.violations}
    end = Configuration({(1, 1): 2, (1, 2): 2})
    assert decision(end, GatheringModel(both)).rule == "final-no-target"
    assert any(is_partitive(a) for a in automorphisms(end))


# =============================================================================================
# Consulted options (groundwork for issue 11)
# =============================================================================================
def consulted_after(R: Configuration, options=None) -> set:
    m = GatheringModel(options)
    assert m.consulted_options() == set()
    m.compute(Snapshot.take(R, R.nodes[0], IDENTITY))
    return m.consulted_options()


def test_consulted_options_of_an_asymmetric_i1_configuration():
    """I1 Case 1 Subcase 1 (two ready robots): plan_configuration reads u_reading (U test);
    i1_staged builds the guard sets (c3_sides), asks is_movable of the boundary robots (guard,
    corner); the closest ready robot moves (step).  No stop_distance (two ready robots), no
    option of I2-I4, of the symmetric cases or of the finalisation."""
    R = C("0,0 4,0 0,4 -4,0 0,-4 1,1 2,-1 -1,2 3,1 -2,-2")
    assert consulted_after(R) == {"u_reading", "c3_sides", "guard", "corner", "step"}
    # Subcase 2 (a unique ready robot, at distance 2): stop_distance is read too, never the I3 one
    R2 = C("3,0 2,1 0,3 -1,2 -2,1 -3,0 -1,-2 0,-3 2,-1 1,1")
    assert consulted_after(R2) == {"u_reading", "c3_sides", "guard", "corner", "step", "stop_distance"}


def test_consulted_options_of_finding_f1_in_i3():
    """F1: U test (u_reading); two central nodes -> tie_break_targets: weber_set, the Weber
    values tie, so the closest-robot distances (closest_robot), which tie, and the views,
    which tie: no target, then i3_sym_break.  With i3_sym_break=no-target the robot on l
    (4,4) is in no guard set of IR (is_movable reads nothing) and its step is ranked (step)."""
    R = C(F1_9)
    base = {"u_reading", "weber_set", "closest_robot", "i3_sym_break"}
    assert consulted_after(R) == base
    assert consulted_after(R, {"i3_sym_break": "no-target"}) == base | {"step"}


def test_consulted_options_of_finalisations():
    """Two multiplicities (S2): the finalisation reads multi_target first (no U test, no class
    rule); weber finds no unique Weber node and stops.  class-target: the I3 target selection
    (weber_set, closest_robot) and the step of the robot that moves.  A unique multiplicity in
    an I4 configuration: i4_final and step, never multi_target."""
    assert consulted_after(S2) == {"multi_target"}
    assert consulted_after(S2, {"multi_target": "class-target"}) == {"multi_target", "weber_set", "closest_robot", "step"}
    R = Configuration({(0, 5): 1, (0, 6): 1, (1, 2): 1, (1, 4): 1, (1, 6): 1, (2, 3): 1, (3, 0): 1, (3, 3): 2,
                       (3, 6): 1, (4, 3): 1, (5, 0): 1, (5, 2): 1, (5, 4): 1, (6, 0): 1, (6, 1): 1})
    assert algorithm_class(R) == "I4" and len(minmax_nodes(R)) == 3
    assert consulted_after(R) == {"i4_final", "step"}


def test_consulted_options_accumulate_and_unread_options_cannot_change_a_plan():
    """The record is the union over every plan computed since creation.  And what it is for:
    on random configurations (symmetric ones and with multiplicities too), changing any option
    the plan did not read leaves the plan unchanged."""
    m = GatheringModel()
    m.compute(Snapshot.take(S2, (0, 0), IDENTITY))
    m.compute(Snapshot.take(C(F1_9), (0, 1), IDENTITY))
    assert m.consulted_options() == {"multi_target", "u_reading", "weber_set", "closest_robot", "i3_sym_break"}
    rng = random.Random(4)
    checked = 0
    while checked < 60:
        span = rng.randint(2, 5)
        base = {(rng.randint(0, span), rng.randint(0, span)) for _ in range(rng.randint(3, 7))}
        if rng.random() < 0.6:
            g = rng.choice(SYMMETRIES[1:])
            base |= {g(v) for v in base}
        labels = {v: (2 if rng.random() < 0.15 else 1) for v in sorted(base)}
        R = Configuration(labels)
        if len(R) < 2:
            continue
        checked += 1
        m = GatheringModel()
        p = m.plan(R)
        read = m.consulted_options()
        for name, (default, allowed, _) in OPTIONS.items():
            if name in read:
                continue
            for value in allowed:
                if value == default:
                    continue
                q = GatheringModel({name: value}).plan(R)
                assert (q.rule, q.target, q.movers) == (p.rule, p.target, p.movers), (R, name, value)


# =============================================================================================
# The command line
# =============================================================================================
def test_verify_run_accepts_every_value_of_the_new_options():
    for name, values in NEW_OPTIONS.items():
        for value in values:
            r = CliRunner().invoke(main, ["run", SQUARE, "--scheduler", "fsync", "--option", f"{name}={value}",
                                          "--no-show-trace"])
            assert r.exit_code in (0, 1), (name, value, r.output)
            assert "scheduler fsync: " in r.output, (name, value, r.output)


def test_verify_run_rejects_bad_values_of_the_new_options_in_one_line():
    for pair in ("multi_target=nearest", "i1_sym_rank=literal", "i1_line_interior=off", "i3_sym_break=first",
                 "weber_set=all", "stop_distance_i3=2", "stop_distance_i3=true"):
        r = CliRunner().invoke(main, ["run", SQUARE, "--option", pair])
        assert r.exit_code == 2, (pair, r.output)
        assert r.output.startswith("Error:") and r.output.strip().count("\n") == 0, (pair, r.output)
        assert "Traceback" not in r.output
