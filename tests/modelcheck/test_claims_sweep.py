"""verify lemmas (verifier.modelcheck.claims_sweep, verifier.report.lemma_sweeps): the one-pass,
resumable check of the algorithm claims agrees with the claims checked one pass at a time."""

import gzip
import json
import shlex

import pytest
from click.testing import CliRunner

from verifier.cli import main
from verifier.cli.lemmas import selected_claims
from verifier.modelcheck.claims_sweep import claim_outcome, claims_sweep, render_claims_sweep
from verifier.modelcheck.engine import Violation
from verifier.modelcheck.sweep import check_algorithm_claims
from verifier.report.lemma_sweeps import RUN_DEFAULT_MAX_STATES, reproduce_command, reread_sweep_run, write_lemma_sweep
from verifier.report.suite import load_extra_runs, reread_extra_run

# The I3 claims: 50 of the 1415 nine-robot configurations of the 4x4 box, a few seconds.
I3 = ("35", "36", "37", "38")


def _claims():
    return selected_claims(I3)


def _strip(line):
    return {k: v for k, v in line.items() if k != "seconds"}


def _lines(path):
    opener = gzip.open if str(path).endswith(".gz") else open
    with opener(path, "rt") as fh:
        return [json.loads(x) for x in fh if x.strip()]


@pytest.fixture(scope="module")
def box4(tmp_path_factory):
    out = tmp_path_factory.mktemp("lemmas") / "pass.jsonl"
    return out, claims_sweep(_claims(), 9, 4, str(out))


def test_the_pass_gives_the_verdicts_and_counterexamples_of_the_one_process_check(box4):
    _, summary = box4
    expected = check_algorithm_claims(_claims(), 9, 4)
    got = summary["claims_results"]
    assert set(got) == set(expected) == {"lemma 35", "lemma 36", "lemma 37", "lemma 38", "lemma 38 gathering"}
    for cid, e in expected.items():
        assert got[cid]["verdict"] == e["verdict"], cid
        if e["counterexample"]:  # the one-process check stops counting at its counterexample
            assert got[cid]["matching"] >= e["matching"] and got[cid]["refuting"] >= 1, cid
            assert got[cid]["counterexample"]["robots"] == e["counterexample"]["robots"], cid
            assert got[cid]["counterexample"]["trace"]["events"] == e["trace"]["events"], cid
        else:
            assert got[cid]["matching"] == e["matching"], cid
            assert got[cid]["counterexample"] is None and got[cid]["refuting"] == 0
    # known at this bound (REPORT.md): Lemma 37 and 38 fail, 35 and 36 hold
    assert [got[c]["verdict"] for c in ("lemma 35", "lemma 36", "lemma 37", "lemma 38")] == \
        ["holds", "holds", "counterexample", "counterexample"]


def test_every_configuration_has_one_line_and_only_the_claims_it_meets(box4):
    out, summary = box4
    lines = _lines(out)
    assert "header" in lines[0] and lines[0]["header"]["claims"][0] == "lemma 35"
    body = lines[1:]
    assert len(body) == summary["configurations"] == 1415
    assert len({ln["config"] for ln in body}) == 1415
    for ln in body:
        assert (ln["class"] == "I3") == bool(ln["claims"]), ln["config"]
        assert set(ln["claims"].values()) <= {"holds", "violated", "unknown"}


def test_two_workers_write_the_same_lines(box4, tmp_path):
    out1, _ = box4
    out2 = tmp_path / "two.jsonl.gz"
    claims_sweep(_claims(), 9, 4, str(out2), workers=2)
    a = sorted((_strip(x) for x in _lines(out1)[1:]), key=lambda x: x["config"])
    b = sorted((_strip(x) for x in _lines(out2)[1:]), key=lambda x: x["config"])
    assert a == b


def test_an_interrupted_pass_resumes_to_the_same_summary(box4, tmp_path):
    _, full = box4
    out = tmp_path / "part.jsonl"
    part = claims_sweep(_claims(), 9, 4, str(out), limit=900)
    assert part["partial"] and all(r["verdict"] in ("unknown", "counterexample", "vacuous")
                                   for r in part["claims_results"].values())
    with open(out, "a") as fh:
        fh.write('{"config": "0,0 1,0", "cla')  # a line torn by the interruption
    again = claims_sweep(_claims(), 9, 4, str(out), resume=True)
    assert again["resumed"] == 900
    for cid, r in full["claims_results"].items():
        g = again["claims_results"][cid]
        assert (g["verdict"], g["matching"], g["refuting"], g["states"]) == \
            (r["verdict"], r["matching"], r["refuting"], r["states"]), cid


def test_resuming_a_file_of_another_pass_is_refused(box4, tmp_path):
    out = tmp_path / "other.jsonl"
    claims_sweep(selected_claims(("35",)), 9, 4, str(out), limit=10)
    with pytest.raises(ValueError, match="another pass"):
        claims_sweep(_claims(), 9, 4, str(out), resume=True)


