"""``verify run / replay / algorithm / simulate``, the sweep with resume, the algorithm claims."""

from __future__ import annotations

import json
import os

import pytest
from click.testing import CliRunner

from models.reference import LineGatherModel, MinViewStepModel
from models.registry import ModelError, load_model, parse_options
from verifier.cli import main
from verifier.paper.configuration import Configuration, parse_config
from verifier.modelcheck.simulate import simulate, simulate_one
from verifier.modelcheck.sweep import check_algorithm_claim, initial_configurations, read_done, sweep
from verifier.paper.symmetry import canonical_form
from verifier.modelcheck.trace import TraceError, load_trace, replay
from verifier.report.catalogue import algorithm_claim, claim_properties


def invoke(*args):
    return CliRunner().invoke(main, list(args), catch_exceptions=False)


def test_run_json_shape_and_exit_code():
    r = invoke("run", "0,0 2,0", "--model", "min-view-step", "--json")
    assert r.exit_code == 1  # a violation
    d = json.loads(r.output)
    assert d["verdict"] == "violation" and d["scheduler"] == "async" and isinstance(d["states"], int)
    props = {v["property"] for v in d["violations"]}
    assert {"gathering", "optimality"} <= props
    assert all(v["trace"]["events"] is not None for v in d["violations"])
    ok = invoke("run", "0,0 1,0 2,0 3,0 4,0", "--model", "line-gather", "--json", "--scheduler", "fsync")
    assert ok.exit_code == 0 and json.loads(ok.output)["verdict"] == "verified"


def test_run_export_then_replay_cli(tmp_path):
    d = tmp_path / "out"
    r = invoke("run", "0,0 3,0 4,0", "--model", "min-view-step", "--export", str(d), "--no-show-trace")
    assert r.exit_code == 1
    files = sorted(p for p in os.listdir(d) if p.endswith(".json"))
    assert files
    for f in files:
        rr = invoke("replay", str(d / f), "--quiet")
        assert rr.exit_code == 0, rr.output
        assert rr.output.startswith("confirmed")


def test_replay_rejects_a_changed_trace(tmp_path):
    d = tmp_path / "out"
    invoke("run", "0,0 2,0", "--model", "min-view-step", "--export", str(d), "--no-show-trace", "--properties", "optimality")
    (f,) = [p for p in os.listdir(d) if p.endswith(".json")]
    tr = load_trace(str(d / f))
    tr["events"] = tr["events"][:-1]
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(tr))
    r = invoke("replay", str(bad), "--quiet")
    assert r.exit_code == 1 and "NOT confirmed" in r.output


def test_bad_input_one_line_errors(tmp_path):
    for args in (
        ["run", "0,0 0,0 1,0", "--model", "stay"],
        ["run", "0,0 1,0", "--model", "nope"],
        ["run", "0,0 1,0", "--model", "stay", "--option", "novalue"],
        ["run", "0,0 1,0", "--model", "stay", "--properties", "liveness"],
        ["run", "0,0 1,0", "--model", "stay", "--claim", "lemma 99"],
        ["replay", str(tmp_path / "missing.json")],
        ["algorithm", "--robots", "20", "--box", "3", "--model", "stay"],
        ["simulate", "--model", "stay"],
    ):
        r = CliRunner().invoke(main, args)
        assert r.exit_code == 2, (args, r.output)
        assert r.output.strip().count("\n") == 0 and r.output.startswith("Error:"), (args, r.output)
    notjson = tmp_path / "x.json"
    notjson.write_text("{")
    r = CliRunner().invoke(main, ["replay", str(notjson)])
    assert r.exit_code == 2 and r.output.startswith("Error:")


def test_registry_options():
    assert parse_options(["a=1", "b=true", "c=x"]) == {"a": 1, "b": True, "c": "x"}
    for bad in (["=1"], ["x"]):
        try:
            parse_options(bad)
        except ModelError:
            pass
        else:  # pragma: no cover
            raise AssertionError(bad)
    assert load_model("line-gather").name == "line-gather"


def test_initial_configurations_count_by_canonical_forms():
    # Independent count: every n-subset of the box, deduplicated by canonical form.
    from itertools import combinations

    for n, box in ((3, 3), (4, 4)):
        cells = [(x, y) for y in range(box) for x in range(box)]
        naive = {canonical_form(Configuration(c)) for c in combinations(cells, n)}
        got = initial_configurations(n, box)
        assert len(got) == len(naive)
        assert {canonical_form(R) for R in got} == naive


