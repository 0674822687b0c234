"""The one results pipeline of `verify all` and `verify claims --box B`: file names, atomic
JSON and Markdown writers, lenient reading of a results file, counterexample files and the
merges of both commands."""

from __future__ import annotations

import json

from verifier.claims.registry import Claim
from verifier.claims.verdict import Verdict
from verifier.paper.configuration import Configuration
from verifier.report.export import build_scene, load_export_input, svg_document
from verifier.report.results import (
    RUNS_JSON,
    RUNS_MD,
    box_record,
    merge_box_record,
    merge_results,
    partial_path,
    read_records,
    slug,
    write_box_counterexample,
    write_json,
    write_partial,
    write_profile,
    write_trace_files,
)


def test_slug_of_both_commands():
    assert slug("corollary 2.1") == "corollary-2-1"  # verify all
    assert slug("corollary 2.1", keep=".") == "corollary-2.1"  # verify claims --box, verify lemma --export
    assert slug("Lemma 23/b") == slug("lemma 23/b", keep=".") == "lemma-23-b"
    assert slug("remark i1-rotation-boundaries") == "remark-i1-rotation-boundaries"


def test_write_json_is_atomic_and_read_records_is_lenient(tmp_path):
    path = tmp_path / "sub" / "claims.json"
    write_json(path, {"records": [{"b": 1, "a": [1, 2]}]})
    assert path.read_text() == '{\n "records": [\n  {\n   "a": [\n    1,\n    2\n   ],\n   "b": 1\n  }\n ]\n}\n'
    assert [p.name for p in path.parent.iterdir()] == ["claims.json"]  # no temporary file left
    assert read_records(path) == [{"a": [1, 2], "b": 1}]
    assert read_records(tmp_path / "missing.json") == []
    (tmp_path / "bad.json").write_text("{not json")
    assert read_records(tmp_path / "bad.json") == []
    (tmp_path / "list.json").write_text("[1, 2]")
    assert read_records(tmp_path / "list.json") == []


CLAIM = Claim(id="corollary 9.1", section="3.2", statement="no row of three", reading="true => no row of 3",
              hypothesis=lambda R: True, conclusion=lambda R: False)


def _verdict(R: Configuration, box: int = 4) -> Verdict:
    return Verdict(claim=CLAIM.id, box=box, method="enum", verdict="counterexample", seconds=0.5,
                   counterexample=R, robots=(1, 3), detail={"n": R.n, "mer_side": 3, "minimal": True})


def test_box_counterexample_keeps_the_dotted_name_and_draws_the_configuration(tmp_path):
    R = Configuration([(0, 0), (1, 0), (2, 0)])
    path = write_box_counterexample(_verdict(R), CLAIM, tmp_path / "cx", robots=(1, 3))
    assert path == str(tmp_path / "cx" / "corollary-9.1-box4-enum-robots1-3.json")
    assert sorted(p.name for p in (tmp_path / "cx").iterdir()) == [
        "corollary-9.1-box4-enum-robots1-3.json", "corollary-9.1-box4-enum-robots1-3.svg"]
    data = json.loads((tmp_path / "cx" / "corollary-9.1-box4-enum-robots1-3.json").read_text())
    assert data["robots"] == [[0, 0], [1, 0], [2, 0]] and data["verdict"] == "counterexample"
    assert load_export_input(json.dumps(data)).config == R
    title = "corollary 9.1: counterexample (3 robots, box 4, enum)"
    assert (tmp_path / "cx" / "corollary-9.1-box4-enum-robots1-3.svg").read_text() == \
        svg_document([build_scene(R, title=title)], title)


def test_merge_box_record_replaces_the_same_claim_and_run(tmp_path):
    R = Configuration([(0, 0), (1, 0), (2, 0)])
    first = box_record(CLAIM, _verdict(R), "enum box 4", None, None)
    merge_box_record(first, tmp_path)
    again = dict(first, seconds=9.0)
    other = dict(first, run="enum box 5", box=5)
    merge_box_record(again, tmp_path)
    merge_box_record(other, tmp_path)
    recs = read_records(tmp_path / RUNS_JSON)
    assert [(r["run"], r["seconds"]) for r in recs] == [("enum box 4", 9.0), ("enum box 5", 0.5)]
    assert (tmp_path / RUNS_MD).read_text().startswith("# Verdicts of the paper's configuration claims")
    assert first["explanation"].startswith("A smallest counterexample has 3 robots in a box of side 3")


def test_write_profile_merges_reports_and_drops_the_partial_file(tmp_path):
    recs = [{"id": "lemma 3", "profile": "quick", "family": "configuration", "section": "3.1",
             "statement": "s", "reading": "r", "box": 3, "method": "enum", "verdict": "vacuous",
             "seconds": 0.1, "robots": [1, 9], "counterexample": None}]
    merge_results(tmp_path / "claims.json", "full", [dict(recs[0], profile="full", verdict="holds")])
    write_partial(tmp_path, "quick", recs)
    assert partial_path(tmp_path, "quick").exists()
    claims_json, report = write_profile(tmp_path, "quick", recs)
    assert not partial_path(tmp_path, "quick").exists()
    assert [r["profile"] for r in read_records(claims_json)] == ["full", "quick"]
    text = report.read_text()
    assert "## Profile `full`" in text and "## Profile `quick`" in text
    assert "**lemma 3** (vacuous). Vacuous at box 3, robots 1-9" in text


def test_trace_files_read_back_as_a_trace(tmp_path):
    trace = {"format": "minmax-verify-trace/1", "model": "stay", "options": {}, "scheduler": "async",
             "property": "gathering", "kind": "dead-end", "message": "m", "claim": "lemma 27",
             "initial": [[0, 0], [2, 0]], "k": 1, "events": [], "loop_start": None}
    path = write_trace_files("lemma 27", trace, tmp_path / "x")
    assert path == str(tmp_path / "x" / "lemma-27.json")
    assert json.loads((tmp_path / "x" / "lemma-27.json").read_text()) == trace
    assert load_export_input((tmp_path / "x" / "lemma-27.json").read_text()).trace is not None
    assert "\\begin{tikzpicture}" in (tmp_path / "x" / "lemma-27.tikz").read_text()
