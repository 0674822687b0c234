"""``verify algorithm --class``, ``--robots A-B`` and the class-targeted algorithm claims."""

from __future__ import annotations

import dataclasses
import json

from click.testing import CliRunner

from models.reference import LineGatherModel
from verifier.cli import main
from verifier.modelcheck.sweep import check_algorithm_claim, initial_configurations, read_done
from verifier.paper.classes import configuration_class
from verifier.report.catalogue import algorithm_claim


def invoke(*args):
    return CliRunner().invoke(main, list(args), catch_exceptions=False)


def test_class_sweep_is_the_full_sweep_filtered(tmp_path):
    """The I4 sweep of 9-10 robots in the 4x4 box checks exactly the I4 lines of the full
    enumeration of both robot counts (same configurations, same order)."""
    out = str(tmp_path / "i4.jsonl")
    r = invoke("algorithm", "--robots", "9-10", "--box", "4", "--class", "I4", "--model", "stay", "--out", out,
               "--json")
    assert r.exit_code == 0, r.output
    summary = json.loads(r.output)
    full = [R for R in initial_configurations((9, 10), 4) if configuration_class(R) == "I4"]
    lines = read_done(out)
    assert summary["configurations"] == len(full) == len(lines) == 21
    assert [" ".join(f"{x},{y}" for x, y in R.robots()) for R in full] == list(lines)
    assert summary["robots"] == "9-10" and summary["cls"] == "I4"
    assert {ln["class"] for ln in lines.values()} == {"I4"}


def test_robot_range_of_a_plain_sweep():
    a = initial_configurations((2, 3), 3)
    assert a == initial_configurations(2, 3) + initial_configurations(3, 3)


def test_class_claim_gives_the_verdict_of_the_whole_box():
    """A claim checked on its class alone has the verdict, matching count and counterexample
    of the same claim checked by filtering the whole box (cls dropped)."""
    for cid, robots, box in [("lemma 40", (4, 5), 3), ("lemma 38", 4, 3), ("lemma 25", 3, 3)]:
        claim = algorithm_claim(cid)
        assert claim.cls in ("I1", "I3", "I4")
        whole = dataclasses.replace(claim, cls=None)
        a = check_algorithm_claim(claim, robots, box, "async", LineGatherModel())
        b = check_algorithm_claim(whole, robots, box, "async", LineGatherModel())
        assert a["verdict"] == b["verdict"] and a["matching"] == b["matching"] > 0, cid
        assert (a["counterexample"] or {}).get("robots") == (b["counterexample"] or {}).get("robots")
        assert a["configurations"] < b["configurations"] or claim.cls == "I1"  # I1: the whole box either way


def test_claims_name_their_class():
    assert algorithm_claim("lemma 28").cls == "I2"
    assert algorithm_claim("lemma 39").cls == "I4"
    assert algorithm_claim("lemma 40").liveness_claim().cls == "I4"
    assert algorithm_claim("lemma 41").cls is None and algorithm_claim("theorem 3").cls is None


def test_lemma_takes_a_robot_range_and_max_states():
    r = invoke("lemma", "39", "--robots", "9-10", "--box", "4", "--max-states", "50", "--json")
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    assert d["robots"] == [9, 10] and d["class"] == "I4" and d["max_states"] == 50
    assert d["configurations"] == 21 and d["matching"] == 21


def test_report_states_the_sample_and_the_state_bound(tmp_path):
    """The md of a sampled sweep with a state bound says how many configurations were drawn
    from how many, with which seed, and how many reached the bound (those are 'unknown')."""
    out, md = str(tmp_path / "s.jsonl"), tmp_path / "s.md"
    r = invoke("algorithm", "--robots", "9-10", "--box", "4", "--class", "I4", "--sample", "5", "--seed", "2",
               "--max-states", "1", "--out", out, "--report", str(md))
    assert r.exit_code == 0, r.output
    lines = read_done(out)
    unknown = sum(1 for ln in lines.values() if ln["verdict"] == "unknown")
    head = md.read_text().splitlines()[2]
    assert len(lines) == 5
    assert "Sample: 5 of the 21 configurations, drawn with seed 2." in head
    assert f"State bound: 1 per configuration ({unknown} reached it without a violation: unknown)." in head
    plain = tmp_path / "p.md"
    r = invoke("algorithm", "--robots", "9", "--box", "3", "--out", str(tmp_path / "p.jsonl"), "--report", str(plain))
    assert r.exit_code == 0 and "Sample" not in plain.read_text() and "State bound" not in plain.read_text()