def test_claim_outcome():
    c = selected_claims(("37",))[0]
    v = Violation("lemma 37", "state", "m", [])
    other = Violation("lemma 35", "state", "m", [])
    assert claim_outcome(c, [v], True) == "violated"
    assert claim_outcome(c, [v], False) == "violated"
    assert claim_outcome(c, [other], True) == "holds"
    assert claim_outcome(c, [], False) == "unknown"


def _reread(run):
    return reread_sweep_run(run, reread_extra_run)


def _run(summary_file, **kw):
    base = {"claim": "lemma 37", "box": 4, "robots": 9, "scheduler": "async", "model": "gathering",
            "command": "verify lemmas --robots 9 --box 4", "sweep": str(summary_file)}
    return base | kw


def test_verify_all_reads_the_committed_pass_back(box4, tmp_path):
    _, summary = box4
    path = tmp_path / "summary.json"
    write_lemma_sweep(summary, "verify lemmas --robots 9 --box 4", str(path), str(tmp_path / "t.md"),
                      str(tmp_path / "traces"))
    cx = _reread(_run(path))
    assert cx["verdict"] == "counterexample" and cx["source"] == "committed sweep"
    assert cx["counterexample_robots"] == summary["claims_results"]["lemma 37"]["counterexample"]["robots"]
    # the counterexample alone: one `verify run`, which finds the same violation of the claim
    pairs = " ".join(f"{x},{y}" for x, y in cx["counterexample_robots"])
    assert cx["reproduce"] == f"verify run '{pairs}' --claim 'lemma 37'"
    assert data_bound(path) == 200000
    res = CliRunner().invoke(main, shlex.split(cx["reproduce"])[1:] + ["--no-show-trace"])
    assert "violation of lemma 37" in res.output, res.output
    held = _reread(_run(path, claim="lemma 35"))
    assert held["verdict"] == "holds" and "not re-run" in held["reason"] and "reproduce" not in held
    assert _reread(_run(path, box=5))["verdict"] == "unknown"
    # a trace that no longer replays gives no verdict
    data = json.loads(path.read_text())
    trace_file = data["claims"]["lemma 37"]["trace"]
    trace = json.loads(open(trace_file).read())
    trace["events"] = trace["events"][:1]
    with open(trace_file, "w") as fh:
        json.dump(trace, fh)
    assert _reread(_run(path))["verdict"] == "unknown"


def data_bound(path):
    """The bound the summary at ``path`` records for lemma 37's counterexample."""
    return json.loads(path.read_text())["claims"]["lemma 37"]["counterexample_max_states"]


def test_the_reproduce_command_carries_the_model_options_scheduler_and_a_larger_bound():
    entry = {"robots": [[0, 0], [1, 2]], "counterexample_max_states": 1000000}
    data = {"model": "gathering-repaired", "options": {"repairs": 11}, "scheduler": "ssync", "max_states": 200000}
    assert reproduce_command("lemma 30", entry, data) == ("verify run '0,0 1,2' --claim 'lemma 30' --model "
                                                          "gathering-repaired --option repairs=11 --scheduler ssync "
                                                          "--max-states 1000000")
    assert reproduce_command("theorem 3", {"robots": [[0, 0]]}, {"max_states": 200000}) == \
        "verify run '0,0' --claim 'theorem 3'"
    # the bound left out is verify run's own default
    default = next(p.default for p in main.commands["run"].params if p.name == "max_states")
    assert default == RUN_DEFAULT_MAX_STATES


def test_bounds_entries_of_a_sweep_need_no_trace_file(tmp_path):
    f = tmp_path / "bounds.toml"
    f.write_text('[[extra_runs]]\nclaim = "lemma 35"\nbox = 5\nsweep = "x.json"\ncommand = "verify lemmas"\n')
    assert load_extra_runs(f)[0]["sweep"] == "x.json"


def test_the_command_rejects_an_unknown_claim_in_one_line():
    res = CliRunner().invoke(main, ["lemmas", "--robots", "9", "--box", "4", "--claim", "99"])
    assert res.exit_code != 0 and "unknown algorithm claim" in res.output
    assert "Traceback" not in res.output


def test_the_command_prints_one_line_per_claim(tmp_path):
    res = CliRunner().invoke(main, ["lemmas", "--robots", "9", "--box", "4", "--claim", "35", "--claim", "37",
                                    "--out", str(tmp_path / "p.jsonl"), "--report", str(tmp_path / "p.md")])
    assert res.exit_code == 0, res.output
    assert "lemma 35" in res.output and "holds" in res.output
    assert "lemma 37" in res.output and "counterexample" in res.output
    assert json.loads((tmp_path / "p.json").read_text())["claims"]["lemma 35"]["verdict"] == "holds"
    assert "| lemma 37 | **counterexample** |" in (tmp_path / "p.md").read_text()


