"""The repaired Gathering() (issue 17, ``models/gathering_repaired.py``, ``specs/repairs.md``).

* with ``repairs=0`` it is the paper's model, decision for decision;
* each change, on a configuration where it decides otherwise than the paper, worked out by
  hand (drawings: top row first, ``o`` a robot, ``2`` a multiplicity, ``*`` the target);
* the paper model's counterexamples at 9 robots, box 4 (the smallest of each class, property
  and kind, none with a certificate) verify under the repaired model, except the 3x3 square,
  which is the configuration that resists (``specs/repairs.md``);
* a seeded sample of the 9-robot 4x4 box verifies.
"""

from __future__ import annotations

import random

import pytest
from click.testing import CliRunner

from models.gathering import GatheringModel
from models.gathering_core import Ctx
from models.gathering_repaired import (
    DEFAULT_REPAIRS,
    OPTIONS,
    REPAIRS,
    GatheringRepairedModel,
    blocked,
    close_mirror_corner_steps,
    half_moved_corner,
    held_back,
    level_contested,
    lone_breaker_pending,
    lone_half_turn_breaker,
    lone_mirror_breaker,
    half_pairs_level,
    lone_pending_robot,
    middle_of_level,
    mirror_blocked,
    mirror_restorers,
    pair_before_line_robot,
    restoring_corner_steps,
    sent_mirror_partner,
)
from models.registry import load_model
from verifier.cli import main
from verifier.modelcheck.engine import Checker
from verifier.modelcheck.sweep import config_key, initial_configurations
from verifier.paper.configuration import Configuration, parse_config
from verifier.paper.definitions import minmax_nodes, weber_nodes
from verifier.paper.grid import SYMMETRIES
from verifier.paper.impossibility import admits_certificate
from verifier.paper.symmetry import automorphisms

SQUARE = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2"

# The first trace of every (class, property, kind) of the paper model's committed sweep
# (results/checker/traces-n9-b4/), the square apart; plus the smallest I1 dead end after it.
PAPER_COUNTEREXAMPLES = {
    "I1 multiplicity": "0,0 0,1 0,2 1,0 1,1 1,3 2,0 3,0 3,3",
    "I1 fair cycle / optimality": "0,0 0,1 1,0 1,2 2,0 2,3 3,0 3,2 3,3",
    "I1 dead end (after the square)": "0,0 0,1 0,2 1,0 1,2 1,3 2,0 3,0 3,3",
    "I2 dead end / multiplicity": "0,0 0,1 0,2 1,0 1,1 1,3 2,0 2,1 3,3",
    "I3 dead end": "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 3,3",
    "I3 multiplicity": "0,0 0,1 0,2 1,0 1,3 2,0 2,3 3,1 3,2",
    "lemma 37": "0,0 1,0 1,1 2,0 2,1 2,2 3,1 3,2 3,3",
}


def C(text: str) -> Configuration:
    return parse_config(text)


def plans(R: Configuration):
    return GatheringModel().plan(R), GatheringRepairedModel().plan(R)


def verdict(model, R: Configuration) -> str:
    return Checker(model, "async", options=dict(model.options)).run(R).verdict


def test_registered_and_options_listed():
    m = load_model("gathering-repaired")
    assert m.name == "gathering-repaired" and m.options["repairs"] == DEFAULT_REPAIRS <= len(REPAIRS)
    assert [r["id"] for r in REPAIRS] == [f"R{i}" for i in range(1, len(REPAIRS) + 1)]
    # the option table is the paper's, with the defaults of the option changes swapped in
    from models.gathering import OPTIONS as PAPER

    assert set(OPTIONS) == set(PAPER) | {"repairs"}
    changed = {n for n in PAPER if OPTIONS[n][0] != PAPER[n][0]}
    assert changed == {r["option"][0] for r in REPAIRS if "option" in r}
    out = CliRunner().invoke(main, ["options", "--model", "gathering-repaired"])
    assert out.exit_code == 0 and "repairs" in out.output
    bad = CliRunner().invoke(main, ["run", SQUARE, "--model", "gathering-repaired", "--option", "repairs=99"])
    assert bad.exit_code == 2 and bad.output.startswith("Error:")


def test_zero_changes_is_the_paper_model():
    """``repairs=0`` gives the paper's plan on random configurations (with and without
    multiplicities) and on every configuration below."""
    rng = random.Random(17)
    paper, zero = GatheringModel(), GatheringRepairedModel({"repairs": 0})
    assert zero.options["i1_sym_rank"] == "line"
    cases = [C(c) for c in PAPER_COUNTEREXAMPLES.values()]
    for _ in range(40):
        cells = {(rng.randrange(5), rng.randrange(5)): rng.choice((1, 1, 1, 2)) for _ in range(rng.randrange(5, 12))}
        cases.append(Configuration(cells))
    for R in cases:
        a, b = paper.plan(R), zero.plan(R)
        assert (a.rule, a.target, a.movers) == (b.rule, b.target, b.movers)


def test_r1_the_pair_closest_to_the_target_moves():
    """Vertical axis x = 2, m = (2,2) (finding F4, 10 robots):
        oo.oo
        .....       paper ("closest to l", then view): the pair (1,0), (3,0), at distance 1
        ..*..       from l and 3 from m; each step lands on the axis or on a robot;
        oo.oo       repaired ("closest to m"): the pair (1,1), (3,1), at distance 2 from m,
        oo.oo       whose steps (1,2), (3,2) are free and off the axis.
    """
    R = C("0,0 0,4 1,0 1,1 1,4 3,0 3,1 3,4 4,0 4,4")
    assert minmax_nodes(R) == [(2, 2)]
    p, r = plans(R)
    assert p.rule == r.rule == "I1-sym-HV"
    assert set(p.movers) == {(1, 0), (3, 0)} and set(r.movers) == {(1, 1), (3, 1)}
    assert r.movers[(1, 1)][0] == [(1, 2)] and r.movers[(3, 1)][0] == [(3, 2)]


def test_r2_a_robot_on_the_target_stays_on_l():
    """Anti-diagonal axis x + y = 3, V_M = {(2,1)} = m, a robot on m:
        ..oo
        .o.o        paper: the robot on m, (2,1), steps off l (its free neighbours
        o.*.        (2,0), (3,1)); it comes back at once (finding F3's cycle).
        oo.o        repaired: no robot on m leaves it; the pair (1,0), (3,2) moves.
    """
    R = C("0,0 1,0 3,0 0,1 2,1 1,2 3,2 2,3 3,3")
    assert minmax_nodes(R) == [(2, 1)] and len(automorphisms(R)) == 1
    p, r = plans(R)
    assert p.rule == "I1-sym-robot-on-line" and set(p.movers) == {(2, 1)}
    assert (2, 1) not in r.movers and set(r.movers) == {(1, 0), (3, 2)}


def test_r3_the_robots_next_to_an_occupied_target_step_onto_it():
    """I3, axis x + y = 3, target (2,1) (lemma 37's counterexample):
        ...o
        ..oo        paper: the interior pair (1,0), (3,2) moves; each step lands on a robot,
        .o*o        so two multiplicities appear off the target, (2,0) and (3,1);
        ooo.        repaired: the pair next to the occupied target, (2,0), (3,1), steps onto it.
    """
    R = C("0,0 1,0 1,1 2,0 2,1 2,2 3,1 3,2 3,3")
    p, r = plans(R)
    assert set(p.movers) == {(1, 0), (3, 2)}
    assert all(w in R.nodes for groups in p.movers.values() for g in groups for w in g)
    assert r.movers == {(2, 0): [[(2, 1)]], (3, 1): [[(2, 1)]]}


def test_r4_a_robot_on_l_steps_onto_a_candidate():
    """I3, axis y = x, V_M = {(1,2), (2,1)} mirror images (no target in the paper):
        ...o
        ooo.        (1,1) on l has both candidates as neighbours; it steps onto one (the
        oO*.        robot's frame picks: both are min-max nodes), making the multiplicity
        ooo.        there.  The paper's model never moves (a dead end at C(0)).
    """
    R = C("0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 3,3")
    p, r = plans(R)
    assert p.rule == "I3-no-target" and not p.movers
    assert r.rule == "I3-line-onto-candidate" and r.movers == {(1, 1): [[(1, 2), (2, 1)]]}


def test_r5_finalisation_blocked_robot_goes_last():
    """Multiplicity on (2,1); the paper's I2 finalisation moves the interior robot (1,0)
    whose steps (1,1), (2,0) are both occupied; repaired: a robot with a free step goes first.
        ...o
        ..oo
        .o2.
        ooo.
    """
    R = Configuration({(0, 0): 1, (1, 0): 1, (1, 1): 1, (2, 0): 1, (2, 1): 2, (2, 2): 1, (3, 2): 1, (3, 3): 1})
    p, r = plans(R)
    assert p.rule == r.rule == "final-I2" and p.target == r.target == (2, 1)
    assert set(p.movers) == {(1, 0)}
    for v in r.movers:
        assert any(w == (2, 1) or w not in R.nodes for g in r.movers[v] for w in g)


def test_r6_i4_finalisation_moves_the_closest_orbit_only():
    """Half-turn about c = (2,2), a multiplicity on c (a state of the 5x5 sample):
        ..o.o
        .o...       paper ("every robot not on c moves"): all six robots;
        ..2..       R6-R14: the closest orbit, (2,0) and (2,4) (distance 2, like
        ...o.       (1,3) and (3,1); the view decides between the two orbits).
        o.o..       R15: (2,0)'s only step (2,1) is next to (3,1), as far from c, while
                    (1,3)'s step (1,2) is next to no such robot: the orbit (1,3), (3,1).
    """
    R = Configuration({(2, 2): 2, (2, 4): 1, (2, 0): 1, (4, 4): 1, (0, 0): 1, (1, 3): 1, (3, 1): 1})
    p = GatheringModel().plan(R)
    r = GatheringRepairedModel({"repairs": 14}).plan(R)
    assert p.rule == "final-I4" and len(p.movers) == 6
    assert r.rule == "final-I4-closest" and set(r.movers) == {(2, 0), (2, 4)}
    r = GatheringRepairedModel({"repairs": 15}).plan(R)
    assert r.rule == "final-I4-closest" and set(r.movers) == {(1, 3), (3, 1)}


def test_r7_an_interior_robot_on_l_moves_along_l():
    """Vertical axis x = 2, m = (2,1) holds a robot, k = 3 (a state of R7's configuration):
        ..o..
        .o.o.       paper: (2,0), interior and on l, steps off l (to (1,0) or (3,0)), and the
        .o.o.       asymmetric rule brings it back (a fair cycle, finding F3's mechanism);
        ..O..       repaired: it moves along l onto m and creates the multiplicity.
        o.o.o
    """
    R = C("0,0 2,0 2,1 1,2 3,2 1,3 3,3 2,4 4,0")
    six, seven = (GatheringRepairedModel({"repairs": k}).plan(R) for k in (6, 7))
    assert six.rule == "I1-sym-robot-on-line" and six.movers == {(2, 0): [[(1, 0), (3, 0)]]}
    assert seven.rule == "I1-sym-HV" and seven.movers == {(2, 0): [[(2, 1)]]}


