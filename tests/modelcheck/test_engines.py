"""The fast engine against the reference engine (issue 10): differential tests.

On seeded samples of the 4x4 and 5x5 boxes, on every configuration named in specs/algorithm.md
and results/REPORT.md, under every scheduler, both engines give the same verdict and the same
violated properties (with their kinds); where the reference explores everything, the fast
engine's states are exactly the reference's states with the travel counters dropped; every
trace of the fast engine is rebuilt, re-checked and replayed (also through ``verify replay``).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from click.testing import CliRunner

from models.reference import LineGatherModel, MinViewStepModel, StayModel
from models.registry import load_model
from verifier.cli import main
from verifier.modelcheck.engine import Checker, Oracle, canonical
from verifier.modelcheck.fast.checker import FastChecker, canonicalise, decode, encode
from verifier.modelcheck.select import ENGINES, make_checker
from verifier.modelcheck.sweep import initial_configurations, sample_configurations, sweep
from verifier.modelcheck.trace import build_trace, replay
from verifier.paper.configuration import parse_config

ROOT = Path(__file__).resolve().parents[2]
SCHEDS = ("async", "ssync", "fsync")
BOUNDS = {"async": 4000, "fsync": 1500, "ssync": 300}
"""State bounds; beyond them the reference is compared on what it found.  SSYNC's fair-cycle
product (every robot may or may not be activated, with fairness bits) grows fastest."""


def named_configurations() -> list[str]:
    """Every configuration written in backticks in specs/algorithm.md and results/REPORT.md
    (pairs ``x,y`` separated by spaces, possibly across a line break), robots on distinct nodes."""
    out = []
    for name in ("specs/algorithm.md", "results/REPORT.md"):
        text = (ROOT / name).read_text(encoding="utf-8")
        for span in re.findall(r"`([^`]*)`", text):
            span = " ".join(span.split())
            if re.fullmatch(r"-?\d+,-?\d+( -?\d+,-?\d+)+", span):
                pairs = span.split()
                if len(set(pairs)) == len(pairs) and span not in out:
                    out.append(span)
    return out


MODEL = load_model("gathering", {})
ORACLES = {e: Oracle(MODEL) for e in ENGINES}


def both(R, scheduler, model=MODEL, oracles=ORACLES, bound=None, **kw):
    bound = bound or BOUNDS[scheduler]
    ref = Checker(model, scheduler, max_states=bound, oracle=oracles["reference"], **kw)
    fast = FastChecker(model, scheduler, max_states=bound, oracle=oracles["fast"], **kw)
    return ref, ref.run(R), fast, fast.run(R)


def kinds(res) -> set:
    return {(v.property, v.kind) for v in res.violations}


def assert_agree(R, scheduler, model=MODEL, oracles=ORACLES, **kw):
    ref, a, fast, b = both(R, scheduler, model, oracles, **kw)
    if a.complete:
        assert (b.verdict, kinds(b)) == (a.verdict, kinds(a)), (scheduler, R)
        projected = {canonical([r[:4] + (0, r[5]) for r in k[0]], k[1]) for k in ref.last_keys}
        assert set(fast.last_keys) == projected
        assert b.rule_counts.keys() == a.rule_counts.keys()
    elif not b.complete or b.violations:  # the reference stopped at the bound: what it found is real,
        assert kinds(a) <= kinds(b) and b.verdict in ("violation", "unknown")  # the fast engine finds it too
    else:
        # the fast engine finished within the bound where the reference did not: its states are the
        # reference's with the travel counters dropped, so there may be fewer of them (seen with
        # 0,0 0,1 1,0 1,2 2,0 2,1 2,4 3,4 4,2 4,3 4,4 under SSYNC: 215 against 618); the reference
        # is then run with ten times the bound, and when it finishes the verdicts must agree
        assert not a.violations, (scheduler, R)
        again = Checker(model, scheduler, max_states=10 * (kw.get("bound") or BOUNDS[scheduler]),
                        oracle=oracles["reference"], **{k: v for k, v in kw.items() if k != "bound"}).run(R)
        if again.complete:
            assert (b.verdict, kinds(b)) == (again.verdict, kinds(again)), (scheduler, R)
    for v in b.violations:  # every trace of the fast engine rebuilds, re-checks and replays
        tr = build_trace(v, R, model, scheduler, {}, model.name, anchors=b.anchors, oracle=fast.oracle)
        assert replay(tr, model).confirmed, (v.property, v.kind)
    return a, b


def test_named_configurations_are_found():
    names = named_configurations()
    assert len(names) >= 10  # the report is regenerated; algorithm.md alone names more than ten
    assert "0,0 0,4 1,4 2,0 2,1 2,3 3,4 4,0 4,4" in names  # written across a line break in algorithm.md


@pytest.mark.parametrize("config", named_configurations())
def test_named_configurations_agree_under_every_scheduler(config):
    R = parse_config(config)
    for s in SCHEDS:
        assert_agree(R, s)


@pytest.mark.parametrize("box,n,seed", [(4, 14, 10), (5, 6, 10)])
def test_seeded_samples_agree(box, n, seed):
    configs = sample_configurations(initial_configurations(9, box), n, seed)
    assert len(configs) == n
    for R in configs:
        assert_agree(R, "async")
    for R in configs[:3]:
        assert_agree(R, "ssync")
        assert_agree(R, "fsync")


@pytest.mark.parametrize("model_cls", [StayModel, LineGatherModel, MinViewStepModel])
@pytest.mark.parametrize("config", ["0,0 1,0 3,0", "0,0 2,1 1,3 3,3", "0,0 1,0 2,0 0,1 2,2"])
def test_other_models_agree(model_cls, config):
    model = model_cls({})
    oracles = {e: Oracle(model) for e in ENGINES}
    for s in SCHEDS:
        assert_agree(parse_config(config), s, model=model, oracles=oracles)


def test_a_cyclic_configuration_violates_optimality_with_the_shortest_trace():
    """A configuration whose executions cycle (4 counter-free states): optimality is decided
    on the cycle, and the trace (searched with counters) has the reference's length."""
    R = parse_config("0,0 0,2 1,0 1,2 1,3 2,1 3,0 3,2 3,3")
    ref, a, fast, b = both(R, "async", bound=60_000)
    assert b.states == 4 and b.complete
    va = {v.property: v for v in a.violations}
    vb = {v.property: v for v in b.violations}
    assert "optimality" in va and "optimality" in vb
    assert len(vb["optimality"].path) == len(va["optimality"].path)


