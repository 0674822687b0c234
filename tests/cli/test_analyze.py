"""Tests of `verify analyze` (issue 2, item 6): every input form, the --json keys and types,
the human-readable picture, and the error paths (one line, non-zero exit, no traceback)."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner
from hypothesis import given, settings

from strategies import bf_minmax_nodes, bf_radius, some_configurations
from verifier.cli import main
from verifier.paper.configuration import Configuration, to_pairs_string

GM = {"single", "step", "disconnected-step", "four-cycle", "other"}
CLASSES = {"I1", "I2", "I3", "I4", "U"}


def run(*args):
    result = CliRunner().invoke(main, ["analyze", *args])
    return result


def run_json(text):
    r = run(text, "--json")
    assert r.exit_code == 0, r.output
    return json.loads(r.stdout)


def check_shape(info):
    assert isinstance(info["radius"], int) and not isinstance(info["radius"], bool)
    vm = info["minmax_nodes"]
    assert isinstance(vm, list) and vm == sorted(vm) and vm
    assert all(isinstance(p, list) and len(p) == 2 and all(type(c) is int for c in p) for p in vm)
    assert info["gm_class"] in GM
    assert isinstance(info["symmetries"], list)
    for s in info["symmetries"]:
        assert s["kind"] in ("reflection", "rotation")
        assert isinstance(s["partitive"], bool)
    assert info["class"] in CLASSES


@pytest.mark.parametrize(
    "text",
    [
        "0,0 3,0 2,1",
        "0,0;3,0;2,1",
        "[[0, 0], [3, 0], [2, 1]]",
        "..o./o..o",
        "..o.\no..o\n",
    ],
)
def test_input_forms_give_the_same_answer(text):
    info = run_json(text)
    check_shape(info)
    # the ASCII forms put the bottom-left of the grid at (0, 0): the same robots as the pairs
    assert info["radius"] == 2
    assert info["minmax_nodes"] == [[1, 0], [2, 0]]
    assert info["gm_class"] == "step"
    assert info["symmetries"] == []
    assert info["class"] == "I2"


def test_file_path_input(tmp_path):
    p = tmp_path / "conf.txt"
    p.write_text("o..o\n")
    info = run_json(str(p))
    assert info["minmax_nodes"] == [[1, 0], [2, 0]]
    q = tmp_path / "conf.json"
    q.write_text("[[0, 0], [3, 0]]")
    info = run_json(str(q))
    check_shape(info)
    kinds = sorted((s["kind"], s["partitive"]) for s in info["symmetries"])
    # axis x = 3/2 (edges: partitive), axis y = 0 (nodes), rotation about (3/2, 0) (an edge)
    assert kinds == [("reflection", False), ("reflection", True), ("rotation", True)]
    assert info["class"] == "I4"


def test_multiplicity_in_ascii_input():
    info = run_json("3..o")
    assert info["n"] == 4 and info["radius"] == 2
    assert info["minmax_nodes"] == [[1, 0], [2, 0]]


@settings(max_examples=40)
@given(some_configurations)
def test_json_matches_bruteforce(R):
    info = run_json(to_pairs_string(R))
    check_shape(info)
    assert info["radius"] == bf_radius(R)
    assert info["minmax_nodes"] == [list(v) for v in bf_minmax_nodes(R)]
    assert Configuration([tuple(p) for p in info["robots"]]) == R


def test_human_output():
    r = run("0,0 3,0 2,1")
    assert r.exit_code == 0
    lines = r.output.splitlines()
    # the picture (margin 1): min-max nodes marked '*'
    assert lines[:4] == ["......", "...o..", ".o**o.", "......"]
    assert "radius k: 2" in lines
    assert any(line.startswith("|V_M|: 2") for line in lines)
    assert "G_M: step" in lines
    assert "symmetry: none (asymmetric)" in lines
    assert any(line.startswith("class: I2") for line in lines)
    assert "Weber min-max nodes: [(2, 0)]" in lines


def test_human_output_symmetric():
    r = run("0,0 3,0")
    assert r.exit_code == 0
    sym = [line for line in r.output.splitlines() if line.startswith("symmetry:")]
    assert len(sym) == 3
    assert any("vertical" in s and "edges" in s and "partitive" in s for s in sym)
    assert any("rotation by 180" in s for s in sym)


BAD = {
    "malformed pair": "0,0 1,x",
    "bad JSON": "[[0, 0], [1, 0]",
    "JSON of wrong shape": '[[0, 0, 1], [1, 0, 2]]',
    "JSON not pairs": '{"robots": "0,0"}',
    "ASCII with bad char": "o.x/.o.",
    "ASCII with bad char newline": "o..\n.#.",
    "empty input": "",
    "blank input": "  ",
    "missing file": "/no/such/dir/config.json",
}


@pytest.mark.parametrize("name", sorted(BAD))
@pytest.mark.parametrize("as_json", [False, True])
def test_error_paths(name, as_json):
    args = [BAD[name]] + (["--json"] if as_json else [])
    r = run(*args)
    assert r.exit_code != 0
    assert r.exception is None or isinstance(r.exception, SystemExit)
    assert "Traceback" not in r.output
    err = r.stderr.strip()
    assert err.startswith("Error: ") and len(err.splitlines()) == 1, err
    assert r.stdout == ""


def test_error_in_file_names_the_file(tmp_path):
    p = tmp_path / "bad.txt"
    p.write_text("0,0 1,")
    r = run(str(p))
    assert r.exit_code != 0
    assert "bad.txt" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_negative_first_coordinate_is_a_config_not_an_option():
    info = run_json("-1,0 2,0")
    assert info["minmax_nodes"] == [[0, 0], [1, 0]]
    assert run("--", "-1,0 2,0").exit_code == 0


def test_missing_argument_is_a_usage_error():
    r = run()
    assert r.exit_code != 0 and "Traceback" not in r.output
    assert "Missing argument" in r.stderr