def test_r8_a_robot_next_to_the_multiplicity_steps_onto_it_first():
    """Multiplicity on (1,1); (1,0) is next to it but on the boundary of IR (asymmetric, I2):
        .o...
        .o...       paper: the interior robot (2,0) moves, to (2,1) since (1,0) is occupied;
        o....       repaired: (1,0) steps onto (1,1) first.
        .2.oo
        .oo..
    """
    R = Configuration({(1, 1): 2, (1, 0): 1, (0, 2): 1, (1, 3): 1, (1, 4): 1, (2, 0): 1, (3, 1): 1, (4, 1): 1})
    seven, eight = (GatheringRepairedModel({"repairs": k}).plan(R) for k in (7, 8))
    assert seven.rule == eight.rule == "final-I2" and seven.target == eight.target == (1, 1)
    assert seven.movers == {(2, 0): [[(2, 1)], [(1, 0)]]} and eight.movers == {(1, 0): [[(1, 1)]]}


def test_r9_a_blocked_robot_does_not_lead_the_creating_cases():
    """I2, V_M = {(1,3), (2,2), (3,1), (4,0)}, target (3,1); interior robots (1,0) and (4,3):
        ....o
        ...oo       paper: (1,0), the closer (distance 3), moves, but both its steps (2,0),
        ..o..       (1,1) hold robots: a multiplicity off the target (then a robot travels
        .o.o.       more than k = 4); repaired: (4,3), whose step (4,2) is free, goes first.
        ooo..
    """
    R = C("0,0 1,0 1,1 2,0 2,2 3,1 3,3 4,3 4,4")
    eight, nine = (GatheringRepairedModel({"repairs": k}).plan(R) for k in (8, 9))
    assert eight.target == nine.target == (3, 1)
    assert eight.movers == {(1, 0): [[(2, 0)], [(1, 1)]]} and nine.movers == {(4, 3): [[(4, 2)], [(3, 3)]]}
    # Case 2: with (4,3) gone, the unique interior robot (1,0) does not approach
    after = C("0,0 1,0 1,1 2,0 2,2 3,1 3,3 4,2 4,4")
    p8, p9 = (GatheringRepairedModel({"repairs": k}).plan(after) for k in (8, 9))
    assert p8.rule.endswith("case2") and set(p8.movers) == {(1, 0)}
    assert (1, 0) not in p9.movers


def test_r10_an_uncontested_step_first():
    """Multiplicity on m = (2,2), five robots at distance 3; (1,0) may hold a pending move to
    (2,0) from an earlier look:
        ...o.
        o...o       (3,0) moves (minimum view).  paper: to (2,0) (minimum view), on the
        ..2..       shortest path of (1,0) to m; repaired: to (3,1), on no other robot's
        .....       shortest path.
        .o.o.
    """
    R = Configuration({(0, 3): 1, (1, 0): 1, (3, 0): 1, (3, 4): 1, (4, 3): 1, (2, 2): 2})
    nine, ten = (GatheringRepairedModel({"repairs": k}).plan(R) for k in (9, 10))
    assert nine.movers == {(3, 0): [[(2, 0)], [(3, 1)]]} and ten.movers == {(3, 0): [[(3, 1)], [(2, 0)]]}


def test_r11_robots_on_l_after_the_pairs():
    """Horizontal axis y = 1, multiplicity on m = (2,1), five robots (the state the motivating
    configuration of R11 reaches after three robots have joined m):
        o...o
        o.2..       R1-R10 (closest to m): (0,1), on l at distance 2, moves and leaves the four
        o...o       corners, one orbit (the 5x3 square mechanism); R11: the robots on l go after
                    the pairs, so a pair of corners moves while (0,1) still breaks the orbit.
    """
    R = Configuration({(2, 1): 2, (0, 0): 1, (0, 1): 1, (0, 2): 1, (4, 0): 1, (4, 2): 1})
    ten, eleven = (GatheringRepairedModel({"repairs": k}).plan(R) for k in (10, 11))
    assert ten.rule == eleven.rule == "final-I1-sym-line"
    assert ten.movers == {(0, 1): [[(1, 1)]]}
    assert set(eleven.movers) == {(0, 0), (0, 2)}
    # R11 amends R1 only: under the paper's ranking (an explicit i1_sym_rank=line) nothing changes
    line = [GatheringRepairedModel({"repairs": k, "i1_sym_rank": "line"}).plan(R) for k in (10, 11)]
    assert line[0].movers == line[1].movers


def _symmetric_cases(rng, n):
    """Random configurations with a line of symmetry (vertical x = 2 or diagonal y = x),
    multiplicities sometimes, so that the symmetric I1 rules are reached."""
    out = []
    while len(out) < n:
        half = {(rng.randrange(5), rng.randrange(5)) for _ in range(rng.randrange(3, 6))}
        axis = rng.choice(("v", "d"))
        cells = {}
        for x, y in half:
            cells[(x, y)] = 1
            cells[(4 - x, y) if axis == "v" else (y, x)] = 1
        if rng.random() < 0.6:
            cells[rng.choice(sorted(cells))] = 2
        out.append(Configuration(cells))
    return out


def test_r12_r8_only_for_a_lone_mirror_breaker_in_i2_i3():
    """R12 (amends R8).  (a) I1, horizontal axis y = 1, multiplicity on m = (2,1):
        o...o
        .o2..       R8 (R1-R11): (1,1), next to m, steps onto it first, although R11 ranks the
        o...o       robots on l after the pairs, and leaves the four corners, one orbit;
                    R12: R8 is for the I2 and I3 finalisations only, so R11's pair moves.
    (b) I2, multiplicity on (1,1), (0,1) next to it:
        .o...
        .o...       R8: (0,1) first.  Without (0,1) the rest is not symmetric in y = x
        ..o..       through (1,1) ((2,0) has no image on (0,2)), so (0,1) is not a pending
        o2.oo       partner: R12 keeps the paragraph's order, the interior robot (1,3) moves.
        ..o..
    (c) R8's own state (test_r8_...): without (1,0) the rest is symmetric in y = x and (0,1)
        is free, so (1,0) still goes first."""
    a = Configuration({(2, 1): 4, (1, 1): 1, (0, 0): 1, (0, 2): 1, (4, 0): 1, (4, 2): 1})
    eleven, twelve = (GatheringRepairedModel({"repairs": k}).plan(a) for k in (11, 12))
    assert eleven.rule == twelve.rule == "final-I1-sym-line"
    assert eleven.movers == {(1, 1): [[(2, 1)]]} and set(twelve.movers) == {(0, 0), (0, 2)}
    b = Configuration({(1, 1): 2, (0, 1): 1, (1, 3): 1, (1, 4): 1, (2, 0): 1, (2, 2): 1, (3, 1): 1, (4, 1): 1})
    eleven, twelve = (GatheringRepairedModel({"repairs": k}).plan(b) for k in (11, 12))
    assert eleven.rule == twelve.rule == "final-I2"
    assert eleven.movers == {(0, 1): [[(1, 1)]]} and twelve.movers == {(1, 3): [[(1, 2)]]}
    c = Configuration({(1, 1): 2, (1, 0): 1, (0, 2): 1, (1, 3): 1, (1, 4): 1, (2, 0): 1, (3, 1): 1, (4, 1): 1})
    assert GatheringRepairedModel({"repairs": 12}).plan(c).movers == {(1, 0): [[(1, 1)]]}


def test_r13_three_rules_on_states_of_its_motivating_configuration():
    """States met while exploring R13's motivating configuration (multiplicity drawn 2):
    (a) asymmetric I1 finalisation, (0,1) moves towards (1,2); both its steps are contested:
        o....
        ...o.       (1,1) lies on the shortest paths of (2,1) and (0,0), the nearest one step
        .2...       away; (0,2) on those of (0,0) and (0,4), both two steps away.
        o.o..       R1-R12 (view): (1,1); R13: (0,2) first.
        o....
    (b) symmetric in y = 2, every robot at distance 3 from m = (1,2): R1-R12 take the pair
        (0,0), (0,4) by view; R13 the pair closer to l, (3,1), (3,3) (the paper's order).
    (c) asymmetric, m = (2,1): (1,2) and (4,1) at distance 2; without (4,1) the rest is
        symmetric in x + y = 3 through m and (4,1)'s image (2,-1) is free, and no robot as far as
        (4,1) has (3,1) on a shortest path: (4,1) may be a pair's pending partner, so R13 takes
        it, R1-R12 take (1,2) by view."""
    twelve, thirteen = GatheringRepairedModel({"repairs": 12}), GatheringRepairedModel({"repairs": 13})
    a = Configuration({(1, 2): 2, (0, 0): 1, (0, 1): 1, (0, 4): 1, (2, 1): 1, (3, 3): 1})
    p, q = twelve.plan(a), thirteen.plan(a)
    assert p.rule == q.rule == "final-I1-asym"
    assert p.movers == {(0, 1): [[(1, 1)], [(0, 2)]]} and q.movers == {(0, 1): [[(0, 2)], [(1, 1)]]}
    b = Configuration({(1, 2): 2, (0, 0): 1, (0, 4): 1, (3, 1): 1, (3, 3): 1})
    p, q = twelve.plan(b), thirteen.plan(b)
    assert p.rule == q.rule == "final-I1-sym-line"
    assert set(p.movers) == {(0, 0), (0, 4)} and set(q.movers) == {(3, 1), (3, 3)}
    c = Configuration({(2, 1): 2, (0, 0): 1, (1, 2): 1, (3, 3): 1, (4, 1): 1})
    p, q = twelve.plan(c), thirteen.plan(c)
    assert p.rule == q.rule == "final-I1-asym"
    assert set(p.movers) == {(1, 2)} and q.movers == {(4, 1): [[(3, 1)]]}


