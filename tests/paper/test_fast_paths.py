"""The fast versions of the paper's functions against their plain definitions.

The model checker spends most of its time in a few functions of Sections 2-3 (automorphisms,
key frames, the shape of G_M, membership in U); each has a faster implementation that must
give exactly what the plain one gives.  Compared here on every configuration of small boxes
(with every pattern of multiplicities where that stays small) and on hypothesis samples with
multiplicities, negative coordinates and larger spans."""

from __future__ import annotations

from itertools import combinations, product

from hypothesis import given, settings
from strategies import configurations

from verifier.paper.symmetry import weak_canonical
from verifier.paper.classes import in_U, in_U_of_key
from verifier.paper.configuration import Configuration
from verifier.paper.definitions import gm_class, gm_class_graph
from verifier.paper.symmetry import (
    automorphisms_fast,
    automorphisms_plain,
    canonical_form,
    key_frames_fast,
    key_frames_plain,
)

READINGS = ("literal", "partitive", "literal-parallel")


def _box_configurations(side: int, max_nodes: int, lam_upto: int):
    """Every weak configuration of a side x side box with 1..max_nodes nodes; every lambda
    pattern when there are at most ``lam_upto`` nodes, else singles and one multiplicity."""
    cells = [(x, y) for x in range(side) for y in range(side)]
    for k in range(1, max_nodes + 1):
        for nodes in combinations(cells, k):
            if k <= lam_upto:
                patterns = product((1, 2), repeat=k)
            else:
                patterns = [(1,) * k, (2,) + (1,) * (k - 1)]
            for lams in patterns:
                yield Configuration(dict(zip(nodes, lams)))


def _same(W: Configuration) -> None:
    assert automorphisms_fast(W, True) == automorphisms_plain(W, True), W
    assert automorphisms_fast(W, False) == automorphisms_plain(W, False), W
    assert key_frames_fast(W) == key_frames_plain(W), W
    assert gm_class(W) == gm_class_graph(W), W


def test_fast_paths_on_every_configuration_of_the_3x3_box():
    for W in _box_configurations(3, 9, 4):
        _same(W)


def test_fast_paths_on_every_configuration_of_the_4x4_box_up_to_four_nodes():
    for W in _box_configurations(4, 4, 1):
        _same(W)


@settings(max_examples=150, deadline=None)
@given(configurations(max_nodes=10, span=7))
def test_fast_paths_on_random_configurations(R):
    _same(R.weak())


def test_canonical_keys_agree():
    """The checker's weak canonical key (the memo key of U) is the paper's canonical form."""
    for W in _box_configurations(3, 6, 3):
        assert weak_canonical(dict(W.items())) == canonical_form(W, weak=True)


@settings(max_examples=200, deadline=None)
@given(configurations(max_nodes=10, span=7))
def test_in_U_of_key_is_in_U_on_random_configurations(R):
    """U through the per-orbit memo equals U of the configuration itself, under every reading."""
    W = R.weak()
    key = canonical_form(W, weak=True)
    for reading in READINGS:
        assert in_U_of_key(key, reading) == in_U(W, reading) == in_U(R, reading)


def test_in_U_of_key_on_every_nine_robot_configuration_of_a_sample():
    import random

    rng = random.Random(7)
    cells = [(x, y) for x in range(5) for y in range(5)]
    for _ in range(300):
        W = Configuration(dict.fromkeys(rng.sample(cells, 9), 1))
        key = canonical_form(W, weak=True)
        for reading in READINGS:
            assert in_U_of_key(key, reading) == in_U(W, reading)
