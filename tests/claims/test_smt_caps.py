"""Caps, the second solver and interrupts (issues 14 and 18 item 2).

* a time or memory cap reached is the verdict ``unknown`` with the cap in the JSON, never a
  crash; a shrinking cut short keeps its counterexample, marked not proven minimal;
* cvc5 reads the same formulas (SMT-LIB 2, pseudo-Boolean constraints as sums), its models are
  decoded and re-checked like z3's, and ``--solver both`` raises on a disagreement;
* Ctrl-C (a real SIGINT) stops a command with status 130 within a couple of seconds, keeps the
  files it names, and never becomes a verdict.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import z3
from click.testing import CliRunner

from verifier.claims import interrupts
from verifier.cli import main
from verifier.paper.configuration import Configuration
from verifier.report.catalogue import all_claims
from verifier.claims.smt import backends
from verifier.claims.smt.backends import Answer, Cvc5Backend, Z3Backend, classify_z3_reason, portable_pb, smtlib
from verifier.claims.smt.encoding import at_least, at_most, exactly
from verifier.claims.smt.solve import check_smt, compare_solvers
from verifier.claims.verdict import EncodingBug, SolverDisagreement

ROOT = Path(__file__).resolve().parent.parent.parent
VERIFY = [sys.executable, "-c", "import sys; from verifier.cli import main; sys.exit(main())"]

needs_cvc5 = pytest.mark.skipif(not backends.cvc5_available(), reason="cvc5 not installed")


def run(*args):
    return CliRunner().invoke(main, list(args))


# ---------------------------------------------------------------------------------------
# caps
# ---------------------------------------------------------------------------------------
def test_time_cap_is_unknown_with_the_cap_in_the_json():
    r = run("lemma", "16", "--box", "9", "--timeout", "0.001", "--json")
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    assert d["verdict"] == "unknown" and d["counterexample"] is None
    assert d["detail"]["cap"] == "time" and "time cap of 0.001 s" in d["detail"]["reason"]
    assert d["caps"] == {"timeout_s": 0.001, "memory_mb": 4096} and d["solver"] == "z3"


def test_memory_cap_is_unknown_with_the_cap():
    """A cap below what the process already holds: z3 may allocate nothing, so the build stops."""
    v = check_smt(all_claims()["lemma 16"], 9, memory=20)
    assert v.verdict == "unknown" and v.detail["cap"] == "memory" and v.caps["memory_mb"] == 20
    assert "memory cap of 20 MB" in v.detail["reason"]
    # and z3 is left without a limit afterwards
    assert check_smt(all_claims()["lemma 16"], 5).verdict == "holds"


def test_z3_reasons_are_classified():
    assert classify_z3_reason("timeout") == "time"
    assert classify_z3_reason("canceled") == "time"
    assert classify_z3_reason("max. memory exceeded") == "memory"
    assert classify_z3_reason("out of memory") == "memory"
    assert classify_z3_reason("(incomplete (theory arithmetic))") is None


def test_z3_keyboard_interrupt_is_raised_not_answered(monkeypatch):
    """z3 catches SIGINT during a check and answers unknown, 'interrupted from keyboard':
    the backend raises KeyboardInterrupt instead (and remembers it for later checkpoints)."""
    b = Z3Backend(memory_mb=None)
    monkeypatch.setattr(b.solver, "check", lambda *a: z3.unknown)
    monkeypatch.setattr(b.solver, "reason_unknown", lambda: "interrupted from keyboard")
    try:
        with pytest.raises(KeyboardInterrupt):
            b.check(5)
        assert interrupts.seen()
        with pytest.raises(KeyboardInterrupt):
            interrupts.checkpoint()
    finally:
        interrupts.reset()


def test_an_interrupt_in_a_destructor_is_remembered_not_printed(monkeypatch, capsys):
    """A KeyboardInterrupt raised inside ``__del__`` (where Ctrl-C lands when z3 frees an AST)
    is silenced and remembered by the command line's hook; any other exception raised there is
    still printed as Python prints it."""
    import gc
    import sys

    class Raises:
        def __init__(self, exc):
            self.exc = exc

        def __del__(self):
            raise self.exc

    monkeypatch.setattr(sys, "unraisablehook", interrupts._unraisable)
    interrupts.reset()
    try:
        Raises(KeyboardInterrupt())
        gc.collect()
        assert interrupts.seen() and capsys.readouterr().err == ""
        with pytest.raises(KeyboardInterrupt):
            interrupts.checkpoint()
        interrupts.reset()
        Raises(ValueError("not an interrupt"))
        gc.collect()
        assert not interrupts.seen() and "ValueError: not an interrupt" in capsys.readouterr().err
    finally:
        interrupts.reset()


def test_after_the_report_a_further_sigint_is_ignored(capsys):
    """Once the command line has reported an interrupt it ignores SIGINT while it exits: a
    second Ctrl-C (or one z3 hands back to Python) raised in a destructor during shutdown was
    once printed after the one-line report (CI)."""
    import signal

    from verifier.cli import _interrupted

    before = signal.getsignal(signal.SIGINT)
    try:
        interrupts.install()
        assert signal.getsignal(signal.SIGINT) is interrupts._handler
        with pytest.raises(SystemExit) as exit_:
            _interrupted(KeyboardInterrupt())
        assert exit_.value.code == interrupts.EXIT_STATUS
        assert capsys.readouterr().err == "Interrupted (Ctrl-C): nothing was written.\n"
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
        signal.raise_signal(signal.SIGINT)  # ignored: no KeyboardInterrupt
    finally:
        signal.signal(signal.SIGINT, before)
        import sys
        sys.unraisablehook = sys.__unraisablehook__
        interrupts.reset()


def test_an_interrupt_wrapped_by_ctypes_is_the_interrupt(monkeypatch, capsys):
    """z3 calls C through ctypes; a SIGINT landing in an argument's conversion comes out as
    ``ctypes.ArgumentError: argument 2: KeyboardInterrupt`` (reproduced under load): in a
    destructor it is silenced once the signal was seen, and out of a command it is reported as
    the interrupt, exit 130, one line."""
    import ctypes
    import gc
    import sys

    import click
    from click.testing import CliRunner

    from verifier.cli import OneLineErrors

    class Raises:
        def __del__(self):
            raise ctypes.ArgumentError("argument 2: KeyboardInterrupt: ")

    monkeypatch.setattr(sys, "unraisablehook", interrupts._unraisable)
    interrupts.reset()
    try:
        Raises()
        gc.collect()
        assert "ArgumentError" in capsys.readouterr().err  # no SIGINT seen: printed as Python does
        interrupts._seen.set()
        Raises()
        gc.collect()
        assert capsys.readouterr().err == ""

        @click.group(cls=OneLineErrors)
        def grp():
            pass

        @grp.command()
        def boom():
            raise ctypes.ArgumentError("argument 2: KeyboardInterrupt: ")

        monkeypatch.setattr(interrupts, "install", lambda: None)
        monkeypatch.setattr(interrupts, "ignore_from_now", lambda: None)
        res = CliRunner().invoke(grp, ["boom"])
        assert res.exit_code == interrupts.EXIT_STATUS
        assert res.output.strip().splitlines() == ["Interrupted (Ctrl-C): nothing was written."]
        interrupts.reset()
        res = CliRunner().invoke(grp, ["boom"])  # no SIGINT seen: the error stays an error
        assert res.exit_code == 1 and isinstance(res.exception, ctypes.ArgumentError)
    finally:
        interrupts.reset()


def test_shrinking_cut_short_keeps_the_counterexample(monkeypatch):
    """Every query after the first ends at the time cap: the first counterexample is kept,
    re-checked, and marked not proven minimal (stopped by the time cap)."""
    real = Z3Backend.check
    calls = []

    def check(self, seconds):
        calls.append(seconds)
        if len(calls) == 1:
            return real(self, seconds)
        return Answer("unknown", "timeout", "time")

    monkeypatch.setattr(Z3Backend, "check", check)
    claim = all_claims()["observation 4"]
    v = check_smt(claim, 5)
    assert v.verdict == "counterexample" and claim.is_counterexample(v.counterexample)
    assert v.minimality["proven"] is False and v.minimality["stopped_by"] == "time cap"
    assert any("minimality not established" in n for n in v.notes)


# ---------------------------------------------------------------------------------------
# SMT-LIB export and cvc5
# ---------------------------------------------------------------------------------------
def test_pseudo_boolean_export_means_the_same():
    """portable_pb rewrites z3's pb atoms as sums; z3 itself proves the text equivalent."""
    bs = z3.Bools("a b c d e")
    forms = [exactly(bs, 2), at_most(bs, 3), at_least(bs[:3], 2), z3.PbLe([(bs[0], 2), (bs[1], 1), (bs[2], 3)], 3),
             z3.PbGe([(bs[3], 2), (bs[4], 1)], 2), z3.Or(exactly(bs[1:], 1), z3.Not(at_most([z3.And(bs[0], bs[1]), bs[2]], 1)))]
    for f in forms:
        text = smtlib([f], set())
        assert "pbeq" not in text and "at-most" not in text and "at-least" not in text and "pble" not in text
        back = z3.parse_smt2_string(text)
        s = z3.Solver()
        s.add(z3.Not(z3.And(*back) == f))
        assert s.check() == z3.unsat, text
    assert portable_pb("(assert ((_ at-most 1)\n  p\n  (not q)))") == "(assert (<= (+ (ite p 1 0) (ite (not q) 1 0)) 1))"


