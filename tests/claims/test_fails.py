"""Which part of the conclusion a counterexample breaks (Claim.failing_parts, issue 18,
item 7): computed from the plain definitions, checked here against independent brute force,
and shown in the text and JSON of verify lemma N."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner
from hypothesis import given, settings

from strategies import apply, bf_automorphisms_fast, configurations, symmetric_configurations
from verifier.claims.dispatch import check
from verifier.cli import main
from verifier.paper.definitions import minimal_enclosing_diamonds
from verifier.paper.grid import rotated
from verifier.report.catalogue import all_claims

CLAIMS = all_claims()


def bf_empty_ir_sides(R) -> set[str]:
    """The sides of IR holding no robot, with IR taken straight from the list of MEDs (each
    the square [u_c - k, u_c + k] x [w_c - k, w_c + k] in rotated coordinates)."""
    meds = minimal_enclosing_diamonds(R)
    sq = [(rotated(M.center), M.k) for M in meds]
    bounds = {"u_lo": max(u - k for (u, _), k in sq), "u_hi": min(u + k for (u, _), k in sq),
              "w_lo": max(w - k for (_, w), k in sq), "w_hi": min(w + k for (_, w), k in sq)}
    return {name for name, b in bounds.items()
            if not any(rotated(v)[0 if name[0] == "u" else 1] == b for v in R.nodes)}


@settings(max_examples=200)
@given(configurations(max_mult=1, max_nodes=6, span=5))
def test_observation_4_names_exactly_the_empty_sides(R):
    claim = CLAIMS["observation 4"]
    parts = claim.failing_parts(R)
    if not claim.is_counterexample(R):
        assert parts == []
        return
    sides = [p for p in parts if p["part"] == "each side of IR holds a robot"]
    got = {e["side"] for p in sides for e in p["empty_sides"]}
    assert got == bf_empty_ir_sides(R) and got  # Observation 4/a holds, so only sides can fail
    assert all(p["part"] != "every robot is on or inside IR" for p in parts)


@settings(max_examples=120)
@given(symmetric_configurations(max_mult=1))
def test_partitive_failures_name_a_fixed_node_of_every_automorphism(R):
    claim = CLAIMS["lemma 16/b"]
    if not claim.is_counterexample(R):
        return
    (part,) = claim.failing_parts(R)
    auts = part["automorphisms"]
    assert len(auts) == len(bf_automorphisms_fast(R))
    for a in auts:  # each named node is fixed by some automorphism of R (brute force)
        v = tuple(a["fixed_node"])
        assert any(apply(m, t, v) == v for m, t in bf_automorphisms_fast(R))


@pytest.mark.parametrize("cid, box", [
    ("observation 4", 3), ("observation 4/b", 3), ("lemma 23/b", 3), ("corollary 4/b", 3),
    ("lemma 16", 7), ("lemma 16/b", 7), ("remark i1-rotation-boundaries", 5),
])
def test_every_found_counterexample_says_what_fails(cid, box):
    robots = {"lemma 16": 4, "lemma 16/b": 4, "remark i1-rotation-boundaries": 9}.get(cid)
    v = check(CLAIMS[cid], box, method="enum", robots=robots)
    assert v.verdict == "counterexample"
    parts = CLAIMS[cid].failing_parts(v.counterexample)
    assert parts and all(p["part"] and p["text"] for p in parts)


def test_remark_failures_by_hand():
    from verifier.paper.configuration import parse_config

    R = parse_config("0,0 0,4 1,0 2,0 2,1 2,3 2,4 3,4 4,0 4,4")  # two rows of five: a half-turn about (2, 2)
    (p,) = CLAIMS["remark rotation-weber"].failing_parts(R)
    assert p["weber_nodes"] == [[2, 1], [2, 2], [2, 3]] and p["centre"] == [2, 2]
    R = parse_config("0,1 0,2 1,0 2,1 2,2 2,3 3,4 4,2 4,3")
    (p,) = CLAIMS["remark i1-rotation-boundaries"].failing_parts(R)
    assert p["empty_boundaries"] == ["UL", "DR"] and p["centre"] == [2, 2]


def test_text_and_json_of_verify_lemma_show_it():
    r = CliRunner().invoke(main, ["observation", "4", "--box", "3", "--method", "enum"])
    (line,) = [ln for ln in r.output.splitlines() if ln.startswith("fails:")]
    assert line.startswith("fails:     each side of IR holds a robot: no robot on the side(s) u_lo (x + y = -1")
    d = json.loads(CliRunner().invoke(main, ["observation", "4", "--box", "3", "--method", "enum", "--json"]).output)
    (part,) = d["fails"]
    assert [e["side"] for e in part["empty_sides"]] == ["u_lo"] and part["ir"] == {"u": [-1, 1], "w": [-1, 1]}
    d = json.loads(CliRunner().invoke(main, ["theorem", "1", "--box", "3", "--method", "enum", "--json"]).output)
    assert d["verdict"] == "holds" and d["fails"] is None
