"""The REPORT section "A repaired algorithm" (``verifier/report/repaired.py``): the domain split
by certificate, the per-class table beside the paper model's, the per-change table, read from
made-up sweep files whose counts are known, and from the committed sweeps."""

from __future__ import annotations

import gzip
import json
from pathlib import Path

from models.gathering_repaired import REPAIRS
from verifier.paper.configuration import parse_config
from verifier.paper.impossibility import admits_certificate
from verifier.report.repaired import read_lines, repaired_section, split_by_certificate
from verifier.report.results import write_report

ROOT = Path(__file__).resolve().parents[2]
CERT = "0,0 0,1 0,2 1,0 1,1 2,0 2,1 3,0 3,1 3,2"  # 10 robots with a certificate (a U-gap kind)
FREE_I2 = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 3,0 3,1"
FREE_I1 = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2"


def line(config, cls, verdict, violations=None):
    return {"config": config, "class": cls, "verdict": verdict, "violations": violations or {}, "states": 3}


def write(path: Path, lines, gz=False):
    text = "".join(json.dumps(x) + "\n" for x in lines)
    if gz:
        with gzip.open(path, "wt", encoding="utf-8") as fh:
            fh.write(text)
    else:
        path.write_text(text, encoding="utf-8")


def test_split_by_certificate():
    assert admits_certificate(parse_config(CERT)) and not admits_certificate(parse_config(FREE_I2))
    inside, outside = split_by_certificate([line(CERT, "I3", "violation"), line(FREE_I2, "I2", "verified")])
    assert [x["config"] for x in inside] == [FREE_I2] and [x["config"] for x in outside] == [CERT]


def test_section_from_made_up_sweeps(tmp_path):
    checker = tmp_path / "checker"
    checker.mkdir()
    write(checker / "algorithm-gathering-n10-b4-async.jsonl",
          [line(CERT, "I3", "violation", {"gathering": ["dead-end"]}), line(FREE_I2, "I2", "violation",
                                                                             {"multiplicity": ["state"]})])
    write(checker / "algorithm-gathering-repaired-n10-b4-async.jsonl.gz",
          [line(CERT, "I3", "violation", {"gathering": ["dead-end"]}), line(FREE_I2, "I2", "verified")], gz=True)
    write(checker / "algorithm-gathering-repaired-n9-b4-async.jsonl",
          [line(FREE_I1, "I1", "violation", {"gathering": ["dead-end"]})])
    first = {FREE_I1: None, FREE_I2: 1}
    (checker / "repairs-steps-n9-b4-async.json").write_text(json.dumps(
        {"command": "python -m verifier.report.repaired steps", "scheduler": "async", "first": first,
         "smallest": {"1": FREE_I2}}), encoding="utf-8")
    text = "\n".join(repaired_section(tmp_path))
    assert text.startswith("## A repaired algorithm")
    for r in REPAIRS:
        assert f"**{r['id']}**" in text
    # 10 robots: one excluded, one in the domain; the paper fails on it, the repaired model not
    assert "2 initial configurations, 1 with a certificate (excluded), 1 in the domain" in text
    assert "| I2 | 1 | 1 | 1 | 0 | 0 |" in text and "| all | 1 | 1 | 1 | 0 | 0 |" in text
    assert "No configuration of the domain violates a property under the repaired model." in text
    # 9 robots: no paper sweep in the made-up directory; the square is listed
    assert "The paper's model was not swept here." in text and "| I1 | 1 | not run | 0 | 1 | 0 |" in text
    assert f"`{FREE_I1}` (I1, violation: gathering (dead-end))" in text
    # per-change table: one configuration verified from R1 on, one left at the end
    assert f"| R1 | 1 | `{FREE_I2}` | 1 |" in text
    assert f"| R1-R{len(REPAIRS)} | 0 |  | 1 |" in text


def test_an_unknown_paper_verdict_is_neither_fixed_nor_broken():
    from verifier.report.repaired import sweep_table

    paper = [line(FREE_I1, "I1", "unknown"), line(FREE_I2, "I2", "violation"), line(CERT, "I3", "verified")]
    rep = [line(FREE_I1, "I1", "verified"), line(FREE_I2, "I2", "verified"), line(CERT, "I3", "unknown")]
    rows = sweep_table(paper, rep)
    assert "| I1 | 1 | 0 | 1 | 0 | 0 | 0 | 0 |" in rows  # unknown -> verified: not fixed
    assert "| I2 | 1 | 1 | 1 | 0 | 0 | 1 | 0 |" in rows
    assert "| I3 | 1 | 0 | 0 | 0 | 1 | 0 | 1 |" in rows  # verified -> unknown: broken
    assert "| all | 3 | 1 | 2 | 0 | 1 | 1 | 1 |" in rows


