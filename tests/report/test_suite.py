"""verify all: bounds, records, comparison with committed results, the report.

The regression test at the bottom re-runs the quick profile and compares every verdict with
results/claims.json, as a user's CI would.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from verifier.cli import main
from verifier.report.results import DEFAULT_RESULTS, merge_results, write_report
from verifier.report.suite import (
    SuiteError,
    compare,
    load_bounds,
    load_results,
    run_suite,
)

ROOT = Path(__file__).resolve().parents[2]
COMMITTED = ROOT / "results" / "claims.json"


def run(*args):
    return CliRunner().invoke(main, list(args))


def test_bounds_profiles_and_errors(tmp_path):
    quick = load_bounds(profile="quick")
    full = load_bounds(profile="full")
    assert quick["configuration"]["box"] <= full["configuration"]["box"]
    assert quick["configuration"]["method"] == "both"  # enum and smt must agree in the quick run
    with pytest.raises(SuiteError, match="no profile"):
        load_bounds(profile="nope")
    bad = tmp_path / "b.toml"
    bad.write_text("[quick]\n[quick.configuration]\nbox = 0\n[quick.algorithm]\n")
    with pytest.raises(SuiteError, match="positive integer"):
        load_bounds(bad, "quick")
    bad.write_text("not toml [")
    with pytest.raises(SuiteError):
        load_bounds(bad, "quick")


def test_cli_errors_are_one_line(tmp_path):
    for args in (["all", "--profile", "nope"], ["all", "--check", str(tmp_path / "missing.json")],
                 ["all", "--only", "lemma 999"]):
        r = run(*args)
        assert r.exit_code == 2, r.output
        lines = [ln for ln in r.output.splitlines() if ln.strip()]
        assert len(lines) == 1 and lines[0].startswith("Error:") and "Traceback" not in r.output


def test_run_records_counterexample_and_vacuous(tmp_path):
    """Observation 4 fails with 3 robots in a 2x2 box (the single MED's lower-left side is
    empty); Lemma 20's hypothesis (a V/H axis with a disconnected step-graph) cannot be met;
    Lemma 3 holds.  The records carry the verdicts, the counterexample is exported."""
    bounds = tmp_path / "bounds.toml"
    bounds.write_text(
        "[t]\n[t.configuration]\nbox = 3\nmethod = \"both\"\ntimeout = 60\n"
        "[t.algorithm]\nrobots = 9\nbox = 3\n"
    )
    recs = run_suite("t", bounds, tmp_path / "results", only=["observation 4", "lemma 20", "lemma 3"],
                     families=("configuration",))
    by = {r["id"]: r for r in recs}
    assert by["observation 4"]["verdict"] == "counterexample"
    assert sorted(map(tuple, by["observation 4"]["counterexample_robots"])) == [(0, 0), (0, 1), (1, 0)]
    # which part fails: the down-left side of IR (x + y = -1) holds no robot
    assert [e["side"] for p in by["observation 4"]["fails"] for e in p["empty_sides"]] == ["u_lo"]
    assert by["lemma 20"]["verdict"] == "vacuous"
    assert by["lemma 3"]["verdict"] == "holds"
    cx = tmp_path / "results" / "counterexamples" / "t"  # profiles other than full get a subfolder
    for ext in ("json", "svg", "tikz"):
        assert (cx / f"observation-4.{ext}").exists()
    assert "\\begin{tikzpicture}" in (cx / "observation-4.tikz").read_text()
    data = merge_results(tmp_path / "results" / "claims.json", "t", recs)
    write_report(data, tmp_path / "results" / "REPORT.md")
    report = (tmp_path / "results" / "REPORT.md").read_text()
    assert "**observation 4** (counterexample)" in report and "**lemma 20** (vacuous)" in report
    assert "0,0 0,1 1,0" in report
    assert "What fails: each side of IR holds a robot: no robot on the side(s) u_lo (x + y = -1" in report


def test_merge_keeps_other_profiles_and_compare_lists_differences(tmp_path):
    path = tmp_path / "claims.json"
    a = [{"id": "lemma 3", "profile": "quick", "verdict": "holds"}]
    b = [{"id": "lemma 3", "profile": "full", "verdict": "holds"}]
    merge_results(path, "quick", a)
    data = merge_results(path, "full", b)
    assert {r["profile"] for r in data["records"]} == {"quick", "full"}
    fresh = [{"id": "lemma 3", "verdict": "counterexample"}, {"id": "lemma 4", "verdict": "holds"}]
    diffs = compare(load_results(path)["records"], fresh, "quick")
    assert any(d.startswith("lemma 3: committed holds, now counterexample") for d in diffs)
    assert any(d.startswith("lemma 4: new claim") for d in diffs)
    assert compare(load_results(path)["records"], [{"id": "lemma 3", "verdict": "holds"}], "quick") == []


def test_check_detects_a_changed_verdict(tmp_path):
    """A committed file whose verdict for Lemma 3 is altered makes --check exit 1 and name it."""
    data = {"records": [{"id": "lemma 3", "profile": "quick", "verdict": "counterexample"}]}
    f = tmp_path / "claims.json"
    f.write_text(json.dumps(data))
    r = run("all", "--quick", "--family", "configuration", "--only", "lemma 3", "--check", str(f))
    assert r.exit_code == 1, r.output
    assert "lemma 3: committed counterexample, now holds" in r.output


@pytest.mark.skipif(not COMMITTED.exists(), reason="no committed results")
def test_quick_profile_reproduces_the_committed_verdicts():
    """The regression: every verdict of the quick profile equals the committed one."""
    committed = load_results(COMMITTED)["records"]
    assert any(r["profile"] == "quick" for r in committed), "results/claims.json holds no quick-profile records"
    fresh = run_suite("quick", out_dir=None)
    # a claim registered since results/ was last regenerated has no committed verdict to
    # reproduce: compare() lists it as new (verify all --check fails on it); here only the
    # committed verdicts are the regression
    known = {r["id"] for r in committed if r["profile"] == "quick"}
    new = [d for d in compare(committed, fresh, "quick") if d.split(":")[0] not in known]
    assert all("new claim" in d for d in new)
    assert compare(committed, [r for r in fresh if r["id"] in known], "quick") == []
    assert DEFAULT_RESULTS == ROOT / "results"


def test_a_run_of_some_claims_keeps_the_others_of_its_profile(tmp_path):
    """verify all --family algorithm (or --only) replaces the records it re-ran, in place, and keeps
    the profile's other records (it once dropped every configuration record)."""
    path = tmp_path / "claims.json"
    conf = [{"id": f"lemma {i}", "profile": "quick", "family": "configuration", "verdict": "holds"} for i in (1, 2)]
    algo = [{"id": "lemma 37", "profile": "quick", "family": "algorithm", "verdict": "holds"}]
    merge_results(path, "quick", conf + algo)
    rerun = [{"id": "lemma 37", "profile": "quick", "family": "algorithm", "verdict": "counterexample"},
             {"id": "lemma 38", "profile": "quick", "family": "algorithm", "verdict": "holds"}]
    data = merge_results(path, "quick", rerun)
    assert [(r["id"], r["verdict"]) for r in data["records"]] == [
        ("lemma 1", "holds"), ("lemma 2", "holds"), ("lemma 37", "counterexample"), ("lemma 38", "holds")]
    again = merge_results(path, "quick", [{"id": "lemma 2", "profile": "quick", "family": "configuration",
                                           "verdict": "counterexample"}])
    assert [(r["id"], r["verdict"]) for r in again["records"]][:2] == [("lemma 1", "holds"), ("lemma 2", "counterexample")]
    assert len(again["records"]) == 4
