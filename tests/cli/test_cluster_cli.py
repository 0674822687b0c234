"""``--cluster local`` on the command line gives what the local run gives; a scheduler that
cannot be reached is a one-line error."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

pytest.importorskip("distributed")

from verifier.cli import main  # noqa: E402

TINY_BOUNDS = """
[tiny]
description = "a few seconds"
[tiny.configuration]
box = 3
method = "enum"
[tiny.algorithm]
robots = 5
box = 3
scheduler = "async"
model = "gathering"
"""
ONLY = ["lemma 12", "lemma 16", "lemma 26", "lemma 27", "theorem 3"]


def run(*args):
    res = CliRunner().invoke(main, list(args), catch_exceptions=False)
    assert res.exit_code == 0, res.output
    return res.output


def lines(path):
    return {ln["config"]: (ln["class"], ln["verdict"], ln["violations"]) for ln in map(json.loads, open(path))}


def test_algorithm_on_a_local_cluster(tmp_path):
    a, b = tmp_path / "cluster.jsonl", tmp_path / "local.jsonl"
    run("algorithm", "--robots", "5", "--box", "3", "--cluster", "local", "--workers", "2", "--out", str(a))
    run("algorithm", "--robots", "5", "--box", "3", "--out", str(b))
    assert lines(a) == lines(b) and len(lines(b)) == 21


def test_suite_on_a_local_cluster(tmp_path):
    bounds = tmp_path / "b.toml"
    bounds.write_text(TINY_BOUNDS)
    only = [x for c in ONLY for x in ("--only", c)]
    for name, extra in (("cluster", ["--cluster", "local", "--workers", "2"]), ("local", [])):
        run("all", "--bounds", str(bounds), "--profile", "tiny", "--results", str(tmp_path / name), *only, *extra)

    def records(name):
        recs = json.loads((tmp_path / name / "claims.json").read_text())["records"]
        drop = ("seconds", "counterexample")
        return [{k: v for k, v in r.items() if k not in drop and k != "beside"} | {"beside": (r.get("beside") or {}).get("verdict")}
                for r in recs]

    got = records("cluster")
    assert got == records("local")
    assert [r["verdict"] for r in got] == ["holds", "vacuous", "holds", "holds", "counterexample"]


def test_claims_box_on_a_local_cluster(tmp_path):
    only = [x for c in ("lemma 12", "corollary 2", "lemma 16") for x in ("--only", c)]
    for name, extra in (("cluster", ["--cluster", "local", "--workers", "2"]), ("local", [])):
        run("claims", "--box", "3", "--method", "enum", "--out", str(tmp_path / name), *only, *extra)

    def verdicts(name):
        recs = json.loads((tmp_path / name / "claims-by-box.json").read_text())["records"]
        return sorted((r["claim"], r["verdict"]) for r in recs)

    assert verdicts("cluster") == verdicts("local") == [("corollary 2", "holds"), ("lemma 12", "holds"),
                                                        ("lemma 16", "vacuous")]


def test_unreachable_scheduler_is_one_line(monkeypatch):
    from verifier.modelcheck import cluster

    real = cluster.DaskExecutor.__init__
    monkeypatch.setattr(cluster.DaskExecutor, "__init__",
                        lambda self, address, workers=1, **kw: real(self, address, workers, connect_timeout=1))
    res = CliRunner().invoke(main, ["algorithm", "--robots", "3", "--box", "2", "--cluster", "tcp://127.0.0.1:1"])
    assert res.exit_code == 2
    assert res.output.strip().splitlines()[-1].startswith("Error: cannot reach the Dask scheduler at tcp://127.0.0.1:1")


def test_workers_without_local_cluster_refused():
    res = CliRunner().invoke(main, ["claims", "--box", "3", "--workers", "2"])
    assert res.exit_code == 2 and "--cluster local" in res.output


def test_lemma_on_a_local_cluster_matches_the_pool():
    args = ["lemma", "27", "--robots", "5", "--box", "3", "--json"]
    got = json.loads(run(*args, "--cluster", "local", "--workers", "2"))
    want = json.loads(run(*args, "--workers", "2"))
    for d in (got, want):
        d.pop("seconds")
    assert got == want
    assert (got["verdict"], got["beside"]["verdict"], got["matching"]) == ("holds", "counterexample", 10)