def test_section_without_files(tmp_path):
    text = "\n".join(repaired_section(tmp_path))
    assert "No sweep of the repaired model is committed" in text and "is not committed" in text


def test_section_from_the_committed_sweeps():
    results = ROOT / "results"
    path = results / "checker" / "algorithm-gathering-repaired-n9-b4-async.jsonl"
    if not path.exists():  # the files come with the results commit
        return
    lines = read_lines(path)
    bad = [x["config"] for x in lines if x["verdict"] != "verified"]
    assert bad == [FREE_I1]  # only the square resists
    ten, excluded = split_by_certificate(read_lines(results / "checker" / "algorithm-gathering-repaired-n10-b4-async.jsonl"))
    assert len(excluded) == 45 and len(ten) == 992
    assert sorted(x["config"] for x in ten if x["verdict"] != "verified") == [
        "0,0 0,1 0,2 1,0 1,2 1,3 2,0 2,1 3,1 3,3", "0,0 0,1 0,2 1,0 1,2 2,0 2,1 2,3 3,2 3,3"]  # specs/repairs.md
    text = "\n".join(repaired_section(results))
    assert "### 9 robots, 4x4 box (ASYNC)" in text and "### 10 robots, 4x4 box (ASYNC)" in text


def test_write_report_appends_the_section_when_a_repaired_sweep_is_committed(tmp_path):
    write_report({"records": []}, tmp_path / "REPORT.md")
    assert "A repaired algorithm" not in (tmp_path / "REPORT.md").read_text(encoding="utf-8")
    (tmp_path / "checker").mkdir()
    write(tmp_path / "checker" / "algorithm-gathering-repaired-n9-b4-async.jsonl", [line(FREE_I2, "I2", "verified")])
    write_report({"records": []}, tmp_path / "REPORT.md")
    text = (tmp_path / "REPORT.md").read_text(encoding="utf-8")
    assert "\n## A repaired algorithm\n" in text and "| I2 | 1 | not run | 1 | 0 | 0 |" in text


def test_partial_repaired_sweep_is_said_and_compared_on_its_own_configurations(tmp_path):
    """A full-box sweep of the repaired model that did not finish: the section says PARTIAL with
    the box's count, and the paper's column counts only the configurations the repaired file has."""
    checker = tmp_path / "checker"
    checker.mkdir()
    other = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 3,3"
    write(checker / "algorithm-gathering-n9-b4-async.jsonl",
          [line(FREE_I1, "I1", "violation", {"gathering": ["dead-end"]}),
           line(other, "I1", "violation", {"multiplicity": ["state"]})])
    (checker / "algorithm-gathering-repaired-n9-b4-async.md").write_text("Options: defaults.  2 initial configurations",
                                                                       encoding="utf-8")
    write(checker / "algorithm-gathering-repaired-n9-b4-async.jsonl",
          [line(FREE_I1, "I1", "violation", {"gathering": ["dead-end"]})])
    text = "\n".join(repaired_section(tmp_path))
    assert "PARTIAL: 1 of 2 configurations" in text
    assert "| all | 1 | 1 | 0 | 1 | 0 |" in text  # the paper's violation on `other` is not counted


def test_the_list_of_resisting_configurations_is_capped(tmp_path):
    from verifier.report import repaired

    checker = tmp_path / "checker"
    checker.mkdir()
    many = [line(f"0,0 0,1 {x},5", "I1", "violation", {"gathering": ["dead-end"]}) for x in range(repaired.MAX_LISTED + 3)]
    write(checker / "algorithm-gathering-repaired-n3-b6-async.jsonl", many)
    text = "\n".join(repaired_section(tmp_path))
    assert text.count("(I1, violation: gathering (dead-end))") == repaired.MAX_LISTED
    assert "- and 3 more (every one in the sweep file)" in text


