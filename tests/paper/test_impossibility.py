"""Tests of verifier.paper.impossibility (issue 11: impossibility certificates and the set U) and
of the generator of symmetric configurations it counts with.

The certificates are compared with a brute-force reading (the automorphisms, V_M and fixed points
of tests/strategies.py, none of them library code), checked by hand on the configurations the
issue names, and shown to commute with the 8 grid symmetries and translations.  The counts of
:func:`u_gaps` are reproduced by a brute force over every subset of the 4x4 box."""

from __future__ import annotations

from collections import Counter
from fractions import Fraction
from itertools import combinations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from strategies import (
    ORTHOGONAL_MATRICES,
    affine_fixed_point,
    apply,
    bf_automorphisms_fast,
    bf_is_rotation,
    bf_minmax_nodes,
    conjugate,
    grid_symmetries,
    some_configurations,
    symmetric_configurations,
    translations,
    valid_translation,
    window,
)
from verifier.paper import enumeration as en
from verifier.paper.classes import in_U_literal
from verifier.paper.configuration import Configuration
from verifier.paper.definitions import gm_class, graph_kind, induced_grid_subgraph, minmax_nodes
from verifier.paper.impossibility import (
    admits_certificate,
    admits_minmax_certificate,
    certificate_kind,
    certificates,
    configuration_kind,
    minmax_certificates,
    partitive_certificates,
    u_gaps,
    ungatherable,
)
from verifier.paper.grid import SYMMETRIES
from verifier.paper.symmetry import automorphisms

C = Configuration


def pairs(records) -> set:
    """The certificates as (matrix, translation), the brute force's notation."""
    from verifier.paper.grid import BY_NAME

    out = set()
    for c in records:
        g = BY_NAME[c["map"]]
        out.add(((g.a, g.b, g.c, g.d), tuple(c["translation"])))
    return out


# ------------------------------------------------------------------------------------------
# Brute-force readings (no library code)
# ------------------------------------------------------------------------------------------
def bf_fixed_nodes(m, t, R):
    """The nodes near R that v -> M v + t fixes (an automorphism's axis or centre meets the MER)."""
    return [v for v in window(R, 1) if apply(m, t, v) == v]


def bf_partitive(R, auts=None) -> set:
    """Automorphisms fixing no grid node at all."""
    auts = bf_automorphisms_fast(R) if auts is None else auts
    return {(m, t) for m, t in auts if not bf_fixed_nodes(m, t, R)}


def bf_minmax_certificates(R, auts=None, vm=None) -> set:
    """Automorphisms that preserve the true counts and fix no robot and no min-max node."""
    mult = dict(R.items())
    auts = bf_automorphisms_fast(R) if auts is None else auts
    vm = bf_minmax_nodes(R) if vm is None else vm
    out = set()
    for m, t in auts:
        if any(mult.get(apply(m, t, v)) != c for v, c in mult.items()):
            continue
        if any(apply(m, t, v) == v for v in list(mult) + vm):
            continue
        out.add((m, t))
    return out


_AXES = {(-1, 0, 0, 1): "vertical/horizontal", (1, 0, 0, -1): "vertical/horizontal",
         (0, 1, 1, 0): "diagonal", (0, -1, -1, 0): "diagonal"}


def bf_kind(m, t, R, partitive: bool) -> str:
    """A certificate's kind, from the matrix and the fixed points (the library's wording)."""
    tag = "partitive" if partitive else "min-max"
    if bf_is_rotation(m):
        angle = 180 if m == (-1, 0, 0, -1) else 90
        halves = sum(Fraction(z).denominator != 1 for z in affine_fixed_point(m, t))
        centre = ("a node", "an edge midpoint", "a unit-square centre")[halves]
        return f"{tag} rotation by {angle} about {centre}"
    through = "nodes" if bf_fixed_nodes(m, t, R) else "edge midpoints"
    return f"{tag} reflection, {_AXES[m]} axis through {through}"


def bf_canonical(cells) -> tuple:
    """The least image, translated to the origin, under the 8 orthogonal matrices."""
    best = None
    for m in ORTHOGONAL_MATRICES:
        img = [apply(m, (0, 0), v) for v in cells]
        x0 = min(x for x, _ in img)
        y0 = min(y for _, y in img)
        key = tuple(sorted((x - x0, y - y0) for x, y in img))
        if best is None or key < best:
            best = key
    return best


# ------------------------------------------------------------------------------------------
# The configurations of the "Must show", by hand
# ------------------------------------------------------------------------------------------
DIAGONAL = C([(0, 5), (1, 6), (3, 0), (6, 3)])
"""Its only symmetry is the reflection in x + y = 6, no robot is on it, and its two min-max
nodes (2, 3) and (3, 4) are mirror images off the axis (the counterexample of lemma 16)."""

