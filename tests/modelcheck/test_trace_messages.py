"""Every node a violation message names is in C(0)'s coordinates, the trace's own (issue 18, item 1).

The checker finds violations in canonical (reduced) states; a message computed there names nodes
of another frame.  These tests check the message against the trace beside it: on a hand-picked
Lemma 38 counterexample under every grid symmetry and a translation, and on every counterexample
committed under results/ (re-checked by replay, which recomputes the message from the plain
property on the replayed last state)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from models.registry import load_model
from verifier.modelcheck.engine import Checker
from verifier.modelcheck.trace import build_trace, replay
from verifier.paper.configuration import Configuration
from verifier.paper.grid import SYMMETRIES
from verifier.report.catalogue import algorithm_claim, claim_properties

ROOT = Path(__file__).resolve().parents[2]
NODE = re.compile(r"\((-?\d+), (-?\d+)\)")

# Lemma 38 (I3): the robots gather, in some execution, on (1, 2), next to the target (1, 1)
# (found by the checker; the gathering node and the target are read off the replayed trace).
LEMMA38 = [(0, 0), (0, 1), (1, 0), (1, 1), (1, 2), (2, 1), (2, 2), (2, 3), (3, 2)]


def nodes_named(message: str) -> list[tuple[int, int]]:
    return [(int(a), int(b)) for a, b in NODE.findall(message)]


def lemma38_trace(robots) -> dict:
    model = load_model("gathering", {})
    claim = algorithm_claim("lemma 38").as_property()
    R = Configuration(robots)
    ch = Checker(model, "async", properties=[], claims=[claim])
    res = ch.run(R)
    (v,) = [v for v in res.violations if v.property == "lemma 38"]
    tr = build_trace(v, R, model, "async", {}, "gathering", anchors=res.anchors, claim="lemma 38",
                     oracle=ch.oracle, claim_properties={"lemma 38": claim})
    assert v.message == tr["message"], "the violation keeps a message of another frame"
    return tr


@pytest.mark.parametrize("g", range(len(SYMMETRIES)))
def test_lemma38_message_names_the_gathering_node_of_the_trace(g):
    """Under each of the 8 symmetries (and a translation) of the initial configuration, the
    gathering node the message names is the node every robot occupies at the trace's end."""
    sym = SYMMETRIES[g]
    robots = [tuple(a + b for a, b in zip(sym(p), (5, -3))) for p in LEMMA38]
    tr = lemma38_trace(robots)
    last = {tuple(p) for p in tr["events"][-1]["configuration"]}
    assert len(last) == 1, "the Lemma 38 trace ends gathered"
    named = nodes_named(tr["message"])
    assert named[0] == next(iter(last))
    # the target it names is a target some robot reported during the trace, in the same frame
    reported = {tuple(e["target"]) for e in tr["events"] if e.get("target") is not None}
    assert set(named[1:]) <= reported


def committed_traces() -> list[Path]:
    out = []
    for p in sorted((ROOT / "results").rglob("*.json")):
        try:
            data = json.loads(p.read_text(encoding="utf-8"))
        except (json.JSONDecodeError, UnicodeDecodeError):
            continue
        if isinstance(data, dict) and str(data.get("format", "")).startswith("minmax-verify-trace"):
            out.append(p)
    return out


@pytest.mark.parametrize("path", committed_traces(), ids=lambda p: str(p.relative_to(ROOT)))
def test_committed_trace_message_is_what_replay_recomputes(path):
    """Replay recomputes a state violation's message from the plain property on the replayed
    last state (C(0)'s coordinates); the committed message must be exactly that."""
    trace = json.loads(path.read_text(encoding="utf-8"))
    rr = replay(trace, claim_properties=claim_properties())
    assert rr.confirmed, rr.reason
    if trace["kind"] == "state":
        assert rr.reason.endswith(trace["message"]), (rr.reason, trace["message"])


def algorithm_records() -> list[dict]:
    data = json.loads((ROOT / "results" / "claims.json").read_text(encoding="utf-8"))
    return [r for r in data["records"] if r.get("family") == "algorithm" and r.get("message")
            and str(r.get("counterexample", "")).endswith(".json")]


@pytest.mark.parametrize("record", algorithm_records(), ids=lambda r: f"{r['id']}-{r['profile']}")
def test_claims_json_message_is_the_trace_message(record):
    """results/claims.json (and REPORT.md, written from it) repeat the trace's message."""
    trace = json.loads((ROOT / record["counterexample"]).read_text(encoding="utf-8"))
    assert record["message"] == trace["message"]
    report = (ROOT / "results" / "REPORT.md").read_text(encoding="utf-8")
    assert record["message"] in report
