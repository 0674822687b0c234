"""Options per family of claims, the model options, and what an unknown claim name gets
(issue 18, items 9 and 10)."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

from verifier.cli import main
from verifier.report.catalogue import ALGORITHM_CLAIMS, all_claims, unknown_claim_hint


def run(*args):
    return CliRunner().invoke(main, list(args))


def one_line_error(r) -> str:
    assert r.exit_code == 2, r.output
    lines = [ln for ln in r.output.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("Error: ") and "Traceback" not in r.output, r.output
    return lines[0]


# ------------------------------------------------------------------------------------------
# item 9: options of the other family are refused; --help lists the claim's own first
# ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("args, option", [
    (("lemma", "12", "--box", "3", "--scheduler", "fsync"), "--scheduler"),
    (("lemma", "12", "--box", "3", "--model", "stay"), "--model"),
    (("lemma", "12", "--box", "3", "--workers", "2"), "--workers"),
    (("theorem", "1", "--workers", "1"), "--workers"),  # even at its default value: it was given
    (("lemma", "37", "--method", "enum"), "--method"),
    (("lemma", "37", "--timeout", "5"), "--timeout"),
    (("theorem", "3", "--method", "smt"), "--method"),
])
def test_an_option_of_the_other_family_is_refused(args, option):
    line = one_line_error(run(*args))
    assert line.startswith(f"Error: {option} applies to ") and f"'verify {args[0]} {args[1]} --help'" in line


def test_options_of_the_own_family_still_work():
    r = run("lemma", "12", "--box", "3", "--method", "enum", "--timeout", "30", "--json")
    assert r.exit_code == 0 and json.loads(r.output)["verdict"] == "holds"


def _sections(text: str) -> list[tuple[str, list[str]]]:
    """(title, option names) of each options section of a --help text."""
    out = []
    for line in text.splitlines():
        if line and not line.startswith(" ") and line.rstrip().endswith(":") and "ption" in line:
            out.append((line, []))
        elif out and line.startswith("  -"):
            out[-1][1].append(line.split()[0].rstrip(","))
    return out


def test_help_lists_the_options_that_apply_first():
    algo = _sections(run("lemma", "37", "--help").output)
    assert [t.split(",")[0] for t, _ in algo] == ["Options for lemma 37", "Options of configuration claims (enumeration or z3)"]
    assert {"--scheduler", "--model", "--workers", "--box", "--robots"} <= set(algo[0][1])
    assert algo[1][1] == ["--method", "--timeout", "--memory", "--solver"] and "refused for lemma 37" in algo[1][0]
    conf = _sections(run("lemma", "12", "--help").output)
    assert conf[0][0].startswith("Options for lemma 12, one of the configuration claims")
    assert {"--method", "--timeout", "--box"} <= set(conf[0][1]) and "--scheduler" not in conf[0][1]
    assert conf[1][1] == ["--scheduler", "--model", "--workers", "--cluster", "--engine", "--max-states"]
    plain = _sections(run("lemma", "--help").output)  # no claim named: configuration first
    assert plain[0][0].startswith("Options for configuration claims") and "--method" in plain[0][1]


def test_verify_options_lists_the_model_table():
    from models.gathering import OPTIONS

    r = run("options")
    assert r.exit_code == 0
    for name, (default, values, meaning) in OPTIONS.items():
        assert f"  {name}={default}  (one of: {', '.join(map(str, values))})" in r.output
        assert meaning in r.output
    d = json.loads(run("options", "--json").output)
    assert d["options"]["u_reading"]["values"] == list(OPTIONS["u_reading"][1])
    assert "has no options" in run("options", "--model", "stay").output
    assert "unknown model" in one_line_error(run("options", "--model", "nope"))
    assert "verify options" in run("run", "--help").output


# ------------------------------------------------------------------------------------------
# item 10: what an unregistered name gets
# ------------------------------------------------------------------------------------------
def test_claims_box_with_an_algorithm_claim_says_how_to_run_it():
    line = one_line_error(run("claims", "--only", "lemma 37", "--box", "4"))
    assert "algorithm claim" in line and "runs the configuration claims only" in line
    assert "verify lemma 37 --robots 9 --box 4" in line
    # the command it proposes exists and runs (here on a box too small for its class: vacuous)
    r = run("lemma", "37", "--robots", "9", "--box", "3", "--json")
    assert r.exit_code == 0 and json.loads(r.output)["verdict"] == "vacuous"


def test_unknown_lemma_gets_the_range_that_exists():
    line = one_line_error(run("lemma", "99"))
    assert "the lemmas registered are 1-41" in line and "25-41 about the algorithm" in line
    # the range is the registry's: every number in it is registered, the next is not
    lemmas = [c for c in list(all_claims()) + list(ALGORITHM_CLAIMS) if c.startswith("lemma ")]
    numbers = {int(c.split()[1].split("/")[0]) for c in lemmas}
    assert numbers == set(range(1, 42))
    line = one_line_error(run("lemma", "23/z"))
    assert "lemma 23 is registered as lemma 23, lemma 23/b, lemma 23/c" in line
    assert "the remarks are i4-shape" in one_line_error(run("remark", "nope"))
    assert "only definition with a claim to check is definition 10" in one_line_error(run("definition", "3"))
    assert "the corollaries registered are 1-4" in one_line_error(run("claims", "--box", "3", "--only", "corollary 9"))


def test_theorem_2_is_cited_not_checked():
    line = one_line_error(run("theorem", "2"))
    assert "cited from Di Stefano and Navarra" in line and "not checked" in line
    assert "theorem 2 is cited" in unknown_claim_hint("theorem 5")