TWO_COLUMNS = C([(x, y) for x in (0, 5) for y in range(5)])
"""Two columns of five robots at x = 0 and x = 5."""

ASYMMETRIC = C([(0, 0), (1, 0), (3, 1)])


def test_single_diagonal_axis_free_of_robots_and_minmax_nodes():
    assert minmax_nodes(DIAGONAL) == [(2, 3), (3, 4)]
    u = ungatherable(DIAGONAL)
    assert u["partitive"] == []
    (c,) = u["minmax"]
    assert (c["kind"], c["axis"], c["equation"], c["through"], c["partitive"]) == (
        "reflection", "anti-diagonal", "x + y = 6", "nodes", False)
    assert "no robot and no min-max node" in c["reason"]
    assert admits_minmax_certificate(DIAGONAL) and admits_certificate(DIAGONAL)
    assert not in_U_literal(DIAGONAL)


def test_two_columns_of_five_are_partitive():
    u = ungatherable(TWO_COLUMNS)
    got = {(c["kind"], c.get("equation"), tuple(c.get("center", ()))) for c in u["partitive"]}
    # the vertical axis x = 5/2 crosses edge midpoints; the half-turn is about (5/2, 2), an edge midpoint
    assert got == {("reflection", "x = 5/2", ()), ("rotation", None, (2.5, 2))}
    assert all(c["partitive"] and "Theorem 2" in c["reason"] for c in u["partitive"])
    # the horizontal axis y = 2 holds robots: no certificate of either kind
    assert pairs(u["minmax"]) == pairs(u["partitive"])


def test_asymmetric_configuration_has_neither():
    assert automorphisms(ASYMMETRIC) == []
    assert ungatherable(ASYMMETRIC) == {"partitive": [], "minmax": []}
    assert not admits_certificate(ASYMMETRIC)


def test_robot_on_the_axis_or_minmax_node_on_the_axis_is_no_certificate():
    # the axis x = 1 holds the robot (1, 0): a reflection through nodes, not a certificate
    assert ungatherable(C([(0, 0), (1, 0), (2, 0)])) == {"partitive": [], "minmax": []}
    # (0,0), (2,0): the min-max node (1, 0) lies on the axis x = 1 and is the rotation's centre;
    # the axis y = 0 holds both robots
    R = C([(0, 0), (2, 0)])
    assert minmax_nodes(R) == [(1, 0)]
    assert len(automorphisms(R)) == 3 and ungatherable(R) == {"partitive": [], "minmax": []}


def test_multiplicities_need_the_true_counts():
    # lambda sees 2 on both ends, the true counts are 2 and 3: the axis x = 1/2 is partitive
    # (it only has to preserve lambda) but the robots cannot be paired: no min-max certificate
    R = C({(0, 0): 2, (1, 0): 3})
    assert [c["equation"] for c in partitive_certificates(R) if c["kind"] == "reflection"] == ["x = 1/2"]
    assert minmax_certificates(R) == []
    S = C({(0, 0): 2, (1, 0): 2})
    assert pairs(minmax_certificates(S)) == pairs(partitive_certificates(S)) != set()


# ------------------------------------------------------------------------------------------
# Against the brute force, and invariance
# ------------------------------------------------------------------------------------------
@settings(max_examples=300)
@given(some_configurations)
def test_certificates_against_bruteforce(R):
    u = ungatherable(R)
    assert pairs(u["partitive"]) == bf_partitive(R)
    assert pairs(u["minmax"]) == bf_minmax_certificates(R)
    assert admits_minmax_certificate(R) == bool(u["minmax"])
    assert admits_certificate(R) == bool(u["minmax"] or u["partitive"])
    for c in certificates(R):
        (m, t), = pairs([c])
        assert certificate_kind(c) == bf_kind(m, t, R, c["partitive"])


@settings(max_examples=200)
@given(some_configurations, grid_symmetries, translations)
def test_certificates_commute_with_grid_automorphisms(R, g, t):
    S = R.map(g, t)
    for key in ("partitive", "minmax"):
        recs = {(c["map"], tuple(c["translation"])) for c in ungatherable(R)[key]}
        phis = [a for a in automorphisms(R) if (a.g.name, a.t) in recs]
        assert len(phis) == len(recs)
        # the certificates of the image are the conjugates of those of R
        assert pairs(ungatherable(S)[key]) == {conjugate(p, g, t) for p in phis}
    assert Counter(map(certificate_kind, certificates(S))) == Counter(map(certificate_kind, certificates(R)))
    if certificates(R):
        assert configuration_kind(S) == configuration_kind(R)


