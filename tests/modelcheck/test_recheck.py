"""Re-checking a committed sweep after a change that alters only some rules' plans
(:func:`verifier.modelcheck.sweep.needs_recheck`, :func:`verifier.modelcheck.sweep.recheck`)."""

from __future__ import annotations

import json

from models.gathering_repaired import R11_RULES
from verifier.modelcheck.sweep import needs_recheck, recheck

SWEEP = "results/checker/algorithm-gathering-repaired-n9-b4-async.jsonl"


def test_needs_recheck_reads_the_rules_record():
    assert needs_recheck({"verdict": "verified", "rules": {"final-I1-sym-line": 3, "gathered": 1}}, R11_RULES)
    assert not needs_recheck({"verdict": "verified", "rules": {"final-I1-asym": 3, "gathered": 1}}, R11_RULES)
    assert needs_recheck({"verdict": "error", "rules": {}}, R11_RULES)  # an error is redone
    assert needs_recheck({"verdict": "verified"}, R11_RULES)  # no record: redone


def _pick(n_fire: int, n_quiet: int) -> list[dict]:
    lines = [json.loads(raw) for raw in open(SWEEP)]
    lines.sort(key=lambda ln: ln["states"])
    fire = [ln for ln in lines if set(ln["rules"]) & set(R11_RULES)][:n_fire]
    quiet = [ln for ln in lines if not set(ln["rules"]) & set(R11_RULES)][:n_quiet]
    return fire + quiet


def test_recheck_reruns_only_the_lines_that_fire_the_rules(tmp_path):
    picked = _pick(2, 2)
    for ln in picked:
        ln["seconds"] = -1.0  # a marker: a re-run line gets its own time
    old = tmp_path / "old.jsonl"
    old.write_text("".join(json.dumps(ln) + "\n" for ln in picked))
    out = tmp_path / "new.jsonl"
    info = recheck(str(old), str(out), R11_RULES, model="gathering-repaired")
    assert info == {"lines": 4, "rerun": 2, "done": 2, "complete": True, "changed": {}}
    new = [json.loads(raw) for raw in out.read_text().splitlines()]
    assert [ln["config"] for ln in new] == [ln["config"] for ln in picked]  # same order
    assert [ln["seconds"] >= 0 for ln in new] == [True, True, False, False]
    # a re-run line is the line a fresh sweep writes: here the verdict and states are the old ones
    for a, b in zip(picked[:2], new[:2]):
        assert (a["verdict"], a["states"], a["rules"]) == (b["verdict"], b["states"], b["rules"])
    assert new[2:] == picked[2:]
    # resumable: a second call finds every re-run line done and runs nothing
    rerun = tmp_path / "new.jsonl.rerun.jsonl"
    before = rerun.read_text()
    assert recheck(str(old), str(out), R11_RULES, model="gathering-repaired")["done"] == 2
    assert rerun.read_text() == before


def test_recheck_reports_a_changed_verdict(tmp_path):
    """A line whose old verdict differs from the fresh run is counted under 'changed'."""
    (ln,) = _pick(1, 0)
    ln["verdict"] = "violation"
    old = tmp_path / "old.jsonl"
    old.write_text(json.dumps(ln) + "\n")
    info = recheck(str(old), str(tmp_path / "new.jsonl"), R11_RULES, model="gathering-repaired")
    assert info["changed"] == {f"{ln['class']} violation -> verified": 1}


def test_recheck_resumes_from_a_cut_gzip_rerun_file(tmp_path):
    """An interrupted run leaves a gzip stream without its end; the next call reads what is
    there, rewrites the file and re-runs the rest."""
    import gzip

    picked = _pick(2, 0)
    old = tmp_path / "old.jsonl"
    old.write_text("".join(json.dumps(ln) + "\n" for ln in picked))
    rerun = tmp_path / "rerun.jsonl.gz"
    data = gzip.compress((json.dumps(picked[0]) + "\n").encode())
    rerun.write_bytes(data[:-6])  # cut inside the trailer
    info = recheck(str(old), str(tmp_path / "new.jsonl"), R11_RULES, model="gathering-repaired", rerun=str(rerun))
    assert info["complete"] and info["done"] == 2
    with gzip.open(rerun, "rt") as fh:
        assert len(fh.read().splitlines()) == 2