def test_r14_the_corners_of_a_box_centred_at_m_move_first():
    """States of the 5x3 orbit's shape (m = (2,1), the corners (0,0), (0,2), (4,0), (4,2) of a
    box centred at m; multiplicity drawn 2):
    (a) asymmetric, two robots on m:
        o...o
        ..2o.       R1-R13: the closest, (2,0), steps onto m; R14: a corner first, (0,0)
        ooo.o       (minimum view), to (0,1) ((1,0) holds a robot).
    (b) the same with (3,2) instead of (3,1): without (2,0) the rest is symmetric under the
        half-turn about m and (2,0)'s image (2,2) is free, so (2,0) may be the pending partner of
        a pair: R14 keeps R1-R13's order ((2,0) onto m).
    (c) a half-turn about m only, three on m, (1,0) and (3,2) left: R1-R13 move that closest
        orbit (towards (1,1), (3,1): the next state has both axes); R14 the orbit of corners
        (0,0), (4,2), which the half-turn maps onto each other but not onto the other two.
    (d) both axes, (1,1) and (3,1) left: the four corners are one orbit, so no corner can
        move without the other three; R14 changes nothing."""
    thirteen, fourteen = GatheringRepairedModel({"repairs": 13}), GatheringRepairedModel({"repairs": 14})
    corners = {(0, 0): 1, (0, 2): 1, (4, 0): 1, (4, 2): 1}
    a = Configuration({(2, 1): 2, (1, 0): 1, (2, 0): 1, (3, 1): 1, **corners})
    p, q = thirteen.plan(a), fourteen.plan(a)
    assert p.rule == q.rule == "final-I1-asym"
    assert p.movers == {(2, 0): [[(2, 1)]]} and q.movers == {(0, 0): [[(0, 1)], [(1, 0)]]}
    b = Configuration({(2, 1): 2, (1, 0): 1, (2, 0): 1, (3, 2): 1, **corners})
    p, q = thirteen.plan(b), fourteen.plan(b)
    assert p.rule == q.rule == "final-I1-asym" and p.movers == q.movers == {(2, 0): [[(2, 1)]]}
    c = Configuration({(2, 1): 3, (1, 0): 1, (3, 2): 1, **corners})
    p, q = thirteen.plan(c), fourteen.plan(c)
    assert p.rule == q.rule == "final-I1-rot"
    assert set(p.movers) == {(1, 0), (3, 2)} and set(q.movers) == {(0, 0), (4, 2)}
    d = Configuration({(2, 1): 3, (1, 1): 1, (3, 1): 1, **corners})
    p, q = thirteen.plan(d), fourteen.plan(d)
    assert (p.rule, p.movers) == (q.rule, q.movers) and set(p.movers) == {(1, 1), (3, 1)}


def test_r15_level_contested_known_answers():
    """m = (2,2) holds three robots (drawn 3), the others single:
        o...o
        .....
        o.3..       (0,2): its one step (1,2) is next to (1,1), as far from m (2): contested.
        .o..o       (1,1): (1,2) is next to (0,2), but (2,1) is next to no robot at distance 2.
        ...o.       (4,1), (3,0) (distance 3): (3,1) is next to the other, (4,2) / (2,0) to
                    none; the corners' steps are next to nobody at distance 4."""
    R = Configuration({(2, 2): 3, (0, 2): 1, (1, 1): 1, (3, 0): 1, (4, 1): 1, (0, 4): 1, (4, 4): 1})
    ctx = Ctx(R, dict(GatheringRepairedModel({"repairs": 15}).options))
    answers = {v: level_contested(ctx, v, (2, 2)) for v in R.nodes if v != (2, 2)}
    assert answers == {(0, 2): True, (1, 1): False, (3, 0): False, (4, 1): False, (0, 4): False, (4, 4): False}
    # a step onto m is never contested; a blocked robot is left to R5's key
    assert not level_contested(ctx, (2, 2), (2, 2))
    S = Configuration({(1, 1): 2, (0, 1): 1, (1, 0): 1, (2, 2): 1})
    ctx = Ctx(S, dict(GatheringRepairedModel({"repairs": 15}).options))
    assert not level_contested(ctx, (0, 1), (1, 1)) and not level_contested(ctx, (2, 2), (1, 1))


def test_r15_the_robot_with_an_uncontested_step_goes_first():
    """The state of the drawing above (asymmetric, I2 finalisation): (0,2) and (1,1) tie at
    distance 2 and R1-R14's view picks (0,2), whose step (1,2) (1,1) may take too (it may have
    looked already).  R15 takes (1,1), and its step (2,1) first (R10/R13: (1,2)'s rival is one
    step away, (2,1)'s nearest rival, (3,0), two)."""
    R = Configuration({(2, 2): 3, (0, 2): 1, (1, 1): 1, (3, 0): 1, (4, 1): 1, (0, 4): 1, (4, 4): 1})
    p = GatheringRepairedModel({"repairs": 14}).plan(R)
    q = GatheringRepairedModel({"repairs": 15}).plan(R)
    assert p.rule == q.rule == "final-I2"
    assert p.movers == {(0, 2): [[(1, 2)]]} and q.movers == {(1, 1): [[(2, 1)], [(1, 2)]]}


def test_r16_the_lone_pending_robot_with_one_step_of_its_own():
    """m = (2,2) holds two robots; without (1,0) the rest is symmetric in the diagonal x = y and
    (1,0)'s image (0,1) is free, so (1,0) may be the pending partner of the pair (0,1), (1,0)
    whose other robot has joined m.  (1,0), (0,3) and (3,0) are at distance 3:
        o...o
        o....
        ..2..       (1,0)'s step (2,0) is on (3,0)'s shortest path, (1,1) on nobody's.
        .....       R13 (and R14, R15) rule it out as the pending robot; R16 keeps it, as
        oo.oo       one of its steps is its own.
    (0,3) too breaks one symmetry alone (x = 2, image (4,3) free) and shares no step, so it is
    a candidate for every version: R13-R15 take it, R16 has two candidates and the view takes
    (1,0) (the robot that is pending in R16's motivating trace; the view, not R16, decides)."""
    R = Configuration({(2, 2): 2, (0, 0): 1, (0, 3): 1, (0, 4): 1, (1, 0): 1, (3, 0): 1, (4, 0): 1, (4, 4): 1})
    ctx15 = Ctx(R, dict(GatheringRepairedModel({"repairs": 15}).options))
    ctx16 = Ctx(R, dict(GatheringRepairedModel({"repairs": 16}).options))
    assert lone_mirror_breaker(ctx15, (1, 0), (2, 2))
    assert not lone_pending_robot(ctx15, (1, 0), (2, 2)) and lone_pending_robot(ctx16, (1, 0), (2, 2))
    assert lone_pending_robot(ctx15, (0, 3), (2, 2)) and lone_pending_robot(ctx16, (0, 3), (2, 2))
    assert not lone_pending_robot(ctx16, (3, 0), (2, 2))  # breaks no mirror symmetry alone
    p = GatheringRepairedModel({"repairs": 15}).plan(R)
    q = GatheringRepairedModel({"repairs": 16}).plan(R)
    assert p.rule == q.rule == "final-I1-asym"
    assert set(p.movers) == {(0, 3)} and set(q.movers) == {(1, 0)}


def test_r17_the_step_off_l_keeps_the_walk_within_k():
    """C(0) of R17's motivating configuration, the diagonal x = y its line l, m = (1,1), k = 3
    ((1,4) and (4,1) are 3 from m):
        .o...
        .....       The robots on l are (0,0), m and (2,2). R2 keeps the robot on m on l, and
        .oo..       (0,0)'s neighbours off l towards m hold robots; (2,2) may step off to (2,3)
        ooo..       or (3,2), 3 from m, so its walk would be 1 + 3 = 4 > k (the paper's test
        oo..o       asks only that the node be in the MED).  R17: no robot steps off l; Case 2
                    (l diagonal) moves the pair (0,1), (1,0) onto m."""
    R = C("0,0 0,1 1,0 1,1 1,2 1,4 2,1 2,2 4,1")
    p = GatheringRepairedModel({"repairs": 16}).plan(R)
    q = GatheringRepairedModel({"repairs": 17}).plan(R)
    assert (p.rule, p.movers) == ("I1-sym-robot-on-line", {(2, 2): [[(2, 3), (3, 2)]]})
    assert (q.rule, q.movers) == ("I1-sym-diagonal", {(0, 1): [[(1, 1)]], (1, 0): [[(1, 1)]]})
    # the paper's model takes the step off l as R1-R16 do
    assert GatheringModel().plan(R).rule == "I1-sym-robot-on-line"


def test_r18_a_mirror_robot_whose_free_step_is_on_the_line_is_held_back():
    """m = (2,2) holds two robots; the line of symmetry is the diagonal x = y (class I3):
        ...o.
        ....o
        o.2..       (0,1) and its image (1,0) are the interior robots of IR (the paragraph's
        o....       first group).  (0,1)'s steps towards m: (0,2) holds a robot, (1,1) is on the
        ooo..       line, where (1,0), selected with it, steps too.  R1-R16 take (0,2) (the
                    step rule keeps off the line) and make two multiplicities off m.
    Under R18 (0,1) and (1,0) are held
    back like R5's blocked robots, so the other robots may go, closest first: the pair (0,2),
    (2,0), whose steps (1,2), (2,1) are free and off the line."""
    R = Configuration({(2, 2): 2, (0, 0): 1, (0, 1): 1, (0, 2): 1, (1, 0): 1, (2, 0): 1, (3, 4): 1, (4, 3): 1})
    ctx17 = Ctx(R, dict(GatheringRepairedModel({"repairs": 17}).options))
    ctx18 = Ctx(R, dict(GatheringRepairedModel({"repairs": 18}).options))
    assert ctx18.symmetry == "reflection"
    assert not mirror_blocked(ctx17, (0, 1), (2, 2)) and mirror_blocked(ctx18, (0, 1), (2, 2))
    assert mirror_blocked(ctx18, (1, 0), (2, 2)) and held_back(ctx18, (1, 0), (2, 2))
    # (0,2) has a free step off the line; (0,0) is on the line (no image to meet)
    assert not mirror_blocked(ctx18, (0, 2), (2, 2)) and not mirror_blocked(ctx18, (0, 0), (2, 2))
    p = GatheringRepairedModel({"repairs": 17}).plan(R)
    q = GatheringRepairedModel({"repairs": 18}).plan(R)
    assert p.rule == q.rule == "final-I3"
    assert p.movers == {(0, 1): [[(0, 2)], [(1, 1)]], (1, 0): [[(2, 0)], [(1, 1)]]}
    assert q.movers == {(0, 2): [[(1, 2)]], (2, 0): [[(2, 1)]]}


def test_r18_the_pending_partner_of_a_half_moved_pair_goes_first():
    """The states after the pair (0,2), (2,0) of the drawing above was sent: (0,2) has reached
    (1,2) (left) or has gone on onto m (right); (2,0) may be on its way to (2,1).
        ...o.        ...o.
        ....o        ....o
        .o2..        ..3..      Left: (2,0)'s step (2,1) makes the configuration symmetric in
        o....        o....      x = y again, with (2,1) the image of (1,2) (R18's restorer).
        ooo..        ooo..      Right: without (2,0) the rest is symmetric, its image (0,2) is
                                free and no robot as far from m shares its step (R13's lone
    pending robot).  Both are asymmetric (I2 finalisation): R1-R16 take the interior robot (1,0),
    whose path (1,1), (2,1) ends on (2,0)'s destination; R18 takes (2,0), no farther from m
    than (1,0)."""
    rest = {(0, 0): 1, (0, 1): 1, (1, 0): 1, (2, 0): 1, (3, 4): 1, (4, 3): 1}
    left = Configuration({(2, 2): 2, (1, 2): 1, **rest})
    right = Configuration({(2, 2): 3, **rest})
    for R in (left, right):
        ctx = Ctx(R, dict(GatheringRepairedModel({"repairs": 18}).options))
        assert ctx.symmetry == "asymmetric"
        assert mirror_restorers(ctx, (2, 2), [(0, 1), (1, 0)]) == [(2, 0)]
        # no farther than the paragraph's closest: with a pool at distance 1, nobody
        assert mirror_restorers(ctx, (2, 2), [(2, 3)]) == []
        p = GatheringRepairedModel({"repairs": 17}).plan(R)
        q = GatheringRepairedModel({"repairs": 18}).plan(R)
        assert p.rule == q.rule == "final-I2"
        assert p.movers == {(1, 0): [[(1, 1)], [(2, 0)]]} and q.movers == {(2, 0): [[(2, 1)]]}


