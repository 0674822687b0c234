"""The registry is handed its claims (it does not load specs/): order, id normalisation,
unknown ids, and two registries that do not share anything."""

from __future__ import annotations

import pytest

from verifier.claims.registry import Claim, Registry, UnknownClaim, normalize_id


def _claim(cid: str) -> Claim:
    return Claim(id=cid, section="t", statement=f"statement of {cid}", reading="true => true",
                 hypothesis=lambda R: True, conclusion=lambda R: True)


def test_registry_keeps_the_order_it_is_handed():
    ids = ["lemma 9", "lemma 2", "corollary 2.1", "lemma 23/b"]
    reg = Registry({c: _claim(c) for c in ids})
    assert list(reg.all_claims()) == ids
    assert [c.id for c in reg.all_claims().values()] == ids


def test_get_claim_normalises_the_id():
    reg = Registry({"lemma 23/b": _claim("lemma 23/b")})
    assert normalize_id("  Lemma   23/B ") == "lemma 23/b"
    assert reg.get_claim("  Lemma   23/B ").id == "lemma 23/b"


def test_unknown_claim_names_the_id_and_the_listing_command():
    reg = Registry({"lemma 1": _claim("lemma 1")})
    with pytest.raises(UnknownClaim) as exc:
        reg.get_claim("Lemma 99")
    assert exc.value.args[0] == "unknown claim 'Lemma 99'; 'verify claims' lists the registered ones"
    with pytest.raises(KeyError):  # UnknownClaim is a KeyError
        reg.get_claim("lemma 2")


def test_registries_are_independent_and_copies_are_returned():
    a = Registry({"lemma 1": _claim("lemma 1")})
    b = Registry({"lemma 2": _claim("lemma 2")})
    assert list(a.all_claims()) == ["lemma 1"] and list(b.all_claims()) == ["lemma 2"]
    got = a.all_claims()
    got.clear()  # the caller's copy, not the registry
    assert list(a.all_claims()) == ["lemma 1"]
    handed = {"lemma 3": _claim("lemma 3")}
    c = Registry(handed)
    handed["lemma 4"] = _claim("lemma 4")  # later changes to the handed mapping are not seen
    assert list(c.all_claims()) == ["lemma 3"]
