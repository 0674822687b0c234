"""verifier.modelcheck.mechanisms: a violating configuration's traces reduced to a mechanism."""

import json

from hypothesis import given, settings
from hypothesis import strategies as st

from verifier.modelcheck import mechanisms
from verifier.modelcheck.mechanisms import (classify, dead_state_kind, final_configuration, label, mechanism_tables,
                                          one_orbit_off, orbit_entry, record_orbit_entry, shape,
                                          summarise_mechanisms)
from verifier.paper.configuration import Configuration, parse_config
from verifier.paper.grid import SYMMETRIES

SQUARE = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2"
# The square's end state of specs/repairs.md: the centre a multiplicity, the four corners single.
SQUARE_END = Configuration({(1, 1): 5, (0, 0): 1, (0, 2): 1, (2, 0): 1, (2, 2): 1})


def test_final_configuration_is_the_last_events_configuration_or_the_initial_one():
    trace = {"initial": [[0, 0], [2, 0]], "events": []}
    assert final_configuration(trace) == Configuration([(0, 0), (2, 0)])
    trace["events"] = [{"configuration": [[1, 0], [2, 0]]}, {"configuration": [[1, 0], [1, 0]]}]
    assert final_configuration(trace) == Configuration({(1, 0): 2})


nodes = st.lists(st.tuples(st.integers(0, 4), st.integers(0, 4)), min_size=1, max_size=7)


@settings(max_examples=60, deadline=None)
@given(nodes, st.integers(-3, 3), st.integers(-3, 3))
def test_shape_is_invariant_under_the_grid_symmetries_and_translations(pts, dx, dy):
    R = Configuration(pts)
    s = shape(R)
    for g in SYMMETRIES:
        assert shape(R.map(g, (dx, dy))) == s


def test_shape_marks_multiplicities_and_forgets_their_numbers():
    assert shape(Configuration({(0, 0): 3, (1, 0): 1})) == shape(Configuration({(5, 5): 2, (5, 6): 1}))
    assert "*" in shape(Configuration({(0, 0): 3, (1, 0): 1}))
    assert "*" not in shape(Configuration([(0, 0), (1, 0)]))


def test_two_neighbouring_multiplicities_are_partitive_whatever_their_numbers():
    # the half-turn about the edge's midpoint swaps them and fixes no node (Definition 14)
    assert dead_state_kind(Configuration({(0, 0): 7, (1, 0): 2})) == "partitive"
    # three robots on a line: the reflections fix the middle node
    assert dead_state_kind(Configuration([(0, 0), (1, 0), (2, 0)])) == "no certificate"
    # a multiplicity next to a single robot: no automorphism of lambda swaps them
    assert dead_state_kind(Configuration({(0, 0): 2, (1, 0): 1})) == "no certificate"


def test_one_orbit_off_the_centre():
    assert one_orbit_off(SQUARE_END, (1, 1))
    moved = SQUARE_END.move((0, 0), (1, 0))
    assert not one_orbit_off(moved, (1, 1))
    # a single robot off the centre is no orbit of two or more
    assert not one_orbit_off(Configuration({(1, 1): 8, (0, 0): 1}), (1, 1))


def test_orbit_entry_skips_states_with_a_pending_move():
    quiet = [[x, y] for x, y in SQUARE_END.robots()]
    trace = {"initial": [[0, 0], [0, 1]],
             "events": [{"configuration": quiet, "pending": [{"robot": 0}]},
                        {"configuration": quiet, "pending": []},
                        {"configuration": [[1, 1]] * 9, "pending": []}]}
    assert orbit_entry(trace) == SQUARE_END
    trace["events"][1]["pending"] = [{"robot": 1}]
    assert orbit_entry(trace) is None


def _line(config, verdict="violation", violations=None):
    return {"config": config, "class": "I1", "verdict": verdict, "violations": violations or {}}


def test_the_square_under_the_repaired_model_passes_through_its_end_state():
    """specs/repairs.md, 'What resists: the 3x3 square': every trace ends after the four
    corners are left around the multiplicity on the centre.  That is the mechanism under
    R1-R11 (``repairs=11``), where it was analysed; R13 changes the square's executions (its
    shortest dead end under R1-R13 is another one, with a multiplicity next to the centre)."""
    with mechanisms.checker_worker("gathering-repaired", {"repairs": 11}):
        rec = mechanisms.recheck(_line(SQUARE, violations={"gathering": ["dead-end"]}))
    assert "mismatch" not in rec
    assert rec["dead_end"]["orbit_entry"]["shape"] == shape(SQUARE_END)
    # the adversary can go on from the end state to two neighbouring multiplicities, nothing else
    u = rec["ungatherable"]
    assert u["confirmed"] and u["shape"] == shape(Configuration({(0, 0): 2, (1, 0): 2}))
    assert u["orbit_entry"]["shape"] == shape(SQUARE_END)
    assert rec["label"] == "reaches an ungatherable (partitive) state through a one-orbit state"