def test_r18_case1_lets_the_other_robots_go_when_every_candidate_is_held_back():
    """Creating multiplicity, I3 (line x + y = 4, target (2,2) holding a robot):
        ....o
        ...oo
        ..o.o       The closest interior robots are the pair (1,0), (4,3); both steps of each
        .o...       ((2,0), (1,1); (4,2), (3,3)) hold robots, so R9 keeps the paper's order and
        ooo..       they make two multiplicities off the target.  R18: the other robots may go,
                    closest first: (2,0), (4,2) step to (2,1), (3,2), next to the target."""
    R = C("0,0 1,0 1,1 2,0 2,2 3,3 4,2 4,3 4,4")
    p = GatheringRepairedModel({"repairs": 17}).plan(R)
    q = GatheringRepairedModel({"repairs": 18}).plan(R)
    assert p.rule == q.rule == "I3-ds-case1" and p.target == q.target == (2, 2)
    assert p.movers == {(1, 0): [[(2, 0)], [(1, 1)]], (4, 3): [[(4, 2)], [(3, 3)]]}
    assert q.movers == {(2, 0): [[(2, 1)]], (4, 2): [[(3, 2)]]}
    assert verdict(GatheringRepairedModel({"repairs": 17}), R) == "violation"
    assert verdict(GatheringRepairedModel({"repairs": 18}), R) == "verified"


def test_r19_a_blocked_boundary_robot_does_not_enter():
    """C(0) of R19's motivating configuration (I2, step-graph, target * = (2,1) by the Weber
    tie-break, k = 3); (1,1) is the one interior robot, one move from the target, so Case 2
    has a movable boundary robot enter:
        ..oo.
        .o..o       The paper's order (minimum view) takes (0,1), whose one step (1,1) holds
        oo*o.       the interior robot: the multiplicity there is not on a min-max node, and
        .oo..       (3,3), 4 from it, walks more than k.  (0,1) and (1,0) are blocked (every
                    step onto a robot); R19 lets (1,2), with free steps, enter instead."""
    R = C("0,1 1,0 1,1 1,2 2,0 2,3 3,1 3,3 4,2")
    p = GatheringRepairedModel({"repairs": 18}).plan(R)
    q = GatheringRepairedModel({"repairs": 19}).plan(R)
    assert p.rule == q.rule == "I2-step-case2" and p.target == q.target == (2, 1)
    assert p.movers == {(0, 1): [[(1, 1)]]} and set(q.movers) == {(1, 2)}
    ctx = Ctx(R, dict(GatheringRepairedModel({"repairs": 19}).options))
    assert ctx.ir_interior() == [(1, 1)]
    assert {v for v in ctx.ir_boundary() if blocked(ctx, v, (2, 1))} == {(0, 1), (1, 0)}


def test_r20_a_guard_set_that_is_one_orbit_does_not_hold_every_robot():
    """C(0) of R20's motivating configuration (I1, a half-turn and two diagonal axes about
    m = (2,2), k = 3):
        ..oo.       The MED's boundaries x + y = 1 and x + y = 7 hold (0,1), (1,0) and (3,4),
        ....o       (4,3); the other two are empty, and their co-boundary sides hold (0,2),
        o.O.o       (2,4) and (2,0), (4,2).  Each guard set is two mirror images, which share
        o....       the maximum view, so under the definition every robot guards and none is
        .oo..       movable: nobody moves.  R20 holds only a robot alone in a guard set; the
                    four robots two from m (the closest) step onto its four neighbours."""
    R = C("0,1 0,2 1,0 2,0 2,2 2,4 3,4 4,2 4,3")
    p = GatheringRepairedModel({"repairs": 19}).plan(R)
    q = GatheringRepairedModel({"repairs": 20}).plan(R)
    assert p.rule == q.rule == "I1-sym-rotation" and p.target == q.target == (2, 2)
    assert p.movers == {}
    assert q.movers == {(0, 2): [[(1, 2)]], (2, 0): [[(2, 1)]], (2, 4): [[(2, 3)]], (4, 2): [[(3, 2)]]}
    ctx = Ctx(R, dict(GatheringRepairedModel({"repairs": 20}).options))
    from models.gathering_core import Diamond, i1_guard_sets
    sets = i1_guard_sets(ctx, Diamond((2, 2), 3))
    assert sorted(map(sorted, sets)) == [[(0, 1), (1, 0)], [(0, 2), (2, 4)], [(2, 0), (4, 2)], [(3, 4), (4, 3)]]
def test_r21_the_multiplicity_on_a_minmax_node_is_the_target():
    """Several multiplicities (``2``), the weak Weber nodes tied, so the paper's finalisation has
    no target and everybody stays (``final-no-target``).  R21's motivating dead state (I4 C(0),
    the centre m = (2,2)) and the 3x3 square's (m = (1,1)):
        ....o
        .....       Weak centralities: (2,2) 4+0+1+4 = 9, (2,3) 5+1+0+3 = 9: two Weber
        ..2..       nodes.  The min-max nodes are (0,4), (1,3), (2,2), (3,1): one
        ..2..       multiplicity is on a node both Weber and min-max, (2,2), the target; the
        o....       robots of (2,3) step onto it, the singles wait.
    (top row y = 4).  Square: singles (0,0), (0,2), multiplicities (1,1), (2,1); Weber nodes
    (0,1), (1,1) (5 each), V_M = {(0,1), (1,1)}, so (1,1) is the target and (2,1)'s robots step
    onto it."""
    before, after = GatheringRepairedModel({"repairs": 20}), GatheringRepairedModel({"repairs": 21})
    R = Configuration({(0, 0): 1, (2, 2): 2, (2, 3): 2, (4, 4): 1})
    assert sorted(minmax_nodes(R)) == [(0, 4), (1, 3), (2, 2), (3, 1)] and sorted(weber_nodes(R)) == [(2, 2), (2, 3)]
    p, q = before.plan(R), after.plan(R)
    assert p.rule == "final-no-target" and p.target is None and not p.movers
    assert q.rule == "final-multi-minmax" and q.target == (2, 2) and q.movers == {(2, 3): [[(2, 2)]]}
    S = Configuration({(0, 0): 1, (0, 2): 1, (1, 1): 2, (2, 1): 2})
    assert sorted(minmax_nodes(S)) == sorted(weber_nodes(S)) == [(0, 1), (1, 1)]
    q = after.plan(S)
    assert q.rule == "final-multi-minmax" and q.target == (1, 1) and q.movers == {(2, 1): [[(1, 1)]]}
    assert q.rule in after.rules


def test_r21_otherwise_everybody_stays():
    """R21 keeps the paper's rule when both multiplicities are Weber and min-max nodes
    ({(0,0), (0,1)}, the partitive state of the square mechanism), and when the other
    multiplicity is not next to the target (singles (0,0), (0,2), multiplicities (1,1), (3,1):
    V_M = {(1,1)}, a Weber node, but a step of (3,1)'s robots would land on (2,1), off it)."""
    after = GatheringRepairedModel({"repairs": 21})
    for cells in ({(0, 0): 2, (0, 1): 2}, {(0, 0): 1, (0, 2): 1, (1, 1): 2, (3, 1): 2}):
        q = after.plan(Configuration(cells))
        assert q.rule == "final-no-target" and q.target is None and not q.movers
    assert minmax_nodes(Configuration({(0, 0): 1, (0, 2): 1, (1, 1): 2, (3, 1): 2})) == [(1, 1)]


def test_r22_a_level_contested_pair_goes_after_a_pair_with_a_step_of_its_own():
    """The symmetric I1 finalisation (line y = 2, m = (2,2) the multiplicity), the state before
    the dead end of R22's motivating configurations:
        .o...
        o....       The four singles are 3 from m, none leaves a square orbit, none is on l.
        ..2..       R13's order: the pair closer to l first, (0,1) and (0,3) (1 from l), step
        o....       (1,1) and (1,3) ((0,2) is on l, where the mirror image steps too).  But
        .o...       (1,1) is next to (1,0), as far from m, which may be moving onto it (in the
                    traces it is: its Look was in C(0), its partner has joined m); (0,2) is
    next to (0,3): every free step of (0,1) is level-contested (R15's test), and so is (0,3)'s.
    (1,0)'s step (2,0) is next to no robot 3 from m.  R22: the pair (1,0), (1,4) goes first,
    by its uncontested steps (2,0), (2,4)."""
    R = Configuration({(2, 2): 2, (0, 1): 1, (0, 3): 1, (1, 0): 1, (1, 4): 1})
    ctx = Ctx(R, dict(GatheringRepairedModel({"repairs": 22}).options))
    assert ctx.symmetry == "reflection" and ctx.axis.axis == "horizontal"
    assert [level_contested(ctx, v, (2, 2)) for v in [(0, 1), (0, 3), (1, 0), (1, 4)]] == [True, True, False, False]
    p = GatheringRepairedModel({"repairs": 21}).plan(R)
    q = GatheringRepairedModel({"repairs": 22}).plan(R)
    assert p.rule == q.rule == "final-I1-sym-line" and p.target == q.target == (2, 2)
    assert p.movers == {(0, 1): [[(1, 1)], [(0, 2)]], (0, 3): [[(1, 3)], [(0, 2)]]}
    assert q.movers == {(1, 0): [[(2, 0)], [(1, 1)]], (1, 4): [[(2, 4)], [(1, 3)]]}


def test_r23_case1_lets_the_other_robots_go_when_every_candidate_is_blocked():
    """C(0) of R23's motivating configuration (I2, asymmetric, disconnected step-graph: the
    min-max nodes (1,2), (2,1), (3,0), k = 3, the target * = (2,1) the central one):
        .....
        ...o.       Case 1: the interior robots of IR are (1,0) and (3,2); each step of
        ..ooo       (1,0) ((1,1), (2,0)) and of (3,2) ((2,2), (3,1)) holds a robot, so R9
        .o*o.       keeps the paper's order (distance, view): (1,0) steps onto (1,1), a
        ooo..       multiplicity off the target, 4 from (4,2) (more than k).
    R23 (R18's rule, in an asymmetric configuration): the other robots with a free step may move,
    closest first; (1,1), (2,0), (2,2), (3,1) are next to the free target, and the view takes
    (1,1), which steps onto it."""
    R = C("0,0 1,0 1,1 2,0 2,2 3,1 3,2 3,3 4,2")
    ctx = Ctx(R, dict(GatheringRepairedModel({"repairs": 23}).options))
    assert ctx.symmetry == "asymmetric" and sorted(ctx.ir_interior()) == [(1, 0), (3, 2)]
    assert all(blocked(ctx, v, (2, 1)) for v in ctx.ir_interior())
    p = GatheringRepairedModel({"repairs": 22}).plan(R)
    q = GatheringRepairedModel({"repairs": 23}).plan(R)
    assert p.rule == q.rule == "I2-ds-case1" and p.target == q.target == (2, 1)
    assert p.movers == {(1, 0): [[(1, 1)], [(2, 0)]]}
    assert q.movers == {(1, 1): [[(2, 1)]]}
