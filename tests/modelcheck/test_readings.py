"""The readings check (verifier.modelcheck.readings, issue 11 items 1 and 4): every
combination of the options the explorations read, with the verdicts re-checked by exploring
single combinations on their own."""

from __future__ import annotations

import itertools
import json

import pytest
from click.testing import CliRunner

from verifier.cli import main
from verifier.modelcheck import readings as rd
from verifier.paper.configuration import parse_config
from verifier.paper.grid import SYMMETRIES

BLOCK = "0,0 0,1 0,2 1,0 1,1 1,2 2,0 2,1 2,2"
DEPENDENT = "0,0 1,0 1,1 2,0"  # violates under the defaults, gathers under guard=unique (hand-checked below)
ROBUST = "0,0 0,1 1,0 2,0"
SMALL = "0,0 1,0 1,2 2,1"  # 72 combinations: brute force is cheap


def _rows(res):
    return sorted((tuple(sorted((k, str(v)) for k, v in r["options"].items())), r["verdict"],
                   tuple(sorted((p, tuple(k)) for p, k in r["violated"].items()))) for r in res["rows"])


def _alone(cfg, combo, max_states=3000):
    row, _, _ = rd.check_one_reading(parse_config(cfg), combo, max_states=max_states)
    return row


def test_classes_agree_with_exploring_every_combination():
    """The classes (one exploration per distinct behaviour) give every combination the
    verdict and violations that exploring it on its own gives."""
    R = parse_config(SMALL)
    fast = rd.check_readings(R, max_states=3000)
    brute = rd.check_readings(R, max_states=3000, explore_all=True)
    assert fast["varied"] == brute["varied"]
    assert _rows(fast) == _rows(brute)
    assert fast["explored"] < brute["explored"] == brute["combinations"] == 72
    assert fast["summary"] == brute["summary"]


def test_reading_dependent_both_directions():
    res = rd.check_readings(parse_config(DEPENDENT), max_states=3000)
    assert res["summary"] == "reading-dependent"
    assert res["rows"][0]["options"] == {k: rd.option_values("gathering")[k][0] for k in res["varied"]}
    assert res["rows"][0]["verdict"] == "violation"  # the defaults come first and violate
    assert _alone(DEPENDENT, {})["verdict"] == "violation"
    # every combination listed as gathering gathers when explored on its own, the others violate
    for r in res["rows"]:
        assert _alone(DEPENDENT, r["options"])["verdict"] == r["verdict"]
    # the saving cubes expand to exactly the verified rows, and name guard=unique
    ok = {tuple(sorted(r["options"].items())) for r in res["rows"] if r["verdict"] == "verified"}
    values = rd.option_values("gathering")
    expanded = set()
    for cube in res["saved_by"]:
        free = [n for n in res["varied"] if n not in cube]
        for vals in itertools.product(*(values[n] for n in free)):
            expanded.add(tuple(sorted({**cube, **dict(zip(free, vals))}.items())))
    assert expanded == ok
    assert any(c.get("guard") == "unique" for c in res["saved_by"])


def test_robust_violates_under_every_combination():
    res = rd.check_readings(parse_config(ROBUST), max_states=3000)
    assert res["summary"] == "robust" and res["saved_by"] == []
    assert res["combinations"] == len(res["rows"]) > 1
    for r in res["rows"]:
        row = _alone(ROBUST, r["options"])
        assert row["verdict"] == "violation"
        for p in res["robust_properties"]:
            prop, _, kind = p.partition(":")
            assert prop in row["violated"] and (not kind or kind in row["violated"][prop])


def test_symmetric_images_get_the_same_table():
    """A grid symmetry of C(0) changes neither the options read nor any verdict."""
    R = parse_config(DEPENDENT)
    base = rd.check_readings(R, max_states=3000)
    for g in SYMMETRIES[1:4]:
        img = rd.check_readings(parse_config(" ".join(f"{x},{y}" for x, y in (g(v) for v in R.robots()))),
                                max_states=3000)
        assert img["varied"] == base["varied"] and _rows(img) == _rows(base)


def test_fixed_options_are_not_varied_and_default_mode_is_one_run():
    res = rd.check_readings(parse_config(DEPENDENT), fixed={"guard": "unique"}, max_states=3000)
    assert "guard" not in res["varied"] and res["fixed"] == {"guard": "unique"}
    one = rd.check_readings(parse_config(DEPENDENT), mode="default")
    assert one["combinations"] == one["explored"] == 1 and one["varied"] == [] and one["summary"] == "robust"
    with pytest.raises(rd.ReadingsError):
        rd.parse_readings_mode("some")


def test_cubes_round_trip():
    values = {"a": [1, 2], "b": ["x", "y", "z"], "c": [0, 1]}
    every = rd.combinations(values, values)
    for pick in ([0, 1, 2, 3, 4, 5], [0, 2, 4, 6, 8, 10], list(range(12)), [3], [1, 2, 3, 9]):
        combos = [every[i] for i in pick]
        got = set()
        for cube in rd.cubes(combos, values):
            free = [n for n in values if n not in cube]
            for vals in itertools.product(*(values[n] for n in free)):
                got.add(tuple(sorted({**cube, **dict(zip(free, vals))}.items())))
        assert got == {tuple(sorted(c.items())) for c in combos}
    assert rd.cubes(every, values) == [{}]


