"""Sweeps on a Dask LocalCluster of 2 worker processes against the local process pool.

One cluster serves the module (starting one costs seconds).  The sample: every 94th initial
configuration of nine robots in the 4x4 box (16 configurations, in enumeration order).
"""

from __future__ import annotations

import json
import os
import signal

import pytest

pytest.importorskip("distributed")

from verifier.modelcheck.cluster import DaskExecutor  # noqa: E402
from verifier.modelcheck.executors import CodeMismatch, LocalPool, batches, run_batch  # noqa: E402
from verifier.modelcheck.sweep import config_key, initial_configurations, sweep  # noqa: E402

SAMPLE = 94
EXPECTED = len(initial_configurations(9, 4)[::SAMPLE])


@pytest.fixture(scope="module")
def cluster():
    ex = DaskExecutor("local", workers=2)
    yield ex
    ex.close()


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The sample through the local process pool (2 forked workers), by configuration."""
    out = tmp_path_factory.mktemp("pool") / "pool.jsonl"
    sweep(9, 4, workers=2, out=str(out), sample=SAMPLE)
    return read_lines(out)


def read_lines(path) -> dict:
    lines = [json.loads(raw) for raw in open(path, encoding="utf-8") if raw.strip()]
    keys = [ln["config"] for ln in lines]
    assert len(keys) == len(set(keys)), "a configuration written twice"
    return {ln["config"]: ln for ln in lines}


def verdicts(lines: dict) -> dict:
    return {k: (ln["class"], ln["verdict"], ln["violations"], ln["states"]) for k, ln in lines.items()}


def test_sample_has_both_verdicts(reference):
    assert len(reference) == EXPECTED == 16
    assert {ln["verdict"] for ln in reference.values()} == {"verified", "violation"}


def test_cluster_gives_the_pools_verdicts(cluster, reference, tmp_path):
    out = tmp_path / "cluster.jsonl"
    summary = sweep(9, 4, out=str(out), sample=SAMPLE, executor=cluster)
    assert verdicts(read_lines(out)) == verdicts(reference)
    assert summary["configurations"] == EXPECTED and summary["executor"].startswith("LocalCluster of 2")


def test_killed_worker_still_completes_the_file(cluster, reference, tmp_path):
    out = tmp_path / "killed.jsonl"
    pids = list(cluster.worker_pids().values())
    seen = []

    def on_line(line):
        seen.append(line["config"])
        if len(seen) == 3:
            os.kill(pids[0], signal.SIGKILL)  # its tasks in flight go to the other worker

    sweep(9, 4, out=str(out), sample=SAMPLE, executor=cluster, on_line=on_line)
    assert verdicts(read_lines(out)) == verdicts(reference)
    cluster.client.wait_for_workers(2, timeout=60)  # the nanny restarts it for the next test
    assert pids[0] not in cluster.worker_pids().values()


def test_interrupted_client_resumes(cluster, reference, tmp_path):
    out = tmp_path / "resumed.jsonl"

    def stop(line):
        if len(read_lines(out)) >= 5:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        sweep(9, 4, out=str(out), sample=SAMPLE, executor=cluster, on_line=stop)
    first = read_lines(out)
    assert 5 <= len(first) < EXPECTED
    with open(out, "a", encoding="utf-8") as fh:
        fh.write('{"config": "0,0 1')  # a line torn by a client killed while writing
    summary = sweep(9, 4, out=str(out), sample=SAMPLE, executor=cluster, resume=True)
    assert summary["resumed"] == len(first)
    again = read_lines(out)
    assert verdicts(again) == verdicts(reference)
    assert all(again[k] == first[k] for k in first)  # what was written stays as it was


def test_algorithm_claim_on_the_cluster(cluster):
    from verifier.modelcheck.sweep import check_algorithm_claim
    from verifier.report.catalogue import algorithm_claim
    from verifier.report.cluster_runs import CLAIM_SOURCE

    claim = algorithm_claim("lemma 26")
    kw = dict(robots=4, box=3)
    local = check_algorithm_claim(claim, **kw)
    remote = check_algorithm_claim(claim, executor=cluster, claim_source=CLAIM_SOURCE, **kw)
    keys = ("verdict", "matching", "checked", "states", "counterexample")
    assert local["matching"] > 0
    assert {k: remote[k] for k in keys if k != "counterexample"} == {k: local[k] for k in keys if k != "counterexample"}
    assert (remote["counterexample"] or {}).get("robots") == (local["counterexample"] or {}).get("robots")


def test_batches_and_the_code_fingerprint():
    assert batches(list(range(7)), 3) == [[0, 1, 2], [3, 4, 5], [6]]
    keys = [config_key(R) for R in initial_configurations(3, 2)]
    init = {"params": {"model_name": "gathering", "options": {}, "scheduler": "async", "max_states": 1000},
            "code": "not-this-code"}
    with pytest.raises(CodeMismatch):
        run_batch("verifier.modelcheck.sweep:check_batch", init, keys)
    init.pop("code")
    got = dict(LocalPool(1).map("verifier.modelcheck.sweep:check_batch", init, batches(keys, 2)))
    assert [ln["config"] for i in sorted(got) for ln in got[i]] == keys
