"""Models that declare ``frame_equivariant()`` keep the promise (issue 10).

The fast engine asks such a model one frame instead of eight for a node of a configuration
without symmetry (``verifier.modelcheck.fast.checker.EquivariantInfo``).  That is exact only if
Compute commutes with the grid symmetries there: for a snapshot S whose lambda-labelled cells
are no translate of any of their 7 other images, and each of the 8 symmetries g, Compute(g S)
has move g(move), target g(target) and the same class, phase, rule and note.  Checked on random
configurations (with multiplicities, every node as the observer, all 8 symmetries) for every
registered model that declares it, under its default options and each single option value;
and the engine with the shortcut against the engine without it.
"""

from __future__ import annotations

import random

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from models.base import Snapshot
from models.registry import load_model, model_names, model_options
from strategies import configurations
from verifier.modelcheck.engine import MATS, Oracle, relative_view
from verifier.modelcheck.fast.checker import FastChecker, fast_cache, lambda_symmetric, model_is_equivariant
from verifier.paper.configuration import parse_config


def _option_sets(name: str) -> list[dict]:
    out = [{}]
    for opt, (default, allowed, _) in model_options(name).items():
        out += [{opt: v} for v in allowed if v != default]
    return out


DECLARING = [(name, opts) for name in model_names() for opts in _option_sets(name)
             if model_is_equivariant(load_model(name, opts))]
MODELS = {(name, tuple(sorted(opts.items()))): load_model(name, opts) for name, opts in DECLARING}


def _apply(m, v):
    if v is None:
        return None
    a, b, c, d = m
    return (a * v[0] + b * v[1], c * v[0] + d * v[1])


def _symmetric_cells(cells: list) -> bool:
    """Brute force: some non-identity symmetry maps the labelled cells onto a translate."""
    def norm(pts):
        mx = min(p[0] for p in pts)
        my = min(p[1] for p in pts)
        return sorted((x - mx, y - my, lam) for x, y, lam in pts)
    base = norm(cells)
    return any(norm([(*_apply(m, (x, y)), lam) for x, y, lam in cells]) == base for m in MATS[1:])


def test_the_paper_model_declares_it_and_the_frame_step_option_does_not():
    assert model_is_equivariant(load_model("gathering", {}))
    assert model_is_equivariant(load_model("gathering-repaired", {}))
    assert not model_is_equivariant(load_model("gathering", {"step": "frame"}))
    assert not model_is_equivariant(load_model("min-view-step", {}))  # steps x first, in its own frame


def test_declaring_does_not_record_an_option_as_consulted():
    model = load_model("gathering", {})
    model_is_equivariant(model)
    assert model.consulted_options() == set()


def _check_commutes(model, counts: dict, label) -> bool:
    """The promise on one configuration (every node as the observer); False if it has a symmetry."""
    cells = [(x, y, 1 if c == 1 else 2) for (x, y), c in counts.items()]
    assert lambda_symmetric(counts) == _symmetric_cells(cells)
    if lambda_symmetric(counts):
        return False
    for v in counts:
        rel = relative_view(counts, v)
        d = model.compute(Snapshot(frozenset(rel)))
        for m in MATS:
            a, b, c, e = m
            dg = model.compute(Snapshot(frozenset((a * x + b * y, c * x + e * y, lam) for x, y, lam in rel)))
            assert (dg.move, dg.target) == (_apply(m, d.move), _apply(m, d.target)), (label, counts, v, m)
            assert (dg.cls, dg.phase, dg.rule, dg.note) == (d.cls, d.phase, d.rule, d.note), (label, counts, v, m)
    return True


DEFAULTS = {name: load_model(name, {}) for name, opts in DECLARING if not opts}


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(config=configurations(min_nodes=2, max_nodes=11, span=5, max_mult=3), name=st.sampled_from(sorted(DEFAULTS)))
def test_compute_commutes_with_every_symmetry_on_snapshots_without_symmetry(config, name):
    _check_commutes(DEFAULTS[name], {v: config.lam(v) for v in config.nodes}, name)


def test_every_declaring_option_set_keeps_the_promise():
    """Each registered model and single option value that declares it, on seeded random
    nine- to eleven-robot configurations of the 4x4 and 5x5 boxes (multiplicities included)."""
    rng = random.Random(20261217)
    for name, opts in DECLARING:
        model = MODELS[(name, tuple(sorted(opts.items())))]
        checked = 0
        while checked < 6:
            box = rng.choice((4, 5))
            counts: dict = {}
            for _ in range(rng.choice((9, 10, 11))):
                v = (rng.randrange(box), rng.randrange(box))
                counts[v] = counts.get(v, 0) + 1
            checked += _check_commutes(model, counts, (name, opts))


def test_the_check_catches_a_frame_dependent_model():
    """The same check fails on the models that do not declare it (their steps are chosen in the
    robot's own frame)."""
    counts = {(0, 0): 1, (1, 0): 1, (3, 0): 1, (0, 2): 1, (2, 3): 1, (4, 4): 1, (1, 4): 1}
    for model in (load_model("min-view-step", {}), load_model("gathering", {"step": "frame"})):
        failed = False
        rng = random.Random(5)
        for _ in range(40):
            try:
                _check_commutes(model, counts, "frame-dependent")
            except AssertionError:
                failed = True
                break
            counts = {(rng.randrange(5), rng.randrange(5)): 1 for _ in range(9)}
        assert failed


def _run_all(model, equivariant: bool, configs, scheduler="async", bound=3000):
    oracle = Oracle(model)
    fast_cache(oracle).equivariant = equivariant
    out = []
    for R in configs:
        r = FastChecker(model, scheduler, oracle=oracle, max_states=bound).run(R)
        out.append((r.verdict, r.states, r.transitions, r.rule_counts, r.final_states, r.dead_ends,
                    [(v.property, v.kind, v.message, v.path, v.loop_start, v.bits_from, v.final_key)
                     for v in r.violations]))
    return out


SAMPLE = [
    "0,0 0,1 0,2 1,0 1,1 2,0 2,1 3,0 3,1",
    "0,0 0,2 1,0 1,1 1,2 2,1 4,0 4,1 4,2",
    "0,0 0,1 0,4 1,0 2,0 3,4 4,0 4,3 4,4",
    "0,0 0,2 1,0 1,1 2,0 3,0 3,1 4,0 4,2",
    "0,0 0,1 1,0 1,1 2,0 3,1 3,2 3,3 4,2",
    "0,0 1,1 1,2 2,1 2,3 3,0 3,2 3,3 4,4",
    "0,0 0,3 1,0 2,1 3,0 3,2 3,3 4,2 4,4",
]


def test_the_engine_gives_the_same_results_with_and_without_the_shortcut():
    configs = [parse_config(c) for c in SAMPLE]
    for name in ("gathering", "gathering-repaired"):
        model = load_model(name, {})
        assert _run_all(model, True, configs) == _run_all(load_model(name, {}), False, configs)
    model = load_model("gathering", {})
    for sched in ("ssync", "fsync"):
        assert _run_all(model, True, configs[:3], sched, 300) == _run_all(load_model("gathering", {}), False,
                                                                          configs[:3], sched, 300)