def test_r24_the_lone_breaker_goes_instead_of_a_level_contested_selection():
    """R24 in its motivating state (the Look at which R1-R23 lose).  I2, asymmetric, m = (2,2):
        ..o.o
        .o.o.       R1-R21: R14's corners (1,1), (1,3), (3,1), (3,3) of the box centred at m
        ..2..       first, the interior ones (1,1), (3,3) of IR, and the view picks (3,3),
        .o.o.       whose steps (2,3), (3,2) are next to (2,4), (3,1), as far from m.  Every
        o....       robot 2 from m is level-contested; (2,4) alone breaks the mirror symmetry
    in x = y (its image (4,2) is free): the pending partner of a pair whose other robot has
    joined m (in the trace of ``0,0 1,1 1,3 2,0 2,1 2,4 3,1 3,3 4,4`` it is pending onto (2,3),
    since an I4 look).  R24 moves (2,4), whatever R14 says."""
    before, after = GatheringRepairedModel({"repairs": 23}), GatheringRepairedModel({"repairs": 24})
    R = Configuration({(0, 0): 1, (1, 1): 1, (1, 3): 1, (2, 2): 2, (2, 4): 1, (3, 1): 1, (3, 3): 1, (4, 4): 1})
    p, q = before.plan(R), after.plan(R)
    assert p.rule == q.rule == "final-I2"
    assert p.movers == {(3, 3): [[(2, 3)], [(3, 2)]]}
    assert q.movers == {(2, 4): [[(2, 3)]]}
    ctx = Ctx(R, dict(after.options))
    assert [v for v in ctx.nodes if lone_mirror_breaker(ctx, v, (2, 2))] == [(2, 4)]
    assert all(level_contested(ctx, v, (2, 2)) for v in ctx.nodes if abs(v[0] - 2) + abs(v[1] - 2) == 2)


def test_r24_keeps_the_paragraphs_choice_otherwise():
    """R24 changes nothing (a) when the lone breaker is not as far from m as the selection: the
    state above with (2,4) on (3,4) (the paragraph's (3,3) is still level-contested, its steps
    (2,3), (3,2) next to (1,3), (3,1); (3,4) alone breaks x = y but is 3 from m, so (3,3) stays);
    (b) in a symmetric configuration, since R24's clause needs an asymmetric one: I3, line
    x + y = 4, (0,0), (0,2), (1,3), (2,4), (4,4) and m (2,2), the pair (0,2),
    (2,4) selected, each step next to (1,3), which is pending in some executions and the pair
    in others (specs/repairs.md, R24: the line-robot clause that was dropped); (c) when some
    robot as far from m has a step of its own: `0,0 0,2 1,1 1,3 m 3,1 3,4 4,3` (I2), the
    paragraph's (1,1) is level-contested and (0,2) alone breaks x = y, but (1,3), (3,1) have the
    free steps (2,3), (3,2); in the trace of ``0,0 0,1 0,2 1,0 1,3 2,0 3,1 3,4 4,3`` (0,2) has
    just arrived and (1,1) is pending onto (1,2), (0,2)'s only step."""
    before, after = GatheringRepairedModel({"repairs": 23}), GatheringRepairedModel({"repairs": 24})
    for cells in ({(0, 0): 1, (1, 1): 1, (1, 3): 1, (2, 2): 2, (3, 4): 1, (3, 1): 1, (3, 3): 1, (4, 4): 1},
                  {(0, 0): 1, (0, 2): 1, (1, 3): 1, (2, 2): 2, (2, 4): 1, (4, 4): 1},
                  {(0, 0): 1, (0, 2): 1, (1, 1): 1, (1, 3): 1, (2, 2): 2, (3, 1): 1, (3, 4): 1, (4, 3): 1}):
        R = Configuration(cells)
        p, q = before.plan(R), after.plan(R)
        assert (p.rule, p.target, p.movers) == (q.rule, q.target, q.movers)


# R25's losing state: asymmetric I1, m = (2,2) (four robots on it), five robots off it
R25_STATE = {(0, 2): 1, (1, 0): 1, (1, 1): 1, (2, 0): 1, (2, 2): 2, (4, 3): 1}


def test_r25_the_middle_robot_goes_instead_of_a_level_contested_selection():
    """R25 in its motivating state (the Look at which R1-R24 lose).  I1, asymmetric, m = (2,2):
        .....
        ....o       (0,2), (1,1), (2,0) are 2 from m; the only free step of (2,0) is (2,1)
        o.2..       and that of (0,2) is (1,2), both next to (1,1), whose two steps are those
        .o...       two nodes: every robot 2 from m is level-contested, none alone breaks a
        .oo..       mirror symmetry through m (R24 does nothing).  R1-R24 pick (2,0) by the
    view; in the trace of ``0,2 1,0 1,1 2,0 2,2 2,4 3,3 4,2 4,3`` (1,1) is pending onto (2,1)
    since its ``I1-sym-diagonal`` look (its partner (3,3) has joined m).  R25 moves (1,1), the
    robot next to the steps of both others."""
    before, after = GatheringRepairedModel({"repairs": 24}), GatheringRepairedModel({"repairs": 25})
    R = Configuration(R25_STATE)
    p, q = before.plan(R), after.plan(R)
    assert p.rule == q.rule == "final-I1-asym"
    assert p.movers == {(2, 0): [[(2, 1)]]}
    assert set(q.movers) == {(1, 1)}
    ctx = Ctx(R, dict(after.options))
    level = [(0, 2), (1, 1), (2, 0)]
    assert all(level_contested(ctx, v, (2, 2)) for v in level)
    assert not any(lone_mirror_breaker(ctx, v, (2, 2)) for v in ctx.nodes)
    # the reflection in x + y = 4 maps (1,0) onto (4,3) and each robot 2 from m onto a free node
    assert half_pairs_level(ctx, (2, 2), 2)
    assert middle_of_level(ctx, (2, 2), level) == (1, 1)


def test_r25_is_invariant_under_the_grid_symmetries():
    """The plan of R25's state, computed directly on each of its eight images (and a
    translate), moves the image of (1,1) towards the image of m."""
    model = GatheringRepairedModel({"repairs": 25})
    R = Configuration(R25_STATE)
    for g in SYMMETRIES:
        phi = lambda v: (g(v)[0] + 3, g(v)[1] - 2)  # noqa: E731
        q = model.plan(R.map(g, (3, -2)))
        assert q.rule == "final-I1-asym" and q.target == phi((2, 2))
        assert set(q.movers) == {phi((1, 1))}


def test_r25_keeps_the_paragraphs_choice_otherwise():
    """R25 changes nothing (a) in the asymmetric I2 finalisation: R25's state with (4,3) on
    (4,4) is I2 (``final-I2``), and (1,1) is chosen there already; (b) when a robot as far from m
    has a step of its own: R25's state with (0,2) on (0,3), 3 from m, so that (1,1)'s step (1,2)
    is next to no robot as far: (1,1) is not level-contested; (c) when the level is not the rest
    of mirror pairs: (2,4), (3,3), (4,2) 2 from m, (1,0) and (3,4) farther, every robot of the
    level level-contested and (3,3) the middle one, but no reflection through m maps (1,0) and
    (3,4) onto robots.  That state is reached from ``0,2 1,0 1,1 2,0 2,1 2,4 3,3 3,4 4,2`` with
    (2,4) pending onto (2,3) since an ``I1-sym-rotation`` look (a half-turn pair, not a mirror
    one); moving (3,3) there, the first version of R25 (without the pairs' test) turned that
    configuration and ten others of the 5x5 sweep into violations."""
    before, after = GatheringRepairedModel({"repairs": 24}), GatheringRepairedModel({"repairs": 25})
    rules = []
    for cells in ({(0, 2): 1, (1, 0): 1, (1, 1): 1, (2, 0): 1, (2, 2): 2, (4, 4): 1},
                  {(0, 3): 1, (1, 0): 1, (1, 1): 1, (2, 0): 1, (2, 2): 2, (4, 3): 1},
                  {(1, 0): 1, (2, 4): 1, (3, 3): 1, (3, 4): 1, (4, 2): 1, (2, 2): 2}):
        R = Configuration(cells)
        p, q = before.plan(R), after.plan(R)
        assert (p.rule, p.target, p.movers) == (q.rule, q.target, q.movers)
        rules.append(p.rule)
    assert rules == ["final-I2", "final-I1-asym", "final-I1-asym"]
    ctx = Ctx(Configuration(cells), dict(after.options))
    assert middle_of_level(ctx, (2, 2), [(2, 4), (3, 3), (4, 2)]) == (3, 3)
    assert not half_pairs_level(ctx, (2, 2), 2)
def test_r26_the_lone_breaker_goes_first_though_a_robot_as_far_shares_its_step():
    """R26 in the two states at which R1-R24 lose (I2 finalisation, m = (2,2), asymmetric).
        ....o        ....o
        .o...        .o..o      Left (group A; R26's motivating trace): the I3 Case 1 pair
        ..2..        o.2..      (0,2), (2,0) was sent; (0,2) has joined m, (2,0) may still be
        o..o.        .....      pending onto (2,1).  It alone breaks x = y, but (3,1), as far,
        oo...        o.o..      has (2,1) on its shortest path, so R16's lone pending robot
    excludes it and R1-R24 move the interior robot (0,1), then (1,0) restores x = y and the
    interior (1,1), with both steps next to the pair, is sent onto (2,1).  R26 moves (2,0).
    Right (group B): the I4 orbit pair (1,3), (3,1) was sent, (3,1) has joined m; (1,3), which
    may be pending onto (2,3), alone breaks the half-turn about m (no mirror symmetry, so R18's
    tests do not see it): R1-R24 move (3,4), R26 moves (1,3)."""
    left = Configuration({(0, 0): 1, (0, 1): 1, (1, 0): 1, (1, 3): 1, (2, 0): 1, (2, 2): 2, (3, 1): 1, (4, 4): 1})
    right = Configuration({(0, 0): 1, (0, 2): 1, (1, 0): 1, (1, 3): 1, (2, 2): 2, (3, 4): 1, (4, 2): 1, (4, 4): 1})
    before, after = GatheringRepairedModel({"repairs": 25}), GatheringRepairedModel({"repairs": 26})
    for R, old, new, lone in ((left, {(0, 1): [[(0, 2)], [(1, 1)]]}, {(2, 0): [[(2, 1)]]}, (2, 0)),
                              (right, {(3, 4): [[(2, 4)], [(3, 3)]]}, {(1, 3): [[(2, 3)], [(1, 2)]]}, (1, 3))):
        p, q = before.plan(R), after.plan(R)
        assert p.rule == q.rule == "final-I2"
        assert (p.movers, q.movers) == (old, new)
        ctx = Ctx(R, dict(after.options))
        assert ctx.symmetry == "asymmetric" and not lone_pending_robot(ctx, lone, (2, 2))
        assert [v for v in ctx.nodes if lone_breaker_pending(ctx, v, (2, 2))] == [lone]
    ctx = Ctx(left, dict(after.options))
    assert lone_mirror_breaker(ctx, (2, 0), (2, 2)) and not lone_half_turn_breaker(ctx, (2, 0), (2, 2))
    ctx = Ctx(right, dict(after.options))
    assert lone_half_turn_breaker(ctx, (1, 3), (2, 2)) and not lone_mirror_breaker(ctx, (1, 3), (2, 2))