@needs_cvc5
def test_cvc5_lemma_12_box_9_holds():
    r = run("lemma", "12", "--box", "9", "--solver", "cvc5", "--json")
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)
    assert d["verdict"] == "holds" and d["solver"] == "cvc5"


@needs_cvc5
def test_cvc5_counterexample_is_decoded_and_rechecked():
    claim = all_claims()["lemma 16"]
    v = check_smt(claim, 7, solver="cvc5")
    assert v.verdict == "counterexample" and claim.is_counterexample(v.counterexample)
    assert v.minimality == {"n": 4, "mer_side": 7, "proven": True}


@needs_cvc5
def test_cvc5_wrong_model_is_an_encoding_bug(monkeypatch):
    monkeypatch.setattr(Cvc5Backend, "true_keys", lambda self, bools: [(0, 0), (1, 0)])
    with pytest.raises(EncodingBug, match="cvc5"):
        check_smt(all_claims()["observation 4"], 4, solver="cvc5")


@needs_cvc5
def test_both_solvers_agree_and_say_so():
    v = check_smt(all_claims()["observation 4"], 5, solver="both")
    assert v.verdict == "counterexample" and v.solver == "both"
    assert v.detail["z3"]["verdict"] == v.detail["cvc5"]["verdict"] == "counterexample"
    assert "z3 and cvc5 agree" in v.notes


