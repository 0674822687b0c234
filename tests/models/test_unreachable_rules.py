"""The arguments of models.gathering.UNREACHABLE_RULES, step by step, and bounded searches
that no configuration reaches those rules under the default options."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from models.gathering import RULES, UNREACHABLE_RULES, GatheringModel
from verifier.paper.classes import algorithm_class, configuration_class
from verifier.paper.configuration import Configuration, parse_config
from verifier.paper.definitions import (BOUNDARY_NAMES, Diamond, boundary, condition_c2, condition_c3, gm_class,
                                        minmax_nodes, radius)
from verifier.paper.enumeration import configurations
from verifier.paper.grid import manhattan
from verifier.paper.symmetry import key_frames

ROOT = Path(__file__).resolve().parents[2]


def test_every_unreachable_rule_is_a_rule():
    assert set(UNREACHABLE_RULES) <= set(RULES)
    assert GatheringModel().unreachable is UNREACHABLE_RULES


def _closed(M):
    c, k = M.center, M.k
    return [(c[0] + dx, c[1] + dy) for dx in range(-k, k + 1) for dy in range(-k, k + 1) if abs(dx) + abs(dy) <= k]


@pytest.mark.parametrize("k", range(1, 7))
def test_a_node_near_an_empty_boundary_is_interior(k):
    """The steps of I1-C2-sub3 and I1-C3-sub2 on the diamond M of radius k: a node of the
    closed M within distance 1 of a boundary B but not on B is at distance k - 1 from the
    centre (an interior node); a node within distance 1 of two opposite boundaries exists only
    for k <= 1."""
    M = Diamond((0, 0), k)
    for name in BOUNDARY_NAMES:
        B = boundary(M, name)
        for v in _closed(M):
            if v not in B and any(manhattan(v, b) <= 1 for b in B):
                assert manhattan(v, (0, 0)) == k - 1, (k, name, v)
    for a, b in (("UR", "DL"), ("UL", "DR")):
        both = [v for v in _closed(M) if any(manhattan(v, x) <= 1 for x in boundary(M, a))
                and any(manhattan(v, x) <= 1 for x in boundary(M, b))]
        assert (both == []) == (k >= 2)
    assert len(_closed(Diamond((0, 0), 1))) == 5


def _interior(R, m, k):
    return sum(1 for v in R.nodes if manhattan(v, m) < k)


def test_c2_and_c3_have_interior_robots_in_every_small_configuration():
    """Every configuration of 6-10 robots in the 4x4 box with a unique min-max node m: C2
    gives an interior robot, C3 two (so I1-C2-sub3 and I1-C3-sub2 never fire)."""
    seen = {"C2": 0, "C3": 0}
    for n, _, R in configurations(4, 6, 10):
        vm = minmax_nodes(R)
        if len(vm) != 1:
            continue
        M = Diamond(vm[0], radius(R))
        if condition_c2(R, M):
            seen["C2"] += 1
            assert _interior(R, vm[0], M.k) >= 1
        if condition_c3(R, M):
            seen["C3"] += 1
            assert _interior(R, vm[0], M.k) >= 2
    assert seen["C2"] > 100 and seen["C3"] > 10


def test_i2_has_a_shape_and_one_key_frame():
    """I2-no-target: over the I2 configurations of the committed 9-robot box-4 sweep, G_M is one
    of the three shapes and there is one key frame (views are distinct), and the plan names a
    target."""
    model = GatheringModel()
    n = 0
    for raw in (ROOT / "results/checker/algorithm-gathering-n9-b4-async.jsonl").read_text().splitlines():
        line = json.loads(raw)
        if line["class"] != "I2":
            continue
        R = parse_config(line["config"])
        assert gm_class(R) in ("step", "disconnected-step", "four-cycle")
        assert len(key_frames(R)) == 1
        assert model.plan(R).rule != "I2-no-target"
        n += 1
    assert n == 869


F1_9 = "0,1 0,2 1,0 2,0 3,5 4,4 4,5 5,3 5,4"


def test_i3_symmetry_breaking_only_under_its_option():
    R = parse_config(F1_9)
    assert configuration_class(R) == "I3"
    assert GatheringModel().plan(R).rule == "I3-no-target"
    assert GatheringModel({"i3_sym_break": "no-target"}).plan(R).rule == "I3-sym-robot-on-line"


def test_i4_closest_finalisation_only_under_its_option():
    """The I4 configuration of results/checker/i4-box5 once (1,1) and its image (3,3) have
    moved onto the centre (2,2): a multiplicity of three on the centre, class I4."""
    R = Configuration({(0, 0): 1, (0, 1): 1, (1, 0): 1, (2, 2): 3, (3, 4): 1, (4, 3): 1, (4, 4): 1})
    assert algorithm_class(R) == "I4"
    assert GatheringModel().plan(R).rule == "final-I4"
    assert GatheringModel({"i4_final": "closest"}).plan(R).rule == "final-I4-closest"


_AWAY = {"UR": (-1, -1), "UL": (1, -1), "DL": (1, 1), "DR": (-1, 1)}  # from a boundary's quadrant, inwards


def test_i1_none_steps_a_second_minmax_node():
    """The two steps of I1-none on every configuration of 5-10 robots in the 4x4 box and every
    MED M (centre m): an empty boundary with no robot within distance 1 makes m moved two
    steps away from it (one diagonal step) a min-max node; two adjacent empty boundaries make
    the neighbour of m away from their corner one."""
    from verifier.paper.definitions import ADJACENT_PAIRS, within_distance_one_of

    loose = adjacent = 0
    for _, _, R in configurations(4, 5, 10):
        vm = set(minmax_nodes(R))
        k = radius(R)
        for m in vm:
            M = Diamond(m, k)
            occ = {b for b in BOUNDARY_NAMES if any(v in boundary(M, b) for v in R.nodes)}
            for b in set(BOUNDARY_NAMES) - occ:
                if not within_distance_one_of(R, M, b):
                    loose += 1
                    assert (m[0] + _AWAY[b][0], m[1] + _AWAY[b][1]) in vm, (R, m, b)
            for a, b in ADJACENT_PAIRS:
                if a not in occ and b not in occ:
                    adjacent += 1
                    step = ((_AWAY[a][0] + _AWAY[b][0]) // 2, (_AWAY[a][1] + _AWAY[b][1]) // 2)
                    assert (m[0] + step[0], m[1] + step[1]) in vm, (R, m, a, b)
    assert loose > 100 and adjacent > 100


def test_i1_none_never_planned():
    """I1-none: every configuration with a unique min-max node meets C1, C2 or C3 on its MED,
    and the model never plans I1-none: all configurations of 5-10 robots in the 4x4 box, and
    2000 seeded diamond-shaped ones of 9-12 robots in boxes 6-8 (robots on the boundaries of a
    diamond, at most two inside: the shapes closest to failing the conditions)."""
    import random

    from verifier.paper.definitions import condition_c1
    from verifier.report.coverage import diamond_sample

    model = GatheringModel()
    rng = random.Random(5)
    samples = [diamond_sample(9 + i % 4, 6 + i % 3, rng) for i in range(2000)]
    unique = 0
    for R in [R for _, _, R in configurations(4, 5, 10)] + [R for R in samples if R is not None]:
        vm = minmax_nodes(R)
        if len(vm) != 1:
            continue
        unique += 1
        M = Diamond(vm[0], radius(R))
        assert condition_c1(R, M) or condition_c2(R, M) or condition_c3(R, M), R
        if configuration_class(R) == "I1":
            assert model.plan(R).rule != "I1-none", R
    assert unique > 1000