def test_in_U_of_counts_is_in_U_literal_on_every_weak_configuration_of_a_small_box():
    """The per-state memo of Lemma 41's property against the plain definition (Corollaries
    2-4), on every set of 1-5 nodes of a 3x3 box, with and without a multiplicity, twice
    (the second time from the memo)."""
    from itertools import combinations

    from verifier.modelcheck.engine import in_U_of_counts
    from verifier.paper.classes import in_U_literal
    from verifier.paper.configuration import Configuration

    nodes = [(x, y) for x in range(3) for y in range(3)]
    for _ in range(2):
        for k in range(1, 6):
            for chosen in combinations(nodes, k):
                for counts in ({v: 1 for v in chosen}, {v: (3 if i == 0 else 1) for i, v in enumerate(chosen)}):
                    assert in_U_of_counts(counts) == in_U_literal(Configuration(counts)), counts


def test_a_gzip_results_file_cut_mid_stream_resumes_from_what_it_holds(tmp_path):
    """A sweep or a pass killed while writing a .gz file leaves a stream without its end
    marker; resuming keeps the lines that can be read and redoes the rest."""
    import gzip as gz

    from verifier.modelcheck.claims_sweep import _lines_only
    from verifier.modelcheck.sweep import read_done

    path = tmp_path / "cut.jsonl.gz"
    lines = [{"config": f"0,0 {i},1", "verdict": "verified"} for i in range(2000)]
    blob = gz.compress("".join(json.dumps(x) + "\n" for x in lines).encode())
    path.write_bytes(blob[: len(blob) // 2])  # the writer killed half-way
    done = read_done(str(path))
    assert 0 < len(done) < 2000
    assert all(done[k] == lines[int(k.split()[1].split(",")[0])] for k in done)
    assert set(_lines_only(str(path))) == set(done)


def test_configurations_past_the_bound_are_retried_alone_with_a_larger_one(box4, tmp_path):
    """With a state bound too small for some I3 explorations, the retry with a larger bound
    gives back the verdicts, counts and counterexamples of the pass made with that bound."""
    _, full = box4
    small = claims_sweep(_claims(), 9, 4, str(tmp_path / "small.jsonl"), max_states=60)
    assert any(r["incomplete"] for r in small["claims_results"].values())
    retried = claims_sweep(_claims(), 9, 4, str(tmp_path / "retry.jsonl"), max_states=60, retry_states=200_000)
    assert sum(r["retried"] for r in retried["claims_results"].values()) > 0
    for cid, r in full["claims_results"].items():
        g = retried["claims_results"][cid]
        assert (g["verdict"], g["matching"], g["refuting"], g["incomplete"]) == \
            (r["verdict"], r["matching"], r["refuting"], 0), cid
        if r["counterexample"]:
            assert g["counterexample"]["robots"] == r["counterexample"]["robots"], cid


def test_the_pass_agrees_with_the_committed_4x4_sweep_where_both_decide(tmp_path):
    """Lemma 38's liveness part is the sweep's property 'gathering' on the I3 configurations:
    the pass and the committed nine-robot 4x4 sweep name the same refuting configurations."""
    from pathlib import Path

    sweep = Path(__file__).resolve().parents[2] / "results" / "checker" / "algorithm-gathering-n9-b4-async.jsonl"
    res = CliRunner().invoke(main, ["lemmas", "--robots", "9", "--box", "4", "--claim", "38",
                                    "--out", str(tmp_path / "p.jsonl"), "--compare-sweep", str(sweep)])
    assert res.exit_code == 0, res.output
    rows = json.loads((tmp_path / "p.json").read_text())["agreement"]["rows"]
    assert [(r["claim"], r["agree"]) for r in rows] == [("lemma 38 gathering", True)]
    assert rows[0]["pass"] == rows[0]["sweep"] > 0


def test_summarise_only_reads_the_file_and_checks_nothing(box4, tmp_path):
    import shutil

    out, full = box4
    copy = tmp_path / "copy.jsonl"
    shutil.copy(out, copy)
    before = copy.read_bytes()
    again = claims_sweep(_claims(), 9, 4, str(copy), summarise_only=True)
    assert copy.read_bytes() == before  # untouched: it may still be written by a running pass
    assert again["resumed"] == 1415
    assert {c: r["verdict"] for c, r in again["claims_results"].items()} == \
        {c: r["verdict"] for c, r in full["claims_results"].items()}
    # its report tells the lines' exploration time (the sum of their seconds), not its own 0 s
    spent = sum(json.loads(ln).get("seconds", 0.0) for ln in before.decode().splitlines()[1:])
    assert again["exploration_seconds"] == pytest.approx(spent, abs=0.1) and spent > 0
    text = render_claims_sweep(again, "verify lemmas ...")
    assert "Summarised from the 1415 lines of the file" in text and "Wall time of this run" not in text
    assert "Wall time of this run" in render_claims_sweep(full, "verify lemmas ...")
    with pytest.raises(ValueError, match="no such file"):
        claims_sweep(_claims(), 9, 4, str(tmp_path / "none.jsonl"), summarise_only=True)
