"""The fast engine's shortcuts give what the searches they replace give (issue 10).

* the ASYNC search with travel counters that rebuilds an optimality trace runs on integer
  records (``FastChecker._counter_search``); it must number the same states in the same order
  as the reference's search (``FastChecker._reference_counter_search``, the reference's
  ``Transitions`` and ``canonical``), so the message, the path and the final state are equal;
* a configuration's weak canonical form (for never-U) and whether it has a symmetry (for the
  one-frame Looks of an equivariant model) come from one pass over its 8 images.
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings

from strategies import configurations

from models.registry import load_model
from verifier.modelcheck.engine import Oracle, initial_context
from verifier.modelcheck.fast.checker import FastChecker, weak_form
from verifier.paper.grid import SYMMETRIES
from verifier.paper.symmetry import weak_canonical
from verifier.paper.configuration import parse_config

MODEL = load_model("gathering", {})
ORACLE = Oracle(MODEL)

# nine-robot configurations that violate optimality (4x4 and 5x5 sweeps), one symmetric
OPTIMALITY = [
    "0,0 0,1 1,0 1,2 2,0 2,3 3,0 3,2 3,3",
    "0,0 0,2 1,0 1,2 1,3 2,0 2,1 2,2 3,1",
    "0,0 0,2 1,0 1,2 1,3 2,1 3,0 3,2 3,3",
    "0,0 0,1 0,4 1,0 2,3 2,4 3,1 4,0 4,2",
    "0,0 0,2 1,0 1,1 1,2 2,1 4,0 4,1 4,2",
]


def _anchor_sets(R):
    robots = sorted(R.robots())
    return [(), (tuple(robots[:2]),), (tuple(robots[:1]), tuple(robots[-3:]))]


@pytest.mark.parametrize("config", OPTIMALITY)
def test_counter_search_is_the_reference_search(config):
    R = parse_config(config)
    k = initial_context(R, "async", {}).k
    for anchors in _anchor_sets(R):
        ch = FastChecker(MODEL, "async", oracle=ORACLE, max_states=60_000)
        a = ch._counter_search(R, anchors, k)
        b = ch._reference_counter_search(R, anchors, k)
        assert b is not None
        assert (a.message, a.path, a.final_key, a.counters) == (b.message, b.path, b.final_key, b.counters)


def test_counter_search_stops_at_the_state_bound_as_the_reference_does():
    R = parse_config(OPTIMALITY[3])
    k = initial_context(R, "async", {}).k
    for bound in (40, 400, 4000):
        ch = FastChecker(MODEL, "async", oracle=ORACLE, max_states=bound)
        a = ch._counter_search(R, (), k)
        b = ch._reference_counter_search(R, (), k)
        assert (a is None) == (b is None)
        if a is not None:
            assert (a.message, a.path, a.final_key) == (b.message, b.path, b.final_key)


@settings(max_examples=200, deadline=None)
@given(config=configurations(min_nodes=1, max_nodes=10, span=5, max_mult=3))
def test_weak_form_is_the_weak_canonical_form_and_its_symmetry(config):
    counts = {v: config.lam(v) for v in config.nodes}
    key, symmetric = weak_form(counts)
    assert key == weak_canonical(counts)
    images = set()
    for g in SYMMETRIES:  # brute force: the number of distinct images is 8 / |automorphisms|
        img = config.weak().map(g).normalized()
        images.add(tuple(sorted(img.items())))
    assert symmetric == (len(images) < 8)


@settings(max_examples=300, deadline=None)
@given(config=configurations(min_nodes=1, max_nodes=12, span=7, max_mult=3))
def test_canon_entry_is_the_image_by_image_computation(config):
    from verifier.modelcheck.fast import checker as fc

    pts = config.robots()  # with repetitions
    mx = min(x for x, _ in pts)
    my = min(y for _, y in pts)
    pk = tuple(sorted((x - mx) * fc.W + y - my for x, y in pts))
    fc._CANON.pop(pk, None)
    assert fc.canon_entry(pk) == fc.canon_entry_plain(pk)


def test_image_min_fixed_is_image_min():
    """Symmetric configurations (several symmetries give the canonical positions), records with
    pending moves and bits, with and without anchors."""
    import random

    from verifier.modelcheck.fast import checker as fc

    rng = random.Random(3)
    for cfg in ("0,0 0,2 1,0 1,1 1,2 2,1 4,0 4,1 4,2", "0,0 0,2 2,0 2,2 1,1", "0,0 1,0 2,0 3,0 4,0 5,0"):
        R = parse_config(cfg)
        key, _ = fc.canonicalise([(x, y, fc.IDLE, 0) for x, y in R.robots()], ())
        ci = fc.ConfigInfo(tuple(r // 18 for r in key[0]), ORACLE)
        assert len(ci.stab) > 1
        ents = ci.fixed_entry()
        for _ in range(50):
            recs = [r // 18 * 18 + rng.randrange(9) * 2 + rng.randrange(2) for r in key[0]]
            anc = ((tuple(sorted(R.robots()[:2])),) if rng.random() < 0.5 else ())
            last = recs.pop() if rng.random() < 0.7 else None
            assert fc.image_min_fixed(ents, recs, last, anc) == fc.image_min(ents, recs, last, anc)


def _opt_outcomes(configs, backward: bool, shared: bool):
    model = load_model("gathering", {})
    oracle = Oracle(model)
    out = []
    for c in configs:
        ch = FastChecker(model, "async", oracle=oracle if shared else Oracle(model), max_states=20_000)
        ch.backward_optimality = backward
        r = ch.run(parse_config(c))
        out.append((r.verdict, sorted((v.property, v.kind, v.message, repr(v.path)) for v in r.violations)))
    return out


def test_backward_optimality_gives_the_forward_verdicts_with_warm_and_cold_memos():
    """The optimality verdict (and every other outcome) with the backward computation, its memo
    shared by consecutive configurations as in a sweep or fresh for each, against the forward
    computation: a seeded sample of the 4x4 and 5x5 boxes and configurations that violate it."""
    import random

    from verifier.modelcheck.sweep import initial_configurations

    rng = random.Random(11)
    four = [" ".join(f"{x},{y}" for x, y in R.robots()) for R in rng.sample(initial_configurations(9, 4), 40)]
    # the last two violate optimality on an acyclic graph (decided by the backward computation)
    configs = OPTIMALITY + four + ["0,0 0,1 0,3 1,0 2,0 3,3 4,0 4,1 4,2", "0,0 0,3 1,0 2,1 3,0 3,2 3,3 4,2 4,4",
                                   "0,0 0,1 0,2 1,0 1,2 2,0 2,2 4,0 4,2", "0,1 1,0 1,1 2,0 2,1 2,2 3,0 3,1 4,1"]
    forward = _opt_outcomes(configs, False, True)
    assert _opt_outcomes(configs, True, True) == forward
    assert _opt_outcomes(configs, True, False) == forward
    assert any(v[0] == "optimality" for _, vs in forward for v in vs)
    assert any(not any(v[0] == "optimality" for v in vs) for _, vs in forward)


def test_tarjan_numbers_of_acyclic_and_cyclic_graphs_are_the_reference_ones():
    """Random acyclic graphs (edges along a random order, cross edges included) take the
    depth-first shortcut; the same graphs with one edge back take Tarjan's search."""
    import random

    from verifier.modelcheck.engine import tarjan_scc
    from verifier.modelcheck.fast.checker import _acyclic_numbers, tarjan_lists

    rng = random.Random(8)
    for _ in range(300):
        n = rng.randint(1, 40)
        rank = list(range(n))
        rng.shuffle(rank)
        succ = [[w for w in rng.sample(range(n), min(n, rng.randint(0, 4))) if rank[w] > rank[v]] for v in range(n)]
        absorbing = {v for v in range(n) if rng.random() < 0.1}
        ref = tarjan_scc(n, lambda v: succ[v], lambda v: v not in absorbing)
        assert _acyclic_numbers(succ, absorbing) == ref
        assert tarjan_lists(succ, absorbing) == ref
        v = rng.randrange(n)
        succ[v].append(v if rng.random() < 0.3 else rng.randrange(n))  # maybe a cycle now
        ref = tarjan_scc(n, lambda v: succ[v], lambda v: v not in absorbing)
        assert tarjan_lists(succ, absorbing) == ref


def test_fair_cycle_candidates_keep_cycles_self_loops_and_idle_loops_only():
    from verifier.modelcheck.engine import fair_cycle_candidates

    # 0 -> 1 <-> 2, 3 -> 3 (a self-loop), 4 an idle-loop state, 5 absorbing (component -1)
    succ = [[1], [2], [1], [3], [], []]
    comp = [0, 1, 1, 2, 3, -1]
    depth = [0, 1, 2, 3, 4, 5]
    got = sorted(fair_cycle_candidates(6, comp, depth, {4, 5}, succ))
    assert got == [(1, 1, [1, 2]), (3, 2, [3]), (4, 3, [4])]
    assert fair_cycle_candidates(2, [0, 1], [0, 1], set(), [[1], []]) == []
