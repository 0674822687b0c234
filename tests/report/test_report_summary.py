"""REPORT.md says what fails, at which bound, with the command that prints its counterexample
(issue 18, items 5 and 6): committed runs at larger bounds, the liveness part of the lemmas
that say the robots gather, the summary at the top, the commands agreeing with what the
report shows, the quick profile's explanations collapsed."""

from __future__ import annotations

import json
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

import verifier.report.suite as suite_mod
from verifier.cli import main
from verifier.report.catalogue import ALGORITHM_CLAIMS
from verifier.report.results import merge_results, summary_lines, write_report
from verifier.report.suite import (
    SuiteError,
    compare,
    load_extra_runs,
    load_results,
    reread_extra_run,
    run_suite,
)

ROOT = Path(__file__).resolve().parents[2]
LEMMA40 = "results/checker/i4-box5/lemma-40.json"

BOUNDS = """
[t]
[t.configuration]
box = 3
method = "both"
timeout = 60
[t.algorithm]
robots = 9
box = 3

[[extra_runs]]
claim = "lemma 40"
robots = 9
box = 5
scheduler = "async"
model = "gathering"
file = "results/checker/i4-box5/lemma-40.json"
command = "verify lemma 40 --robots 9 --box 5 --workers 2"
"""


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    """The suite at box 3 (9 robots in a 3x3 box is the full square, an I1 configuration):
    configuration claims by enumeration and z3, algorithm claims by the model checker."""
    d = tmp_path_factory.mktemp("suite")
    (d / "bounds.toml").write_text(BOUNDS)
    recs = run_suite("t", d / "bounds.toml", d / "results")
    data = merge_results(d / "results" / "claims.json", "t", recs)
    write_report(data, d / "results" / "REPORT.md")
    return {r["id"]: r for r in recs}, (d / "results" / "REPORT.md").read_text(), d


def run_cli(args: list[str]) -> dict:
    r = CliRunner().invoke(main, [*args, "--json"])
    assert r.exit_code == 0, r.output
    return json.loads(r.output)


def printed_robots(command: str, fresh_process: bool = False, part: str = "") -> list:
    """The counterexample (or witness) a ``verify ...`` command prints, run as a user runs it;
    of the liveness part checked beside the claim when ``part`` names it."""
    args = shlex.split(command)[1:]
    if fresh_process:
        out = subprocess.run([sys.executable, "-m", "verifier.cli", *args, "--json"], cwd=ROOT,
                             capture_output=True, text=True, check=True).stdout
        d = json.loads(out)
    else:
        d = run_cli(args)
    cx = d["beside"]["counterexample"] if part.endswith("(gathering)") else d["counterexample"]
    return sorted(map(tuple, cx["robots"]))


# ------------------------------------------------------------------------------------------
# item 5: committed runs at larger bounds, the liveness part beside the gathering lemmas
# ------------------------------------------------------------------------------------------
def test_the_committed_box5_run_of_lemma_40_is_reread_and_replayed():
    (run,) = [r for r in load_extra_runs() if r["claim"] == "lemma 40"]
    x = reread_extra_run(run)
    assert (x["verdict"], x["box"], x["robots"]) == ("counterexample", 5, [9, 9])
    assert x["counterexample_robots"][0] == [0, 0] and len(x["counterexample_robots"]) == 9
    assert x["replay"].startswith("lemma 40 violation confirmed")


def test_the_committed_box5_run_of_lemma_28_is_reread_and_replayed():
    """Lemma 28 at box 5: the trace's C(0) is I2 with a disconnected step-graph of 3 min-max
    nodes (odd), and after the first move V_M has 4 nodes and another target is computed."""
    from verifier.paper.configuration import Configuration
    from verifier.paper.definitions import gm_class, minmax_nodes

    (run,) = [r for r in load_extra_runs() if r["claim"] == "lemma 28"]
    x = reread_extra_run(run)
    assert (x["verdict"], x["box"], x["robots"]) == ("counterexample", 5, [9, 9])
    assert x["replay"].startswith("lemma 28 violation confirmed")
    R = Configuration([tuple(p) for p in x["counterexample_robots"]])
    assert gm_class(R) == "disconnected-step" and len(minmax_nodes(R)) == 3
    trace = json.loads((ROOT / run["file"]).read_text())
    after = Configuration([tuple(p) for p in trace["events"][-1]["configuration"]])
    assert len(minmax_nodes(after)) == 4