@settings(max_examples=100)
@given(symmetric_configurations(), grid_symmetries, translations)
def test_symmetric_configurations_keep_their_certificates(R, g, t):
    S = R.map(g, t)
    assert Counter(map(certificate_kind, certificates(S))) == Counter(map(certificate_kind, certificates(R)))
    assert admits_certificate(S) == admits_certificate(R)


def test_results_are_json_ready_and_deterministic():
    import json

    for R in (DIAGONAL, TWO_COLUMNS, ASYMMETRIC):
        u = ungatherable(R)
        assert json.loads(json.dumps(u)) == u
        assert ungatherable(Configuration(list(reversed(R.robots())))) == u


# ------------------------------------------------------------------------------------------
# Over every configuration of the small boxes
# ------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def box4():
    return [R for _, _, R in en.configurations(4)]


def test_every_partitive_automorphism_is_a_minmax_certificate(box4):
    partitive_seen = 0
    for R in box4:
        u = ungatherable(R)
        assert pairs(u["partitive"]) <= pairs(u["minmax"])
        partitive_seen += bool(u["partitive"])
    assert partitive_seen > 100


def test_minmax_only_certificates_are_diagonal_axes_across_an_even_disconnected_step_graph(box4):
    """A min-max certificate that is not partitive is a diagonal reflection, and G_M is then a
    disconnected step-graph with an even number of nodes, perpendicular to the axis (the
    argument is in specs/impossibility.md).  At box 4 there are such configurations (with a
    partitive half-turn too)."""
    seen = 0
    for R in box4:
        for c in minmax_certificates(R):
            if c["partitive"]:
                continue
            seen += 1
            assert c["kind"] == "reflection" and c["axis"] in ("diagonal", "anti-diagonal")
            assert gm_class(R) == "disconnected-step" and len(minmax_nodes(R)) % 2 == 0
            # V_M lies on one line perpendicular to the axis (x + y constant across x - y = c)
            across = {x + y for x, y in minmax_nodes(R)} if c["axis"] == "diagonal" else {x - y for x, y in minmax_nodes(R)}
            assert len(across) == 1
    assert seen > 0
    assert minmax_certificates(DIAGONAL)[0]["partitive"] is False and gm_class(DIAGONAL) == "disconnected-step"


@pytest.mark.parametrize("box", [1, 2, 3, 4])
def test_symmetric_configurations_are_the_symmetric_ones_of_the_enumeration(box):
    full = [R for _, _, R in en.configurations(box)]
    sym = list(en.symmetric_configurations(box))
    assert len({R for _, _, R in sym}) == len(sym)
    assert {R for _, _, R in sym} == {R for R in full if automorphisms(R)}
    for n, s, R in sym:
        xs, ys = [x for x, _ in R.nodes], [y for _, y in R.nodes]
        assert n == R.n and min(xs) == min(ys) == 0 and s == max(xs) + 1 >= max(ys) + 1
    assert en.symmetric_sets_to_scan(box) >= len(sym)


def test_symmetric_configurations_honour_the_robot_range():
    got = {R for _, _, R in en.symmetric_configurations(4, 3, 5)}
    assert got == {R for _, _, R in en.symmetric_configurations(4) if 3 <= R.n <= 5}


# ------------------------------------------------------------------------------------------
# u_gaps against a brute force over every subset of the 4x4 box
# ------------------------------------------------------------------------------------------
def bf_u_gaps(box: int) -> dict:
    """Per (MER side, robots): configurations, with a certificate, partitive, in U, missed by U,
    and the missed ones by kind.  Classes by a canonical form of the test's own; certificates
    from the brute force above; U and the shape of G_M from the library (they are what the
    claim compares against)."""
    cells = [(x, y) for x in range(box) for y in range(box)]
    classes = {bf_canonical(S) for n in range(1, box * box + 1) for S in combinations(cells, n)}
    rows: dict = {}
    for cls in classes:
        R = C(list(cls))
        side = max(max(x for x, _ in cls), max(y for _, y in cls)) + 1
        r = rows.setdefault((side, R.n), Counter())
        r["configurations"] += 1
        inu = in_U_literal(R)
        r["in_U"] += inu
        auts = bf_automorphisms_fast(R)
        if not auts:
            continue
        vm = bf_minmax_nodes(R, pad=1)
        mm, part = bf_minmax_certificates(R, auts, vm), bf_partitive(R, auts)
        if not (mm or part):
            continue
        r["certified"] += 1
        r["partitive"] += bool(part)
        if inu:
            continue
        r["gaps"] += 1
        g = graph_kind(induced_grid_subgraph(vm))
        if g == "step":
            g = "step-graph, 2 nodes" if len(vm) == 2 else "step-graph, 3+ nodes"
        kinds = sorted({bf_kind(m, t, R, (m, t) in part) for m, t in mm | part})
        r["kind: " + f"{g}: " + " + ".join(kinds)] += 1
    return rows


