"""The claims CLI: ``verify lemma 12 ...``, ``verify claims [--box B]``; JSON shape, files,
error paths (one line, exit 2)."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

from verifier.cli import main
from verifier.paper.configuration import Configuration
from verifier.report.catalogue import all_claims

KEYS = {"claim", "box", "method", "verdict", "seconds", "counterexample"}


def run(*args):
    return CliRunner().invoke(main, list(args))


def test_json_shape_counterexample():
    r = run("lemma", "23/b", "--box", "3", "--method", "enum", "--json")
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    assert KEYS <= set(d)
    assert d["claim"] == "lemma 23/b" and d["box"] == 3 and d["method"] == "enum"
    assert d["verdict"] == "counterexample" and isinstance(d["seconds"], float)
    R = Configuration([tuple(p) for p in d["counterexample"]["robots"]])
    assert all_claims()["lemma 23/b"].is_counterexample(R)


def test_json_shape_holds_and_witness():
    d = json.loads(run("theorem", "1", "--box", "3", "--method", "enum", "--json").output)
    assert d["verdict"] == "holds" and d["counterexample"] is None
    d = json.loads(run("observation", "1", "--box", "3", "--method", "enum", "--json").output)
    assert d["verdict"] == "witness" and len(d["counterexample"]["robots"]) == 2


def test_alias_forms_and_robots():
    for args in (("corollary", "2.1"), ("definition", "10"), ("remark", "i4-shape"), ("observation", "4/a")):
        r = run(*args, "--box", "2", "--method", "enum", "--json")
        assert r.exit_code == 0, (args, r.output)
        assert json.loads(r.output)["claim"] == " ".join(args)
    d = json.loads(run("observation", "4", "--box", "3", "--method", "enum", "--robots", "4-5", "--json").output)
    assert d["robots"] == [4, 5] and len(d["counterexample"]["robots"]) == 4


def test_human_output_has_picture_and_minmax_marks():
    r = run("observation", "4", "--box", "3", "--method", "enum")
    assert r.exit_code == 0
    out = r.output
    assert "statement:" in out and "reading:" in out and "COUNTEREXAMPLE" in out
    assert "O" in out  # a robot on a min-max node in the picture
    assert "3 robots, MER side 2" in out


@pytest.mark.parametrize("args, fragment", [
    (("lemma", "99", "--box", "3"), "unknown claim"),
    (("lemma", "12", "--box", "0", "--method", "enum"), "bad --box"),
    (("lemma", "12", "--box", "1000"), "bad --box"),
    (("lemma", "12", "--box", "3", "--robots", "5-2"), "range is empty"),
    (("lemma", "12", "--box", "3", "--robots", "x"), "bad --robots"),
    (("lemma", "12", "--box", "3", "--robots", "0"), "at least 1"),
    (("lemma", "12", "--box", "3", "--robots", "10"), "at most 9"),
    (("lemma", "12", "--box", "9", "--method", "enum"), "would look at"),
    (("claims", "--box", "3", "--only", "lemma 77", "--method", "enum"), "unknown claim"),
])
def test_errors_are_one_line_exit_2(args, fragment):
    r = run(*args)
    assert r.exit_code == 2, r.output
    lines = [ln for ln in r.output.splitlines() if ln.strip()]
    assert len(lines) == 1 and fragment in lines[0] and "Traceback" not in r.output


def test_claims_listing():
    r = run("claims")
    assert r.exit_code == 0
    from specs.claims_algorithm import ALGORITHM_CLAIMS

    lines = r.output.splitlines()
    assert len(lines) == len(all_claims()) + len(ALGORITHM_CLAIMS)
    first = next(iter(all_claims()))
    assert lines[0].startswith(first + " ")
    assert lines[-1].startswith("theorem 3 ") and lines[-1].endswith("[model checker]")
    assert any(ln.startswith("lemma 12 ") and "step-graph" in ln for ln in lines)


def test_algorithm_claim_through_the_claims_cli():
    """verify lemma N for N in 25..41 runs the model checker on the claim's class.  With the
    correct-on-its-class reference model line-gather, Lemma 41 holds on 4 robots in a 4x4 box;
    a range of robots covers both counts; an impossible bound is a one-line error."""
    r = run("lemma", "41", "--robots", "4", "--box", "4", "--model", "line-gather", "--json")
    assert r.exit_code == 0, r.output
    out = json.loads(r.output)
    assert out["verdict"] == "holds" and out["method"] == "model-checker" and out["matching"] > 0
    both = json.loads(run("lemma", "41", "--robots", "3-4", "--box", "4", "--model", "line-gather", "--json").output)
    three = json.loads(run("lemma", "41", "--robots", "3", "--box", "4", "--model", "line-gather", "--json").output)
    assert both["robots"] == [3, 4] and both["matching"] == three["matching"] + out["matching"]
    for args, frag in [(("lemma", "41", "--robots", "17", "--box", "4"), "impossible bound"),
                       (("lemma", "41", "--model", "nope", "--box", "3"), "cannot load model")]:
        r = run(*args)
        assert r.exit_code == 2 and "Traceback" not in r.output, r.output
        assert frag in r.output


def test_claims_run_writes_results_incrementally(tmp_path):
    out = tmp_path / "res"
    r = run("claims", "--box", "3", "--method", "enum", "--out", str(out),
            "--only", "observation 4", "--only", "lemma 12", "--only", "lemma 23")
    assert r.exit_code == 0, r.output
    data = json.loads((out / "claims-by-box.json").read_text())
    recs = {x["claim"]: x for x in data["records"]}
    assert set(recs) == {"observation 4", "lemma 12", "lemma 23"}
    for x in recs.values():
        assert {"claim", "statement", "reading", "box", "method", "verdict", "seconds", "counterexample_file"} <= set(x)
    assert recs["lemma 12"]["verdict"] == "holds" and recs["lemma 23"]["verdict"] == "vacuous"
    cx = recs["observation 4"]["counterexample_file"]
    assert cx and (out / "counterexamples").is_dir()
    saved = json.loads(open(cx).read())
    assert saved["robots"] == recs["observation 4"]["counterexample"]
    assert open(cx[:-5] + ".svg").read().lstrip().startswith(("<?xml", "<svg"))
    md = (out / "claims-by-box.md").read_text()
    assert "| observation 4 |" in md and "vacuous" in md and "```" in md
    # a second run at another box merges, keeping the first run's records
    r = run("claims", "--box", "2", "--method", "enum", "--out", str(out), "--only", "lemma 12")
    assert r.exit_code == 0
    data = json.loads((out / "claims-by-box.json").read_text())
    assert sorted((x["claim"], x["box"]) for x in data["records"]) == [
        ("lemma 12", 2), ("lemma 12", 3), ("lemma 23", 3), ("observation 4", 3)]


def test_export_writes_json_and_svg(tmp_path):
    r = run("lemma", "23/b", "--box", "3", "--method", "enum", "--export", str(tmp_path))
    assert r.exit_code == 0, r.output
    files = sorted(p.name for p in tmp_path.iterdir())
    assert files == ["lemma-23-b-box3-enum.json", "lemma-23-b-box3-enum.svg"]
    d = json.loads((tmp_path / files[0]).read_text())
    assert d["claim"] == "lemma 23/b" and len(d["robots"]) == 3