def test_categories():
    # two unit columns at x = 0 and x = 3, mirrored: a partitive reflection (a certificate)
    from verifier.paper.classes import in_U_literal
    from verifier.paper.impossibility import ungatherable

    gap = parse_config("0,1 0,2 1,0 2,0 4,5 5,4")  # results/u-gaps.md: min-max certificate, not in U
    assert ungatherable(gap)["minmax"] and not in_U_literal(gap)
    assert rd.certificate_category(gap) == rd.UNGATHERABLE
    asym = parse_config(DEPENDENT + " 3,3")
    assert ungatherable(asym) == {"partitive": [], "minmax": []}
    assert rd.certificate_category(asym) == rd.ALGORITHM_FLAW
    assert rd.counterexample_category(asym, "robust")["label"] == "no certificate, Gathering() fails; robust"
    assert rd.counterexample_category(asym, None)["robustness"] == "defaults only"


FROZEN = "0,0 0,1 0,2 1,0 1,2 2,0 2,1 2,4 4,2"  # specs/impossibility.md: the robot on (0,0) is frozen on x = y


def test_frozen_axis_category_under_the_grid_symmetries():
    """A configuration with a frozen-axis certificate (and no partitive or min-max one) is
    named so, not "Gathering() fails", in every image under the 8 symmetries and a
    translation; a mirror-symmetric one whose fixed robot can escape keeps the flaw category."""
    from verifier.paper.grid import SYMMETRIES
    from verifier.paper.impossibility import ungatherable

    R = parse_config(FROZEN)
    assert ungatherable(R) == {"partitive": [], "minmax": []}
    for g in SYMMETRIES:
        img = parse_config(" ".join(f"{x + 7},{y - 3}" for x, y in (g(v) for v in R.nodes)))
        assert rd.certificate_category(img) == rd.FROZEN_AXIS
    assert rd.counterexample_category(R, None)["label"] == f"{rd.FROZEN_AXIS}; defaults only"
    # symmetric in x = y too, but its robot on (0,0) has a free neighbour: an escape, no
    # certificate (the first of specs/repairs.md's four I3 dead ends at C(0))
    esc = parse_config("0,0 0,2 1,2 1,3 2,0 2,1 2,4 3,1 4,2")
    assert rd.certificate_category(esc) == rd.ALGORITHM_FLAW
    # with a multiplicity there is no frozen-axis test (initial configurations only)
    multi = parse_config(FROZEN + " 4,2")
    assert rd.certificate_category(multi) != rd.FROZEN_AXIS


def test_run_cli_block_lists_every_combination():
    """verify run BLOCK --readings all --json: every combination tried, with its verdict, and a
    summary (issue 11, must show)."""
    res = CliRunner().invoke(main, ["run", BLOCK, "--readings", "all", "--json"])
    assert res.exit_code == 1, res.output  # violations: exit 1
    data = json.loads(res.output)
    values = rd.option_values("gathering")
    n = 1
    for name in data["varied"]:
        n *= len(values[name])
    assert data["combinations"] == len(data["rows"]) == n
    assert len({tuple(sorted(r["options"].items())) for r in data["rows"]}) == n
    assert all(r["verdict"] in ("violation", "verified", "unknown") for r in data["rows"])
    assert sum(c["combinations"] for c in data["classes"]) == n
    assert data["summary"] == "robust" and data["category"]["certificate"] == rd.ALGORITHM_FLAW
    assert "gathering:dead-end" in data["robust_properties"]
    # one class re-explored on its own
    c = data["classes"][-1]
    assert _alone(BLOCK, c["options"], 200_000)["verdict"] == c["verdict"]


@pytest.mark.parametrize("args, text", [
    (["run", DEPENDENT, "--readings", "every"], "'--readings'"),
    (["run", DEPENDENT, "--readings", "all", "--export", "x"], "--export"),
    (["algorithm", "--robots", "3", "--box", "2", "--readings-max-states", "5"], "--readings all"),
    (["algorithm", "--robots", "3", "--box", "2", "--readings", "al"], "'--readings'"),
    (["run", DEPENDENT, "--readings", "all", "--option", "guard=none"], "guard"),
])
def test_bad_flags_one_line(args, text):
    res = CliRunner().invoke(main, args)
    assert res.exit_code == 2
    lines = [ln for ln in res.output.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("Error: ") and text in lines[0]
    assert "Traceback" not in res.output


def test_run_cli_text_reading_dependent():
    res = CliRunner().invoke(main, ["run", DEPENDENT, "--readings", "all", "--max-states", "3000"])
    assert res.exit_code == 1
    assert "summary: reading-dependent" in res.output and "guard=unique" in res.output
    assert "category: no certificate, Gathering() fails; reading-dependent" in res.output


def test_sweep_lines_carry_readings_and_category(tmp_path):
    from verifier.modelcheck.sweep import render_report, sweep

    out = tmp_path / "r.jsonl"
    s = sweep(4, 3, out=str(out), limit=6, readings="all", readings_max_states=3000)
    lines = [json.loads(x) for x in out.read_text().splitlines()]
    viol = [ln for ln in lines if ln["verdict"] == "violation"]
    assert viol and all("readings" in ln and "category" in ln for ln in viol)
    assert all("readings" not in ln for ln in lines if ln["verdict"] != "violation")
    for ln in viol:
        again = rd.check_readings(parse_config(ln["config"]), max_states=3000)
        assert ln["readings"]["summary"] == again["summary"] and ln["category"]["robustness"] == again["summary"]
    total = [r for r in s["categories"] if r["class"] == "all"]
    assert sum(r["configurations"] for r in total) == len(viol)
    text = render_report(s)
    assert "| class | certificate | readings | violating configs |" in text
    assert "Every violating configuration under every reading" in text
    # resuming with the readings keeps the lines that have them
    s2 = sweep(4, 3, out=str(out), limit=6, readings="all", readings_max_states=3000, resume=True)
    assert s2["resumed"] == 6
