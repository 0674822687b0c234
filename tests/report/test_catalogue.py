"""The catalogue hands the claims of specs/ to the lower layers: the same claims, in the same
order, and the lookups the model checker needs for traces of a claim."""

from __future__ import annotations

import pytest

from specs.claims_algorithm import ALGORITHM_CLAIMS
from specs.configuration_claims import CLAIMS
from verifier.claims.registry import UnknownClaim
from verifier.report import catalogue


def test_configuration_claims_are_those_of_specs_in_paper_order():
    assert list(catalogue.all_claims()) == list(CLAIMS)
    assert all(catalogue.all_claims()[cid] is CLAIMS[cid] for cid in CLAIMS)
    assert catalogue.get_claim(" Lemma  12 ") is CLAIMS["lemma 12"]
    with pytest.raises(UnknownClaim):
        catalogue.get_claim("lemma 999")


def test_algorithm_claims_and_their_properties():
    assert list(catalogue.algorithm_claims()) == list(ALGORITHM_CLAIMS)
    assert catalogue.algorithm_claim("Theorem  3") is ALGORITHM_CLAIMS["theorem 3"]
    assert catalogue.is_algorithm_claim("LEMMA 38") and not catalogue.is_algorithm_claim("lemma 12")
    with pytest.raises(KeyError):
        catalogue.algorithm_claim("lemma 12")  # a configuration claim, not an algorithm claim
    props = catalogue.claim_properties()
    assert list(props) == list(ALGORITHM_CLAIMS)
    for cid, p in props.items():
        assert p.name == cid and p.check is ALGORITHM_CLAIMS[cid].check
    # no id is both kinds of claim
    assert not set(CLAIMS) & set(ALGORITHM_CLAIMS)
