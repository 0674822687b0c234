"""Output to something other than a terminal (a pipe, a file, CI's log): one line per table row
whatever its length, no colour or cursor codes, no progress bar; ``--json`` output is one JSON
document and nothing else.  Checked with click's CliRunner and with real processes piped
through ``cat``."""

from __future__ import annotations

import itertools
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from verifier.cli import main

ROOT = Path(__file__).resolve().parents[2]
ROW = re.compile(r"^(\S.*?)\s{2,}(\S+)\s+([\d.]+)s\s+(.+)$")  # a row of `verify all`
ONLY = ["--only", "observation 4", "--only", "theorem 3"]  # a counterexample each; theorem 3's row is 91 characters
ESC = "\x1b"


def verify_cmd() -> list[str]:
    exe = Path(sys.executable).parent / "verify"
    return [str(exe)] if exe.exists() else [sys.executable, "-c", "from verifier.cli import main; main()"]


def piped(args: list[str], tmp_path: Path) -> tuple[str, str]:
    """Run `verify ARGS | cat` in a shell, as a user would, in an environment that looks like a
    colour terminal of 80 columns; (stdout through cat, stderr)."""
    if not shutil.which("cat") or not shutil.which("bash"):
        pytest.skip("needs bash and cat")
    env = {k: v for k, v in os.environ.items() if k not in ("FORCE_COLOR", "CLICOLOR_FORCE", "NO_COLOR")}
    env.update(TERM="xterm-256color", COLUMNS="80", COLORTERM="truecolor")
    cmd = " ".join(_quote(a) for a in verify_cmd() + args) + " | cat"
    res = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], capture_output=True, text=True, env=env,
                         cwd=tmp_path, timeout=600)
    return res.stdout, res.stderr


def _quote(a: str) -> str:
    return "'" + a.replace("'", "'\\''") + "'"


def check_suite_rows(out: str, results: Path) -> None:
    assert ESC not in out and "━" not in out
    records = json.loads((results / "claims.json").read_text())["records"]
    rows = [m.groups() for m in map(ROW.match, out.splitlines()) if m]
    # the method, then (after "; ") the runs at larger bounds and the liveness part, if any
    assert [(i.strip(), v, meth.split("; ")[0]) for i, v, _, meth in rows] == \
        [(r["id"], r["verdict"], r["method"]) for r in records]
    assert max(len(line) for line in out.splitlines()) > 80  # long rows stay whole


def check_table(out: str, summary: dict) -> None:
    assert ESC not in out and "━" not in out
    lines = out.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("|"))
    table = list(itertools.takewhile(lambda line: line.startswith("|"), lines[start:]))  # the first table
    assert len({line.count("|") for line in table}) == 1  # every row complete on its line
    assert len(table[0]) > 80  # the header is longer than a narrow terminal, and whole
    body = table[2:]
    assert [c.split("|")[1].strip() for c in body] == [r["class"] for r in summary["table"]]
    for line, r in zip(body, summary["table"]):
        cells = [c.strip() for c in line.strip("|").split("|")]
        assert cells[:5] == [r["class"], str(r["configurations"]), str(r["verified"]), str(r["violation"]),
                             str(r["unknown"] + r.get("error", 0))]


def test_verify_all_rows_cli_runner(tmp_path):
    res = CliRunner().invoke(main, ["all", "--quick", *ONLY, "--results", str(tmp_path / "r")])
    assert res.exit_code == 0, res.output
    check_suite_rows(res.stdout, tmp_path / "r")
    assert ESC not in res.output


def test_verify_all_rows_through_a_pipe(tmp_path):
    out, err = piped(["all", "--quick", *ONLY, "--results", str(tmp_path / "r")], tmp_path)
    check_suite_rows(out, tmp_path / "r")
    assert ESC not in err and "━" not in err  # stderr is no terminal either: no bar


ALGO = ["algorithm", "--robots", "4", "--box", "3", "--model", "line-gather"]


def test_algorithm_table_cli_runner(tmp_path):
    r = CliRunner().invoke(main, ALGO + ["--out", str(tmp_path / "a.jsonl"), "--json"])
    summary = json.loads(r.stdout)  # --json: one JSON document, nothing else
    res = CliRunner().invoke(main, ALGO + ["--out", str(tmp_path / "b.jsonl")])
    assert res.exit_code == 0, res.output
    check_table(res.stdout, summary)


def test_algorithm_table_through_a_pipe(tmp_path):
    out, err = piped(ALGO + ["--out", str(tmp_path / "a.jsonl"), "--json"], tmp_path)
    summary = json.loads(out)
    assert ESC not in err
    out, err = piped(ALGO + ["--out", str(tmp_path / "b.jsonl")], tmp_path)
    check_table(out, summary)
    assert ESC not in err and "━" not in err


@pytest.mark.parametrize("args", [
    ["run", "0,0 3,0 4,0", "--model", "line-gather", "--json"],
    ["simulate", "0,0 3,0 4,0", "--model", "line-gather", "--runs", "3", "--json"],
    ["analyze", "0,0 1,0 3,2", "--json"],
    ["replay", str(ROOT / "results" / "counterexamples" / "theorem-3.json"), "--json"],
])
def test_json_is_alone_on_stdout(args, tmp_path):
    out, err = piped(args, tmp_path)
    assert json.loads(out) is not None and out.count("\n") == 1
    assert ESC not in out + err
