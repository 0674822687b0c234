"""Exploratory runs write to ./verify-out (or where they are told), never into the committed
results/ by default (issue 18, item 3).  Every test runs in an empty directory."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from click.testing import CliRunner

from verifier.cli import main
import verifier.cli.claims as claims_cli


@pytest.fixture
def runner(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return CliRunner()


def files_under(root: Path) -> list[str]:
    return sorted(str(p.relative_to(root)) for p in root.rglob("*") if p.is_file())


def test_claims_box_writes_to_the_scratch_folder(runner, tmp_path):
    r = runner.invoke(main, ["claims", "--box", "2", "--method", "enum", "--only", "lemma 3",
                             "--only", "observation 4"])
    assert r.exit_code == 0, r.output
    got = files_under(tmp_path)
    assert "verify-out/claims-by-box.json" in got and "verify-out/claims-by-box.md" in got
    assert all(f.startswith("verify-out/") for f in got), got  # nothing else, no results/
    recs = json.loads((tmp_path / "verify-out" / "claims-by-box.json").read_text())["records"]
    assert {x["claim"] for x in recs} == {"lemma 3", "observation 4"}
    (cx,) = [x["counterexample_file"] for x in recs if x["counterexample_file"]]
    assert cx.startswith("verify-out/counterexamples/")


def test_claims_box_write_results_goes_to_the_repository_results(runner, tmp_path, monkeypatch):
    repo_results = tmp_path / "repo" / "results"
    monkeypatch.setattr(claims_cli, "DEFAULT_RESULTS", repo_results)
    r = runner.invoke(main, ["claims", "--box", "2", "--method", "enum", "--only", "lemma 3", "--write-results"])
    assert r.exit_code == 0, r.output
    assert (repo_results / "claims-by-box.json").exists() and not (tmp_path / "verify-out").exists()
    r = runner.invoke(main, ["claims", "--box", "2", "--method", "enum", "--write-results", "--out", "x"])
    assert r.exit_code == 2 and "not both" in r.output


def test_claims_help_says_where_it_writes(runner):
    text = runner.invoke(main, ["claims", "--help"]).output
    assert "./verify-out" in text and "--write-results" in text


def test_lemma_export_without_a_directory(runner, tmp_path):
    r = runner.invoke(main, ["lemma", "23/b", "--box", "3", "--method", "enum", "--export"])
    assert r.exit_code == 0, r.output
    assert files_under(tmp_path) == ["verify-out/lemma-23-b-box3-enum.json", "verify-out/lemma-23-b-box3-enum.svg"]
    # --export followed by another option still means the default folder
    r = runner.invoke(main, ["lemma", "23/b", "--export", "--box", "3", "--method", "enum"])
    assert r.exit_code == 0, r.output
    r = runner.invoke(main, ["lemma", "23/b", "--box", "3", "--method", "enum", "--export", "mine"])
    assert (tmp_path / "mine" / "lemma-23-b-box3-enum.json").exists()


def test_run_export_without_a_directory(runner, tmp_path):
    r = runner.invoke(main, ["run", "0,0 1,0 2,1", "--export", "--no-show-trace"])
    assert r.exit_code == 1, r.output  # a dead end: a violation
    got = files_under(tmp_path)
    assert got and all(f.startswith("verify-out/trace-") for f in got), got


def test_algorithm_sweep_writes_to_the_scratch_folder(runner, tmp_path):
    r = runner.invoke(main, ["algorithm", "--robots", "3", "--box", "2", "--model", "line-gather"])
    assert r.exit_code == 0, r.output
    assert files_under(tmp_path) == ["verify-out/algorithm-line-gather-n3-b2-async.jsonl"]
    assert not os.path.exists("results")