def test_a_committed_run_that_does_not_check_out_is_unknown(tmp_path):
    trace = json.loads((ROOT / LEMMA40).read_text())
    base = {"claim": "lemma 40", "robots": 9, "box": 5, "scheduler": "async", "model": "gathering",
            "command": "verify lemma 40 --robots 9 --box 5"}

    def reread(data, **over):
        p = tmp_path / "t.json"
        p.write_text(json.dumps(data))
        return reread_extra_run({**base, "file": str(p), **over})

    bad = json.loads(json.dumps(trace))
    bad["events"][0]["destination"] = [9, 9]  # the model does not compute this move
    x = reread(bad)
    assert x["verdict"] == "unknown" and "does not replay" in x["reason"]
    assert reread(trace, box=4)["verdict"] == "unknown"  # its C(0) does not fit a 4x4 box
    assert reread(trace, robots=10)["verdict"] == "unknown"
    assert reread(trace, claim="lemma 39")["verdict"] == "unknown"  # a trace of another claim
    x = reread_extra_run({**base, "file": "results/checker/i4-box5/none.json"})
    assert x["verdict"] == "unknown" and "cannot read" in x["reason"]


def test_extra_runs_are_validated(tmp_path):
    p = tmp_path / "b.toml"
    p.write_text('[[extra_runs]]\nclaim = "lemma 99"\nbox = 5\nfile = "x"\ncommand = "y"\n')
    with pytest.raises(SuiteError, match="lemmas registered are 1-41"):
        load_extra_runs(p)
    p.write_text('[[extra_runs]]\nclaim = "lemma 40"\nbox = 5\nfile = "x"\n')
    with pytest.raises(SuiteError, match="no 'command'"):
        load_extra_runs(p)


def test_the_verdict_table_shows_the_larger_bound(small_run):
    by, report, _ = small_run
    r = by["lemma 40"]
    assert r["verdict"] == "vacuous" and r["extra_runs"][0]["verdict"] == "counterexample"
    row = next(ln for ln in report.splitlines() if ln.startswith("| lemma 40 |"))
    assert "**vacuous**; box 5, n 9-9 (committed run): **counterexample**" in row


def test_the_gathering_lemmas_show_their_liveness_part(small_run):
    by, report, _ = small_run
    # the reading: every lemma saying the robots gather at the target carries the property
    # gathering beside it; Theorem 3 has it in its own reading
    gathers = {cid for cid, c in ALGORITHM_CLAIMS.items() if "gather at" in c.statement}
    assert gathers == {"lemma 27", "lemma 34", "lemma 38", "lemma 40"}
    assert all(ALGORITHM_CLAIMS[c].liveness == ("gathering",) for c in gathers)
    assert "gathering" in ALGORITHM_CLAIMS["theorem 3"].builtin
    # the full 3x3 square (I1) dead-ends: Lemma 27 holds as read, its liveness part fails
    r = by["lemma 27"]
    assert r["verdict"] == "holds" and r["beside"]["verdict"] == "counterexample"
    assert r["beside"]["counterexample_robots"] == [[x, y] for x in range(3) for y in range(3)]
    row = next(ln for ln in report.splitlines() if ln.startswith("| lemma 27 |"))
    assert "holds; liveness (gathering): **counterexample**" in row
    d = run_cli(["lemma", "27", "--box", "3"])
    assert d["verdict"] == "holds" and d["beside"]["verdict"] == "counterexample"


def test_compare_reads_the_new_fields_only_where_committed(small_run):
    by, _, _ = small_run
    fresh = list(by.values())
    old_style = [{k: v for k, v in r.items() if k not in ("extra_runs", "beside")} for r in fresh]
    assert compare([{**r, "profile": "t"} for r in old_style], fresh, "t") == []
    changed = json.loads(json.dumps(fresh))
    for r in changed:
        if r["id"] == "lemma 40":
            r["extra_runs"][0]["verdict"] = "unknown"
        if r["id"] == "lemma 27":
            r["beside"]["verdict"] = "holds"
    diffs = compare(changed, fresh, "t")
    assert any(d.startswith("lemma 40: committed runs at larger bounds") for d in diffs)
    assert any(d.startswith("lemma 27: its gathering part was holds, now counterexample") for d in diffs)


# ------------------------------------------------------------------------------------------
# item 6: the summary, and the commands that print what the report shows
# ------------------------------------------------------------------------------------------
def test_report_opens_with_what_fails(small_run):
    by, report, _ = small_run
    assert report.index("## What fails") < report.index("## Profile `t`")
    summary = report.split("## What fails")[1].split("\n## ")[0]  # up to the next section
    lines = [ln for ln in summary.splitlines() if ln.startswith("- **")]
    failing = {r["id"] for r in by.values() if r["verdict"] == "counterexample"}
    named = {ln[4:].split("**")[0].split(",")[0] for ln in lines}
    assert failing | {"lemma 27", "lemma 40"} == named
    for ln in lines:
        assert "fails at box" in ln and "reproduce: `verify " in ln
    (l40,) = [ln for ln in lines if ln.startswith("- **lemma 40**")]
    assert "box 5, n 9-9" in l40 and "committed run" in l40 and LEMMA40 in l40
    (t3,) = [ln for ln in lines if ln.startswith("- **theorem 3**")]
    assert "trace: [" in t3 and "verify replay" in t3