def test_r26_keeps_the_paragraphs_choice_in_a_symmetric_configuration():
    """R26 needs an asymmetric configuration: in `0,0 0,2 2,0 m 2,4 3,1 4,2 4,4` (I3, line
    x + y = 4) (3,1) alone breaks x = y and the half-turn, but it is on the configuration's own
    line, and sending it (a first version without the condition) broke two I1 configurations
    of the seeded 5x5 samples (`0,0 0,1 0,3 1,0 1,4 2,1 3,0 4,3 4,4`: the pair (0,2), (2,4) is
    the paragraph's, one of them pending)."""
    R = Configuration({(0, 0): 1, (0, 2): 1, (2, 0): 1, (2, 2): 2, (2, 4): 1, (3, 1): 1, (4, 2): 1, (4, 4): 1})
    before, after = GatheringRepairedModel({"repairs": 25}), GatheringRepairedModel({"repairs": 26})
    ctx = Ctx(R, dict(after.options))
    assert ctx.symmetry == "reflection"
    assert lone_mirror_breaker(ctx, (3, 1), (2, 2)) and lone_half_turn_breaker(ctx, (3, 1), (2, 2))
    assert not lone_breaker_pending(ctx, (3, 1), (2, 2))
    p, q = before.plan(R), after.plan(R)
    assert (p.rule, p.movers) == (q.rule, q.movers) == ("final-I3", {(0, 2): [[(1, 2)]], (2, 4): [[(2, 3)]]})


def test_r26_not_when_a_rival_on_the_line_of_the_broken_reflection_shares_the_step():
    """R26's exception: in `0,2 0,4 1,1 m 3,4 4,0 4,3` (I2, m = (2,2) holding three robots)
    (0,2) alone breaks x = y (and x + y = 4), but (1,1), as far from m and on the line x = y,
    has (0,2)'s step (1,2) on its path; in the trace of `0,0 0,3 0,4 1,0 2,0 3,0 4,0 4,3 4,4`
    (1,1) looked while (0,2) was still on (0,1) and is pending onto (1,2).  The paragraph's
    choice stands."""
    R = Configuration({(0, 2): 1, (0, 4): 1, (1, 1): 1, (2, 2): 3, (3, 4): 1, (4, 0): 1, (4, 3): 1})
    before, after = GatheringRepairedModel({"repairs": 25}), GatheringRepairedModel({"repairs": 26})
    ctx = Ctx(R, dict(after.options))
    assert ctx.symmetry == "asymmetric" and lone_mirror_breaker(ctx, (0, 2), (2, 2))
    assert not lone_breaker_pending(ctx, (0, 2), (2, 2))
    p, q = before.plan(R), after.plan(R)
    assert (p.rule, p.movers) == (q.rule, q.movers) == ("final-I2", {(3, 4): [[(2, 4)], [(3, 3)]]})


def test_r27_the_pair_goes_instead_of_the_line_robot_between_it():
    """R27 in the state at which R1-R26 lose on its motivating configuration (I3, line x = y,
    m = (2,2) holding four robots):
        ....o
        .....       the paragraph's robot is the line robot (1,1); its steps (1,2), (2,1) are
        o.4..       each next to one robot as far from m, (0,2) and (2,0), whose only step it is.
        .o...       In the trace (0,2) has been pending onto (1,2) since the I4 Look that sent
        o.o..       the orbit (0,2), (2,0), (2,4), (4,2); the symmetric snapshot cannot say
    which of the pair it is.  R27 moves the pair.  Not where a step of the line robot is next to
    a second robot as far: the 10-robot `0,0 0,2 1,1x2 1,3 2,0 2,2 2,3 3,1 3,2` (m = (1,1); (1,2)
    is next to (0,2) and (1,3)), where moving the pair (a first version without that condition)
    broke six configurations of the 10-robot 4x4 box."""
    before, after = GatheringRepairedModel({"repairs": 26}), GatheringRepairedModel({"repairs": 27})
    R = Configuration({(0, 0): 1, (0, 2): 1, (1, 1): 1, (2, 0): 1, (2, 2): 4, (4, 4): 1})
    p, q = before.plan(R), after.plan(R)
    assert p.rule == q.rule == "final-I3"
    assert p.movers == {(1, 1): [[(1, 2), (2, 1)]]}
    assert q.movers == {(0, 2): [[(1, 2)]], (2, 0): [[(2, 1)]]}
    ctx = Ctx(R, dict(after.options))
    assert pair_before_line_robot(ctx, (2, 2), [(1, 1)]) == [(0, 2), (2, 0)]
    assert pair_before_line_robot(ctx, (2, 2), [(0, 2), (2, 0)]) == [(0, 2), (2, 0)]
    S = Configuration({(0, 0): 1, (0, 2): 1, (1, 1): 2, (1, 3): 1, (2, 0): 1, (2, 2): 1, (2, 3): 1, (3, 1): 1, (3, 2): 1})
    p, q = before.plan(S), after.plan(S)
    assert (p.rule, p.movers) == (q.rule, q.movers) == ("final-I3", {(2, 2): [[(1, 2), (2, 1)]]})
def test_r28_the_pending_corner_of_a_half_moved_pair_goes_first():
    """R28 in its motivating state (the Look at which R1-R24 lose).  I2, asymmetric, m = (2,2):
        o.o.o
        .o...       R14 sent the corner pair (1,0), (1,4) of the box m + (+-1, +-2) from the
        ..2.o       state symmetric in y = 2; (1,4) has reached (2,4), (1,0) is still pending
        .o...       onto (2,0).  R1-R24: the closest robot (1,1), 2 from m, steps onto (2,1)
        o.o.o       (or (1,2)); once (1,0) is on (2,0) its only step is (2,1).  (1,0) is 3
    from m, farther than R18's restorers may be.  R28: (1,0) stands on a corner whose mirror
    corner (1,4) is free, the other two corners (3,0), (3,4) hold robots, and its step (2,0)
    restores the symmetry in y = 2, and with (2,4)'s robot back on (1,4) the finalisation sends
    the pair (1,0), (1,4): it goes, by that step.  The same state with (3,2) still out (R1-R24:
    (3,2) onto m, which does not cross the corner's way: R1-R24's choice is kept), and the
    losing state of ``0,0 0,4 1,0 1,3 1,4 2,0 3,0 3,1 3,3 3,4 4,2`` ((1,4) has reached (1,3),
    (1,0) is pending onto (1,1), R1-R24 send (3,1) onto (2,1)) too."""
    before, after = GatheringRepairedModel({"repairs": 27}), GatheringRepairedModel({"repairs": 28})
    m = (2, 2)
    cases = [("0,0 0,4 1,0 1,1 1,3 2,4 3,0 3,4 4,2", "final-I2", (1, 0), (2, 0), {(1, 1): [[(2, 1)], [(1, 2)]]}),
             ("0,0 0,4 1,0 1,3 3,0 3,1 3,3 3,4 4,2", "final-I2", (1, 0), (1, 1), {(3, 1): [[(2, 1)], [(3, 2)]]})]
    for text, rule, corner, step, old in cases:
        R = Configuration({**{v: 1 for v in C(text).nodes}, m: 2})
        p, q = before.plan(R), after.plan(R)
        assert p.rule == q.rule == rule
        assert p.movers == old
        if old == {(3, 2): [[(2, 2)]]}:
            assert q.movers == old  # the step onto m crosses nobody's way
            continue
        assert list(q.movers) == [corner] and q.movers[corner][0] == [step]
        ctx = Ctx(R, dict(after.options))
        ctx.overrides = dict(after.OVERRIDES)
        assert [v for v in ctx.nodes if half_moved_corner(ctx, v, m)] == [corner]


def test_r28_keeps_the_paragraphs_choice_otherwise():
    """R28 changes nothing (a) in the symmetric state before the pair moves (the motivating
    state with (1,4) still on its corner: R14's pair (1,0), (1,4) goes, as under R1-R24), (b)
    when the other two corners are not both held (the first state of the test above with (3,0)
    on (3,1): no box is left), and (c) at a corner of a square box: the state of the 12-robot
    ``0,0 0,1 0,3 1,0 1,1 1,4 3,0 3,1 3,4 4,0 4,3 4,4`` (m = (2,2)) in which (4,0) faces the free
    corner (0,4) of the 5x5 box, (1,4) would restore the diagonal x = y, and R1-R24 send (3,0);
    no robot ever stood on (0,4) there, and moving (4,0) broke that configuration; and (d) in
    the I1 classes: the half-turn state of ``0,0 1,0 1,2 1,3 1,4 2,2 3,0 3,1 3,4 4,4`` ((1,0)
    has reached (1,1), (3,4) is pending onto (3,3)), where the same test fires but, in other
    I1 configurations, on robots that never had a partner (specs/repairs.md, R28)."""
    before, after = GatheringRepairedModel({"repairs": 27}), GatheringRepairedModel({"repairs": 28})
    m = (2, 2)
    for text in ("0,0 0,4 1,0 1,1 1,3 1,4 3,0 3,2 3,4 4,2", "0,0 0,4 1,0 1,1 1,3 2,4 3,1 3,4 4,2",
                 "0,0 0,1 0,3 1,0 1,4 3,0 3,4 4,0 4,3 4,4", "0,0 1,1 1,3 1,4 3,0 3,1 3,4 4,4"):
        R = Configuration({**{v: 1 for v in C(text).nodes}, m: 2})
        p, q = before.plan(R), after.plan(R)
        assert (p.rule, p.target, p.movers) == (q.rule, q.target, q.movers)
        ctx = Ctx(R, dict(after.options))
        ctx.overrides = dict(after.OVERRIDES)
        assert not any(half_moved_corner(ctx, v, m) for v in ctx.nodes) or text == "0,0 1,1 1,3 1,4 3,0 3,1 3,4 4,4"


