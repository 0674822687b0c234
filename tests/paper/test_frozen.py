"""Tests of verifier.paper.frozen (the frozen-axis certificate, issue 17).

Known answers worked by hand, agreement with the exact game of verifier.modelcheck.endgame on
the smallest certified configuration (five robots; a second, independent method), invariance
under the grid's symmetries and translations, and the relation to the min-max certificate."""

from __future__ import annotations

from itertools import combinations

import pytest
from hypothesis import given, settings

from strategies import grid_symmetries, symmetric_configurations, translations
from verifier.paper.configuration import Configuration, parse_config
from verifier.paper.frozen import (
    common_targets,
    escapes,
    explore_frozen_axis,
    fixing_involutions,
    frozen_axis_certificate,
    frozen_axis_certificate_found,
    invariant_successors,
)
from verifier.paper.impossibility import minmax_certificates

# finding F1's shape in the 5x5 box: axis x = y, V_M = {(1,2), (2,1)}, k = 3, (0,0) alone on the axis
F1_SHAPE = "0,0 0,1 0,2 1,0 1,2 2,0 2,1 2,4 4,2"
# the same shape with (1,0) and (0,1) free: the robot on (0,0) can step off the axis at once
F1_FREE = "0,0 0,2 1,2 1,3 2,0 2,1 2,4 3,1 4,2"
# the smallest certified configuration with a robot on the axis (no configuration of 3 or 4
# robots in an 8x8 box, none of 5 in a 4x4 box, is certified with a fixed robot)
FIVE = "0,0 0,1 1,0 2,4 4,2"


def start(R: Configuration):
    return tuple(sorted((x, y, 0) for x, y in R.nodes))


def test_five_robots_by_hand():
    """k = 3, V_M = {(1,2), (2,1)}.  (0,0) may only step to (1,0) or (0,1) (the other two
    steps leave it 4 from both candidates with 2 edges left), both occupied by robots off
    V_M: no escape.  The pair (1,0), (0,1): (1,1) is on the axis (the pair would meet there),
    (0,0) is occupied, (2,0) and (1,-1) are 3 from a candidate with 2 edges left.  The pair
    (4,2), (2,4) is exactly 3 from both candidates: only (3,2) (and its image (2,3)) is a step
    towards both; from there (2,2) is on the axis and (3,1), (4,2)... are too far.  So two
    invariant states, no escape in either."""
    R = parse_config(FIVE)
    (sigma,) = fixing_involutions(R)
    assert sigma.sentence() == "reflection in x - y = 0 (diagonal axis through nodes)"
    s0 = start(R)
    targets, k = ((1, 2), (2, 1)), 3
    assert common_targets(s0, targets, k) == targets
    assert escapes(s0, sigma, targets, k) == []
    (s1,) = invariant_successors(s0, sigma, targets, k)
    assert s1 == ((0, 0, 0), (0, 1, 0), (1, 0, 0), (2, 3, 1), (3, 2, 1))
    assert list(invariant_successors(s1, sigma, targets, k)) == []
    assert escapes(s1, sigma, targets, k) == []
    res = frozen_axis_certificate(R)
    assert res is not None and res.certified and res.states == 2 and res.fixed_robots == ((0, 0),)


def test_f1_shape_by_hand():
    """As for FIVE: the pairs (1,0), (2,0) and (2,1) block each other (every step lands on a
    robot, on the axis or out of a candidate's reach), and only the far pair (4,2), (2,4)
    steps once, to (3,2), (2,3)."""
    R = parse_config(F1_SHAPE)
    res = frozen_axis_certificate(R)
    assert res is not None and res.certified and res.states == 2
    assert res.describe()["fixed_robots"] == [[0, 0]]


def test_a_free_neighbour_is_an_escape():
    R = parse_config(F1_FREE)
    (sigma,) = fixing_involutions(R)
    res = explore_frozen_axis(R, sigma)
    assert not res.certified and res.states == 1
    assert res.escape == (start(R), ((0, 0), (1, 0)))
    assert frozen_axis_certificate(R) is None


