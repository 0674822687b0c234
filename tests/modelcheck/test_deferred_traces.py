"""Traces searched for only when kept (issue 10): a sweep's workers build the traces their
parent may export, and the fast engine defers the search with travel counters that only
rebuilds an optimality trace.  Nothing else of a line may change."""

from __future__ import annotations

from dataclasses import fields

import pytest

from models.registry import load_model
from verifier.modelcheck import sweep as sw
from verifier.modelcheck.engine import DeferredViolation, Oracle, Violation
from verifier.modelcheck.fast.checker import FastChecker
from verifier.paper.configuration import parse_config

CYCLIC = "0,0 0,2 1,0 1,2 1,3 2,1 3,0 3,2 3,3"  # executions cycle: optimality is violated
CYCLIC_2 = "0,0 0,1 1,0 1,2 2,0 2,3 3,0 3,2 3,3"  # the same class and violations (I1)
OTHERS = ["0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2", "0,0 0,3 1,0 1,1 2,2 3,0 3,1 3,2 3,3"]


def run(config: str, defer: bool):
    model = load_model("gathering", {})
    ch = FastChecker(model, "async", max_states=60_000, oracle=Oracle(model))
    ch.defer_traces = defer
    return ch, ch.run(parse_config(config))


def test_a_deferred_optimality_violation_is_the_eager_one_once_read(monkeypatch):
    _, eager = run(CYCLIC, defer=False)
    calls = []
    real = FastChecker._optimality_trace
    monkeypatch.setattr(FastChecker, "_optimality_trace", lambda self, *a: calls.append(1) or real(self, *a))
    ch, lazy = run(CYCLIC, defer=True)
    assert [(v.property, v.kind) for v in lazy.violations] == [(v.property, v.kind) for v in eager.violations]
    assert (lazy.verdict, lazy.states, lazy.transitions, lazy.rule_counts) == \
        (eager.verdict, eager.states, eager.transitions, eager.rule_counts)
    (opt,) = [v for v in lazy.violations if v.property == "optimality"]
    assert isinstance(opt, DeferredViolation) and calls == []  # decided without the search
    ch.run(parse_config(OTHERS[0]))  # the checker runs again before the trace is read
    (want,) = [v for v in eager.violations if v.property == "optimality"]
    assert opt.path == want.path and calls == [1]  # searched once, on first read
    assert (opt.message, opt.final_key, opt.counters, opt.loop_start) == \
        (want.message, want.final_key, want.counters, want.loop_start)
    assert all(getattr(opt, f.name) == getattr(want, f.name) for f in fields(Violation)) and calls == [1]


def test_a_deferred_trace_that_cannot_be_found_raises_when_read():
    def fail():
        raise RuntimeError("no trace")

    v = DeferredViolation("optimality", "state", fail)
    assert (v.property, v.kind) == ("optimality", "state")
    with pytest.raises(RuntimeError, match="no trace"):
        v.path  # noqa: B018


def test_a_deferred_violation_checks_what_it_resolves_to():
    v = DeferredViolation("optimality", "state", lambda: Violation("optimality", "state", "m", [1, 2]))
    assert v.message == "m" and v.path == [1, 2] and v.resolve() is v


def lines(policy: str, configs: list[str]) -> list[dict]:
    sw._init_worker("gathering", {}, "async", 60_000, None, traces=policy)
    return [sw.check_configuration(parse_config(c)) for c in configs]


def test_trace_policies_change_only_which_traces_a_line_carries():
    configs = [CYCLIC, *OTHERS, CYCLIC_2]
    full = lines("all", configs)
    first = lines("first", configs)
    none = lines("none", configs)
    strip = lambda ln: {k: v for k, v in ln.items() if k not in ("seconds", "traces")}  # noqa: E731
    assert [strip(a) for a in full] == [strip(b) for b in first] == [strip(c) for c in none]
    assert all("traces" not in ln for ln in none)
    # "first": a trace for the first violation of each (class, property, kind), the same one
    assert full[0]["class"] == full[-1]["class"] and full[0]["violations"] == full[-1]["violations"]
    assert first[0]["traces"] == full[0]["traces"] and len(full[0]["traces"]) == 2
    assert first[-1]["traces"] == [] and len(full[-1]["traces"]) == 2
    seen = set()
    for a, b in zip(full, first):
        want = []
        for tr in a.get("traces", []):
            key = (a["class"], tr["property"], tr["kind"])
            if key not in seen:
                seen.add(key)
                want.append(tr)
        assert b.get("traces", []) == want


def test_an_unknown_trace_policy_is_refused():
    with pytest.raises(ValueError, match="traces: one of all, first, none"):
        sw._init_worker("gathering", {}, "async", 1000, None, traces="some")
