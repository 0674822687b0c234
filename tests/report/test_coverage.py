"""verify coverage (verifier.report.coverage): the rule table, the directed search, and the
committed results/checker/coverage.json, whose every witness is re-run with the checker."""

from __future__ import annotations

import json
import random
from pathlib import Path

import pytest
from click.testing import CliRunner

from models.gathering import RULES, UNREACHABLE_RULES, GatheringModel
from verifier.cli import main
from verifier.modelcheck.engine import Checker
from verifier.paper.classes import configuration_class
from verifier.paper.configuration import parse_config
from verifier.report import coverage as cv

ROOT = Path(__file__).resolve().parents[2]
COMMITTED = ROOT / "results" / "checker" / "coverage.json"


def test_every_rule_has_a_paragraph_and_a_class():
    for r in RULES:
        para, lemmas = cv.rule_paragraph(r)
        assert para != "?", r
        if r.startswith("I2-ds"):
            assert "lemma 28" in lemmas
        if r.startswith("I4-"):
            assert lemmas == ("lemma 39", "lemma 40")
    assert cv.rule_class("I1-C2-sub1") == "I1" and cv.rule_class("final-I2") is None
    assert cv.rule_class("U-stay") == "U"


def test_sweep_coverage_by_hand(tmp_path):
    p = tmp_path / "s.jsonl"
    lines = [
        {"config": "0,0 1,0 2,0", "class": "I1", "states": 7, "rules": {"a": 2, "b": 1}},
        {"config": "0,0 1,1", "class": "I2", "states": 9, "rules": {"a": 5}},
        {"config": "0,0 3,0", "class": "I2", "states": 1, "rules": {"a": 1}},
    ]
    p.write_text("\n".join(json.dumps(x) for x in lines) + "\n{torn")
    cov = cv.sweep_coverage([str(p)], ["a", "b", "c"])
    assert (cov["a"].configurations, cov["a"].states) == (3, 8)
    # fewest robots first (2), then the smaller box (0,0 1,1 has side 2, 0,0 3,0 side 4)
    assert cov["a"].witness["config"] == "0,0 1,1" and cov["a"].witness["box"] == 2
    assert cov["b"].witness["config"] == "0,0 1,0 2,0" and cov["b"].status == "fired"
    assert cov["c"].status == "never" and cov["c"].witness is None


def test_boundary_samples_are_in_the_box_and_seeded():
    a = [cv.boundary_sample(9, 6, random.Random(3), cls) for cls in (None, "I3", "I4")]
    b = [cv.boundary_sample(9, 6, random.Random(3), cls) for cls in (None, "I3", "I4")]
    assert a == b
    for R in filter(None, a):
        assert R.n == 9 and all(0 <= x < 6 and 0 <= y < 6 for x, y in R.nodes)


def test_directed_search_finds_i4_create_and_the_checker_agrees():
    model = GatheringModel()
    hits, stages, why = cv.directed_search(["I4-create"], model, robots=(9, 9), boxes=(5, 5), samples=0)
    assert why == "every rule found"
    w = hits["I4-create"]
    R = parse_config(w["config"])
    assert configuration_class(R) == "I4" and w["robots"] == 9 and w["box"] == 5
    assert stages[0].method == "exhaustive"
    assert cv.rule_fires(model, R, "I4-create", max_states=1)


