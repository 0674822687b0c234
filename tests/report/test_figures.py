"""Tests of verifier/report/figures.py and `verify figures`: every figure's search finds a
configuration whose check passes, the checks are re-derived here from brute-force
definitions, the checks reject configurations that do not show the caption, and the written
files are well formed (and compile, when pdflatex is installed)."""

from __future__ import annotations

import itertools
import json
import xml.etree.ElementTree as ET
from functools import lru_cache

import pytest
from click.testing import CliRunner
from test_export import assert_balanced_tikz, compile_tikz, robot_circles, svg_root

from verifier.cli import main
from verifier.paper.configuration import Configuration, parse_config
from verifier.paper.definitions import gm_class, minmax_nodes, minmax_nodes_bruteforce
from verifier.report.export import Annotations, Panel
from verifier.report.figures import (
    ALGORITHM_MIN_ROBOTS,
    BY_ID,
    FIGURE1_STRING,
    FIGURES,
    check_figure2,
    check_figure3,
    check_I1,
    check_I4,
    lemma20_symmetric_dsg_count,
    moves_towards,
    paper_captions,
)
from verifier.paper.grid import manhattan
from verifier.paper.symmetry import automorphisms

IDS = [f.id for f in FIGURES]


@lru_cache(maxsize=None)
def result(fig_id: str):
    return BY_ID[fig_id].search()


@pytest.mark.parametrize("fig_id", IDS)
def test_search_finds_a_configuration_its_check_accepts(fig_id):
    spec = BY_ID[fig_id]
    res = result(fig_id)
    assert res.status == "found", res.reason
    ok, facts = spec.check(res.panels)
    assert ok, facts
    for p in res.panels:
        # the minmax nodes the check relied on agree with the brute-force definition
        assert minmax_nodes(p.config) == minmax_nodes_bruteforce(p.config)
    if spec.algorithm:
        R = res.panels[0].config
        assert R.n >= ALGORITHM_MIN_ROBOTS and not R.has_multiplicity()


def test_searches_are_deterministic():
    for fig_id in ("figure3", "I2", "lemma19"):
        a, b = result(fig_id), BY_ID[fig_id].search()
        assert [p.to_json() for p in a.panels] == [p.to_json() for p in b.panels]


# ------------------------------------------------------------------------------------------
# Independent re-checks (brute force, straight from the definitions)
# ------------------------------------------------------------------------------------------
def labels(panel: Panel) -> dict[str, tuple[int, int]]:
    return {t: v for v, t in panel.annotations.labels.items()}