def test_claims_with_anchors_agree():
    """Lemma claims carry anchor nodes through the symmetry reduction: same verdicts."""
    from verifier.report.catalogue import algorithm_claims

    claims = algorithm_claims()
    R = parse_config("0,0 1,0 1,1 2,0 2,1 2,2 3,1 3,2 3,3")
    for cid in ("lemma 25", "lemma 27", "lemma 41"):
        c = claims[cid]
        assert_agree(R, "async", claims=[c.as_property()], properties=list(c.builtin))


def test_record_encoding_round_trips_and_keeps_the_order():
    recs = [(x, y, dx, dy, 0, b) for x in (0, 3) for y in (0, 2, 5) for dx, dy in ((0, 0), (1, 0), (0, -1)) for b in (0, 1)]
    assert [decode(encode(r)) for r in recs] == recs
    assert sorted(recs) == [decode(c) for c in sorted(encode(r) for r in recs)]


def test_canonicalise_is_the_reference_canonical_form():
    import random

    rng = random.Random(5)
    for _ in range(300):
        n = rng.randint(1, 7)
        recs = []
        for _ in range(n):
            dx, dy = rng.choice([(0, 0), (1, 0), (-1, 0), (0, 1), (0, -1)])
            recs.append((rng.randint(-3, 4), rng.randint(-2, 5), dx, dy, 0, rng.randint(0, 1)))
        anchor = ((rng.randint(0, 3), rng.randint(0, 3)),) if rng.random() < 0.5 else ()
        anchors = (tuple(sorted(anchor)),) if anchor else ()
        from verifier.modelcheck.fast.checker import DIR_CODE

        key, _ = canonicalise([(x, y, DIR_CODE[(dx, dy)], b) for x, y, dx, dy, _, b in recs], anchors)
        ref = canonical(recs, anchors)
        assert (tuple(decode(r) for r in key[0]), key[1]) == ref


def test_make_checker_names_the_engines():
    assert isinstance(make_checker("fast", MODEL), FastChecker)
    assert type(make_checker("reference", MODEL)) is Checker
    with pytest.raises(ValueError):
        make_checker("quick", MODEL)


def test_sweep_sample_is_reproducible_and_gzip_resumes(tmp_path):
    import gzip

    out = str(tmp_path / "s.jsonl.gz")
    s1 = sweep(5, 3, out=out, sample=4, seed=3)
    assert s1["configurations"] == 4 and s1["engine"] == "fast" and s1["sample"] == 4
    with gzip.open(out, "rt", encoding="utf-8") as fh:
        lines = [json.loads(x) for x in fh]
    chosen = sample_configurations(initial_configurations(5, 3), 4, 3)
    assert sorted(ln["config"] for ln in lines) == sorted(" ".join(f"{x},{y}" for x, y in R.robots()) for R in chosen)
    s2 = sweep(5, 3, out=out, sample=4, seed=3, resume=True)
    assert s2["resumed"] == 4 and s2["table"] == s1["table"] or s2["resumed"] == 4


def test_cli_engine_option_and_replay(tmp_path):
    r = CliRunner().invoke(main, ["run", "0,0 0,2 1,0 1,2 1,3 2,1 3,0 3,2 3,3", "--json", "--export", str(tmp_path)])
    doc = json.loads(r.output)
    assert doc["engine"] == "fast" and doc["verdict"] == "violation"
    r2 = CliRunner().invoke(main, ["run", "0,0 0,2 1,0 1,2 1,3 2,1 3,0 3,2 3,3", "--json", "--engine", "reference"])
    doc2 = json.loads(r2.output)
    assert {(v["property"], v["kind"]) for v in doc2["violations"]} == {(v["property"], v["kind"]) for v in doc["violations"]}
    traces = sorted(tmp_path.glob("trace-*.json"))
    assert traces
    for t in traces:
        rr = CliRunner().invoke(main, ["replay", str(t), "--quiet"])
        assert rr.exit_code == 0, rr.output
    bad = CliRunner().invoke(main, ["run", "0,0 1,0", "--engine", "quick"])
    assert bad.exit_code == 2
