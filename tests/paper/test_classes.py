"""Tests of verifier.paper.classes (I1-I4 and U of Section 4 / Corollaries 2-4), and the property
tests: every notion of the foundations commutes with translations and the 8 grid symmetries."""

from __future__ import annotations

from collections import Counter

from hypothesis import given, settings

from strategies import (
    bf_algorithm_class,
    bf_automorphisms,
    bf_minmax_nodes,
    grid_symmetries,
    some_configurations,
    symmetric_configurations,
    translations,
)
from verifier.paper.classes import (
    CLASSES,
    algorithm_class,
    configuration_class,
    corollary2_applies,
    corollary3_applies,
    corollary4_applies,
    in_U,
    in_U_literal,
    ir_fixed_sides,
)
from verifier.paper.configuration import Configuration
from verifier.paper.definitions import conditions, gm_class, minmax_nodes, radius, weber_minmax_nodes
from verifier.paper.grid import translate
from verifier.paper.symmetry import Automorphism, automorphisms, is_partitive

C = Configuration


# ------------------------------------------------------------------------------------------
# Classes I1-I4 against a brute-force reading
# ------------------------------------------------------------------------------------------


@settings(max_examples=200)
@given(some_configurations)
def test_algorithm_class_against_bruteforce(R):
    assert algorithm_class(R) == bf_algorithm_class(R)
    assert configuration_class(R) in CLASSES
    assert configuration_class(R) == ("U" if in_U_literal(R) else algorithm_class(R))


def test_class_hand_examples():
    assert algorithm_class(C([(0, 0), (2, 0)])) == "I1"  # V_M = {(1, 0)}
    R = C([(0, 0), (3, 0), (2, 1)])  # V_M = {(1,0), (2,0)}, no symmetry
    assert minmax_nodes(R) == [(1, 0), (2, 0)] and not automorphisms(R)
    assert algorithm_class(R) == "I2"
    R = C([(0, 0), (3, 0), (1, 1), (2, 1)])  # only the axis x = 3/2
    assert minmax_nodes(R) == [(1, 0), (2, 0)]
    assert algorithm_class(R) == "I3"
    # two robots: two reflection axes and a rotation (their composition) -> I4
    R = C([(0, 0), (3, 0)])
    assert sorted(a.kind for a in automorphisms(R)) == ["reflection", "reflection", "rotation"]
    assert algorithm_class(R) == "I4"


def test_two_node_step_graph_with_partitive_axis_is_not_in_literal_U():
    # Corollary 4, item 1 asks for more than two min-max nodes; the axis x = 3/2 holds no
    # node, so the reflection is partitive (Lemma 16 / Theorem 2 make it ungatherable).
    R = C([(0, 0), (3, 0), (1, 1), (2, 1)])
    (a,) = automorphisms(R)
    assert a.axis == "vertical" and is_partitive(a)
    assert gm_class(R) == "step"
    assert not in_U_literal(R) and in_U(R, "partitive")
    assert configuration_class(R) == "I3"


def test_four_cycle_with_vertical_axis_is_in_U():
    R = C([(2, 1), (-1, 1), (1, -1), (0, -1)])
    assert bf_minmax_nodes(R) == [(0, 0), (0, 1), (1, 0), (1, 1)] and gm_class(R) == "four-cycle"
    auts = bf_automorphisms(R)
    assert ((-1, 0, 0, 1), (1, 0)) in auts  # x -> 1 - x
    assert corollary2_applies(R) and in_U_literal(R)
    assert configuration_class(R) == "U"
    assert algorithm_class(R) == "I3"


def test_four_cycle_with_only_a_diagonal_axis_is_not_in_U():
    # Corollary 2 names vertical and horizontal axes only; the axis y = x holds nodes.
    R = C([(2, 1), (1, 2), (-1, 0), (0, -1), (1, -1), (-1, 1)])
    assert bf_minmax_nodes(R) == [(0, 0), (0, 1), (1, 0), (1, 1)] and gm_class(R) == "four-cycle"
    assert bf_automorphisms(R) == {((0, 1, 1, 0), (0, 0))}
    (a,) = automorphisms(R)
    assert a.axis == "diagonal" and not is_partitive(a)
    assert not corollary2_applies(R) and not in_U_literal(R) and not in_U(R, "partitive")
    assert configuration_class(R) == "I3"


def test_four_cycle_pinwheel_rotation_about_square_centre():
    # Corollary 2, item 2 asks for a rotation about a node: this rotation is about the centre of
    # a unit square, so the literal U misses it although it is partitive (Lemma 19).
    R = C([(2, 1), (-1, 0), (1, -1), (0, 2)])
    assert gm_class(R) == "four-cycle"
    rots = [a for a in automorphisms(R) if a.kind == "rotation"]
    assert sorted(a.angle for a in rots) == [90, 180, 270]
    assert all(a.center_kind == "square" and is_partitive(a) for a in rots)
    assert not corollary2_applies(R) and corollary2_applies(R, rotation_reading="any")
    assert not in_U_literal(R) and in_U(R, "partitive")
    assert algorithm_class(R) == "I4"