@needs_cvc5
def test_both_solvers_disagreeing_is_an_error_naming_both(monkeypatch):
    """A cvc5 that answers unsat to everything: z3 finds the counterexample, cvc5 calls the
    claim vacuous; that is an error naming the claim, the box and both answers (exit 3)."""
    monkeypatch.setattr(Cvc5Backend, "check", lambda self, seconds: Answer("unsat"))
    with pytest.raises(SolverDisagreement, match=r"observation 4 box 4: z3 says 'counterexample', cvc5 says 'vacuous'"):
        check_smt(all_claims()["observation 4"], 4, solver="both")
    r = run("observation", "4", "--box", "4", "--solver", "both")
    assert r.exit_code == 3 and "z3 says 'counterexample', cvc5 says 'vacuous'" in r.output


def test_compare_solvers_ignores_unknown_and_checks_sizes():
    from verifier.claims.verdict import Verdict

    def V(word, minimality=None):
        return Verdict(claim="c", box=5, method="smt", verdict=word, seconds=0.0, minimality=minimality)

    compare_solvers(all_claims()["lemma 12"], 5, V("holds"), V("unknown"))
    with pytest.raises(SolverDisagreement, match="proven smallest differ"):
        compare_solvers(all_claims()["lemma 12"], 5, V("counterexample", {"n": 3, "mer_side": 2, "proven": True}),
                        V("counterexample", {"n": 4, "mer_side": 2, "proven": True}))


@needs_cvc5
def test_cvc5_memory_cap_is_unknown():
    """The worker's address space is capped: far too little memory for cvc5 to load is the
    verdict unknown with the memory cap, not a crash."""
    b = Cvc5Backend(memory_mb=40)
    try:
        a = b.check(10)
    finally:
        b.close()
    assert a.status == "unknown" and a.cap == "memory"


# ---------------------------------------------------------------------------------------
# interrupts, with real signals
# ---------------------------------------------------------------------------------------
def _start(args, cwd):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.Popen(VERIFY + list(args), cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=env)


_IMPORT_SECONDS: list = []


def _startup_seconds() -> float:
    """How long the command takes to import here and now (the machine may be loaded): a
    signal sent before the imports end interrupts them, before the command's own handler is
    installed, which is not what these tests are about."""
    if not _IMPORT_SECONDS:
        t = time.monotonic()
        subprocess.run([sys.executable, "-c", "import verifier.cli"], cwd=ROOT, check=True,
                       env=dict(os.environ, PYTHONPATH=str(ROOT)))
        _IMPORT_SECONDS.append(time.monotonic() - t)
    return _IMPORT_SECONDS[0]


def _interrupt(proc, after_line: str | None = None, after: float = 3.0, limit: float = 240.0) -> tuple[int, str, str, float]:
    """Wait for a stdout line containing ``after_line`` (or ``after`` seconds, and at least
    twice the command's start-up time plus one second), send SIGINT, and return (exit status,
    stdout, stderr, seconds from the signal to the exit)."""
    out = []
    if after_line is not None:
        t0 = time.monotonic()
        while time.monotonic() - t0 < limit:
            line = proc.stdout.readline()
            if not line:
                break
            out.append(line)
            if after_line in line:
                break
    else:
        time.sleep(max(after, 2 * _startup_seconds() + 1.0))
    proc.send_signal(signal.SIGINT)
    t = time.monotonic()
    rest, err = proc.communicate(timeout=60)
    return proc.returncode, "".join(out) + rest, err, time.monotonic() - t


