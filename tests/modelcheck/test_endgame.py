"""The endgame solver (verifier.modelcheck.endgame): hand-computed answers, a brute force over
every strategy on small games, symmetry invariance, the re-checks, bounds, the command."""

from __future__ import annotations

import json
import pytest
from click.testing import CliRunner
from hypothesis import given, settings
from hypothesis import strategies as st

from verifier.cli import main
from verifier.modelcheck import endgame as eg
from verifier.paper.configuration import parse_config
from verifier.paper.grid import SYMMETRIES
from verifier.paper.symmetry import admits_partitive_automorphism


def q_of(pairs, m, budget=None, scheduler="ssync", budgets=None):
    return eg.Question.of(parse_config(pairs), m, budget, budgets, scheduler)


def answer(pairs, m, budget=None, scheduler="ssync", **kw):
    return eg.decide(q_of(pairs, m, budget, scheduler), **kw)


# -- hand-computed answers ---------------------------------------------------------------
@pytest.mark.parametrize("scheduler", ["ssync", "async", "fsync", "centralized"])
def test_three_on_a_line_gather_on_the_middle(scheduler):
    # the end robots see the same view, fixed by the reflection in the line: step inwards
    v = answer("0,0 1,0 2,0", (1, 0), scheduler=scheduler)
    assert v.answer == "yes" and v.recheck.ok
    moves = [mv for mv in v.strategy.values() if mv != eg.STAY]
    assert moves  # the end robots step towards the middle
    if v.engine is not None:
        assert v.engine["verdict"] == "verified"


def test_two_robots_meet_between_them_only_under_fsync():
    # the two robots see mirror images (a partitive reflection once they are adjacent):
    # the classic two-robot impossibility under SSYNC, while FSYNC moves both at once
    for sch in ("ssync", "async", "centralized"):
        assert answer("0,0 2,0", (1, 0), scheduler=sch).answer == "no"
    v = answer("0,0 2,0", (1, 0), scheduler="fsync")
    assert v.answer == "yes" and v.engine["verdict"] == "verified"


@pytest.mark.parametrize("scheduler", ["ssync", "async", "fsync", "centralized"])
def test_m_and_a_neighbour_both_multiplicities_is_lost(scheduler):
    W = parse_config("0,0 0,0 1,0 1,0")
    assert admits_partitive_automorphism(W)
    assert answer("0,0 0,0 1,0 1,0", (0, 0), scheduler=scheduler).answer == "no"


def test_one_robot_steps_towards_a_visible_multiplicity():
    v = answer("0,0 0,0 2,0", (0, 0))
    assert v.answer == "yes"
    # at (2,0) and again at (1,0) the robot's decision, in its observation's frame, points at
    # the multiplicity: it lies at t times the move, t > 0
    moves = [(k, d) for k, d in v.strategy.items() if d != eg.STAY]
    assert len(moves) == 2
    for key, (dx, dy) in moves:
        (mx, my), = [(x, y) for x, y, lam in key if lam == 2]
        assert any((mx, my) == (t * dx, t * dy) for t in (1, 2))


def test_a_lone_robot_cannot_find_an_empty_target():
    # alone, its view is fixed by all 8 symmetries: the adversary picks the direction
    assert answer("0,0", (2, 0)).answer == "no"
    assert answer("0,0", (0, 0)).answer == "yes"


# -- a set of targets (gather on any one of them) ----------------------------------------
def test_two_neighbours_gather_centrally_only_when_either_node_will_do():
    # (0,0) and (1,0), budget 1: one robot a round, whichever moves lands on the other, so
    # with both nodes as targets the centralized adversary loses; with m = (0,0) alone it
    # activates the robot on m first and the pair ends on (1,0); SSYNC swaps them either way
    two = parse_config("0,0 1,0")
    either = eg.Question.of(two, (0, 0), 1, None, "centralized", ((1, 0),))
    v = eg.decide(either)
    assert v.answer == "yes" and v.recheck.ok
    assert eg.decide(eg.Question.of(two, (0, 0), 1, None, "centralized")).answer == "no"
    for sch in ("ssync", "async"):
        assert eg.decide(eg.Question.of(two, (0, 0), 1, None, sch, ((1, 0),)), engine=False).answer == "no"