def test_candidates_of_the_certificate():
    # a min-max node on the axis: no candidate (the robots may gather there symmetrically)
    assert fixing_involutions(parse_config("0,0 1,1 2,2")) == []
    # every symmetry of a segment of three fixes its middle robot, the unique min-max node
    assert fixing_involutions(parse_config("0,0 1,0 2,0")) == []
    with pytest.raises(ValueError):
        explore_frozen_axis(Configuration({(0, 0): 2, (1, 0): 1}), None)


def test_the_exact_game_agrees_on_five_robots():
    """The second method: the exact game over every algorithm (SSYNC, targets V_M, budget k).
    With multiplicities allowed only on a target (never on two at once) no algorithm gathers
    FIVE, as the certificate says; without that demand, once the robot on (0,0) has stepped
    onto (0,1) (a multiplicity off V_M, the step the certificate's condition forbids) some
    algorithm gathers (budgets lowered to 2 there, which can only hurt)."""
    from verifier.modelcheck import endgame as eg

    R = parse_config(FIVE)
    q = eg.Question.of(R, (1, 2), budget=3, others=((2, 1),), multiplicity_on_target=True)
    assert eg.decide(q, max_states=100_000, engine=False).answer == "no"
    after = Configuration({(0, 1): 2, (1, 0): 1, (2, 4): 1, (4, 2): 1})
    q2 = eg.Question.of(after, (1, 2), budget=3, budgets={(0, 1): 2}, others=((2, 1),))
    v = eg.decide(q2, max_states=100_000, engine=False)
    assert v.answer == "yes" and v.recheck.ok


@settings(max_examples=60, deadline=None)
@given(symmetric_configurations(), grid_symmetries, translations)
def test_invariant_under_grid_automorphisms(R, g, t):
    if R.has_multiplicity():
        return
    S = R.map(g, t)
    a, b = frozen_axis_certificate(R), frozen_axis_certificate(S)
    assert (a is None) == (b is None)
    if a is not None:
        assert (a.states, len(a.fixed_robots)) == (b.states, len(b.fixed_robots))


@pytest.mark.parametrize("text", [F1_SHAPE, FIVE])
def test_known_certificates_under_the_eight_symmetries(text):
    from verifier.paper.grid import SYMMETRIES

    R = parse_config(text)
    ref = frozen_axis_certificate(R).states
    for g in SYMMETRIES:
        S = R.map(g, (3, -5))
        res = frozen_axis_certificate(S)
        assert res is not None and res.states == ref


def test_node_fixing_minmax_certificates_are_frozen_certificates():
    """A min-max certificate (issue 11) that fixes a node fixes no robot; no robot can reach
    the fixed set alone, so nobody can escape: the frozen-axis certificate holds.  Checked on
    every union of 2 to 4 nodes above the diagonal of the 5x5 box with its mirror image
    (the configurations of the box with such a certificate are rare)."""
    above = [(x, y) for x in range(5) for y in range(5) if x < y]
    seen = 0
    for n in (2, 3, 4):
        for P in combinations(above, n):
            R = Configuration(list(P) + [(y, x) for x, y in P])
            if not any(c["kind"] == "reflection" and c["through"] == "nodes" for c in minmax_certificates(R)):
                continue
            seen += 1
            res = frozen_axis_certificate(R)
            assert res is not None and res.fixed_robots == ()
    assert seen == 6  # counted when the test was written (deterministic enumeration)


def test_found_says_none_where_the_certificate_cannot_answer():
    """frozen_axis_certificate_found: the certificate where it answers, None where the
    exploration is stopped by its bound (frozen_axis_certificate raises there) or the
    configuration has a multiplicity."""
    R = parse_config(F1_SHAPE)
    assert frozen_axis_certificate_found(R).describe() == frozen_axis_certificate(R).describe()
    assert frozen_axis_certificate_found(parse_config(F1_FREE)) is None
    with pytest.raises(ValueError):
        frozen_axis_certificate(R, max_states=1)
    assert frozen_axis_certificate_found(R, max_states=1) is None
    assert frozen_axis_certificate_found(parse_config(F1_SHAPE + " 4,2")) is None

