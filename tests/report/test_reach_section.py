"""The REPORT sections "Section 4 by (robots, box)" and "Rule coverage of Section 4"
(``verifier/report/reach.py``), read from made-up sweep and coverage files whose counts are
known, and from the committed ones."""

from __future__ import annotations

import gzip
import json
from pathlib import Path

from verifier.report.reach import describe_file, extent, reach_section, sweep_files, sweep_rows

ROOT = Path(__file__).resolve().parents[2]


def line(config, verdict, rules=None, violations=None):
    return {"config": config, "class": "I1", "verdict": verdict, "violations": violations or {}, "states": 3,
            "rules": rules or {}}


A9 = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2"
B9 = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 3,3"
C10 = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2 3,3"


def write(path: Path, lines, gz=False, torn=False):
    text = "".join(json.dumps(x) + "\n" for x in lines) + ('{"config": "0,0' if torn else "")
    if gz:
        with gzip.open(path, "wt", encoding="utf-8") as fh:
            fh.write(text)
    else:
        path.write_text(text, encoding="utf-8")


def fixture(tmp_path: Path) -> Path:
    ch = tmp_path / "checker"
    ch.mkdir()
    # exhaustive, with its md (robots, box, class from the md's first line)
    write(ch / "algorithm-gathering-n9-10-b4-async-I1.jsonl",
          [line(A9, "verified", {"gathered": 1}), line(B9, "violation", {"I1-C1-sub1": 2}, {"gathering": ["dead-end"]}),
           line(C10, "unknown")], torn=True)
    (ch / "algorithm-gathering-n9-10-b4-async-I1.md").write_text(
        "# verify algorithm --robots 9-10 --box 4 --class I1 --scheduler async --model gathering\n\n"
        "Options: defaults.  3 initial configurations (up to symmetry); wall time 1.0 s.  State bound: 50 per "
        "configuration (1 reached it without a violation: unknown).\n")
    # a sample named by its file only (no md), gzipped
    write(ch / "algorithm-gathering-n9-b5-sample2-seed7-async.jsonl.gz",
          [line(A9, "verified", {"gathered": 1, "I4-create": 3}), line(B9, "verified", {"I1-C1-sub1": 1})], gz=True)
    # a sample whose md gives the population
    write(ch / "algorithm-gathering-repaired-n9-b5-async-sample3-seed1.jsonl", [line(A9, "verified")])
    (ch / "algorithm-gathering-repaired-n9-b5-async-sample3-seed1.md").write_text(
        "# verify algorithm --robots 9 --box 5 --scheduler async --model gathering-repaired\n\n"
        "Options: defaults.  3 initial configurations (up to symmetry); wall time 1.0 s.  Sample: 3 of the 900 "
        "configurations, drawn with seed 1.\n")
    # a partial run
    write(ch / "algorithm-gathering-n9-b5-ssync.jsonl",
          [line(B9, "violation", {"gathered": 1}, {"gathering": ["dead-end"], "optimality": ["state"]})])
    (ch / "algorithm-gathering-n9-b5-ssync.md").write_text(
        "# verify algorithm --robots 9 --box 5 --scheduler ssync --model gathering\n\n"
        "Options: defaults.  40 initial configurations (up to symmetry); wall time not measured (partial run).\n\n"
        "PARTIAL: 1 of 40 configurations done (the table counts those); complete it with the same command and "
        "--resume.\n")
    # not sweep files: the engines' copies, a temporary file
    (ch / "engines-n9-b4").mkdir()
    write(ch / "engines-n9-b4" / "fast.jsonl", [line(A9, "verified")])
    (ch / "coverage.json").write_text(json.dumps({
        "command": "verify coverage --out x", "model": "gathering",
        "counts": {"fired": 1, "found": 1, "unreachable": 1, "not-found": 1},
        "rules": [
            {"rule": "gathered", "status": "fired", "witness": {"config": A9, "robots": 9, "box": 3}, "lemmas": ["lemma 27"]},
            {"rule": "I1-C2-sub2", "status": "found", "witness": {"config": B9, "robots": 9, "box": 4}, "lemmas": []},
            {"rule": "I1-none", "status": "unreachable", "witness": None, "lemmas": [], "argument": "ARG"},
            {"rule": "I3-fc-case3", "status": "not-found", "witness": None, "lemmas": ["lemma 36"],
             "searched": {"bound": "9-12 robots, boxes 4-8 (class I3)", "stopped": "time budget reached"}}]}))
    return tmp_path


