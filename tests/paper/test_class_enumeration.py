"""Class-targeted enumeration (verifier.paper.enumeration.class_configurations): the
configurations built from orbits of a symmetry are exactly those that the full enumeration,
filtered by class, finds (same representatives, same order)."""

from __future__ import annotations

import pytest

from verifier.paper import enumeration as en
from verifier.paper.classes import configuration_class
from verifier.paper.configuration import Configuration
from verifier.paper.symmetry import automorphisms


def _robots(items):
    return [R.robots() for _, _, R in items]


@pytest.mark.parametrize("w,h", [(3, 3), (4, 3), (4, 4), (5, 2), (5, 3)])
@pytest.mark.parametrize("gens", [("rot180",), ("flip_x", "flip_y", "diag", "anti"), en.GENERATORS["U"]])
def test_invariant_sets_are_the_fixed_canonical_sets(w, h, gens):
    """Brute force: every canonical set of canonical_sets fixed by one of the generators
    (the fixed test written with the cells' coordinates here)."""
    names = en.rectangle_symmetry_names(w, h)
    from verifier.paper.grid import BY_NAME

    for n in range(1, w * h + 1):
        want = []
        for combo in en.canonical_sets(w, h, n):
            cells = {(i % w, i // w) for i in combo}
            for g in gens:
                if g not in names:
                    continue
                img = [BY_NAME[g](c) for c in cells]
                mx, my = min(p[0] for p in img), min(p[1] for p in img)
                if {(x - mx, y - my) for x, y in img} == cells:
                    want.append(combo)
                    break
        assert en.invariant_sets(w, h, n, gens) == want, (w, h, n)


@pytest.mark.parametrize("cls", ["I3", "I4", "U"])
def test_orbits_and_filter_agree_at_box_4(cls):
    a = _robots(en.class_configurations(4, cls, 9, 10, method="orbits"))
    b = _robots(en.class_configurations(4, cls, 9, 10, method="filter"))
    assert a == b and a


def test_every_member_of_a_symmetric_class_has_an_automorphism():
    for cls in ("I3", "I4", "U"):
        for n, s, R in en.class_configurations(5, cls, 9, 9):
            assert configuration_class(R) == cls and automorphisms(R)


def test_i4_nine_robots_box_5_is_the_full_enumerations():
    """--class I4 --robots 9 --box 5: the 34 configurations the full enumeration of the 215,864
    initial configurations finds (results/checker/i4-box5/verify-lemma-40.txt).  The full scan
    is cut to the configurations with a half-turn (a necessary condition checked on the
    cells here) before classifying."""
    orb = _robots(en.class_configurations(5, "I4", 9, 9, method="orbits"))
    full = []
    for _, _, R in en.configurations(5, 9, 9):
        cells = set(R.robots())
        mx = max(x for x, _ in cells)
        my = max(y for _, y in cells)
        if {(mx - x, my - y) for x, y in cells} == cells and configuration_class(R) == "I4":
            full.append(R.robots())
    assert orb == full
    assert len(orb) == 34


def test_class_enumeration_orders_and_bounds():
    got = list(en.class_configurations(4, "I4", 8, 10))
    keys = [(n, s) for n, s, _ in got]
    assert keys == sorted(keys)
    assert all(8 <= n <= 10 and s <= 4 and Configuration(R.robots()).n == n for n, s, R in got)


def test_bad_class_and_method():
    with pytest.raises(ValueError):
        list(en.class_configurations(4, "I5"))
    with pytest.raises(ValueError):
        list(en.class_configurations(4, "I1", method="orbits"))
    with pytest.raises(ValueError):
        list(en.class_configurations(4, "I4", method="fast"))