def test_the_game_of_a_target_set_is_taken_up_to_the_symmetries_keeping_the_set():
    q = eg.Question.of(parse_config("0,0 1,0"), (0, 0), 1, None, "ssync", ((1, 0), (0, 0)))
    assert q.targets == ((0, 0), (1, 0))  # m itself is not repeated
    syms = q.symmetries()
    assert len(syms) == 2 and all(g((1, 0)) == (1, 0) for g in syms)  # identity, the mirror y -> -y
    assert len(eg.Question.of(parse_config("0,0"), (0, 0), 0).symmetries()) == 8
    assert eg.gathered(((1, 0, 0), (1, 0, 0)), q.targets) and not eg.gathered(((2, 0, 0),), q.targets)
    assert not eg.gathered(((0, 0, 0), (1, 0, 0)), q.targets)  # on targets, but not on one node
    assert eg.distance_to_targets((3, 0), q.targets) == 2


def test_the_default_budget_with_a_target_set_is_the_distance_to_the_nearest():
    q = eg.Question.of(parse_config("0,0 4,0"), (0, 0), None, None, "ssync", ((3, 0),))
    assert sorted(q.robots) == [(0, 0, 0), (4, 0, 1)]


def test_a_pending_move_is_executed_whatever_the_robot_would_now_decide():
    # alone, a robot cannot find an empty target (above); one that has already looked and
    # steps onto it arrives, and one stepping away runs out of budget
    onto = eg.Question((), (1, 0), "async", pending=((0, 0, 1, 1, 0),))
    v = eg.decide(onto)
    assert v.answer == "yes" and v.recheck.ok and v.engine["verdict"] == "not run"
    assert eg.decide(eg.Question((), (1, 0), "async", pending=((0, 0, 2, -1, 0),))).answer == "no"
    assert eg.decide(eg.Question((), (1, 0), "async", pending=((0, 0, 3, -1, 0),))).answer == "no"
    with pytest.raises(ValueError):
        eg.Question((), (1, 0), "ssync", pending=((0, 0, 1, 1, 0),))
    with pytest.raises(ValueError):
        eg.Question((), (1, 0), "async", pending=((0, 0, 1, 1, 1),))


def test_a_budget_below_the_distance_is_lost_at_once():
    assert answer("0,0 0,0 3,0", (0, 0), budget=2).answer == "no"


# -- the square's end state (finding F7) --------------------------------------------------
def test_square_end_state():
    for sch, expected in (("ssync", "no"), ("async", "no"), ("fsync", "yes"), ("centralized", "yes")):
        v = eg.decide(eg.named_question("square-end", sch))
        assert v.answer == expected, sch


# -- a second solver: a depth-first search over strategies, no SAT --------------------------
SMALL = [
    ("0,0 2,0", (1, 0), None), ("0,0 1,0 2,0", (1, 0), None), ("0,0 0,0 2,0", (0, 0), None),
    ("0,0 0,0 1,0 1,0", (0, 0), None), ("0,0 2,0", (1, 0), 3), ("0,0 1,1", (0, 0), None),
    ("0,0 0,0 1,1 2,2", (0, 0), None), ("0,1 1,0 1,1 1,1", (1, 1), None), ("0,0 1,0 1,0 3,0", (1, 0), None),
]


@pytest.mark.parametrize("pairs,m,budget", SMALL)
@pytest.mark.parametrize("scheduler", ["ssync", "async", "fsync", "centralized", "pairs"])
def test_solver_agrees_with_the_lazy_search(pairs, m, budget, scheduler):
    q = q_of(pairs, m, budget, scheduler)
    res, strategy = eg.search_lazy(q)
    assert res != "unknown"
    assert eg.decide(q, engine=False).answer == res
    if res == "yes":
        assert eg.recheck(q, strategy).ok if scheduler != "async" else eg.recheck_async(q, strategy).ok


