"""benchmarks/checked_game.py: the checker's question put to every algorithm, for each failing
line of a sweep; answered once per configuration, kept as it is answered, resumed."""

from __future__ import annotations

import json
from pathlib import Path

from benchmark_scripts import load

import pytest

ROOT = Path(__file__).resolve().parents[2]
FROZEN_FIVE = "0,0 0,1 1,0 2,4 4,2"  # no algorithm keeps every property (the frozen-axis certificate)
LINE = "0,0 1,0 2,0"  # three on a line: gatherable by some algorithm


def _script():
    return load("checked_game")


def _sweep(path: Path) -> Path:
    cat = {"certificate": "no certificate, Gathering() fails", "robustness": "defaults only", "label": "x"}
    lines = [{"config": FROZEN_FIVE, "class": "I3", "verdict": "violation", "violations": {"gathering": ["dead-end"]},
              "category": cat},
             {"config": "0,0 0,1", "class": "I1", "verdict": "verified"},
             {"config": LINE, "class": "I1", "verdict": "violation", "violations": {"gathering": ["dead-end"]},
              "category": {**cat, "certificate": "ungatherable, not in U"}}]
    path.write_text("".join(json.dumps(ln) + "\n" for ln in lines))
    return path


def test_failing_lines_and_the_answers(tmp_path):
    mod = _script()
    sweep = _sweep(tmp_path / "s.jsonl")
    assert [ln["config"] for _, ln in mod.failing_lines([str(sweep), str(sweep)], False)] == [FROZEN_FIVE, LINE]
    assert [ln["config"] for _, ln in mod.failing_lines([str(sweep)], True)] == [FROZEN_FIVE]
    out = tmp_path / "out"
    assert mod.main([str(sweep), "--out", str(out), "--scheduler", "ssync"]) == 0
    recs = {r["config"]: r for r in map(json.loads, (out / "checked-game.jsonl").read_text().splitlines())}
    assert recs[FROZEN_FIVE]["answer"] == "no" and recs[FROZEN_FIVE]["multiplicity_on_target"]
    assert recs[FROZEN_FIVE]["targets"] == [[1, 2], [2, 1]] and recs[FROZEN_FIVE]["budget"] == 3
    assert recs[LINE]["answer"] == "yes"
    md = (out / "checked-game.md").read_text()
    assert f"| `{FROZEN_FIVE}` | I3 | gathering | on the meeting node | ssync | **no** |" in md


def test_a_second_run_asks_nothing_again(tmp_path, monkeypatch):
    mod = _script()
    sweep = _sweep(tmp_path / "s.jsonl")
    out = tmp_path / "out"
    assert mod.main([str(sweep), "--out", str(out), "--scheduler", "pairs", "--only-uncertified"]) == 0
    before = (out / "checked-game.jsonl").read_text()

    def boom(*_a, **_k):
        raise AssertionError("asked again")

    monkeypatch.setattr(mod, "ask", boom)
    assert mod.main([str(sweep), "--out", str(out), "--scheduler", "pairs", "--only-uncertified"]) == 0
    assert (out / "checked-game.jsonl").read_text() == before
    with pytest.raises(AssertionError):  # another bound is another question
        mod.main([str(sweep), "--out", str(out), "--scheduler", "pairs", "--max-states", "10", "--only-uncertified"])


def test_a_missing_sweep_is_one_line(tmp_path, capsys):
    assert _script().main([str(tmp_path / "nope.jsonl"), "--out", str(tmp_path)]) == 2
    assert "no such sweep file" in capsys.readouterr().err
