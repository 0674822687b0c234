"""`verify analyze` reports the impossibility certificates (issue 11), and `verify u-gaps` counts the
configurations U misses; bad input to the new command is one line."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

from verifier.cli import main
from verifier.paper.impossibility import u_gaps

DIAGONAL = "0,5 1,6 3,0 6,3"
TWO_COLUMNS = " ".join(f"{x},{y}" for x in (0, 5) for y in range(5))
ASYMMETRIC = "0,0 1,0 3,1"


def invoke(*args):
    return CliRunner().invoke(main, list(args))


def analyze_json(config):
    r = invoke("analyze", config, "--json")
    assert r.exit_code == 0, r.output
    return json.loads(r.stdout)["ungatherable"]


def test_analyze_diagonal_axis_reports_a_minmax_certificate_and_no_partitive_one():
    u = analyze_json(DIAGONAL)
    assert u["partitive"] == []
    assert [(c["kind"], c["axis"], c["equation"], c["partitive"]) for c in u["minmax"]] == [
        ("reflection", "anti-diagonal", "x + y = 6", False)]
    r = invoke("analyze", DIAGONAL)
    (line,) = [ln for ln in r.output.splitlines() if ln.startswith("impossibility certificates:")]
    assert "partitive: none" in line and "min-max [anti-diagonal axis x + y = 6]" in line


def test_analyze_two_columns_reports_a_partitive_one():
    u = analyze_json(TWO_COLUMNS)
    assert sorted(c["where"] for c in u["partitive"]) == ["rotation by 180 about (2.5, 2)", "vertical axis x = 5/2"]
    assert [c["where"] for c in u["minmax"]] == [c["where"] for c in u["partitive"]]
    line = [ln for ln in invoke("analyze", TWO_COLUMNS).output.splitlines() if ln.startswith("impossibility")][0]
    assert "partitive [rotation by 180 about (2.5, 2), vertical axis x = 5/2]" in line and "min-max [the same]" in line


def test_analyze_asymmetric_reports_neither():
    assert analyze_json(ASYMMETRIC) == {"partitive": [], "minmax": []}
    out = invoke("analyze", ASYMMETRIC).output
    assert "impossibility certificates: none" in out


def test_u_gaps_json_is_the_library_result_and_files_round_trip(tmp_path):
    r = invoke("u-gaps", "--box", "3", "--json", "--out", str(tmp_path / "g"))
    assert r.exit_code == 0, r.output
    got = json.loads(r.stdout)
    want = u_gaps(3)
    assert {k: got[k] for k in want} == json.loads(json.dumps(want))
    assert got["command"] == f"verify u-gaps --box 3 --out {tmp_path / 'g'}"
    on_disk = json.loads((tmp_path / "g.json").read_text())
    assert on_disk == got
    md = (tmp_path / "g.md").read_text()
    # the box table: 3x3 has 85 configurations, 7 with a certificate (all partitive), 1 in U, 6 missed
    assert "| 3x3 | 85 | 58 | 7 | 7 | 1 | 0 | 6 |" in md
    assert f"Made by `{got['command']}`" in md
    for kind, label in got["labels"].items():
        assert f"| {label} | {kind} |" in md


def test_u_gaps_text_output():
    r = invoke("u-gaps", "--box", "2")
    assert r.exit_code == 0, r.output
    assert "2  with a certificate, not in U" in r.output
    assert "(e.g. 0,0 1,0)" in r.output and "(e.g. 0,0 1,1)" in r.output


@pytest.mark.parametrize("args,fragment", [
    (["--box", "0"], "bad --box 0"),
    (["--box", "7"], "bad --box 7"),
    (["--box", "x"], "Invalid value for '--box'"),
    (["--robots", "abc"], "bad --robots 'abc'"),
    (["--box", "3", "--robots", "10-12"], "bad --robots 10-12"),
    (["--box", "2", "--out", "/proc/no/such/dir/x"], "cannot write"),
])
def test_u_gaps_bad_input_is_one_line(args, fragment):
    r = invoke("u-gaps", *args)
    assert r.exit_code == 2, r.output
    lines = [ln for ln in r.output.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("Error:") and fragment in lines[0], r.output


def test_u_gaps_interrupted_keeps_and_writes_what_was_counted(tmp_path, monkeypatch):
    from verifier.cli import ugaps as cmd

    def interrupted(box, robots, tick):
        calls = []

        def stop(k):
            calls.append(k)
            if len(calls) == 20:  # inside side 3 of the 3x3 box
                raise KeyboardInterrupt

        return u_gaps(box, robots, stop)

    monkeypatch.setattr(cmd, "u_gaps", interrupted)
    r = invoke("u-gaps", "--box", "3", "--out", str(tmp_path / "g"))
    assert r.exit_code == 130
    assert "Error: interrupted; the counts cover the MER sides [1, 2] in full and were written" in r.output
    data = json.loads((tmp_path / "g.json").read_text())
    assert data["complete"] is False and data["sides_done"] == [1, 2]
    assert "**Incomplete** (interrupted): MER sides counted in full: 1, 2." in (tmp_path / "g.md").read_text()
