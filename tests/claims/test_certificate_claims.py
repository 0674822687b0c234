"""The claims of issue 11 (lemma 16/c, lemma 17/c, remark u-complete) through the dispatch layer:
enumeration and z3 agree at box 4, the failing claim's counterexample is re-checked by the plain
definitions, and the z3 encoders of the new module are those the solver uses."""

from __future__ import annotations

import pytest

from strategies import bf_automorphisms_fast, bf_minmax_nodes, apply
from verifier.claims.dispatch import check, recheck
from verifier.claims.smt.encoders import ENCODERS
from verifier.claims.smt.certificates import CERTIFICATE_ENCODERS
from verifier.claims.verdict import EncodingBug
from verifier.paper.classes import in_U_literal
from verifier.paper.configuration import Configuration
from verifier.report.catalogue import get_claim

NEW = ("lemma 16/c", "lemma 17/c", "remark u-complete")


def test_the_new_claims_are_registered_with_their_encoders():
    for cid in NEW:
        claim = get_claim(cid)
        assert ENCODERS[cid] is CERTIFICATE_ENCODERS[cid]
        assert claim.statement and claim.reading and claim.notes
    assert "lemma 16/c" in get_claim("lemma 16").alternatives and "lemma 17/c" in get_claim("lemma 17").alternatives


@pytest.mark.parametrize("cid", ["lemma 16/c", "lemma 17/c"])
def test_lemma_16c_and_17c_hold_at_box_4_by_both_methods(cid):
    v = check(get_claim(cid), 4, method="both", timeout=120)
    assert v.verdict == "holds", v
    assert v.detail["enum"]["verdict"] == v.detail["smt"]["verdict"] == "holds"
    assert v.hypothesis_met > 50  # not vacuous: many configurations meet the hypothesis


def test_u_completeness_fails_with_a_rechecked_counterexample():
    claim = get_claim("remark u-complete")
    v = check(claim, 4, method="both", timeout=120)
    assert v.verdict == "counterexample"
    assert v.detail["enum"]["verdict"] == v.detail["smt"]["verdict"] == "counterexample"
    R = v.counterexample
    # the smallest: two robots side by side (a partitive axis between them and a half-turn)
    assert R.n == 2 and v.detail["minimal"]
    # re-checked with the plain definitions: an automorphism (brute force) that fixes no robot and
    # no min-max node, and not in U
    vm = bf_minmax_nodes(R)
    assert any(all(apply(m, t, v_) != v_ for v_ in list(R.nodes) + vm) for m, t in bf_automorphisms_fast(R))
    assert not in_U_literal(R)
    # the dispatch layer refuses a configuration that is not a counterexample
    with pytest.raises(EncodingBug):
        recheck(claim, Configuration([(0, 0), (1, 0), (3, 1)]), "counterexample", 4, 1, 16, "a test")


def test_u_completeness_counterexample_at_box_9_is_rechecked():
    v = check(get_claim("remark u-complete"), 9, method="smt", timeout=120)
    assert v.verdict == "counterexample" and v.counterexample.n == 2
    assert get_claim("remark u-complete").is_counterexample(v.counterexample)
