"""benchmarks/export_sweep_traces.py: the traces of a re-checked sweep, re-made from its lines.

On the committed repaired 4x4 sweep (one violating configuration, the 3x3 square): the traces
written cover every (class, property, kind) of the file, each replays, and a file whose line
the model does not reproduce is refused."""

from __future__ import annotations

import json
from pathlib import Path

from benchmark_scripts import load

from verifier.modelcheck.trace import replay

ROOT = Path(__file__).resolve().parents[2]
SWEEP = ROOT / "results" / "checker" / "algorithm-gathering-repaired-n9-b4-async.jsonl"


def _script():
    return load("export_sweep_traces")


def _kinds(path: Path) -> set:
    out = set()
    for raw in path.read_text().splitlines():
        line = json.loads(raw)
        out |= {(line["class"], p, k) for p, kinds in line.get("violations", {}).items() for k in kinds}
    return out


def test_every_kind_of_the_sweep_gets_a_trace_that_replays(tmp_path):
    out = tmp_path / "traces"
    out.mkdir()
    (out / "stale.json").write_text("{}")  # an old trace is removed
    assert _script().main([str(SWEEP), "--out", str(out), "--model", "gathering-repaired"]) == 0
    traces = [json.loads(p.read_text()) for p in sorted(out.glob("*.json"))]
    assert not (out / "stale.json").exists()
    got = set()
    for tr in traces:
        assert replay(tr).confirmed
        got.add((tr["property"], tr["kind"]))
    assert got == {(p, k) for _, p, k in _kinds(SWEEP)} and got
    assert len(list(out.glob("*.txt"))) == len(traces)


def test_a_line_the_model_does_not_reproduce_is_an_error(tmp_path, capsys):
    lines = [json.loads(raw) for raw in SWEEP.read_text().splitlines()]
    verified = next(ln for ln in lines if ln["verdict"] == "verified")
    forged = dict(verified, verdict="violation", violations={"gathering": ["dead-end"]})
    sweep = tmp_path / "forged.jsonl"
    sweep.write_text(json.dumps(forged) + "\n")
    assert _script().main([str(sweep), "--out", str(tmp_path / "t"), "--model", "gathering-repaired"]) == 1
    assert "the model gives verified" in capsys.readouterr().err
