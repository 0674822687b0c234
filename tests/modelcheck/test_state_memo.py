"""The fast engine's memos shared across initial configurations (issue 10): a state's ASYNC
successors are kept for the next initial configurations (FastCache.remember), bounded memos
forget their oldest half.  Checking configurations one after the other with warm memos, or
with memos small enough to be trimmed all the time, gives exactly what fresh memos give."""

from __future__ import annotations

from models.registry import load_model
from verifier.modelcheck.engine import Oracle
from verifier.modelcheck.fast.checker import FastCache, FastChecker
from verifier.modelcheck.sweep import initial_configurations, sample_configurations

CONFIGS = sample_configurations(initial_configurations(9, 4), 12, 5) + initial_configurations(9, 4)[:6]


def summary(res) -> tuple:
    return (res.verdict, res.states, res.transitions, res.complete, res.rule_counts, res.final_states,
            res.dead_ends, [(v.property, v.kind, v.path, v.final_key, v.loop_start) for v in res.violations])


def run_all(oracle_for, scheduler="async") -> list:
    model = load_model("gathering", {})
    out = []
    shared = Oracle(model)
    for R in CONFIGS:
        oracle = oracle_for(model, shared)
        out.append(summary(FastChecker(model, scheduler, max_states=20_000, oracle=oracle).run(R)))
    return out


def test_warm_and_trimmed_memos_give_what_fresh_ones_give():
    fresh = run_all(lambda model, shared: Oracle(model))
    warm = run_all(lambda model, shared: shared)
    assert warm == fresh

    def tiny(model, shared):
        if not hasattr(shared, "fast_cache"):
            shared.fast_cache = FastCache(shared, max_configs=7, max_states=5)
        return shared

    assert run_all(tiny) == fresh
    # the memo was used and stayed within its bound
    model = load_model("gathering", {})
    oracle = Oracle(model)
    for R in CONFIGS[:3]:
        FastChecker(model, "async", max_states=20_000, oracle=oracle).run(R)
    assert 0 < len(oracle.fast_cache.succ) <= oracle.fast_cache.max_states


def test_the_successor_memo_is_kept_for_async_only():
    model = load_model("gathering", {})
    oracle = Oracle(model)
    for sched in ("ssync", "fsync"):
        FastChecker(model, sched, max_states=300, oracle=oracle).run(CONFIGS[0])
    assert oracle.fast_cache.succ == {}


def test_tarjan_over_lists_numbers_components_as_the_reference_does():
    import random

    from verifier.modelcheck.engine import tarjan_scc
    from verifier.modelcheck.fast.checker import tarjan_lists

    rng = random.Random(7)
    for _ in range(300):
        n = rng.randint(1, 30)
        succ = [[rng.randrange(n) for _ in range(rng.randint(0, 3))] for _ in range(n)]
        absorbing = {v for v in range(n) if rng.random() < 0.15}
        assert tarjan_lists(succ, absorbing) == tarjan_scc(n, lambda v: succ[v], lambda v: v not in absorbing)


def test_the_class_of_a_configuration_is_remembered_exactly():
    from verifier.paper.classes import algorithm_class, configuration_class, in_U

    for R in CONFIGS:
        want = "U" if in_U(R.weak(), "literal") else algorithm_class(R)
        assert configuration_class(R) == want == configuration_class(R)