def test_u_gaps_counts_match_a_bruteforce_over_every_subset():
    result = u_gaps(4)
    assert result["complete"] and result["sides_done"] == [1, 2, 3, 4] and result["robots"] == [1, 16]
    expected = bf_u_gaps(4)
    got = {}
    for r in result["rows"]:
        c = Counter({k: r[k] for k in ("configurations", "certified", "partitive", "in_U", "gaps") if r[k]})
        c.update({f"kind: {k}": v for k, v in r["by_kind"].items()})
        got[(r["side"], r["robots"])] = c
    assert got == {k: v for k, v in expected.items()}
    assert sum(r["in_U_without_certificate"] for r in result["rows"]) == 0
    # every example is a missed configuration of its kind, and the smallest of its kind
    for kind, robots in result["examples"].items():
        R = C([tuple(p) for p in robots])
        assert admits_certificate(R) and not in_U_literal(R) and configuration_kind(R) == kind
        n = min(r["robots"] for r in result["rows"] if r["by_kind"].get(kind))
        assert R.n == n


def test_u_gaps_by_hand_in_the_2x2_box():
    # the 2x2 box: two robots side by side (a two-node step-graph, partitive axis and half-turn)
    # and two robots diagonal to each other (a disconnected step-graph, partitive half-turn) are
    # missed by U; the full 2x2 square (a four-cycle, rotation about a square centre, and
    # vertical and horizontal axes) is in U
    result = u_gaps(2)
    assert result["examples"] == {
        "disconnected-step: partitive rotation by 180 about a unit-square centre": [[0, 0], [1, 1]],
        "step-graph, 2 nodes: partitive reflection, vertical/horizontal axis through edge midpoints + "
        "partitive rotation by 180 about an edge midpoint": [[0, 0], [1, 0]],
    }
    rows = {(r["side"], r["robots"]): r for r in result["rows"]}
    assert rows[(2, 2)]["gaps"] == 2 and rows[(2, 4)]["in_U"] == 1 and rows[(2, 4)]["gaps"] == 0
    assert rows[(2, 3)]["symmetric"] == 1 and rows[(2, 3)]["certified"] == 0  # an L: one diagonal axis through a robot


def test_u_gaps_robot_range_and_interruption():
    full = u_gaps(4)
    part = u_gaps(4, (4, 6))
    assert [r for r in full["rows"] if 4 <= r["robots"] <= 6] == part["rows"] and part["robots"] == [4, 6]
    calls = []

    def tick(k):
        calls.append(k)
        if len(calls) == 30:
            raise KeyboardInterrupt

    cut = u_gaps(4, tick=tick)
    assert not cut["complete"] and cut["sides_done"] and cut["sides_done"] != [1, 2, 3, 4]
    done = set(cut["sides_done"])
    assert [r for r in cut["rows"] if r["side"] in done] == [r for r in full["rows"] if r["side"] in done]


# ------------------------------------------------------------------------------------------
# The fixed-node test on V_M's rotated box, without listing V_M
# ------------------------------------------------------------------------------------------
@settings(max_examples=400)
@given(st.integers(-6, 6), st.integers(0, 5), st.integers(-6, 6), st.integers(0, 5),
       st.sampled_from(SYMMETRIES[1:]), st.integers(-6, 6), st.integers(-6, 6))
def test_fixes_a_node_of_a_rotated_box_against_listing_its_nodes(u0, du, w0, dw, g, tx, ty):
    """Any rotated box, any non-identity grid map of finite order (g plus a translation, no
    glide reflection: the automorphisms of finite configurations): the analytic answer equals
    the one got by listing the box's nodes and applying the map to each."""
    from verifier.paper.definitions import RotatedBox
    from verifier.paper.impossibility import fixes_a_node_of
    from verifier.paper.symmetry import Automorphism

    B = RotatedBox(u0, u0 + du, w0, w0 + dw)
    phi = Automorphism(g, valid_translation(g, tx, ty))
    assert fixes_a_node_of(phi, B) == any(phi(v) == v for v in B.nodes())


def test_certificates_of_huge_coordinates_answer_without_listing_v_m():
    """Two robots 10^11 apart: V_M is a path of about 10^11 nodes, yet the certificates are
    decided at once (the mirror x = 49999999999.5 is partitive and a min-max certificate; the
    mirror y = 0 holds both robots, so it is neither)."""
    R = C([(0, 0), (99999999999, 0)])
    u = ungatherable(R)
    assert [c["where"] for c in u["partitive"]] == [c["where"] for c in u["minmax"]]
    assert any("x = 99999999999/2" in c["where"] or "49999999999.5" in c["where"] for c in u["partitive"])
    assert all("y = 0" not in c["where"] for c in u["minmax"])