# R29's losing state: (1,0) of the corner orbit (1,0), (3,4) has reached (1,1), (3,4) may be pending
R29_STATE = "0,0 1,1 1,3 1,4 3,0 3,1 3,4 4,4"


def test_r29_the_step_off_the_half_moved_corners_way_first():
    """R29 in its motivating state (the Look at which R1-R28 lose).  I1, asymmetric, m = (2,2):
        .o.oo
        .o...       R14 sent the half-turn corner orbit (1,0), (3,4) of the box m + (+-1, +-2)
        ..2..       from the state symmetric under the half-turn; (1,0) has reached (1,1), (3,4)
        .o.o.       is still pending onto (3,3).  R1-R28: the closest robot (1,3), 2 from m,
        o..o.       steps first to (2,3), on the corner's way from (3,3) to m, where (3,4)'s
    partner (1,1) in the half-turn state that follows sends it.  R29: (3,4) is the one robot
    whose free step (3,3) restores the half-turn (its partner corner (1,0) free, (3,0), (1,4)
    held, and with (1,1)'s robot back on (1,0) the rotational finalisation sends the pair), so
    (1,3)'s step (2,3) on its way comes after (1,2), off it; who moves is unchanged."""
    before, after = GatheringRepairedModel({"repairs": 28}), GatheringRepairedModel({"repairs": 29})
    m = (2, 2)
    R = Configuration({**{v: 1 for v in C(R29_STATE).nodes}, m: 2})
    p, q = before.plan(R), after.plan(R)
    assert p.rule == q.rule == "final-I1-asym"
    assert p.movers == {(1, 3): [[(2, 3)], [(1, 2)]]}
    assert q.movers == {(1, 3): [[(1, 2)], [(2, 3)]]}
    ctx = Ctx(R, dict(after.options))
    ctx.overrides = dict(after.OVERRIDES)
    corners = {v: restoring_corner_steps(ctx, v, m, half_turn_only=True) for v in ctx.nodes}
    assert {v: ws for v, ws in corners.items() if ws} == {(3, 4): {(3, 3)}}


def test_r29_is_invariant_under_the_grid_symmetries():
    """The plan of R29's state, computed directly on each of its eight images (and a
    translate), sends the image of (1,3) first to the image of (1,2)."""
    model = GatheringRepairedModel({"repairs": 29})
    R = Configuration({**{v: 1 for v in C(R29_STATE).nodes}, (2, 2): 2})
    for g in SYMMETRIES:
        phi = lambda v: (g(v)[0] + 3, g(v)[1] - 2)  # noqa: E731
        q = model.plan(R.map(g, (3, -2)))
        assert q.rule == "final-I1-asym" and q.target == phi((2, 2))
        assert q.movers == {phi((1, 3)): [[phi((1, 2))], [phi((2, 3))]]}


def test_r29_keeps_the_plans_otherwise():
    """R29 changes nothing (a) in the half-turn states around its state (the orbit (1,0), (3,4)
    before it moves; both corners moved, (1,1) and (3,3)): the rotational finalisation is not
    asymmetric; (b) where the half-moved corner is a mirror one (the I1 state of the three R1
    configurations of the 10-12-robot samples, ``0,1 1,0 1,1 1,2 1,3 1,4 2,0 2,4 3,0 3,3 3,4
    4,1``: (1,0) of the pair (1,0), (3,0) has reached (1,1), (3,0) is pending; R29 with the mirror
    pairs too broke two 10-robot lines, specs/repairs.md, R29, version 3); (c) in I2 (R28's
    state, where R28 sends the corner itself)."""
    before, after = GatheringRepairedModel({"repairs": 28}), GatheringRepairedModel({"repairs": 29})
    m = (2, 2)
    for text, lam in (("0,0 1,0 1,3 1,4 3,0 3,1 3,4 4,4", 2), ("0,0 1,1 1,3 1,4 3,0 3,1 3,3 4,4", 2),
                      ("0,1 1,1 4,1 3,0 1,3 3,3 1,4 2,4 3,4", 3), ("0,0 0,4 1,0 1,1 1,3 2,4 3,0 3,4 4,2", 2)):
        R = Configuration({**{v: 1 for v in C(text).nodes}, m: lam})
        p, q = before.plan(R), after.plan(R)
        assert (p.rule, p.target, p.movers) == (q.rule, q.target, q.movers)


# R30's losing state: (1,3) of the mirror pair (1,1), (1,3) has joined m, (1,1) may be pending
R30_STATE = "0,2 1,0 1,1 1,4 2,0 2,4 4,1 4,3"


def test_r30_the_sent_mirror_partner_goes_first():
    """R30 in its motivating state (the Look at which R1-R29 lose).  I1, asymmetric, m = (2,2):
        .oo..
        ....o       the finalisation sent the pair (1,1), (1,3) from the state symmetric in
        o.2..       y = 2; (1,3) has joined m, (1,1) may be pending onto (2,1).  (1,1) alone
        .o..o       breaks y = 2, but each of its steps is on the shortest path of a robot as far
        .oo..       ((2,0) for (2,1), (0,2) for (1,2)), so R16 does not count it as the lone
    pending robot, and R1-R29 take (2,4); once it has joined m no robot alone breaks a symmetry
    and (2,0) is sent onto (2,1).  R30: with (1,3) put back the symmetric finalisation sends
    (1,1) and (1,3), so (1,1) goes first."""
    before, after = GatheringRepairedModel({"repairs": 29}), GatheringRepairedModel({"repairs": 30})
    m = (2, 2)
    R = Configuration({**{v: 1 for v in C(R30_STATE).nodes}, m: 2})
    p, q = before.plan(R), after.plan(R)
    assert p.rule == q.rule == "final-I1-asym"
    assert p.movers == {(2, 4): [[(2, 3)]]}
    assert q.movers == {(1, 1): [[(2, 1)], [(1, 2)]]}
    ctx = Ctx(R, dict(after.options))
    ctx.overrides = dict(after.OVERRIDES)
    assert [v for v in ctx.nodes if v != m and sent_mirror_partner(ctx, v, m)] == [(1, 1)]


def test_r30_is_invariant_under_the_grid_symmetries():
    """The plan of R30's state, computed directly on each of its eight images (and a
    translate), moves the image of (1,1) only."""
    model = GatheringRepairedModel({"repairs": 30})
    R = Configuration({**{v: 1 for v in C(R30_STATE).nodes}, (2, 2): 2})
    for g in SYMMETRIES:
        phi = lambda v: (g(v)[0] + 3, g(v)[1] - 2)  # noqa: E731
        q = model.plan(R.map(g, (3, -2)))
        assert q.rule == "final-I1-asym" and q.target == phi((2, 2))
        assert set(q.movers) == {phi((1, 1))}


def test_r30_keeps_the_plans_otherwise():
    """R30 changes nothing (a) in the symmetric state before the pair moves (R30's state with
    (1,3) still out: the finalisation sends (1,1), (1,3), as under R1-R29), (b) once another
    robot has left its mirror place (R30's state with (2,4) on (2,3): no robot alone breaks
    y = 2), and (c) in I2 (R28's state)."""
    before, after = GatheringRepairedModel({"repairs": 29}), GatheringRepairedModel({"repairs": 30})
    m = (2, 2)
    for text in ("0,2 1,0 1,1 1,3 1,4 2,0 2,4 4,1 4,3", "0,2 1,0 1,1 1,4 2,0 2,3 4,1 4,3",
                 "0,0 0,4 1,0 1,1 1,3 2,4 3,0 3,4 4,2"):
        R = Configuration({**{v: 1 for v in C(text).nodes}, m: 2})
        p, q = before.plan(R), after.plan(R)
        assert (p.rule, p.target, p.movers) == (q.rule, q.target, q.movers)


# R31's losing state: (3,0) of the mirror corner pair (1,0), (3,0) has reached (3,1), (1,0) may be pending
R31_STATE = "0,1 1,0 1,3 1,4 3,1 3,3 3,4 4,1"


def test_r31_the_step_off_the_half_moved_mirror_corners_way_first():
    """R31 in its motivating state (the Look at which R1-R30 lose).  I1, asymmetric, m = (2,2)
    holding 3:
        .o.o.
        .o.o.       the finalisation sent the corner pair (1,0), (3,0) of the box m + (+-1, +-2)
        ..3..       from the state symmetric in x = 2; (3,0) has reached (3,1), (1,0) is still
        o..oo       pending onto (1,1).  R1-R30: the closest robot (1,3), 2 from m, steps first
        .o...       to (1,2) (R13: the nearest rival of (2,3), (3,3), is 1 away, those of (1,2)
    2), on the corner's way from (1,1) to m, where (1,0)'s stale move and the pair's next step
    meet.  R31: (1,0) is the one pending corner of a mirror pair across x = 2 lying close to it
    (|a| = 1 < |b| = 2), the state with it on (1,1) is of class I1, so (1,3) takes (2,3) first;
    who moves is unchanged.  The same in the 12-robot R1 state (the one of R29's test), where
    (3,0) of the pair is pending onto (3,1) and (3,3) takes (2,3) before (3,2)."""
    before, after = GatheringRepairedModel({"repairs": 30}), GatheringRepairedModel({"repairs": 31})
    m = (2, 2)
    R = Configuration({**{v: 1 for v in C(R31_STATE).nodes}, m: 3})
    p, q = before.plan(R), after.plan(R)
    assert p.rule == q.rule == "final-I1-asym"
    assert p.movers == {(1, 3): [[(1, 2)], [(2, 3)]]}
    assert q.movers == {(1, 3): [[(2, 3)], [(1, 2)]]}
    ctx = Ctx(R, dict(after.options))
    ctx.overrides = dict(after.OVERRIDES)
    corners = {v: close_mirror_corner_steps(ctx, v, m) for v in ctx.nodes}
    assert {v: ws for v, ws in corners.items() if ws} == {(1, 0): {(1, 1)}}
    R = Configuration({**{v: 1 for v in C("0,1 1,1 4,1 3,0 1,3 3,3 1,4 2,4 3,4").nodes}, m: 3})
    p, q = before.plan(R), after.plan(R)
    assert p.movers == {(3, 3): [[(3, 2)], [(2, 3)]]} and q.movers == {(3, 3): [[(2, 3)], [(3, 2)]]}


def test_r31_is_invariant_under_the_grid_symmetries():
    """The plan of R31's state, computed directly on each of its eight images (and a
    translate), sends the image of (1,3) first to the image of (2,3)."""
    model = GatheringRepairedModel({"repairs": 31})
    R = Configuration({**{v: 1 for v in C(R31_STATE).nodes}, (2, 2): 3})
    for g in SYMMETRIES:
        phi = lambda v: (g(v)[0] + 3, g(v)[1] - 2)  # noqa: E731
        q = model.plan(R.map(g, (3, -2)))
        assert q.rule == "final-I1-asym" and q.target == phi((2, 2))
        assert q.movers == {phi((1, 3)): [[phi((2, 3))], [phi((1, 2))]]}