def test_disconnected_step_rotation_about_square_centre():
    R = C([(2, 0), (-1, 1)])  # V_M = {(0,0), (1,1)}; 180 degrees about (1/2, 1/2)
    assert gm_class(R) == "disconnected-step"
    kinds = sorted((a.kind, a.center_kind if a.kind == "rotation" else a.axis) for a in automorphisms(R))
    assert ("rotation", "square") in kinds
    assert not corollary3_applies(R)  # no vertical/horizontal axis, rotation not about a node
    assert corollary3_applies(R, rotation_reading="any")


def test_step_graph_diagonal_axis_parallel_to_fixed_sides():
    # V_M = {(0,1), (1,0), (1,1)}; the axis x = y holds nodes and runs parallel to the fixed
    # sides w = -1, w = 1 of IR, strictly between them: not "crossing" them.
    R = C([(0, 0), (1, 2), (2, 1)])
    assert minmax_nodes(R) == [(0, 1), (1, 0), (1, 1)] and gm_class(R) == "step"
    assert ir_fixed_sides(R) == ["w_lo", "w_hi"]
    (a,) = [a for a in automorphisms(R) if a.kind == "reflection"]
    assert a.axis == "diagonal" and a.axis_equation == "x - y = 0" and not is_partitive(a)
    assert not corollary4_applies(R)
    assert corollary4_applies(R, fixed_line_reading="parallel")
    assert in_U(R, "literal-parallel") and not in_U(R, "partitive")


# ------------------------------------------------------------------------------------------
# Invariance under translations and the 8 grid symmetries
# ------------------------------------------------------------------------------------------


def conjugate(a: Automorphism, g, t) -> tuple:
    """psi o phi o psi^-1 for psi(v) = g(v) + t, as (matrix, translation)."""
    G = g.compose(a.g).compose(g.inverse())
    # psi phi psi^-1 (v) = G v - G t + g(a.t) + t
    Gt = G(t)
    ga = g(a.t)
    s = (-Gt[0] + ga[0] + t[0], -Gt[1] + ga[1] + t[1])
    return ((G.a, G.b, G.c, G.d), s)


def invariant_kind(a: Automorphism) -> tuple:
    """What a grid symmetry cannot change: the kind, whether the axis is axis-parallel or
    diagonal and what it passes through, the rotation angle up to orientation (90 = 270),
    the kind of centre, and partitivity."""
    if a.kind == "reflection":
        family = "parallel" if a.axis in ("vertical", "horizontal") else "diagonal"
        return ("reflection", family, a.through, is_partitive(a))
    return ("rotation", 180 if a.angle == 180 else 90, a.center_kind, is_partitive(a))


@settings(max_examples=200)
@given(some_configurations, grid_symmetries, translations)
def test_everything_commutes_with_grid_automorphisms(R, g, t):
    S = R.map(g, t)

    def img(v):
        return translate(g(v), t)

    assert minmax_nodes(S) == sorted(img(v) for v in minmax_nodes(R))
    assert radius(S) == radius(R)
    assert gm_class(S) == gm_class(R)
    assert algorithm_class(S) == algorithm_class(R)
    assert in_U_literal(S) == in_U_literal(R)
    assert in_U(S, "partitive") == in_U(R, "partitive")
    assert in_U(S, "literal-parallel") == in_U(R, "literal-parallel")
    assert configuration_class(S) == configuration_class(R)
    assert conditions(S) == conditions(R)
    assert weber_minmax_nodes(S) == sorted(img(v) for v in weber_minmax_nodes(R))
    auts_R, auts_S = automorphisms(R), automorphisms(S)
    assert Counter(map(invariant_kind, auts_S)) == Counter(map(invariant_kind, auts_R))
    assert {((a.g.a, a.g.b, a.g.c, a.g.d), a.t) for a in auts_S} == {conjugate(a, g, t) for a in auts_R}


@settings(max_examples=100)
@given(symmetric_configurations(), grid_symmetries, translations)
def test_symmetric_configurations_commute_too(R, g, t):
    S = R.map(g, t)
    assert Counter(map(invariant_kind, automorphisms(S))) == Counter(map(invariant_kind, automorphisms(R)))
    assert algorithm_class(S) == algorithm_class(R)
    assert in_U_literal(S) == in_U_literal(R)
    assert gm_class(S) == gm_class(R)
