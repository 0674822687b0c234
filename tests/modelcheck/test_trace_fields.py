"""What a trace records of the model's Compute step (rule, class, phase, target), and that
``replay`` reads old traces (without class, phase and target) and new ones alike."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest

from models.base import Snapshot
from models.reference import LineGatherModel
from verifier.modelcheck.engine import Checker
from verifier.modelcheck.trace import build_trace, replay
from verifier.paper.configuration import Configuration
from verifier.paper.grid import BY_NAME
from verifier.report.catalogue import claim_properties

ROOT = Path(__file__).resolve().parents[2]


def traces_of(R: Configuration, model, scheduler: str = "async") -> list[dict]:
    ch = Checker(model, scheduler)
    res = ch.run(R)
    return [build_trace(v, R, model, scheduler, {}, model.name, anchors=res.anchors, oracle=ch.oracle)
            for v in res.violations]


def looks(trace: dict) -> list[dict]:
    out = []
    for e in trace["events"]:
        out += [e] if e["kind"] == "look" else e.get("activations", [])
    return out


@pytest.mark.parametrize("robots, middle", [
    # line-gather on a line of even span: every robot's target is the middle node (hand-computed),
    # in C(0)'s coordinates whatever frame the robot looks in
    ([(0, 0), (3, 0), (4, 0)], (2, 0)),
    ([(5, 1), (5, 4), (5, 5)], (5, 3)),
    ([(-2, 7), (1, 7), (2, 7)], (0, 7)),
])
@pytest.mark.parametrize("scheduler", ["async", "ssync"])
def test_line_gather_reports_the_middle_as_target(robots, middle, scheduler):
    traces = traces_of(Configuration(robots), LineGatherModel(), scheduler)
    assert traces, "0,0 3,0 4,0 is a dead end of line-gather (its docstring)"
    for tr in traces:
        acts = looks(tr)
        assert acts
        for a in acts:
            assert a["class"] == "line" and a["phase"] == "creating-multiplicity"
            assert tuple(a["target"]) == middle, a
            assert a["rule"] in ("approach", "endpoint-waits", "on-target", "wait-approach")
        assert replay(tr, LineGatherModel()).confirmed


def test_target_is_the_local_target_mapped_back():
    """For every look of a Gathering() trace: the frame applied to (target - node) is the target
    the model reports in the robot's own snapshot (the forward map, not to_global's inverse)."""
    from models.registry import load_model

    data = json.loads((ROOT / "results" / "counterexamples" / "theorem-3.json").read_text())
    model = load_model(data["model"], data.get("options") or {})
    R = Configuration([tuple(p) for p in data["initial"]])
    (tr,) = [t for t in traces_of(R, model) if t["kind"] == data["kind"] and t["property"] == data["property"]][:1]
    config = R
    seen = 0
    for e in tr["events"]:
        for a in ([e] if e["kind"] == "look" else e.get("activations", [])):
            g = BY_NAME[a["frame"]]
            node = tuple(a["node"])
            dec = model.compute(Snapshot.take(config, node, g))
            assert (a["rule"], a["class"], a["phase"]) == (dec.rule, dec.cls, dec.phase)
            if dec.target is None:
                assert a["target"] is None
            else:
                t = tuple(a["target"])
                assert g((t[0] - node[0], t[1] - node[1])) == dec.target
                seen += 1
        config = Configuration([tuple(p) for p in e["configuration"]])
    assert seen > 0


def test_replay_reads_old_and_new_traces():
    old = json.loads((ROOT / "results" / "counterexamples" / "lemma-38.json").read_text())
    assert replay(old, claim_properties=claim_properties()).confirmed
    new = traces_of(Configuration([(0, 0), (3, 0), (4, 0)]), LineGatherModel())[0]
    assert all("class" in a and "phase" in a and "target" in a for a in looks(new))
    stripped = copy.deepcopy(new)
    for a in looks(stripped):
        for k in ("class", "phase", "target"):
            del a[k]
    assert replay(new, LineGatherModel()).confirmed and replay(stripped, LineGatherModel()).confirmed
