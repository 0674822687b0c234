"""benchmarks/recheck_repaired.py: the driver that re-checks every committed sweep of the repaired
model.  Run on a small slice of the committed 4x4 sweep, the current model reproduces every
verdict; a committed verdict the model does not reproduce (verified where the model finds a
violation) is a regression: the driver exits 1 and adopts nothing."""

from __future__ import annotations

import json
from pathlib import Path

from benchmark_scripts import load

ROOT = Path(__file__).resolve().parents[2]
SWEEP = ROOT / "results" / "checker" / "algorithm-gathering-repaired-n9-b4-async.jsonl"
NAME = "algorithm-gathering-repaired-n9-b4-async"
SQUARE = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2"  # the one violation of the committed 4x4 sweep (finding F7)


def _script():
    return load("recheck_repaired")


def _slice(tmp_path: Path, edit=None) -> Path:
    """A committed-sweeps directory holding the square and the first 11 verified lines."""
    lines = [json.loads(raw) for raw in SWEEP.read_text().splitlines()]
    keep = [ln for ln in lines if ln["config"] == SQUARE] + [ln for ln in lines if ln["verdict"] == "verified"][:11]
    if edit:
        keep = [edit(ln) for ln in keep]
    d = tmp_path / "checker"
    d.mkdir()
    (d / f"{NAME}.jsonl").write_text("".join(json.dumps(ln, sort_keys=True) + "\n" for ln in keep))
    (d / f"{NAME}.md").write_text("# committed\n\nOptions: defaults.  12 initial configurations; wall time 1.0 s.  "
                                  "Sample: 12 of the 1415 configurations, drawn with seed 3.\n")
    return d


def test_compare_counts_differing_lines_and_verdict_changes():
    mod = _script()
    old = [{"config": "a", "class": "I1", "verdict": "verified", "seconds": 1, "states": 3},
           {"config": "b", "class": "I2", "verdict": "violation", "seconds": 1, "states": 5},
           {"config": "c", "class": "I2", "verdict": "verified", "seconds": 1, "states": 5}]
    new = [{**old[0], "seconds": 9},  # only the time differs: the same line
           {**old[1], "verdict": "verified"},
           {**old[2], "states": 6}]
    row = mod.compare(old, new)
    assert row == {"lines": 3, "differ": 2, "verdicts": {"I2 violation -> verified": 1}}
    assert mod.regressions(row) == 0
    assert mod.regressions({"verdicts": {"I1 verified -> violation": 2, "I2 violation -> verified": 1}}) == 2


def test_the_current_model_reproduces_the_committed_slice(tmp_path, monkeypatch, capsys):
    mod = _script()
    stale = {"n": 0}

    def stale_count(ln):  # one line recorded with a wrong state count: the re-check corrects it
        if ln["verdict"] == "verified" and not stale["n"]:
            stale["n"] += 1
            return {**ln, "states": ln["states"] + 1}
        return ln

    checker = _slice(tmp_path, stale_count)
    monkeypatch.chdir(ROOT)
    out = tmp_path / "out"
    rc = mod.main(["--change", "R28", "--out", str(out), "--checker", str(checker), "--adopt"])
    assert rc == 0
    assert capsys.readouterr().out.count(f"== {NAME}") == 1
    summary = json.loads((out / "summary.json").read_text())
    assert summary[NAME]["lines"] == 12 and summary[NAME]["verdicts"] == {} and summary[NAME]["differ"] >= 1
    # the re-checked report keeps the committed report's sample sentence
    assert "drawn with seed 3." in (out / f"{NAME}.md").read_text()
    # adopted: the re-checked sweep itself (not the re-run file beside it) replaces the committed one
    assert sorted(q.name for q in checker.iterdir()) == [f"{NAME}.jsonl", f"{NAME}.md"]
    assert (checker / f"{NAME}.jsonl").read_text() == (out / f"{NAME}.jsonl").read_text()
    # a second run finds the sweep done and re-runs nothing
    assert mod.main(["--change", "R28", "--out", str(out), "--checker", str(checker)]) == 0
    assert f"== {NAME}" not in capsys.readouterr().out


def test_a_verdict_the_model_does_not_reproduce_is_a_regression_and_nothing_is_adopted(tmp_path, monkeypatch):
    mod = _script()

    def forge(ln):  # the committed file claims the square verifies
        return {**ln, "verdict": "verified", "violations": {}} if ln["config"] == SQUARE else ln

    checker = _slice(tmp_path, forge)
    before = (checker / f"{NAME}.jsonl").read_text()
    monkeypatch.chdir(ROOT)
    rc = mod.main(["--change", "R28", "--out", str(tmp_path / "out"), "--checker", str(checker), "--adopt"])
    assert rc == 1
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary[NAME]["verdicts"] == {"I1 verified -> violation": 1}
    assert (checker / f"{NAME}.jsonl").read_text() == before