def test_r31_keeps_the_plans_otherwise():
    """R31 changes nothing (a) where the corner's arrival leaves class I1: the state of the
    10-robot line ``0,0 0,1 0,2 1,0 1,1 1,2 2,0 3,1 4,0 4,2`` (m = (2,1); (4,0) of the pair
    (4,0), (4,2) across y = 1 has reached (3,0), (4,2) is pending onto (3,2); with it there the
    configuration is of class I3; R29's version 3, without this test, sent (1,2) onto (1,1) and
    broke that line), and (b) in I2 (R28's state)."""
    before, after = GatheringRepairedModel({"repairs": 30}), GatheringRepairedModel({"repairs": 31})
    for text, m, lam in (("0,0 0,1 0,2 1,0 1,2 3,0 4,2", (2, 1), 3),
                         ("0,0 0,4 1,0 1,1 1,3 2,4 3,0 3,4 4,2", (2, 2), 2)):
        R = Configuration({**{v: 1 for v in C(text).nodes}, m: lam})
        p, q = before.plan(R), after.plan(R)
        assert (p.rule, p.target, p.movers) == (q.rule, q.target, q.movers)
    ctx = Ctx(Configuration({**{v: 1 for v in C("0,0 0,1 0,2 1,0 1,2 3,0 4,2").nodes}, (2, 1): 3}),
              dict(after.options))
    ctx.overrides = dict(after.OVERRIDES)
    assert {v: close_mirror_corner_steps(ctx, v, (2, 1)) for v in ctx.nodes}[(4, 2)] == {(3, 2)}


# R12's second motivating configuration: the I1 part (R8 no longer overrides R11's order)
R12_I1 = "0,0 0,2 1,0 1,1 2,0 2,1 2,2 4,0 4,2"


def test_r12_repairs_its_i1_configuration():
    R = C(R12_I1)
    assert verdict(GatheringRepairedModel({"repairs": 11}), R) == "violation"
    assert verdict(GatheringRepairedModel({"repairs": 12}), R) == "verified"


# The motivating configuration of each change from R7 on (specs/repairs.md; the seeded 5x5 sample)
MOTIVATING = {
    7: "0,0 1,0 1,2 1,3 2,0 2,4 3,2 3,3 4,0",
    8: "0,1 0,2 1,0 1,1 1,3 1,4 2,0 3,1 4,1",
    9: "0,0 1,0 1,1 2,0 2,2 3,1 3,3 4,3 4,4",
    10: "0,1 0,3 1,0 1,3 2,0 3,0 3,2 3,4 4,3",
    11: "0,0 0,1 0,2 1,1 2,0 2,1 3,1 4,0 4,2",
    12: "0,1 0,2 1,0 1,3 1,4 2,0 2,2 3,1 4,1",
    13: "0,1 1,0 1,2 1,4 2,1 2,2 3,0 3,4 4,1",
    14: "0,0 0,4 1,2 2,0 2,1 2,3 2,4 4,0 4,4",
    15: "0,0 0,2 1,0 1,1 2,1 2,4 3,0 4,0 4,2",
    16: "0,0 0,1 0,3 0,4 1,0 2,0 3,0 4,0 4,4",
    17: "0,0 0,1 1,0 1,1 1,2 1,4 2,1 2,2 4,1",
    18: "0,0 0,1 0,2 1,0 2,0 2,1 2,2 3,4 4,3",
    19: "0,1 1,0 1,1 1,2 2,0 2,3 3,1 3,3 4,2",
    20: "0,1 0,2 1,0 2,0 2,2 2,4 3,4 4,2 4,3",
    21: "0,0 0,2 1,1 2,0 2,2 2,4 3,3 4,2 4,4",
    22: "0,1 0,3 1,0 1,4 2,0 2,2 3,4 4,2 4,3",
    23: "0,0 1,0 1,1 2,0 2,2 3,1 3,2 3,3 4,2",
    24: "0,0 1,1 1,3 2,0 2,1 2,4 3,1 3,3 4,4",
    25: "0,2 1,0 1,1 2,0 2,2 2,4 3,3 4,2 4,3",
    26: "0,0 0,1 0,2 1,0 1,3 2,0 2,2 3,1 4,4",
    27: "0,0 0,2 1,1 2,0 2,1 2,4 3,3 4,2 4,4",
    28: "0,0 0,4 1,0 1,1 1,3 1,4 2,1 2,2 3,0 3,2 3,4 4,2",
    29: "0,0 1,0 1,2 1,3 1,4 2,2 3,0 3,1 3,4 4,4",
    30: "0,2 1,0 1,1 1,2 1,3 1,4 2,0 2,4 3,1 3,2 4,1 4,3",
    31: "0,1 0,2 1,0 1,1 1,3 1,4 2,0 3,0 3,3 3,4 4,1",
}


# For each change with a list of rules, the configurations whose exploration provides the states
# its plans are compared on (its motivating configuration; R11: and R1's; R12: and its I1 one)
EXPLORED = {11: [MOTIVATING[11], "0,0 0,1 0,2 1,0 1,1 1,3 2,0 2,1 3,1"], 12: [MOTIVATING[12], R12_I1],
            14: [MOTIVATING[14]], 15: [MOTIVATING[15]], 16: [MOTIVATING[16]], 17: [MOTIVATING[17]],
            18: [MOTIVATING[18]], 19: [MOTIVATING[19]], 20: [MOTIVATING[20]], 21: [MOTIVATING[21]],
            22: [MOTIVATING[22]], 23: [MOTIVATING[23]], 24: [MOTIVATING[24]],
            25: [MOTIVATING[25]],
            26: [MOTIVATING[26], "0,0 0,2 1,0 1,3 2,1 3,1 3,4 4,2 4,4"], 27: [MOTIVATING[27]],
            28: [MOTIVATING[28]], 29: [MOTIVATING[29]],
            30: [MOTIVATING[30]], 31: [MOTIVATING[31]]}

# A change whose plans carry a rule of their own (R21: final-no-target states become final-multi-minmax)
NEW_RULE = {21: "final-multi-minmax"}


@pytest.mark.parametrize("k", sorted(EXPLORED))
def test_a_change_alters_only_the_plans_of_its_rules(k):
    """What the incremental re-check of a committed sweep relies on (verifier.modelcheck.sweep.
    needs_recheck, benchmarks/recheck_sweep.py): change k's plan differs from that of the first
    k - 1 changes only where the latter fires one of change k's ``rules``, and (but for R17,
    which may leave the step off l out) under the same rule.  Checked on random symmetric and
    asymmetric configurations and on every state planned while exploring ``EXPLORED[k]``, some
    of which it does change.  R21's plans carry their own rule (``NEW_RULE``)."""
    rules = next(r["rules"] for r in REPAIRS if r["id"] == f"R{k}")
    rng = random.Random(k)
    before, after = GatheringRepairedModel({"repairs": k - 1}), GatheringRepairedModel({"repairs": k})
    cases = _symmetric_cases(rng, 150 if k == 11 else 100)
    for _ in range(60):
        cells = {(rng.randrange(5), rng.randrange(5)): rng.choice((1, 1, 1, 2)) for _ in range(rng.randrange(6, 12))}
        cases.append(Configuration(cells))
    for text in EXPLORED[k]:
        Checker(before, "async", options=dict(before.options)).run(C(text))
    cases += [Configuration({(x, y): lam for x, y, lam in key}) for key in before.planned()]
    differ = 0
    for R in cases:
        a, b = before.plan(R), after.plan(R)
        if (a.rule, a.target, a.movers) != (b.rule, b.target, b.movers):
            differ += 1
            assert a.rule in rules and (b.rule in (a.rule, NEW_RULE.get(k)) or k == 17)
    assert differ > 0


@pytest.mark.parametrize("k", sorted(MOTIVATING))
def test_every_motivating_configuration_verifies_with_every_change(k):
    """A later change (R12 amends R8) keeps what the earlier ones repair: with every change,
    and with the default number of changes when it includes change k."""
    assert verdict(GatheringRepairedModel({"repairs": len(REPAIRS)}), C(MOTIVATING[k])) == "verified"
    if k <= DEFAULT_REPAIRS:
        assert verdict(GatheringRepairedModel(), C(MOTIVATING[k])) == "verified"


@pytest.mark.parametrize("k", sorted(MOTIVATING))
def test_each_change_repairs_its_motivating_configuration(k):
    R = C(MOTIVATING[k])
    assert not admits_certificate(R)
    assert verdict(GatheringRepairedModel({"repairs": k - 1}), R) == "violation"
    assert verdict(GatheringRepairedModel({"repairs": k}), R) == "verified"


def test_r1_motivating_configuration_still_verifies_with_r11():
    """R11 amends R1; R1's own motivating configuration (specs/repairs.md) keeps verifying."""
    R = C("0,0 0,1 0,2 1,0 1,1 1,3 2,0 2,1 3,1")
    assert verdict(GatheringRepairedModel({"repairs": 0}), R) == "violation"
    assert verdict(GatheringRepairedModel({"repairs": 1}), R) == "verified"
    assert verdict(GatheringRepairedModel(), R) == "verified"


def test_the_five_by_three_orbit_resists_up_to_r14():
    """The square mechanism with the orbit further out (specs/repairs.md, "What resists: the
    square mechanism further out"): a violation under R1-R14 (a multiplicity on (3,1), next to
    m); R15 repairs it (the finalisation's ties no longer send a robot into a level rival's
    step)."""
    R = C("0,0 0,1 0,2 1,0 1,2 2,0 3,2 4,0 4,2")
    assert not admits_certificate(R)
    assert verdict(GatheringRepairedModel({"repairs": 14}), R) == "violation"
    assert verdict(GatheringRepairedModel({"repairs": 15}), R) == "verified"
    assert verdict(GatheringRepairedModel(), R) == "verified"


@pytest.mark.parametrize("name", sorted(PAPER_COUNTEREXAMPLES))
def test_paper_counterexamples_verify_under_the_repaired_model(name):
    R = C(PAPER_COUNTEREXAMPLES[name])
    assert not admits_certificate(R)
    assert verdict(GatheringModel(), R) == "violation"
    assert verdict(GatheringRepairedModel(), R) == "verified"


def test_the_square_resists():
    """The 3x3 square (Theorem 3's counterexample, finding F7) still dead-ends: once the four
    edge robots are on m, the four corners are equivalent under all eight symmetries, each
    corner's two steps lie on axes and are shared with a neighbouring corner, and the
    adversary pairs two corners on one node next to m; the state {m, that node}, both
    multiplicities, has a partitive automorphism."""
    R = C(SQUARE)
    assert not admits_certificate(R)
    assert verdict(GatheringRepairedModel(), R) == "violation"
    assert admits_certificate(Configuration({(1, 1): 2, (1, 2): 2}))


def test_seeded_sample_of_the_nine_robot_box_verifies():
    configs = [R for R in initial_configurations(9, 4) if config_key(R) != SQUARE]
    model = GatheringRepairedModel()
    for R in random.Random(2026).sample(configs, 12):
        assert verdict(model, R) == "verified", config_key(R)