def test_a_configuration_that_gathers_reaches_no_ungatherable_state():
    from verifier.paper.configuration import parse_config

    with mechanisms.checker_worker("gathering"):
        assert mechanisms.reach_ungatherable(parse_config("0,0 0,1 0,2 1,0 1,1 2,0 2,1 3,0 3,1")) is None
    # a partitive C(0) is reached by the empty execution
    with mechanisms.checker_worker("stay"):
        u = mechanisms.reach_ungatherable(parse_config("0,0 1,0"))
    assert u["events"] == 0 and u["confirmed"]


def test_label_of_a_dead_end_at_the_start_and_of_state_properties():
    assert label({"dead_end": {"events": 0, "kind": "no certificate"}, "failures": {}}) == "dead end at C(0)"
    assert label({"failures": {"gathering": ["fair-cycle"]}}) == "fair cycle"
    assert label({"failures": {"multiplicity": ["state"], "optimality": ["state"]}}) == \
        "state property only: multiplicity, optimality"


def test_a_frozen_axis_c0_is_named_before_its_dead_end():
    """Finding F1's shape in the 5x5 box (tests/paper/test_frozen.py works its certificate by
    hand): the record carries the certificate and the label says no algorithm passes; a dead
    end at C(0) of a configuration whose fixed robot can step off the axis keeps its label."""
    line = {"config": "0,0 0,1 0,2 1,0 1,2 2,0 2,1 2,4 4,2", "class": "I3", "violations": {"gathering": ["dead-end"]}}
    dead = {"property": "gathering", "kind": "dead-end", "events": [],
            "initial": [list(map(int, p.split(","))) for p in line["config"].split()]}
    rec = mechanisms.mechanism(line, [dead])
    assert rec["frozen_axis"]["certified"] and rec["frozen_axis"]["fixed_robots"] == [[0, 0]]
    assert rec["label"] == "no algorithm can pass every property (frozen-axis certificate of C(0))"
    free = dict(line, config="0,0 0,2 1,2 1,3 2,0 2,1 2,4 3,1 4,2")
    dead_free = dict(dead, initial=[list(map(int, p.split(","))) for p in free["config"].split()])
    rec = mechanisms.mechanism(free, [dead_free])
    assert "frozen_axis" not in rec and rec["label"] == "dead end at C(0)"


def test_the_losing_look_of_a_multiplicity_off_the_target():
    """Group E of R24's section (specs/repairs.md): under R1-R21 the repaired model gathers
    ``0,2 1,0 1,1 2,0 2,2 2,4 3,3 4,2 4,3`` but forms a multiplicity off the target.  With the
    multiplicity demand the walk back on its 16-event trace finds that some algorithm still
    gathers with multiplicities only on a min-max node after 13 events, none after 14 (a robot
    next to m looks and steps towards a node that a pending robot will also reach)."""
    from verifier.modelcheck import sweep

    config = "0,2 1,0 1,1 2,0 2,2 2,4 3,3 4,2 4,3"
    with mechanisms.checker_worker("gathering-repaired", {"repairs": 21}):
        again = sweep.check_configuration(parse_config(config))
        assert again["verdict"] == "violation" and set(again["violations"]) == {"multiplicity"}
        sweep._WORKER["turning_points"] = 100_000
        rec = mechanisms.mechanism({"config": config, "class": again["class"], "violations": again["violations"]},
                                   again["traces"])
    tp = rec["multiplicity_turning_point"]
    assert (tp["last_yes"], tp["first_no"], tp["rule"]) == (13, 14, "final-I1-asym")
    assert rec["label"] == "state property only: multiplicity"