def test_rows_of_made_up_sweeps(tmp_path):
    d = fixture(tmp_path)
    files = [p.name for p in sweep_files(d / "checker")]
    assert "fast.jsonl" not in files and len(files) == 4
    rows = {r["file"]: r for r in sweep_rows(d / "checker")}
    r = rows["algorithm-gathering-n9-10-b4-async-I1.jsonl"]
    assert (r["robots"], r["box"], r["cls"], r["scheduler"], r["model"]) == ("9-10", 4, "I1", "async", "gathering")
    assert (r["configurations"], r["verified"], r["violation"], r["incomplete"]) == (3, 1, 1, 1)  # the torn line skipped
    assert r["max_states"] == 50 and extent(r) == "exhaustive" and r["robots_seen"] == [9, 10]
    s = rows["algorithm-gathering-n9-b5-sample2-seed7-async.jsonl.gz"]
    assert (s["sample"], s["seed"], s["configurations"], s["verified"]) == (2, 7, 2, 2)
    assert extent(s) == "sample of 2, seed 7"
    t = rows["algorithm-gathering-repaired-n9-b5-async-sample3-seed1.jsonl"]
    assert t["model"] == "gathering-repaired" and extent(t) == "sample of 3 of 900, seed 1 (PARTIAL: 1 done)"
    p = rows["algorithm-gathering-n9-b5-ssync.jsonl"]
    assert p["scheduler"] == "ssync" and extent(p) == "PARTIAL: 1 of 40"
    # the paper's model first, then by robots, box
    assert [r["file"] for r in sweep_rows(d / "checker")][-1].startswith("algorithm-gathering-repaired")


def test_section_text_from_made_up_files(tmp_path):
    d = fixture(tmp_path)
    text = "\n".join(reach_section(d))
    assert text.startswith("## Section 4 by (robots, box)")
    assert ("| gathering | 9-10 | 4 | I1 | async | 3 | 1 | 1 | 1 | 50 | exhaustive | fails | gathering 1 | - | "
            "`checker/algorithm-gathering-n9-10-b4-async-I1.jsonl` |") in text
    assert ("| gathering | 9 | 5 | all | async | 2 | 2 | 0 | 0 | 200000 | sample of 2, seed 7 | "
            "no violation in the sample | - | `I4-create` |") in text
    assert "| PARTIAL: 1 of 40 | fails | gathering 1, optimality 1 | none |" in text
    assert "## Rule coverage of Section 4" in text
    assert "4 rules: 1 fired in the sweeps, 1 found by the directed search" in text
    assert f"| `I1-C2-sub2` | found by the directed search | `{B9}` (9, 4) | - |" in text
    assert "- `I1-none`, unreachable: ARG" in text
    assert "- `I3-fc-case3`, not found: searched 9-12 robots, boxes 4-8 (class I3); stopped: time budget reached." in text


def test_section_without_files(tmp_path):
    text = "\n".join(reach_section(tmp_path))
    assert "No sweep file" in text and "No `checker/coverage.json`" in text


def test_describe_file_refuses_other_names(tmp_path):
    import pytest

    with pytest.raises(ValueError):
        describe_file(tmp_path / "bench.jsonl")


def test_committed_sweeps_have_rows():
    """Every committed sweep file has a row whose counts add up, and the box-4 sweeps of
    9-12 robots are exhaustive."""
    rows = sweep_rows(ROOT / "results" / "checker")
    assert rows
    for r in rows:
        assert r["verified"] + r["violation"] + r["incomplete"] == r["configurations"] > 0, r["file"]
    ex = {(r["robots"], r["box"]) for r in rows if r["model"] == "gathering" and r["cls"] is None and extent(r) == "exhaustive"}
    assert {("9", 4), ("10", 4), ("11", 4), ("12", 4)} <= ex
