"""The lead of REPORT.md's part on Gathering() (verifier.report.headline, issue 11 item 5),
on hand-made inputs whose answer is known."""

from __future__ import annotations

import json

from verifier.modelcheck.readings import ALGORITHM_FLAW, UNGATHERABLE
from verifier.report.headline import read_lines, robust_flaws, robust_lemma, section4_lead, size_key


def _line(config, summary, props, cert=ALGORITHM_FLAW, saved=(), cls="I1"):
    return {"config": config, "class": cls, "verdict": "violation", "violations": {"gathering": ["dead-end"]},
            "category": {"certificate": cert, "robustness": summary, "label": f"{cert}; {summary}"},
            "readings": {"summary": summary, "robust_properties": props, "combinations": 12, "explored": 3,
                         "varied": ["guard", "step"], "saved_by": list(saved)}}


BIG = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 3,3"      # side 4
SMALL = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2"    # side 3, same robots
GAP = "0,0 0,1 0,2 0,3 3,0 3,1 3,2 3,3 1,1"

LINES = [
    _line(BIG, "robust", ["gathering", "gathering:dead-end"]),
    _line(SMALL, "robust", ["gathering", "gathering:dead-end", "optimality"]),
    _line("0,0 1,0 2,0 3,0 0,1 1,1 2,1 3,1 0,3", "reading-dependent", [], saved=[{"guard": "unique"}]),
    _line("0,0 1,0 2,0 3,0 0,1 1,1 2,1 3,1 1,3", "reading-dependent", [], saved=[{"guard": "unique"}]),
    _line(GAP, "robust", ["gathering", "gathering:fair-cycle"], cert=UNGATHERABLE),
]

GAPS = {"box": 6, "robots": [1, 36], "rows": [
    {"gaps": 3, "by_kind": {"kind A": 2, "kind B": 1}}, {"gaps": 4, "by_kind": {"kind A": 4}}],
    "examples": {"kind A": [[0, 0], [1, 1]], "kind B": [[0, 1], [1, 0]]}, "labels": {"kind A": "K2", "kind B": "K7"}}


def test_smallest_robust_flaw_of_each_kind():
    f = robust_flaws(LINES)
    assert f["dead end"]["config"] == SMALL  # side 3 beats side 4
    assert f["optimality"]["config"] == SMALL
    assert f["fair cycle"] is None  # the only robust fair cycle has a certificate: a flaw of U
    assert size_key([(0, 0), (3, 0)]) < size_key([(0, 0), (0, 1), (0, 2)])


def test_lead_order_and_counts():
    text = "\n".join(section4_lead([], LINES, GAPS))
    heads = [text.index(h) for h in ("### Robust flaws of Gathering()", "### The configurations U misses",
                                     "### Reading-dependent findings")]
    assert heads == sorted(heads)
    assert f"**dead end**: `{SMALL}`" in text and "**fair cycle**: none robust" in text
    assert "7 configurations up to box 6" in text
    assert "| kind A | K2 | 6 | `0,0 1,1` |" in text and "| kind B | K7 | 1 | `0,1 1,0` |" in text
    assert text.index("| kind A") < text.index("| kind B")  # the larger count first
    assert "1 violating configurations are of this kind" in text
    assert "2 saved by `guard=unique`: e.g. `0,0 1,0 2,0 3,0 0,1 1,1 2,1 3,1 0,3`" in text


def test_lemma_kind_needs_robust_and_no_certificate():
    rec = {"family": "algorithm", "id": "lemma 37", "counterexample_robots": [list(map(int, p.split(","))) for p in SMALL.split()],
           "command": "verify lemma 37 --robots 9 --box 3",
           "readings": {"summary": "robust", "combinations": 4, "varied": ["step"], "saved_by": []}}
    dep = {**rec, "id": "lemma 38", "readings": {"summary": "reading-dependent", "saved_by": [{"step": "view"}]}}
    assert robust_lemma([rec, dep])["id"] == "lemma 37"
    quick = {**dep, "profile": "quick"}  # the same counterexample found by a second profile: said once
    text = "\n".join(section4_lead([rec, dep, quick], LINES, None))
    assert "**lemma**: lemma 37 fails from" in text and "No `results/u-gaps.json`" in text
    assert text.count("lemma 38: reading-dependent; on its counterexample the lemma holds under `step=view`") == 1
    assert robust_lemma([dep]) is None


def test_missing_sweep_is_said(tmp_path):
    text = "\n".join(section4_lead([], None, None))
    assert "No readings sweep is committed" in text
    assert read_lines(tmp_path / "none.jsonl") is None
    p = tmp_path / "x.jsonl"
    p.write_text("\n".join(json.dumps(x) for x in LINES) + "\n")
    assert read_lines(p) == LINES


def test_counterexample_files_carry_the_category(tmp_path):
    """An algorithm counterexample's JSON, HTML page and TikZ carry its category and readings."""
    from pathlib import Path
    from types import SimpleNamespace

    from verifier.modelcheck.readings import counterexample_category
    from verifier.paper.configuration import Configuration
    from verifier.report import results

    trace = json.loads(Path(results.ROOT / "results/counterexamples/lemma-37.json").read_text())
    cat = counterexample_category(Configuration([tuple(p) for p in trace["initial"]]), "reading-dependent")
    rd = {"summary": "reading-dependent", "combinations": 6, "varied": ["step"], "saved_by": [{"step": "view"}]}
    entry = SimpleNamespace(id="lemma 37", statement="s", reading="r")
    results.write_profile_counterexample(entry, trace, {"category": cat, "readings": rd}, tmp_path)
    base = tmp_path / "counterexamples" / results.slug("lemma 37")
    assert json.loads(base.with_suffix(".json").read_text())["category"] == cat
    assert cat["label"] == "no certificate, Gathering() fails; reading-dependent"
    html = base.with_suffix(".html").read_text()
    assert cat["label"] in html and "holds under: step=view" in html
    assert base.with_suffix(".tikz").read_text().startswith(f"% category: {cat['label']}\n")


def test_report_block_names_the_category():
    from verifier.report.results import _block

    rec = {"id": "lemma 38", "verdict": "counterexample", "family": "algorithm", "box": 4, "robots": [9, 9],
           "method": "model-checker (async, gathering)", "reading": "r", "statement": "s",
           "category": {"label": "no certificate, Gathering() fails; reading-dependent"},
           "readings": {"summary": "reading-dependent", "combinations": 6, "varied": ["step"], "failing_under": 4,
                        "saved_by": [{"step": "view"}]}}
    text = "\n".join(_block(rec, {}))
    assert ("Category: no certificate, Gathering() fails; reading-dependent (under 6 combinations of step: "
            "fails under 4; holds under step=view).") in text