@pytest.mark.parametrize("pairs,m,budget", SMALL + [("0,0 2,0 0,2 2,2", (1, 1), None), ("0,0 0,2 2,0 1,1", (1, 1), 3)])
def test_the_pairs_adversary_is_a_sub_adversary_of_ssync(pairs, m, budget):
    # one or two robots a round are SSYNC rounds: a strategy that beats SSYNC beats pairs,
    # and a pairs "no" is an SSYNC "no"
    ss = eg.decide(q_of(pairs, m, budget, "ssync"), engine=False).answer
    pa = eg.decide(q_of(pairs, m, budget, "pairs"), engine=False).answer
    assert ss != "unknown" and pa != "unknown"
    assert not (ss == "yes" and pa == "no")


def test_the_pairs_adversary_loses_the_square_end_state_but_wins_its_start_with_the_demand():
    # at the end state two corners moving together are not enough (SSYNC needs more at once);
    # from C(0), with every multiplicity on m demanded, two at a time already defeat every
    # algorithm: the square (finding F7) has no algorithm that keeps every property
    assert eg.decide(eg.named_question("square-end", "pairs")).answer == "yes"
    square = parse_config("0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2")
    strict = eg.Question.of(square, (1, 1), 2, None, "pairs", multiplicity_on_target=True)
    assert eg.decide(strict).answer == "no"
    assert eg.decide(eg.Question.of(square, (1, 1), 2, None, "ssync", multiplicity_on_target=True)).answer == "no"


def test_lazy_search_on_the_square_end_state():
    # (its "no" under SSYNC is beyond this search: it re-explores from scratch at every node)
    for sch, expected in (("centralized", "yes"), ("fsync", "yes")):
        assert eg.search_lazy(eg.named_question("square-end", sch))[0] == expected


# -- symmetry: the verdict does not depend on where or how the state is drawn -------------
@st.composite
def small_states(draw):
    n = draw(st.integers(1, 2))
    pts = draw(st.lists(st.tuples(st.integers(-1, 1), st.integers(-1, 1)), min_size=n, max_size=n))
    pts.append((0, 0))
    slack = draw(st.lists(st.integers(0, 1), min_size=len(pts), max_size=len(pts)))
    robots = tuple(sorted((x, y, abs(x) + abs(y) + s) for (x, y), s in zip(pts, slack)))
    g = draw(st.sampled_from(SYMMETRIES))
    t = draw(st.tuples(st.integers(-5, 5), st.integers(-5, 5)))
    return robots, g, t


@settings(max_examples=25, deadline=None)
@given(small_states())
def test_verdict_invariant_under_grid_automorphisms(case):
    robots, g, t = case
    a = eg.decide(eg.Question(robots, (0, 0)), engine=False).answer
    moved = tuple(sorted((*(c + s for c, s in zip(g((x, y)), t)), b) for x, y, b in robots))
    assert eg.decide(eg.Question(moved, t), engine=False).answer == a


@settings(max_examples=15, deadline=None)
@given(small_states(), st.sampled_from([(1, 0), (1, 1), (2, 0)]))
def test_verdict_with_a_target_set_invariant_under_grid_automorphisms(case, other):
    robots, g, t = case
    a = eg.decide(eg.Question(robots, (0, 0), others=(other,)), engine=False).answer
    move = lambda v: tuple(c + s for c, s in zip(g(v), t))  # noqa: E731
    moved = tuple(sorted((*move((x, y)), b) for x, y, b in robots))
    assert eg.decide(eg.Question(moved, move((0, 0)), others=(move(other),)), engine=False).answer == a


# -- the re-checks, the bounds ------------------------------------------------------------
def test_found_strategy_rechecks_and_a_broken_one_does_not():
    q = q_of("0,0 1,0 2,0", (1, 0))
    v = eg.decide(q)
    assert eg.recheck(q, v.strategy).ok
    assert eg.recheck_with_engine(q, v.strategy)["verdict"] == "verified"
    broken = {k: eg.STAY for k in v.strategy}  # nobody moves: a dead end
    rc = eg.recheck(q, broken)
    assert not rc.ok and "dead end" in rc.message


def test_square_c0_strategy_under_ssync_rechecks_with_the_model_checker():
    q = eg.named_question("square-c0", "fsync")
    v = eg.decide(q)
    assert v.answer == "yes" and v.engine["verdict"] == "verified"