def test_classify_rechecks_resumes_and_flags_a_line_that_does_not_come_back(tmp_path):
    """A C(0) dead end of the paper's model (specs/algorithm.md's I3 case without target), and a
    line that wrongly claims a violation for a configuration that gathers."""
    sweep = tmp_path / "s.jsonl"
    dead = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 3,3"
    gathers = "0,0 0,1 0,2 1,0 1,1 2,0 2,1 3,0 3,1"
    sweep.write_text("\n".join(json.dumps(x) for x in [
        _line(dead, violations={"gathering": ["dead-end"]}), _line(gathers, violations={"gathering": ["dead-end"]}),
        _line("0,0 1,0", verdict="verified")]) + "\n")
    out = tmp_path / "m.jsonl"
    recs = classify(str(sweep), "gathering", out=str(out))
    assert [r["config"] for r in recs] == [dead, gathers]
    assert recs[0]["label"] == "dead end at C(0)" and "mismatch" not in recs[0]
    assert recs[1]["mismatch"]["verdict"] == "verified"
    # resume: the lines already written are read back, not re-checked
    calls = []
    import verifier.modelcheck.sweep as sw
    real = sw.check_configuration
    sw.check_configuration = lambda R: calls.append(R) or real(R)
    try:
        again = classify(str(sweep), "gathering", out=str(out))
    finally:
        sw.check_configuration = real
    assert calls == [] and again == recs
    # a gzipped records file is written and resumed the same way
    packed = tmp_path / "m.jsonl.gz"
    assert classify(str(sweep), "gathering", out=str(packed)) == recs
    sw.check_configuration = lambda R: calls.append(R) or real(R)
    try:
        assert classify(str(sweep), "gathering", out=str(packed)) == recs
    finally:
        sw.check_configuration = real
    assert calls == []
    summary = summarise_mechanisms(recs)
    assert summary["labels"]["dead end at C(0)"] == 1


def test_the_command_names_the_failures_and_rejects_a_missing_file(tmp_path):
    from click.testing import CliRunner

    from verifier.cli import main

    sweep = tmp_path / "s.jsonl"
    sweep.write_text(json.dumps(_line("0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 3,3", violations={"gathering": ["dead-end"]})) + "\n")
    r = CliRunner().invoke(main, ["failures", str(sweep), "--out", str(tmp_path / "o.jsonl"),
                                  "--report", str(tmp_path / "o.md")])
    assert r.exit_code == 0, r.output
    assert "| dead end at C(0) | 1 |" in (tmp_path / "o.md").read_text()
    r = CliRunner().invoke(main, ["failures", str(tmp_path / "none.jsonl"), "--out", str(tmp_path / "x")])
    assert r.exit_code == 2 and "no such sweep file" in r.output


def test_resuming_a_records_file_of_other_options_is_refused(tmp_path):
    import pytest

    sweep = tmp_path / "s.jsonl"
    sweep.write_text(json.dumps(_line("0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 3,3", violations={"gathering": ["dead-end"]})) + "\n")
    out = tmp_path / "m.jsonl"
    recs = classify(str(sweep), "gathering", out=str(out))
    assert recs[0]["model"] == {"name": "gathering", "options": {}}
    with pytest.raises(ValueError, match="write to another file"):
        classify(str(sweep), "gathering", {"u_reading": "literal"}, out=str(out))


def test_record_orbit_entry_prefers_the_ungatherable_trace():
    """The one-orbit state of a record is read from its trace into an ungatherable state when
    there is one, else from its dead end's, else there is none."""
    u = {"state": "u", "shape": "U"}
    d = {"state": "d", "shape": "D"}
    assert record_orbit_entry({"ungatherable": {"orbit_entry": u}, "dead_end": {"orbit_entry": d}}) == u
    assert record_orbit_entry({"ungatherable": {}, "dead_end": {"orbit_entry": d}}) == d
    assert record_orbit_entry({"dead_end": None}) is None


def test_the_losing_look_of_the_square_into_its_ungatherable_state(tmp_path):
    """The 3x3 square under the repaired model: its shortest way into an ungatherable state
    (two neighbouring multiplicities) loses at a Look whose state before it some algorithm
    gathers from and after which none does (verify endgame --trace)."""
    sweep = tmp_path / "s.jsonl"
    sweep.write_text(json.dumps(_line("0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2", violations={"gathering": ["dead-end"]})) + "\n")
    (rec,) = classify(str(sweep), "gathering-repaired", turning_points=100_000)
    u = rec["ungatherable"]
    tp = u["turning_point"]
    assert u["confirmed"] and u["shape"] == "0,0* 0,1*"
    assert tp["first_no"] == tp["last_yes"] + 1 <= u["events"] and tp["rule"].startswith("final-")
    assert "looks" in tp["look"]
    summary = summarise_mechanisms([rec])
    assert summary["losing"] == [{"shape": tp["rule"], "count": 1, "first": rec["config"], "classes": {"I1": 1}}]
    assert any("losing decision" in line for line in mechanism_tables(summary))
    # without the option no game is played
    (plain,) = classify(str(sweep), "gathering-repaired")
    assert "turning_point" not in plain["ungatherable"]