def test_every_failing_claim_prints_what_the_report_shows(small_run):
    """For every failure of the summary, its command prints the configuration the report
    shows (enumeration and the model checker in this process, the same functions a user's
    command calls)."""
    by, report, _ = small_run
    for rec in by.values():
        from verifier.report.results import failures

        for x in failures(rec) + ([{"command": rec["command"], "robots": rec["counterexample_robots"]}]
                                  if rec["verdict"] == "witness" else []):
            if "committed run" in x.get("bound", ""):
                continue  # a 4-minute sweep; its trace is re-read and replayed instead (above)
            got = printed_robots(x["command"], part=x.get("what", ""))
            want = sorted(map(tuple, x["robots"]))
            assert got == want, (rec["id"], x["command"])
            assert f"`{' '.join(f'{a},{b}' for a, b in want)}`" in report


def test_a_z3_reproduction_runs_as_the_command_in_a_fresh_process(tmp_path, monkeypatch):
    """Where enumeration would be too large the command uses z3, whose answer depends on the
    process's history: the suite then takes the answer of that very command run afresh."""
    monkeypatch.setattr(suite_mod, "REPRO_ENUM_LIMIT", 0)
    (tmp_path / "b.toml").write_text(BOUNDS.split("[[extra_runs]]")[0])
    recs = run_suite("t", tmp_path / "b.toml", None, only=["observation 4", "lemma 23/b"], families=("configuration",))
    for r in recs:
        assert "--method smt" in r["command"]
        got = printed_robots(r["command"], fresh_process=True)
        assert got == sorted(map(tuple, r["counterexample_robots"]))


def test_the_second_profile_collapses_its_explanations(small_run):
    by, _, d = small_run
    recs = [{**r, "profile": "full"} for r in by.values()] + [{**r, "profile": "quick"} for r in by.values()]
    write_report({"records": recs}, d / "two.md")
    text = (d / "two.md").read_text()
    full, quick = text.split("## Profile `quick`")
    assert full.count("**observation 4** (counterexample)") == 1
    assert "**observation 4** (counterexample)" not in quick
    assert "As in profile `full` (same verdict and counterexample, explained there): " in quick
    assert len(summary_lines(recs)) == len(summary_lines([r for r in recs if r["profile"] == "full"]))


COMMITTED = ROOT / "results" / "claims.json"


@pytest.mark.skipif(not COMMITTED.exists(), reason="no committed results")
def test_the_committed_report_agrees_with_its_commands():
    """Every failure of the committed results: its command prints the counterexample that
    results/claims.json and REPORT.md show.  (Records written before the commands existed
    carry none, and there is nothing to compare until results/ is regenerated.)"""
    from verifier.report.results import failures

    recs = load_results(COMMITTED)["records"]
    report = (ROOT / "results" / "REPORT.md").read_text()
    checked = set()
    for rec in recs:
        for x in failures(rec):
            if (not x.get("command") or "committed run" in x["bound"] or "committed sweep" in x["bound"]
                    or x["command"] in checked):  # a run at a larger bound is re-read, not re-run here
                continue
            checked.add(x["command"])
            got = printed_robots(x["command"], fresh_process="--method smt" in x["command"], part=x["what"])
            want = sorted(map(tuple, x["robots"]))
            assert got == want, x["command"]
            assert f"reproduce: `{x['command']}`" in report and f"`{' '.join(f'{a},{b}' for a, b in want)}`" in report
    if not checked:
        pytest.skip("results/claims.json predates the reproduction commands (regenerate results/)")


def test_an_extra_run_with_rerun_is_checked_again(tmp_path):
    """rerun = true: no file; verify all checks the claim at that bound on its class (the 21 I4
    configurations of 10 robots in the 4x4 box: their centre is not a node, the robots stay,
    so no target is ever reported and Lemma 39 holds there; its C(0) count is the class's)."""
    p = tmp_path / "b.toml"
    p.write_text('[[extra_runs]]\nclaim = "lemma 39"\nrobots = 10\nbox = 4\nrerun = true\n'
                 'command = "verify lemma 39 --robots 10 --box 4"\n')
    (run,) = load_extra_runs(p)
    x = reread_extra_run(run)
    assert (x["verdict"], x["box"], x["robots"], x["source"]) == ("holds", 4, [10, 10], "re-run")
    assert "21 initial configurations (class I4" in x["reason"]
    p.write_text('[[extra_runs]]\nclaim = "lemma 39"\nbox = 4\ncommand = "y"\n')
    with pytest.raises(SuiteError, match="no 'file'"):
        load_extra_runs(p)


def test_extra_run_profiles_are_validated(tmp_path):
    p = tmp_path / "b.toml"
    p.write_text('[[extra_runs]]\nclaim = "lemma 39"\nbox = 4\nrerun = true\ncommand = "y"\nprofiles = "full"\n')
    with pytest.raises(SuiteError, match="profiles must be a list"):
        load_extra_runs(p)
    p.write_text('[[extra_runs]]\nclaim = "lemma 39"\nbox = 4\nrerun = true\ncommand = "y"\nprofiles = ["full"]\n')
    assert load_extra_runs(p)[0]["profiles"] == ["full"]