def test_a_bounded_search_is_unknown_never_no():
    v = eg.decide(eg.named_question("square-end"), max_states=5)
    assert v.answer == "unknown" and "bound" in v.reason


def test_observation_of_equivalent_robots_is_equal():
    s = eg.named_question("square-end").relative()
    info = eg.StateInfo.of(s)
    corners = {info.node_obs[v][0] for v in [(-1, -1), (1, 1), (-1, 1), (1, -1)]}
    assert len(corners) == 1
    key = corners.pop()
    # a corner's two steps towards m are mirror images: one decision class besides stay
    assert len(eg.decision_classes(key)) == 3  # stay, towards m (either way), away (either way)


# -- the command ------------------------------------------------------------------------------
def test_cli_endgame():
    r = CliRunner().invoke(main, ["endgame", "0,0 4,0 0,2 4,2", "--multiplicity", "2,1", "--target", "2,1",
                                  "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    assert d["answer"] == "no" and d["scheduler"] == "ssync"
    r = CliRunner().invoke(main, ["endgame", "0,0 1,0 2,0", "--target", "1,0"])
    assert r.exit_code == 0 and "answer: YES" in r.output and "strategy:" in r.output


@pytest.mark.parametrize("args", [["endgame", "0,0"], ["endgame", "0,0", "--target", "1,x"],
                                  ["endgame", "0,0", "--target", "0,0", "--budget-at", "5,5=1"],
                                  ["endgame", "0,0", "--target", "0,0", "--budget-at", "0,0"]])
def test_cli_bad_input_one_line(args):
    r = CliRunner().invoke(main, args)
    assert r.exit_code == 2
    assert r.output.strip().count("\n") == 0 and r.output.startswith("Error:")


def test_seeded_lazy_search_never_says_no():
    q = q_of("0,0 2,0", (1, 0), scheduler="ssync")  # no algorithm
    assert eg.search_lazy(q)[0] == "no"
    seed = {k: eg.STAY for k in eg.encode(q).classes}
    assert eg.search_lazy(q, seed=seed)[0] == "unknown"
    q3 = q_of("0,0 1,0 2,0", (1, 0), scheduler="async")
    found = eg.decide(q_of("0,0 1,0 2,0", (1, 0)), engine=False).strategy
    res, strategy = eg.search_lazy(q3, seed=found)
    assert res == "yes" and eg.recheck_async(q3, strategy).ok


# -- a counterexample trace, state by state ------------------------------------------------
@pytest.fixture(scope="module")
def square_trace(tmp_path_factory):
    """The 3x3 square's shortest ASYNC counterexample under the repaired model with the
    reading multi_target=class-target (20 events, two multiplicities side by side at the end)."""
    out = tmp_path_factory.mktemp("trace")
    res = CliRunner().invoke(main, ["run", "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2", "--model", "gathering-repaired",
                                    "--option", "multi_target=class-target", "--export", str(out)])
    assert res.exit_code == 1 and "violation of gathering" in res.output, res.output  # 1: a violation found
    (path,) = out.glob("*.json")
    return str(path), json.loads(path.read_text())


def test_trace_states_match_the_trace_and_spend_the_budgets(square_trace):
    _, trace = square_trace
    qs = eg.trace_questions(trace)
    assert len(qs) == len(trace["events"]) + 1 and qs[0][1].pending == ()
    assert {r[2] for r in qs[0][1].robots} == {trace["k"]} and qs[0][1].targets == ((1, 1),)
    for (n, q), e in zip(qs[1:], trace["events"]):
        assert sorted(q.config().robots()) == sorted(map(tuple, e["configuration"]))
        assert sorted((x, y, x + dx, y + dy) for x, y, _, dx, dy in q.pending) == sorted(
            (*p["node"], *p["destination"]) for p in e["pending"])
    # budgets: k minus the edges walked, summed over the robots = k * n - the number of moves
    last = qs[-1][1]
    spent = trace["k"] * 9 - sum(r[2] for r in last.robots) - sum(r[2] for r in last.pending)
    assert spent == sum(1 for e in trace["events"] if e["kind"] == "move")


def test_the_losing_event_of_a_trace_is_a_look(square_trace):
    path, trace = square_trace
    tp = eg.turning_point(trace)
    assert tp.first_no == tp.last_yes + 1 and tp.event == trace["events"][tp.first_no - 1]
    assert tp.event["kind"] == "look"  # a Move never turns "yes" into "no" (turning_point's argument)
    res = CliRunner().invoke(main, ["endgame", "--trace", path])
    assert res.exit_code == 0 and f"losing decision is event {tp.first_no}" in res.output
    bad = CliRunner().invoke(main, ["endgame", "--trace", path, "--target", "1,1"])
    assert bad.exit_code != 0 and "Traceback" not in bad.output


@settings(max_examples=30, deadline=None)
@given(small_states(), st.lists(st.integers(0, 3), min_size=3, max_size=3))
def test_the_weak_configuration_cache_gives_the_plain_observations_and_images(case, budgets):
    robots, _, _ = case
    cache = eg.WeakCache()
    # two states with the same nodes and other budgets share the cached entry
    other = tuple(sorted((x, y, b) for (x, y, _), b in zip(robots, budgets + [0] * len(robots))))
    for state in (robots, other, robots):
        plain, cached = eg.StateInfo.of(state), eg.StateInfo.of(state, cache)
        assert plain.node_obs == cached.node_obs
        for v in plain.node_obs:
            for d in eg.decision_classes(plain.node_obs[v][0]):
                assert plain.dests(v, d) == cached.dests(v, d)


def test_a_state_past_a_robots_budget_is_lost_without_a_game():
    """An optimality counterexample of the repaired 5x5 sweep: its last states have a robot
    that has walked more than k, so they are 'no' at once (no game); the walk back goes on."""
    import pathlib

    path = pathlib.Path(__file__).parents[2] / "results" / "checker" / "traces-repaired-n9-b5" / \
        "I1-optimality-state-0_0-0_2-1_0-1_2-2_0-3_0-3_2-4_0-4_2.json"
    trace = json.loads(path.read_text())
    qs = eg.trace_questions(trace)
    assert qs[-1][1] is None and qs[0][1] is not None
    tp = eg.turning_point(trace, max_states=2_000)
    assert tp.decided[0]["answer"] == "no" and "more than k" in tp.decided[0]["reason"]
    assert tp.decided[0]["states"] == 0


# -- the question the checker's properties put to every algorithm (--checked) ---------------
def test_the_checked_question_of_the_frozen_five_is_the_named_one():
    q = eg.checked_question(parse_config(eg.FROZEN_FIVE))
    named = eg.named_question("frozen-five", "ssync")
    assert q.targets == named.targets == ((1, 2), (2, 1))
    assert sorted(q.robots) == sorted(named.robots) and {b for *_, b in q.robots} == {3}
    assert q.multiplicity_on_target


def test_the_checked_question_exempts_a_rotational_configuration_from_the_demand():
    q = eg.checked_question(parse_config(eg.SQUARE), "pairs")
    assert q.targets == ((1, 1),) and {b for *_, b in q.robots} == {2} and q.scheduler == "pairs"
    assert not q.multiplicity_on_target  # the square has a rotation: property 5 is exempt
    with pytest.raises(ValueError):
        eg.checked_question(parse_config("0,0 0,0 1,0"))


def test_endgame_checked_command():
    runner = CliRunner()
    res = runner.invoke(main, ["endgame", eg.FROZEN_FIVE, "--checked", "--scheduler", "pairs", "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.output)
    assert doc["answer"] == "no" and doc["multiplicity_on_target"] and doc["other_targets"] == [[2, 1]]
    bad = runner.invoke(main, ["endgame", eg.FROZEN_FIVE, "--checked", "--target", "1,2"])
    assert bad.exit_code != 0 and "--checked sets the targets" in bad.output and "Traceback" not in bad.output
    multi = runner.invoke(main, ["endgame", "0,0 0,0 1,0", "--checked"])
    assert multi.exit_code != 0 and "one robot per node" in multi.output