def test_coverage_command_without_search(tmp_path):
    sweep = ROOT / "results/checker/algorithm-gathering-n9-b4-async.jsonl"
    out = tmp_path / "cov"
    r = CliRunner().invoke(main, ["coverage", "--sweep", str(sweep), "--no-search", "--out", str(out), "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    assert [t["rule"] for t in d["rules"]] == RULES
    fired = {t["rule"] for t in d["rules"] if t["status"] == "fired"}
    assert "I2-step-case1" in fired and "I4-create" not in fired  # no 9-robot I4 configuration in the 4x4 box
    assert {t["rule"] for t in d["rules"] if t["status"] == "unreachable"} == set(UNREACHABLE_RULES)
    md = (tmp_path / "cov.md").read_text().splitlines()
    assert [ln.split("`")[1] for ln in md if ln.startswith("| `")] == RULES
    bad = CliRunner().invoke(main, ["coverage", "--sweep", str(tmp_path / "none.jsonl")])
    assert bad.exit_code == 2 and "no such sweep file" in bad.output


@pytest.fixture(scope="module")
def committed():
    return json.loads(COMMITTED.read_text())


def test_the_committed_table_lists_every_rule(committed):
    assert [t["rule"] for t in committed["rules"]] == RULES
    for t in committed["rules"]:
        assert t["status"] in ("fired", "found", "unreachable", "not-found")
        if t["status"] == "unreachable":
            assert t["argument"] == UNREACHABLE_RULES[t["rule"]]
        elif t["status"] == "not-found":
            assert t["searched"]["bound"] and t["searched"]["stopped"]
        else:
            assert t["witness"]["robots"] >= 9


def test_every_committed_witness_fires_its_rule(committed):
    """Each fired or found rule: the checker run from its witness (what verify run does) has
    the rule in its rule coverage.  A rule found by the search fires in C(0) itself, so its
    initial state suffices; a sweep's witness is explored in full (its recorded states) by the
    fast engine, the default of verify run (a sweep by the reference engine records at least as
    many states: its travel counters only add states)."""
    from verifier.modelcheck.select import make_checker

    model = GatheringModel()
    for t in committed["rules"]:
        if t["status"] not in ("fired", "found"):
            continue
        w = t["witness"]
        R = parse_config(w["config"])
        res = make_checker("fast", model, "async", properties=[], max_states=max(1, w.get("states") or 1)).run(R)
        assert t["rule"] in res.rule_counts, (t["rule"], w)


def test_default_sweeps_are_the_models_own(tmp_path, monkeypatch):
    """Without --sweep, verify coverage reads results/checker/algorithm-MODEL-n*.jsonl*: the
    sweeps of the repaired model (another model's rules) are not counted for gathering."""
    ch = tmp_path / "results" / "checker"
    ch.mkdir(parents=True)
    cfg = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2"
    (ch / "algorithm-gathering-n9-b3-async.jsonl").write_text(
        json.dumps({"config": cfg, "class": "I1", "states": 2, "rules": {"gathered": 1}}) + "\n")
    (ch / "algorithm-gathering-repaired-n9-b3-async.jsonl").write_text(
        json.dumps({"config": cfg, "class": "I1", "states": 2, "rules": {"U-stay": 1}}) + "\n")
    monkeypatch.chdir(tmp_path)
    r = CliRunner().invoke(main, ["coverage", "--no-search", "--out", str(tmp_path / "c"), "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    assert d["sweeps"] == ["results/checker/algorithm-gathering-n9-b3-async.jsonl"]
    status = {t["rule"]: t["status"] for t in d["rules"]}
    assert status["gathered"] == "fired" and status["U-stay"] == "not-found"


def test_diamond_samples_are_in_the_box_and_seeded():
    a = [cv.diamond_sample(n, b, random.Random(4)) for n in (9, 12) for b in (5, 6, 8)]
    assert a == [cv.diamond_sample(n, b, random.Random(4)) for n in (9, 12) for b in (5, 6, 8)]
    for R, (n, b) in zip(a, [(n, b) for n in (9, 12) for b in (5, 6, 8)]):
        if R is not None:
            assert R.n == n and all(0 <= x < b and 0 <= y < b for x, y in R.nodes)


def test_directed_search_finds_i1_c2_sub2_by_diamond_samples():
    """C2 with a single interior robot: nine robots on three boundaries of a diamond of
    radius 3 and one next to the fourth (box 6); the diamond samples reach it, and the
    checker fires it from that configuration's initial state."""
    model = GatheringModel()
    hand = parse_config("0,3 1,2 2,1 -1,2 -2,1 -3,0 -2,-1 -1,-2 2,0")
    assert configuration_class(hand) == "I1" and model.plan(hand).rule == "I1-C2-sub2"
    hits, stages, why = cv.directed_search(["I1-C2-sub2"], model, robots=(9, 9), boxes=(6, 6), samples=400, seed=1)
    assert why == "every rule found", stages
    assert stages[-1].method == "diamond-sample"
    R = parse_config(hits["I1-C2-sub2"]["config"])
    assert cv.rule_fires(model, R, "I1-C2-sub2", max_states=1)