def test_sweep_resume(tmp_path):
    out = str(tmp_path / "sweep.jsonl")
    tdir = str(tmp_path / "traces")
    full = sweep(2, 4, "async", "min-view-step", out=out, export=tdir, export_all=True)
    n = full["configurations"]
    assert sum(r["configurations"] for r in full["table"] if r["class"] != "all") == n
    # an interrupted run: keep the first half of the lines (and a torn last line)
    lines = open(out).read().splitlines()
    with open(out, "w") as fh:
        fh.write("\n".join(lines[: n // 2]) + "\n" + lines[n // 2][:10])
    seen = []
    resumed = sweep(2, 4, "async", "min-view-step", out=out, resume=True, on_line=seen.append)
    assert len(seen) == n - n // 2  # only the missing ones were checked again
    assert resumed["table"] == full["table"] or [
        {k: v for k, v in r.items() if k not in ("seconds", "states_per_second")} for r in resumed["table"]
    ] == [{k: v for k, v in r.items() if k not in ("seconds", "states_per_second")} for r in full["table"]]
    assert len(read_done(out)) == n
    # every trace written by the sweep replays, one per violation in the results file
    files = [f for f in os.listdir(tdir) if f.endswith(".json")]
    assert len(files) == sum(len(ln["violations"]) for ln in read_done(out).values()) > 0
    for f in files:
        assert replay(load_trace(os.path.join(tdir, f))).confirmed


def test_algorithm_command_table(tmp_path):
    out = str(tmp_path / "a.jsonl")
    rep = str(tmp_path / "a.md")
    r = invoke("algorithm", "--robots", "3", "--box", "3", "--model", "line-gather", "--out", out, "--report", rep)
    assert r.exit_code == 0, r.output
    assert "| class |" in r.output and "| all |" in r.output
    assert "Rule coverage" in open(rep).read()


def test_check_algorithm_claim_counterexample_and_vacuous():
    # min-view-step gathers 0,0 2,0 (an I1 configuration) on (2,0), not on m = (1,0): a
    # counterexample to "gathering is finalised at the target" (lemma 27 read on this model).
    v = check_algorithm_claim(algorithm_claim("lemma 27"), 2, 3, "async", MinViewStepModel())
    assert v["verdict"] == "counterexample"
    assert replay(v["counterexample"]["trace"], MinViewStepModel(), claim_properties()).confirmed
    # the model checker does not load the claims itself: without their properties, a trace of
    # a claim cannot be re-checked
    with pytest.raises(TraceError, match="unknown property 'lemma 27'"):
        replay(v["counterexample"]["trace"], MinViewStepModel())
    par = check_algorithm_claim(algorithm_claim("lemma 27"), 2, 3, "async", "min-view-step", workers=2)
    assert par["verdict"] == "counterexample" and par["counterexample"]["robots"] == v["counterexample"]["robots"]
    # line-gather never finishes on two robots, so nothing is gathered anywhere: holds
    h = check_algorithm_claim(algorithm_claim("lemma 27"), 2, 3, "async", LineGatherModel())
    assert h["verdict"] == "holds" and h["matching"] > 0
    # no four-cycle I2 configuration of 2 robots in a 2x2 box: vacuous
    assert check_algorithm_claim(algorithm_claim("lemma 30"), 2, 2, "async", LineGatherModel())["verdict"] == "vacuous"


def test_simulate_reproducible_and_traces_replay():
    a = simulate(MinViewStepModel(), "async", 4, 7, robots=4, box=4, max_steps=400)
    b = simulate(MinViewStepModel(), "async", 4, 7, robots=4, box=4, max_steps=400)
    assert [o.to_json() for o in a] == [o.to_json() for o in b]
    viol = [o for o in a if o.outcome == "violation"]
    assert viol
    for o in viol:
        assert replay(o.trace, MinViewStepModel()).confirmed


def test_simulate_line_gather_gathers():
    R = parse_config("0,0 1,0 2,0 5,0 6,0")
    for sched in ("async", "ssync", "fsync"):
        for seed in range(5):
            o = simulate_one(LineGatherModel(), R, sched, seed, max_steps=3000)
            assert o.outcome == "gathered", (sched, seed, o.message)


def test_simulate_cli_json():
    r = invoke("simulate", "0,0 2,0", "--model", "min-view-step", "--runs", "3", "--seed", "1", "--json")
    d = json.loads(r.output)
    assert len(d["runs"]) == 3 and d["seed"] == 1


class ReportsTarget:
    """Stays; reports as its target either the true unique min-max node of the snapshot
    (``honest``) or the node one step 'up' in its own frame (a wrong target)."""

    rules = ["stay"]

    def __init__(self, honest: bool):
        self.honest = honest
        self.name = f"reports-{honest}"

    def compute(self, snap):
        from models.base import STAY, Decision
        from verifier.paper.definitions import minmax_nodes

        if self.honest:
            vm = minmax_nodes(snap.configuration())
            return Decision(STAY, target=vm[0] if len(vm) == 1 else None, rule="stay")
        return Decision(STAY, target=(0, 1), rule="stay")


def test_claim_anchor_follows_the_symmetry_reduction():
    # Lemma 25 compares the target each robot reports, mapped to global coordinates, with
    # the unique min-max node m of C(0).  A model reporting m holds; one reporting another
    # node is refuted at once (a trace of 0 events), whatever the frame.
    assert check_algorithm_claim(algorithm_claim("lemma 25"), 3, 3, "async", ReportsTarget(True))["verdict"] == "holds"
    bad = check_algorithm_claim(algorithm_claim("lemma 25"), 3, 3, "async", ReportsTarget(False))
    assert bad["verdict"] == "counterexample" and bad["trace"]["events"] == []
    # line-gather reports the middle node while robots walk towards it: the anchor must be
    # carried correctly through every canonicalised state of these runs
    ok = check_algorithm_claim(algorithm_claim("lemma 25"), 4, 5, "async", LineGatherModel())
    assert ok["verdict"] == "holds" and ok["states"] > ok["checked"]


def test_algorithm_claims_registry():
    from specs.claims_algorithm import ALGORITHM_CLAIMS

    assert list(ALGORITHM_CLAIMS) == [f"lemma {i}" for i in range(25, 42)] + ["theorem 3"]
    assert ALGORITHM_CLAIMS["theorem 3"].builtin == ("gathering", "optimality")
    R = parse_config("0,0 2,0 1,1 1,-1 4,0 -2,0 1,3 1,-3 3,2")  # 9 robots
    for c in ALGORITHM_CLAIMS.values():
        assert c.statement and c.concerns and c.reading
        p = c.as_property()
        assert p.name == c.id and callable(p.check)
        c.hypothesis(R)  # runs on a 9-robot configuration


def test_theorem3_batch_agrees_with_single_claims():
    """check_algorithm_claims (one pass, several claims) gives each claim the verdict and the
    counterexample that check_algorithm_claim gives it alone.  With line-gather (correct only
    for robots on one line) Lemmas 25 and 41 hold on 4 robots in a 5x5 box, while Theorem 3
    fails on the first configuration off a line: 0,0 0,1 1,0 2,0, where nothing moves."""
    from verifier.modelcheck.sweep import check_algorithm_claim, check_algorithm_claims
    from models.reference import LineGatherModel

    ids = ["lemma 25", "lemma 41", "theorem 3"]
    batch = check_algorithm_claims([algorithm_claim(c) for c in ids], 4, 5, "async", LineGatherModel())
    for cid in ids:
        one = check_algorithm_claim(algorithm_claim(cid), 4, 5, "async", LineGatherModel())
        assert batch[cid]["verdict"] == one["verdict"], cid
        assert (batch[cid]["counterexample"] or {}).get("robots") == (one["counterexample"] or {}).get("robots")
    assert [batch[c]["verdict"] for c in ids] == ["holds", "holds", "counterexample"]
    assert batch["theorem 3"]["counterexample"]["robots"] == [[0, 0], [0, 1], [1, 0], [2, 0]]


def test_summary_of_an_unfinished_sweep_file(tmp_path):
    """The table of an interrupted sweep counts exactly the lines in its file and says PARTIAL."""
    from verifier.modelcheck.sweep import render_report, summary_of_file

    out = str(tmp_path / "sweep.jsonl")
    full = sweep(2, 4, "async", "min-view-step", out=out)
    n = full["configurations"]
    lines = open(out).read().splitlines()
    with open(out, "w") as fh:
        fh.write("\n".join(lines[: n // 3]) + "\n")
    part = summary_of_file(out, 2, 4, "async", "min-view-step")
    assert part["partial"] and part["done"] == n // 3 and part["configurations"] == n
    total = next(r for r in part["table"] if r["class"] == "all")
    kept = [json.loads(x) for x in lines[: n // 3]]
    assert total["configurations"] == n // 3
    assert total["violation"] == sum(ln["verdict"] == "violation" for ln in kept)
    text = render_report(part)
    assert f"PARTIAL: {n // 3} of {n} configurations" in text and "not measured" in text
    with open(out, "w") as fh:  # the whole file again: not partial
        fh.write("\n".join(lines) + "\n")
    assert not summary_of_file(out, 2, 4, "async", "min-view-step")["partial"]


def test_interrupted_algorithm_sweep_exits_130_and_keeps_its_file(tmp_path, monkeypatch, capsys):
    """Ctrl-C during ``verify algorithm``: exit status 130 like every command, one line naming
    the file kept and --resume, and the PARTIAL table of what the file holds."""
    import verifier.modelcheck.sweep as sweep_module

    out, report = tmp_path / "s.jsonl", tmp_path / "s.md"
    real = sweep_module.sweep

    def interrupted(*args, **kwargs):
        kwargs["limit"] = 3
        real(*args, **kwargs)
        raise KeyboardInterrupt

    monkeypatch.setattr(sweep_module, "sweep", interrupted)
    with pytest.raises(SystemExit) as exc:
        main.main(["algorithm", "--robots", "2", "--box", "4", "--model", "min-view-step", "--out", str(out),
                   "--report", str(report)], prog_name="verify")
    assert exc.value.code == 130
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(out) in err[0] and "--resume" in err[0]
    assert len(out.read_text().splitlines()) == 3
    assert "PARTIAL: 3 of" in report.read_text()
