"""Every usage error of every command is one line 'Error: ...' with exit status 2."""

import pytest
from click.testing import CliRunner

from verifier.cli import main

CASES = [
    (["analyze"], "Missing argument 'CONFIG'"),
    (["nosuch"], "No such command 'nosuch'"),
    (["lemma", "12", "--method", "foo"], "Invalid value for '--method'"),
    (["simulate", "0,0 1,0", "--runs", "-1"], "Invalid value for '--runs'"),
    (["export", "x.json", "--format", "png"], "Invalid value for '--format'"),
    (["all", "--family", "nope"], "Invalid value for '--family'"),
    (["run", "0,0 1,0", "--scheduler", "psync"], "Invalid value for '--scheduler'"),
]


@pytest.mark.parametrize("args,fragment", CASES)
def test_usage_errors_are_one_line(args, fragment):
    r = CliRunner().invoke(main, args)
    assert r.exit_code == 2, r.output
    lines = [ln for ln in r.output.splitlines() if ln.strip()]
    assert len(lines) == 1, r.output
    assert lines[0].startswith("Error:") and fragment in lines[0]
    assert "Traceback" not in r.output and "Usage:" not in r.output


def test_help_and_version_exit_zero():
    assert CliRunner().invoke(main, ["--help"]).exit_code == 0
    r = CliRunner().invoke(main, ["--version"])
    assert r.exit_code == 0 and "version" in r.output
    r = CliRunner().invoke(main, ["lemma", "--help"])
    assert r.exit_code == 0 and "--box" in r.output
