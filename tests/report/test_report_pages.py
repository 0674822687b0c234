"""`verify all` writes one HTML page per counterexample into counterexamples/ and REPORT.md links
each page (verifier/report/results.py with verifier/report/html.py)."""

from __future__ import annotations

import json
import re

from test_html import Page, header_row

from verifier.report.html import page
from verifier.report.results import merge_results, write_report, write_trace_files
from verifier.report.suite import run_suite


def test_verify_all_writes_and_links_a_page_per_counterexample(tmp_path):
    bounds = tmp_path / "bounds.toml"
    bounds.write_text("[t]\n[t.configuration]\nbox = 3\nmethod = \"both\"\ntimeout = 60\n"
                      "[t.algorithm]\nrobots = 9\nbox = 4\n")
    out = tmp_path / "results"
    recs = run_suite("t", bounds, out, only=["observation 4", "lemma 37", "lemma 3"])
    by = {r["id"]: r for r in recs}
    assert by["observation 4"]["verdict"] == "counterexample" and by["lemma 37"]["verdict"] == "counterexample"
    cx = out / "counterexamples" / "t"
    pages = sorted(p.name for p in cx.glob("*.html"))
    assert pages == ["lemma-37.html", "observation-4.html"]  # lemma 3 holds: no page
    for name in pages:
        payload = json.loads((cx / name).with_suffix(".json").read_text())
        assert (cx / name).read_text() == page(payload)
    obs = (cx / "observation-4.html").read_text()
    assert header_row(obs, "by the definitions") == "a counterexample: the hypothesis holds and the conclusion fails"
    trace = json.loads((cx / "lemma-37.json").read_text())
    assert len(Page((cx / "lemma-37.html").read_text()).frames) == 1 + len(trace["events"])
    data = merge_results(out / "claims.json", "t", recs)
    write_report(data, out / "REPORT.md")
    report = (out / "REPORT.md").read_text()
    links = re.findall(r"\[[^\]]*\]\(([^)]*\.html)\)", report)
    assert sorted(links) == sorted(str(cx / p) for p in pages)


def test_report_links_only_pages_that_exist(tmp_path):
    """A record whose files were written before the pages existed gets no dead link."""
    rec = {"id": "lemma 16", "profile": "full", "family": "configuration", "section": "3.2", "statement": "s",
           "reading": "a => b", "box": 4, "method": "enum", "verdict": "counterexample", "seconds": 0.1,
           "robots": [1, 4], "counterexample": str(tmp_path / "counterexamples" / "lemma-16.json"),
           "counterexample_robots": [[0, 5], [1, 6], [3, 0], [6, 3]]}
    write_report({"records": [rec]}, tmp_path / "REPORT.md")
    assert ".html" not in (tmp_path / "REPORT.md").read_text()
    (tmp_path / "counterexamples").mkdir()
    (tmp_path / "counterexamples" / "lemma-16.html").write_text("x")
    write_report({"records": [rec]}, tmp_path / "REPORT.md")
    assert f"({tmp_path / 'counterexamples' / 'lemma-16.html'})" in (tmp_path / "REPORT.md").read_text()


def test_lemma_export_writes_the_page(tmp_path):
    trace = {"format": "minmax-verify-trace/1", "model": "stay", "options": {}, "scheduler": "async",
             "property": "gathering", "kind": "dead-end", "message": "m", "claim": "lemma 27",
             "initial": [[0, 0], [2, 0]], "k": 1, "events": [], "loop_start": None}
    write_trace_files("lemma 27", trace, tmp_path)
    assert (tmp_path / "lemma-27.html").read_text() == page(trace)