def test_figure1_string_read_by_hand():
    """Read the figure's configuration column by column from the corner C along CB: the
    characters are the string of Section 2."""
    p = result("figure1").panels[0]
    lab = labels(p)
    C, B, D = lab["C"], lab["B"], lab["D"]
    step_line = ((B[0] - C[0]) // manhattan(B, C), (B[1] - C[1]) // manhattan(B, C))
    step_next = ((D[0] - C[0]) // manhattan(D, C), (D[1] - C[1]) // manhattan(D, C))
    s = ""
    for i in range(manhattan(C, D) + 1):
        for j in range(manhattan(C, B) + 1):
            v = (C[0] + i * step_next[0] + j * step_line[0], C[1] + i * step_next[1] + j * step_line[1])
            s += "1" if v in p.config else "0"
    assert s == FIGURE1_STRING
    assert manhattan(C, B) < manhattan(C, D)


def test_figure3_by_brute_force():
    p0, p1, p2 = result("figure3").panels
    lab = labels(p0)
    m1, m2 = lab["m1"], lab["m2"]
    assert {m1, m2} <= set(minmax_nodes_bruteforce(p0.config))
    (a, b), = p1.arrows
    assert manhattan(b, m1) == manhattan(a, m1) - 1 and manhattan(a, b) == 1
    (c, d), = p2.arrows
    assert a != c and manhattan(d, m1) == manhattan(c, m1) - 1
    assert minmax_nodes_bruteforce(p2.config) == [m2]


def test_figure4_by_brute_force():
    p0, p1 = result("figure4").panels
    m1, m2 = labels(p0)["m1"], labels(p1)["m2"]
    before, after = set(minmax_nodes_bruteforce(p0.config)), set(minmax_nodes_bruteforce(p1.config))
    assert m1 in before and m1 in after and m2 in after and m2 not in before


def test_algorithm_examples_by_hand():
    I3 = result("I3").panels[0].config
    (phi,) = automorphisms(I3)
    assert phi.kind == "reflection" and phi.axis in ("diagonal", "anti-diagonal")
    assert len(minmax_nodes_bruteforce(I3)) == 2
    I4 = result("I4").panels[0].config
    # a half-turn maps the configuration to itself
    assert any(I4.map(phi.g, phi.t) == I4 and phi.kind == "rotation" for phi in automorphisms(I4))
    assert len(minmax_nodes_bruteforce(I4)) == 3
    assert not automorphisms(result("I2").panels[0].config)


# ------------------------------------------------------------------------------------------
# The checks can fail
# ------------------------------------------------------------------------------------------
def test_checks_reject_wrong_configurations():
    one = Configuration([(0, 0), (2, 0), (1, 1)])  # a single min-max node
    assert not check_figure2([Panel(one, annotations=Annotations(labels={(1, 0): "m1"}))])[0]
    p0, p1, p2 = result("figure3").panels
    assert not check_figure3([p0, p2, p1])[0]
    assert not check_figure3([p0, p1])[0]
    R = result("I1").panels[0].config
    fewer = Configuration(R.nodes[:-1])
    assert fewer.n < ALGORITHM_MIN_ROBOTS
    assert not check_I1([Panel(fewer, annotations=Annotations(labels={minmax_nodes(fewer)[0]: "m"}))])[0]
    I4 = result("I4").panels[0]
    broken = Configuration(I4.config.nodes[1:] + [(40, 40)])
    assert not check_I4([Panel(broken, annotations=I4.annotations)])[0]
    for spec in FIGURES:  # every check rejects a bare two-robot configuration
        two = [Panel(Configuration([(0, 0), (5, 1)]))] * len(result(spec.id).panels)
        assert not spec.check(two)[0], spec.id


# ------------------------------------------------------------------------------------------
# Findings: the impossibility reasons hold on bounded searches
# ------------------------------------------------------------------------------------------
def test_no_vertical_symmetry_with_a_disconnected_step_graph():
    tried, hits = lemma20_symmetric_dsg_count()
    assert tried > 1000 and hits == 0


def test_rotations_and_three_minmax_nodes():
    """Bounded check of i4_reason: among configurations symmetric under a half-turn or a
    quarter-turn about a node, edge midpoint or square centre (orbits of a small window),
    every one with exactly three min-max nodes is a half-turn about the middle min-max node
    with G_M a disconnected step-graph; none is a quarter-turn."""
    seen3 = 0
    for c in ((0, 0), (1, 0), (1, 1)):  # centre c/2
        for quarter in (False, True):
            def orbit(v):
                x, y = v
                if not quarter:
                    return frozenset({(x, y), (c[0] - x, c[1] - y)})
                # quarter-turn about (c/2, c/2) needs c[0] == c[1]
                h = c[0]
                return frozenset({(x, y), (h - y, x), (h - x, h - y), (y, h - x)})
            if quarter and c[0] != c[1]:
                continue
            orbits = sorted({orbit((x, y)) for x in range(-2, 3) for y in range(-2, 3)}, key=sorted)
            for r in range(1, 4):
                for combo in itertools.combinations(orbits, r):
                    R = Configuration(set().union(*combo))
                    vm = minmax_nodes(R)
                    if len(vm) != 3:
                        continue
                    seen3 += 1
                    assert not quarter
                    mid = (c[0] / 2, c[1] / 2)
                    assert gm_class(R) == "disconnected-step" and sorted(vm)[1] == mid
    assert seen3 > 0


def test_paper_captions_nested_braces():
    tex = (r"\begin{figure}\centering\includegraphics{ }\caption{A $\mathcal{IR}(\mathcal R)$ test.}"
           r"\label{x1}\end{figure} \begin{figure}\caption{no label}\end{figure}")
    assert paper_captions(tex) == {"x1": r"A $\mathcal{IR}(\mathcal R)$ test."}


# ------------------------------------------------------------------------------------------
# `verify figures DIR`
# ------------------------------------------------------------------------------------------
def test_verify_figures_writes_checked_files(tmp_path):
    out = tmp_path / "figs"
    res = CliRunner().invoke(main, ["figures", str(out)])
    assert res.exit_code == 0, res.output
    index = (out / "README.md").read_text(encoding="utf-8")
    pictures = []
    for spec in FIGURES:
        rec = json.loads((out / f"{spec.id}.json").read_text(encoding="utf-8"))
        assert rec["status"] == "found" and rec["check_passed"] is True and rec["check"]
        first = Panel.from_json(rec["panels"][0])
        assert parse_config(json.dumps(rec["robots"])) == first.config
        # the check re-run on the configuration read back from the file
        assert spec.check([Panel.from_json(p) for p in rec["panels"]])[0]
        root = svg_root((out / f"{spec.id}.svg").read_text(encoding="utf-8"))
        assert len(robot_circles(root)) == sum(len(Panel.from_json(p).config.nodes) for p in rec["panels"])
        tikz = (out / f"{spec.id}.tex").read_text(encoding="utf-8")
        assert_balanced_tikz(tikz)
        assert tikz.count("\\begin{tikzpicture}") == len(rec["panels"])
        assert f"[json]({spec.id}.json)" in index
        pictures.append(tikz)
    # `verify export` reads a figure file back
    res = CliRunner().invoke(main, ["export", str(out / "figure4.json"), "--format", "svg"])
    assert res.exit_code == 0 and len(robot_circles(ET.fromstring(res.output.encode()))) > 0
    compile_tikz(pictures, tmp_path)


def test_verify_figures_unknown_id(tmp_path):
    res = CliRunner().invoke(main, ["figures", str(tmp_path), "--only", "nope"])
    assert res.exit_code == 2 and res.output.startswith("Error: unknown figure")


def test_moves_towards():
    assert sorted(moves_towards((0, 0), (2, 1))) == [(0, 1), (1, 0)]
    assert moves_towards((2, 0), (2, 0)) == []


def test_no_diagonal_axis_crosses_the_fixed_lines():
    """Bounded check of the Lemma 23 finding: configurations symmetric in y = x or in
    x + y = 1 (up to 4 orbits of a 5x5 window) whose G_M is a step-graph never have a
    diagonal axis crossing the fixed lines of IR; the parallel reading does occur."""
    from verifier.paper.classes import diagonal_axis_relation, reflections

    relations = set()
    steps = 0
    for orbit in (lambda v: frozenset({v, (v[1], v[0])}), lambda v: frozenset({v, (1 - v[1], 1 - v[0])})):
        orbits = sorted({orbit((x, y)) for x in range(-2, 3) for y in range(-2, 3)}, key=sorted)
        for r in range(1, 5):
            for combo in itertools.combinations(orbits, r):
                R = Configuration(set().union(*combo))
                if gm_class(R) != "step":
                    continue
                steps += 1
                for phi in reflections(R):
                    relations |= diagonal_axis_relation(R, phi)
    assert steps > 0
    assert "crosses" not in relations and "parallel" in relations


def test_compact_json_round_trip():
    from verifier.cli.export import compact_json

    obj = {"a": [[1, 2], [3, [4, 5]]], "s": "text [ with ] brackets", "e": [], "d": {"x": [1, "m1"]}}
    text = compact_json(obj)
    assert json.loads(text) == obj
    assert '"x": [1, "m1"]' in text
