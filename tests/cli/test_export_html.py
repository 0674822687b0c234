"""`verify export FILE --format html` and `verify run ... --export DIR` write the counterexample
page of verifier/report/html.py."""

from __future__ import annotations

import json
import os
from pathlib import Path

from click.testing import CliRunner

from verifier.cli import main
from verifier.report.html import trace_page

THEOREM3 = Path(__file__).resolve().parents[2] / "results" / "counterexamples" / "theorem-3.json"


def test_cli_export_html(tmp_path):
    out = tmp_path / "t.html"
    r = CliRunner().invoke(main, ["export", str(THEOREM3), "--format", "html", "-o", str(out)])
    assert r.exit_code == 0, r.output
    assert out.read_text() == trace_page(json.loads(THEOREM3.read_text()))
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "minmax-verify-trace/1", "initial": [[0, 0]], "events": [{"kind": "move"}]}')
    r = CliRunner().invoke(main, ["export", str(bad), "--format", "html"])
    assert r.exit_code == 2 and r.output.startswith("Error: ") and len(r.output.strip().splitlines()) == 1


def test_run_export_writes_the_page_beside_the_json(tmp_path):
    d = tmp_path / "out"
    r = CliRunner().invoke(main, ["run", "0,0 3,0 4,0", "--model", "line-gather", "--export", str(d), "--no-show-trace"])
    assert r.exit_code == 1
    stems = sorted(f[:-5] for f in os.listdir(d) if f.endswith(".json"))
    assert stems and stems == sorted(f[:-5] for f in os.listdir(d) if f.endswith(".html"))
    for s in stems:
        trace = json.loads((d / f"{s}.json").read_text())
        assert (d / f"{s}.html").read_text() == trace_page(trace)