def test_the_mechanisms_of_the_violations_are_tabulated_from_their_file(tmp_path):
    """A committed failures file beside a repaired sweep: its labels and shapes appear, and a file
    that covers fewer configurations than the sweep's violations says so."""
    from verifier.report.repaired import failures_file

    checker = tmp_path / "checker"
    checker.mkdir()
    other = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 3,3"
    sweep = checker / "algorithm-gathering-repaired-n9-b4-async.jsonl"
    write(sweep, [line(FREE_I1, "I1", "violation", {"gathering": ["dead-end"]}),
                  line(other, "I3", "violation", {"gathering": ["dead-end"]})])
    assert failures_file(sweep).name == "failures-gathering-repaired-n9-b4-async.jsonl"
    rec = {"config": FREE_I1, "class": "I1", "failures": {"gathering": ["dead-end"]},
           "label": "reaches an ungatherable (partitive) state through a one-orbit state",
           "ungatherable": {"confirmed": True, "shape": "0,0* 0,1*", "events": 20,
                            "orbit_entry": {"shape": "0,0 0,2 1,1* 2,0 2,2"}}}
    failures_file(sweep).write_text(json.dumps(rec) + "\n", encoding="utf-8")
    text = "\n".join(repaired_section(tmp_path))
    assert "| reaches an ungatherable (partitive) state through a one-orbit state | 1 |" in text
    assert "| `0,0* 0,1*` | 1 | I1 1 | `" + FREE_I1 + "` |" in text
    assert "| `0,0 0,2 1,1* 2,0 2,2` | 1 | I1 1 |" in text
    assert "(The file covers 1 of the 2 violating configurations.)" in text


def test_fixed_and_broken_are_counted_configuration_by_configuration(tmp_path):
    """One configuration the repaired model fixes, one it breaks, one violating under both: the
    violation counts are equal (2 and 2) while fixed and broken are 1 each."""
    checker = tmp_path / "checker"
    checker.mkdir()
    a, b, c = FREE_I1, "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 3,3", "0,0 0,1 0,2 1,0 1,1 1,3 2,0 2,1 3,1"
    write(checker / "algorithm-gathering-n9-b4-async.jsonl",
          [line(a, "I1", "violation"), line(b, "I1", "verified"), line(c, "I1", "violation")])
    write(checker / "algorithm-gathering-repaired-n9-b4-async.jsonl",
          [line(a, "I1", "verified"), line(b, "I1", "violation"), line(c, "I1", "violation")])
    text = "\n".join(repaired_section(tmp_path))
    assert "| I1 | 3 | 2 | 1 | 2 | 0 | 1 | 1 |" in text
    assert "| all | 3 | 2 | 1 | 2 | 0 | 1 | 1 |" in text


def test_the_endgame_table_matches_one_orbit_states_by_shape(tmp_path):
    """A made-up endgame file with one state lost under SSYNC (so under ASYNC) and one record
    passing through a translated, rotated copy of it."""
    from verifier.report.repaired import endgame_lines

    checker = tmp_path / "checker"
    checker.mkdir()
    end = {"command": "verify endgame --all-named", "records": [
        {"name": "lost", "configuration": "0,0 0,2 1,1 1,1 2,0 2,2", "scheduler": "ssync", "answer": "no"},
        {"name": "won", "configuration": "0,0 1,1 1,1", "scheduler": "async", "answer": "yes"}]}
    (checker / "endgame.json").write_text(json.dumps(end), encoding="utf-8")
    recs = [{"config": FREE_I1, "class": "I1", "ungatherable": {"confirmed": True,
             "orbit_entry": {"shape": "0,0 0,2 1,1* 2,0 2,2"}}},
            {"config": FREE_I2, "class": "I2"}]
    text = "\n".join(endgame_lines(checker, recs))
    assert "| lost | `0,0 0,2 1,1* 2,0 2,2` | 1 | no | no (from SSYNC) |" in text
    assert "| won | `0,0 1,1*` | 0 |  | yes |" in text
    assert "So 1 of those 2 failing configurations pass" in text
    assert endgame_lines(tmp_path / "none", recs) == []
    # records that name no quiet one-orbit state (the repaired model's 5x5 records under R1-R13)
    text = "\n".join(endgame_lines(checker, [{"config": FREE_I2, "class": "I2"}]))
    assert "| lost | `0,0 0,2 1,1* 2,0 2,2` | 0 | no | no (from SSYNC) |" in text
    assert "None of those 1 failing configurations passes" in text and "So 0" not in text


def test_mechanisms_made_under_other_options_say_so(tmp_path):
    from verifier.report.repaired import failures_file

    checker = tmp_path / "checker"
    checker.mkdir()
    sweep = checker / "algorithm-gathering-repaired-n9-b4-async.jsonl"
    write(sweep, [line(FREE_I1, "I1", "verified"), line(FREE_I2, "I2", "violation", {"gathering": ["dead-end"]})])
    rec = {"config": FREE_I1, "class": "I1", "failures": {"gathering": ["dead-end"]}, "label": "dead end at C(0)",
           "model": {"name": "gathering-repaired", "options": {"repairs": 10}}}
    failures_file(sweep).write_text(json.dumps(rec) + "\n", encoding="utf-8")
    text = "\n".join(repaired_section(tmp_path))
    assert "--model gathering-repaired --option repairs=10 --out" in text
    assert "The records were made with --option repairs=10" in text
    assert "| dead end at C(0) | 1 |" in text and "The file covers" not in text
