"""The box-4 / box-5 comparison of REPORT.md (verifier.report.larger_box), on hand-made sweep lines."""

import json

from verifier.report.larger_box import compare_sweeps, larger_box_section, mer_side


def _line(config, verdict="verified", violations=None, rules=None, states=10, cls="I1"):
    return {"config": config, "verdict": verdict, "violations": violations or {}, "rules": rules or {},
            "states": states, "class": cls}


A = "0,0 0,1 1,0"          # fits a 2x2 box
B = "0,0 0,2 2,0"          # needs a 3x3 box
C = "0,0 1,2 2,1"          # needs a 3x3 box


def test_mer_side():
    assert (mer_side(A), mer_side(B), mer_side("5,5")) == (2, 3, 1)


def test_compare_counts_new_properties_rules_and_smallest():
    small = {A: _line(A, "violation", {"gathering": ["dead-end"]}, {"r1": 3})}
    large = {A: _line(A, "violation", {"gathering": ["dead-end"]}, {"r1": 3}),
             B: _line(B, "violation", {"never-U": ["state"], "gathering": ["fair-cycle"]}, {"r2": 1}, states=50),
             C: _line(C, "violation", {"never-U": ["state"]}, {"r2": 2, "r3": 0}, states=7)}
    cmp = compare_sweeps(small, large, small_box=2)
    g, u = cmp["properties"]["gathering"], cmp["properties"]["never-U"]
    assert (g["small"], g["large"], g["beyond"], g["smallest_beyond"]) == (1, 2, 1, B)
    assert (u["small"], u["large"], u["beyond"], u["smallest_beyond"], u["states"]) == (0, 2, 2, C, 7)
    assert cmp["new_properties"] == ["never-U"]
    assert cmp["new_rules"] == {"r2": 2}  # r3 never fired (count 0)
    assert cmp["common"] == 1 and cmp["disagree"] == []


def test_compare_flags_an_inconsistent_configuration():
    small = {A: _line(A)}
    large = {A: _line(A, "violation", {"optimality": ["cycle"]})}
    assert compare_sweeps(small, large, 2)["disagree"] == [A]


def test_section_reads_the_committed_files_and_says_partial(tmp_path):
    checker = tmp_path / "checker"
    checker.mkdir()
    (checker / "algorithm-gathering-n9-b2-async.jsonl").write_text(json.dumps(_line(A)) + "\n")
    (checker / "algorithm-gathering-n9-b3-async.jsonl").write_text(
        json.dumps(_line(A)) + "\n" + json.dumps(_line(B, "violation", {"never-U": ["state"]})) + "\n")
    text = "\n".join(larger_box_section(tmp_path, small_box=2, large_box=3, total=5))
    assert "PARTIAL: 2 of 5 configurations" in text
    assert "**never-U**" in text and f"`{B}`" in text
    assert "the 1 configurations in both sweeps have the same verdict" in text
    assert "complete" in "\n".join(larger_box_section(tmp_path, small_box=2, large_box=3, total=2))
    assert larger_box_section(tmp_path, small_box=7, large_box=8) == []
