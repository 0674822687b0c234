"""verify run says when C(0) is outside the paper's hypotheses; verify simulate refuses a
CONFIG with --robots/--box and prints what reproduces a run (issue 18, item 8)."""

from __future__ import annotations

import json

from click.testing import CliRunner

from verifier.cli import main
from verifier.paper.classes import in_U
from verifier.paper.configuration import parse_config

SQUARE = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2"  # 9 robots, class I1, not in U
IN_U = "0,0 0,1 1,0 1,1 1,2 2,0 2,1 2,2 3,0 3,1"  # 10 robots in U under the literal reading


def run(*args):
    return CliRunner().invoke(main, list(args))


def test_the_examples_are_what_they_claim_to_be():
    assert in_U(parse_config(IN_U), "literal") and parse_config(IN_U).n == 10
    assert not in_U(parse_config(SQUARE), "literal") and parse_config(SQUARE).n == 9


def test_few_robots_get_a_note_beside_the_verdict():
    r = run("run", "0,0 1,0 2,1", "--no-show-trace")
    lines = r.output.splitlines()
    i = next(i for i, ln in enumerate(lines) if ln.startswith("model gathering, scheduler async: "))
    assert lines[i + 1].startswith("note: outside the paper's hypotheses: 3 robots, the paper assumes n >= 9")
    d = json.loads(run("run", "0,0 1,0 2,1", "--json").output)
    assert d["hypotheses"]["met"] is False and d["hypotheses"]["robots"] == 3 and d["hypotheses"]["min_robots"] == 9
    assert len(d["hypotheses"]["notes"]) == 1


def test_a_configuration_in_U_gets_a_note_under_the_chosen_reading():
    r = run("run", IN_U, "--no-show-trace")
    assert "note: outside the paper's hypotheses: C(0) is in U, the ungatherable configurations (u_reading=literal" in r.output
    d = json.loads(run("run", IN_U, "--json").output)["hypotheses"]
    assert (d["in_U"], d["u_reading"], d["met"]) == (True, "literal", False)


def test_no_note_inside_the_hypotheses():
    r = run("run", SQUARE, "--no-show-trace")
    assert "outside the paper's hypotheses" not in r.output
    d = json.loads(run("run", SQUARE, "--json").output)["hypotheses"]
    assert d == {"robots": 9, "min_robots": 9, "u_reading": "literal", "in_U": False, "met": True, "notes": []}


def test_simulate_refuses_a_config_with_random_options():
    for extra in (["--robots", "9"], ["--box", "4"], ["--robots", "9", "--box", "4"]):
        r = run("simulate", SQUARE, *extra)
        assert r.exit_code == 2 and "not both" in r.output and len(r.output.strip().splitlines()) == 1


def test_simulate_prints_what_reproduces_a_run():
    r = run("simulate", SQUARE, "--runs", "2", "--seed", "3")
    assert r.exit_code == 0, r.output
    lines = r.output.strip().splitlines()  # (the progress display may leave a blank line)
    assert lines[0] == f"initial configuration: {SQUARE}"
    assert lines[1:4] == ["ooo", "ooo", "ooo"]
    runs = [ln for ln in lines if ln.startswith("run ")]
    assert len(runs) == 2 and all(": gathered on (1, 1) after " in ln for ln in runs)
    d = json.loads(run("simulate", SQUARE, "--runs", "2", "--seed", "3", "--json").output)
    assert [o["node"] for o in d["runs"]] == [[1, 1], [1, 1]]
    # random configurations: each run names its own initial configuration, and re-running
    # simulate on that configuration with the run's seed repeats the run
    r = run("simulate", "--robots", "9", "--box", "4", "--runs", "1", "--seed", "5")
    (line,) = [ln for ln in r.output.splitlines() if ln.startswith("run ")]
    start = line.split(" from ")[1].split(":")[0]
    first = json.loads(run("simulate", "--robots", "9", "--box", "4", "--runs", "1", "--seed", "5", "--json").output)
    assert " ".join(f"{x},{y}" for x, y in first["runs"][0]["initial"]) == start


def test_run_and_simulate_refuse_a_configuration_too_large_for_the_box_they_scan():
    for cmd in ("run", "simulate"):
        r = run(cmd, "0,0 10000000,0")
        assert r.exit_code == 2 and len(r.output.strip().splitlines()) == 1
        assert "spans 10000001 x 1 nodes" in r.output and "'verify analyze' takes any size" in r.output