def test_ctrl_c_single_claim_exits_130_without_a_verdict(tmp_path):
    proc = _start(["lemma", "5", "--box", "33"], tmp_path)  # still running when the signal comes (about 25 s idle)
    code, out, err, took = _interrupt(proc, after=3.0)
    assert code == 130, (out, err)
    assert "verdict:" not in out and "UNKNOWN" not in out
    assert [ln for ln in err.splitlines() if ln.strip()] == ["Interrupted (Ctrl-C): nothing was written."]
    assert took < 30  # stops long before the work would end (minutes); the exact delay depends on the load


def test_ctrl_c_claims_both_keeps_the_finished_entries(tmp_path):
    proc = _start(["claims", "--box", "7", "--method", "both", "--out", str(tmp_path / "res")], tmp_path)
    code, out, err, took = _interrupt(proc, after_line="[ 2/")
    assert code == 130, (out, err)
    assert took < 30  # stops long before the work would end (minutes); the exact delay depends on the load
    data = json.loads((tmp_path / "res" / "claims-by-box.json").read_text())
    done = [r["claim"] for r in data["records"]]
    assert len(done) >= 2 and all(r["verdict"] != "unknown" for r in data["records"])
    line = [ln for ln in err.splitlines() if ln.strip()][-1]
    assert line.startswith("Interrupted (Ctrl-C): stopped at ") and "claims-by-box.json" in line


def test_ctrl_c_verify_all_writes_the_partial_file(tmp_path):
    res = tmp_path / "res"
    proc = _start(["all", "--quick", "--family", "configuration", "--results", str(res)], tmp_path)
    code, out, err, took = _interrupt(proc, after_line="observation 6")
    assert code == 130, (out, err)
    assert took < 30  # stops long before the work would end (minutes); the exact delay depends on the load
    partial = res / ".partial-quick.json"
    assert partial.exists(), err
    recs = json.loads(partial.read_text())
    assert [r["id"] for r in recs][:2] == ["observation 5", "observation 6"]
    assert str(partial) in err and not (res / "claims.json").exists()


def test_a_real_time_cap_is_still_unknown_exit_0(tmp_path):
    proc = _start(["lemma", "24", "--box", "17", "--timeout", "2", "--json"], tmp_path)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    d = json.loads(out)
    assert d["verdict"] == "unknown" and d["detail"]["cap"] == "time"


# ---------------------------------------------------------------------------------------
# progress of a single long check (issue 18, item 11)
# ---------------------------------------------------------------------------------------
def _run_on_pty(args, stdout_is_tty: bool = True) -> tuple[str, str]:
    """Run verify with stderr (and stdout, unless told otherwise) on a pseudo-terminal; return
    (what the terminal showed, what the stdout pipe got)."""
    import pty
    import select

    master, slave = pty.openpty()
    env = dict(os.environ, PYTHONPATH=str(ROOT), COLUMNS="120", TERM="xterm")
    proc = subprocess.Popen(VERIFY + list(args), stdin=slave, stdout=slave if stdout_is_tty else subprocess.PIPE,
                            stderr=slave, env=env, cwd=ROOT)
    os.close(slave)
    seen = b""
    while True:
        r, _, _ = select.select([master], [], [], 0.2)
        if r:
            try:
                chunk = os.read(master, 65536)
            except OSError:
                break
            if not chunk:
                break
            seen += chunk
        elif proc.poll() is not None:
            break
    piped = proc.stdout.read().decode() if not stdout_is_tty else ""
    proc.wait(timeout=30)
    os.close(master)
    return seen.decode(errors="replace"), piped


def test_a_long_single_check_shows_progress_on_a_terminal_only():
    # theorem 1 at box 21 takes minutes (results/smt_bench.md): the 5 s cap always stops it, after
    # the 2 s the status line waits, whatever the load of the machine
    args = ["theorem", "1", "--box", "21", "--timeout", "5"]
    shown, _ = _run_on_pty(args)
    assert "theorem 1 box 21 (z3)" in shown and "looking for a counterexample" in shown
    assert "verdict:" in shown  # and the verdict after it
    # stdout into a pipe: no status line on the terminal (stderr), the verdict in the pipe
    shown, piped = _run_on_pty(args, stdout_is_tty=False)
    assert "looking for a counterexample" not in shown and "verdict:" in piped
    # --json on a terminal: only the JSON object
    shown, _ = _run_on_pty(args + ["--json"])
    assert "looking for a counterexample" not in shown
    assert json.loads(shown.strip())["verdict"] == "unknown"
