"""benchmarks/recategorise.py: the committed sweeps' categories are what
:func:`verifier.modelcheck.readings.certificate_category` says now, and re-categorising a
sweep whose category was the old one restores the file, its Markdown table included."""

from __future__ import annotations

import json
from pathlib import Path

from benchmark_scripts import load

from verifier.modelcheck import readings as rd
from verifier.paper.configuration import parse_config

ROOT = Path(__file__).resolve().parents[2]
SWEEP = ROOT / "results" / "checker" / "algorithm-gathering-repaired-n10-b4-async.jsonl"
FROZEN_10 = "0,0 0,1 0,2 1,0 1,2 2,0 2,1 2,3 3,2 3,3"  # one of the two 10-robot failures (specs/repairs.md)


def _script():
    return load("recategorise")


def test_committed_categories_are_current():
    lines = [json.loads(raw) for raw in SWEEP.read_text().splitlines()]
    for ln in lines:
        if ln.get("category"):
            assert ln["category"]["certificate"] == rd.certificate_category(parse_config(ln["config"])), ln["config"]
    assert {ln["config"]: ln["category"]["certificate"] for ln in lines if ln.get("category")}[FROZEN_10] == rd.FROZEN_AXIS


def test_an_old_category_is_rewritten_file_and_table(tmp_path):
    mod = _script()
    raws = SWEEP.read_text().splitlines(keepends=True)
    old = []
    for raw in raws:
        ln = json.loads(raw)
        if ln["config"] == FROZEN_10:  # as the sweep wrote it before the frozen-axis category
            rob = ln["category"]["robustness"]
            ln["category"] = {**ln["category"], "certificate": rd.ALGORITHM_FLAW, "label": f"{rd.ALGORITHM_FLAW}; {rob}"}
            raw = json.dumps(ln, sort_keys=True) + "\n"
        old.append(raw)
    sweep = tmp_path / SWEEP.name
    sweep.write_text("".join(old))
    md = tmp_path / SWEEP.name.replace(".jsonl", ".md")
    committed_md = SWEEP.with_suffix(".md").read_text()
    md.write_text(committed_md.replace(f"| I3 | {rd.FROZEN_AXIS} | defaults only | 1 |\n", "")
                  .replace(f"| I3 | {rd.ALGORITHM_FLAW} | defaults only | 1 |", f"| I3 | {rd.ALGORITHM_FLAW} | defaults only | 2 |"))
    assert mod.main([str(sweep)]) == 0
    assert sweep.read_text() == SWEEP.read_text()  # unchanged lines keep their bytes
    assert md.read_text() == committed_md
    assert mod.main([str(sweep)]) == 0 and sweep.read_text() == SWEEP.read_text()  # idempotent


def test_a_missing_sweep_is_a_one_line_error(tmp_path, capsys):
    assert _script().main([str(tmp_path / "none.jsonl")]) == 2
    assert capsys.readouterr().err.startswith("Error: no such sweep file")
