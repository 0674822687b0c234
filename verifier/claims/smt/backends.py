"""The solvers behind :func:`verifier.claims.smt.solve.check_smt`, each under a time and a memory cap.

Both backends take the same z3 formulas (the encoding is built once, with z3's Python API) and
answer ``sat`` / ``unsat`` / ``unknown``:

* :class:`Z3Backend` solves them in this process.  Caps: z3's ``timeout`` (wall-clock
  milliseconds of one ``check``), z3's solver parameter ``max_memory`` (megabytes allocated by
  z3; the search stops with "max. memory exceeded") and the global ``memory_max_size`` (a hard
  limit on every z3 allocation, the encoding's terms included, raising "out of memory").
  z3's ``rlimit`` is a deterministic count of internal steps, neither seconds nor bytes, so it
  is not used as a cap.  z3 counts only its own allocations, so its limit is the memory cap
  minus what the process holds besides z3 when the check starts (:func:`z3_memory_budget`).
* :class:`Cvc5Backend` sends the same formulas, printed as SMT-LIB 2 (:func:`smtlib`), to cvc5
  in a worker process (:mod:`verifier.claims.smt.cvc5_worker`).  cvc5 has a per-check time limit
  (``tlimit-per``) but no memory limit, so the worker runs under an address-space limit
  (``RLIMIT_AS``) equal to the memory cap; a worker that runs out of memory or past the time cap
  (plus a grace period) is ended and the answer is ``unknown`` with that cap.

A cap reached is ``Answer(status="unknown", cap="time" | "memory")``; a solver's own
``unknown`` (incompleteness) keeps its reason with ``cap=None``.  An interrupt (Ctrl-C) is never
an answer: it is raised as :class:`KeyboardInterrupt` (z3 catches SIGINT during a check and
reports "interrupted from keyboard"; the cvc5 worker ignores SIGINT and is ended by us).
"""

from __future__ import annotations

import json
import os
import re
import select
import subprocess
import sys
import time
from dataclasses import dataclass

import z3

from .. import interrupts

GRACE = 5.0
"""Seconds a worker may run past its time cap before it is ended."""

SOLVERS = ("z3", "cvc5")


class CapReached(Exception):
    """A cap stopped the work outside a solver call (e.g. building the encoding took the time)."""

    def __init__(self, cap: str, message: str):
        super().__init__(message)
        self.cap = cap


class SolverUnavailable(RuntimeError):
    """The solver cannot be started (e.g. the cvc5 package is not installed)."""


@dataclass
class Answer:
    status: str  # "sat", "unsat" or "unknown"
    reason: str | None = None  # the solver's words, when unknown
    cap: str | None = None  # "time" or "memory" when a cap stopped it

    @property
    def decided(self) -> bool:
        return self.status in ("sat", "unsat")


# ---------------------------------------------------------------------------------------
# memory accounting
# ---------------------------------------------------------------------------------------
def resident_mb() -> float:
    """The resident memory of this process now (megabytes)."""
    try:
        with open("/proc/self/statm") as fh:
            pages = int(fh.read().split()[1])
        return pages * os.sysconf("SC_PAGE_SIZE") / 2**20
    except (OSError, ValueError, IndexError):  # not Linux: the peak instead
        import resource

        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def z3_allocated_mb() -> float:
    return z3.z3core.Z3_get_estimated_alloc_size() / 2**20


def z3_memory_budget(cap_mb: float) -> int:
    """Megabytes z3 may allocate in all so that the process stays under ``cap_mb``: the cap less
    what the process holds outside z3 (Python, the libraries, the encoding's Python objects),
    less a margin of 5% for the allocator's slack.  At least 1."""
    outside = max(0.0, resident_mb() - z3_allocated_mb())
    return max(1, int(cap_mb * 0.95 - outside))


class Z3MemoryCap:
    """Context manager: z3's hard allocation limit (``memory_max_size``) for the duration of a
    check, building included; restored to "no limit" on exit."""

    def __init__(self, cap_mb: float | None):
        self.cap_mb = cap_mb

    def __enter__(self):
        if self.cap_mb is not None:
            z3.set_param("memory_max_size", z3_memory_budget(self.cap_mb))
        return self

    def __exit__(self, *exc):
        if self.cap_mb is not None:
            z3.set_param("memory_max_size", 0)
        return False


def _text(exc: BaseException) -> str:
    v = getattr(exc, "value", None)
    return v.decode(errors="replace") if isinstance(v, bytes) else str(exc)


def is_out_of_memory(exc: BaseException) -> bool:
    return isinstance(exc, MemoryError) or (isinstance(exc, z3.Z3Exception) and "out of memory" in str(exc))


# ---------------------------------------------------------------------------------------
# z3
# ---------------------------------------------------------------------------------------
_Z3_TIME = ("timeout", "canceled")
_Z3_MEMORY = ("max. memory exceeded", "out of memory")


def classify_z3_reason(reason: str) -> str | None:
    """Which cap a z3 ``reason_unknown`` reports (None for a solver's own incompleteness)."""
    r = reason.lower()
    if any(m in r for m in _Z3_MEMORY):
        return "memory"
    if any(m in r for m in _Z3_TIME):
        return "time"
    return None


class Z3Backend:
    name = "z3"

    def __init__(self, memory_mb: float | None = None):
        self.memory_mb = memory_mb
        self.solver = z3.Solver()

    def add(self, *formulas) -> None:
        self.solver.add(*formulas)

    def push(self) -> None:
        self.solver.push()

    def pop(self) -> None:
        self.solver.pop()

    def check(self, seconds: float | None) -> Answer:
        interrupts.checkpoint()
        if seconds is not None:
            if seconds <= 0:
                return Answer("unknown", "time cap reached before the query", "time")
            self.solver.set("timeout", max(1, int(seconds * 1000)))
        if self.memory_mb is not None:
            self.solver.set("max_memory", z3_memory_budget(self.memory_mb))
        t0 = time.monotonic()
        try:
            res = self.solver.check()
        except z3.Z3Exception as exc:
            if is_out_of_memory(exc):
                return Answer("unknown", _text(exc), "memory")
            raise
        if res == z3.sat:
            return Answer("sat")
        if res == z3.unsat:
            return Answer("unsat")
        reason = self.solver.reason_unknown()
        if "interrupted from keyboard" in reason or interrupts.seen():
            interrupts.raise_now()
        cap = classify_z3_reason(reason)
        if reason == "canceled" and (seconds is None or time.monotonic() - t0 < 0.9 * seconds - 0.5):
            # nothing of ours cancels a check early: z3 caught a SIGINT outside check() (its
            # handler is installed by other calls too) and cancelled this one
            interrupts.raise_now()
        return Answer("unknown", reason, cap)

    def true_keys(self, bools: dict) -> list:
        """The keys of ``bools`` (key -> z3 Bool constant) that the last model makes true."""
        m = self.solver.model()
        return [k for k, b in bools.items() if z3.is_true(m.eval(b, model_completion=True))]

    def close(self) -> None:
        pass


# ---------------------------------------------------------------------------------------
# SMT-LIB 2 export (what cvc5 reads)
# ---------------------------------------------------------------------------------------
def smtlib(formulas, declared: set[str]) -> str:
    """The SMT-LIB 2 text asserting ``formulas``: z3's own printer (with its sharing of common
    subterms), without the declarations of the symbols in ``declared`` (which is updated), and
    with z3's pseudo-Boolean constraints (``(_ pbeq k c1 .. cn)``, ``at-most``, ...) written as
    the standard sums of 0/1 terms they stand for (:func:`portable_pb`)."""
    s = z3.Solver()
    s.add(*formulas)
    out = []
    for line in s.sexpr().splitlines():
        if line.startswith("(declare-fun "):
            name = line.split()[1]
            if name in declared:
                continue
            declared.add(name)
        out.append(line)
    return portable_pb("\n".join(out))


_PB_OPS = {"pbeq": "=", "pble": "<=", "pbge": ">=", "at-most": "<=", "at-least": ">="}
_PB_HEAD = re.compile(r"\(\(_\s+(?:pbeq|pble|pbge|at-most|at-least)\s")


def _sexpr_end(text: str, i: int) -> int:
    """The index just after the s-expression (or atom) that starts at ``text[i]``."""
    if text[i] != "(":
        j = i
        while j < len(text) and text[j] not in " \t\n()":
            j += 1
        return j
    depth = 0
    j = i
    while True:
        ch = text[j]
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
            if depth == 0:
                return j + 1
        elif ch == "|":  # a quoted symbol
            j = text.index("|", j + 1)
        j += 1


def portable_pb(text: str) -> str:
    """Rewrite every pseudo-Boolean application of z3's printer as standard SMT-LIB:
    ``((_ pbeq k c1 .. cn) a1 .. an)`` -> ``(= (+ (ite a1 c1 0) .. (ite an cn 0)) k)``, and
    ``pble`` / ``pbge`` / ``at-most`` / ``at-least`` with ``<=`` / ``>=`` (unit coefficients for
    the last two)."""
    out = []
    i = 0
    while True:
        m = _PB_HEAD.search(text, i)
        if m is None:
            out.append(text[i:])
            return "".join(out)
        j = m.start()
        out.append(text[i:j])
        end = _sexpr_end(text, j)
        out.append(_rewrite_pb(text[j:end]))
        i = end


def _rewrite_pb(app: str) -> str:
    head_end = app.index(")") + 1  # "((_ name k c1 ..)" has no nested parentheses
    _, name, k, *coeffs = app[2:head_end - 1].split()
    args = []
    p = head_end
    while True:
        while app[p] in " \t\n":
            p += 1
        if app[p] == ")":
            break
        e = _sexpr_end(app, p)
        args.append(portable_pb(app[p:e]))
        p = e
    coeffs = coeffs or ["1"] * len(args)
    terms = [f"(ite {a} {c} 0)" for a, c in zip(args, coeffs)]
    total = terms[0] if len(terms) == 1 else f"(+ {' '.join(terms)})"
    return f"({_PB_OPS[name]} {total} {k})"


# ---------------------------------------------------------------------------------------
# cvc5 (worker process)
# ---------------------------------------------------------------------------------------
def cvc5_available() -> bool:
    try:
        import cvc5  # noqa: F401
    except ImportError:
        return False
    return True


class Cvc5Backend:
    """cvc5 in a worker process that reads SMT-LIB 2 (see the module docstring)."""

    name = "cvc5"

    def __init__(self, memory_mb: float | None = None):
        if not cvc5_available():
            raise SolverUnavailable("cvc5 is not installed (pip install cvc5)")
        self.memory_mb = memory_mb
        self.declared: set[str] = set()
        self.pending: list[str] = []
        self.logic: str | None = None
        self.dead: Answer | None = None  # set once the worker is gone: every later check answers it
        cmd = [sys.executable, "-m", "verifier.claims.smt.cvc5_worker", str(int(memory_mb) if memory_mb else 0)]
        env = dict(os.environ)
        root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
        env["PYTHONPATH"] = root + os.pathsep + env.get("PYTHONPATH", "")
        self.proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                     env=env, text=True, bufsize=1)
        hello = self._call(None, 60.0)
        if hello.get("memory_error") or (hello.get("died") and hello.get("memory")):
            self._kill()  # too little memory even to load cvc5: every check answers the cap
            self.dead = Answer("unknown", f"cvc5 cannot start under the memory cap of {memory_mb} MB", "memory")
        elif hello.get("error") or not hello.get("ready"):
            self._kill()
            raise SolverUnavailable(f"the cvc5 worker did not start: {hello.get('error') or hello}")

    # -- plumbing -------------------------------------------------------------------------
    def _kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
        try:
            self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:  # pragma: no cover
            pass

    def _died(self) -> dict:
        """The worker is gone: say why (an address-space limit shows as MemoryError or abort)."""
        self._kill()
        err = (self.proc.stderr.read() or "") if self.proc.stderr else ""
        tail = " ".join(err.strip().splitlines()[-2:])[-300:]
        memoryish = ("MemoryError" in err or "bad_alloc" in err or "memory" in err.lower()
                     or self.proc.returncode in (-6, -9, 134, 137))
        return {"died": True, "returncode": self.proc.returncode, "stderr": tail, "memory": memoryish}

    def _call(self, request: dict | None, seconds: float | None) -> dict:
        """Send one request (None: only read the greeting) and wait for the reply, at most
        ``seconds`` (None: no limit).  Interruptible: Ctrl-C ends the worker and is raised."""
        try:
            if request is not None:
                self.proc.stdin.write(json.dumps(request) + "\n")
                self.proc.stdin.flush()
            deadline = None if seconds is None else time.monotonic() + seconds
            while True:
                wait = 0.5 if deadline is None else max(0.0, min(0.5, deadline - time.monotonic()))
                ready, _, _ = select.select([self.proc.stdout], [], [], wait)
                if ready:
                    line = self.proc.stdout.readline()
                    if not line:
                        return self._died()
                    return json.loads(line)
                if self.proc.poll() is not None:
                    return self._died()
                if deadline is not None and time.monotonic() >= deadline:
                    self._kill()
                    return {"timeout": True}
        except BrokenPipeError:
            return self._died()
        except KeyboardInterrupt:
            self._kill()
            raise

    def _gone(self, reply: dict, seconds: float | None) -> Answer | None:
        if reply.get("timeout"):
            self.dead = Answer("unknown", f"cvc5 did not answer within the time cap (+{GRACE:g} s); worker ended",
                               "time")
        elif reply.get("died"):
            if reply.get("memory"):
                self.dead = Answer("unknown", f"cvc5 ran out of memory under the cap of {self.memory_mb} MB "
                                              f"(worker exit {reply.get('returncode')})", "memory")
            else:
                raise RuntimeError(f"the cvc5 worker died (exit {reply.get('returncode')}): {reply.get('stderr')}")
        elif reply.get("memory_error"):
            self._kill()
            self.dead = Answer("unknown", f"cvc5 ran out of memory under the cap of {self.memory_mb} MB", "memory")
        elif reply.get("error"):
            raise RuntimeError(f"cvc5: {reply['error']}")
        return self.dead

    def _script(self, text: str) -> None:
        self.pending.append(text)

    def _flush(self) -> None:
        """Send the text added since the last check.  Before the first check the logic is set
        from it: cvc5 is much faster told QF_LIA (Booleans and integers) than ALL, and only the
        frame strings of Section 2 bring bit-vectors (QF_BVLIA)."""
        if self.dead is not None or not self.pending:
            return
        text = "\n".join(self.pending)
        self.pending = []
        if self.logic is None:
            self.logic = "QF_BVLIA" if re.search(r"BitVec|#b[01]|\(concat |\(bvu", text) else "QF_LIA"
            text = f"(set-logic {self.logic})\n" + text
        self._gone(self._call({"op": "script", "text": text}, None), None)

    # -- the backend interface ---------------------------------------------------------------
    def add(self, *formulas) -> None:
        if formulas:
            self._script(smtlib(formulas, self.declared))

    def push(self) -> None:
        self._script("(push 1)")

    def pop(self) -> None:
        self._script("(pop 1)")

    def check(self, seconds: float | None) -> Answer:
        interrupts.checkpoint()
        self._flush()
        if self.dead is not None:
            return self.dead
        if seconds is not None and seconds <= 0:
            return Answer("unknown", "time cap reached before the query", "time")
        ms = 0 if seconds is None else max(1, int(seconds * 1000))
        reply = self._call({"op": "check", "ms": ms}, None if seconds is None else seconds + GRACE)
        gone = self._gone(reply, seconds)
        if gone is not None:
            return gone
        status = reply["status"]
        if status != "unknown":
            return Answer(status)
        reason = reply.get("reason") or "unknown"
        cap = "time" if "TIMEOUT" in reason.upper() else ("memory" if "MEMORY" in reason.upper() else None)
        return Answer("unknown", f"cvc5: {reason}", cap)

    def true_keys(self, bools: dict) -> list:
        names = {k: str(b) for k, b in bools.items()}
        if self.pending:
            raise RuntimeError("cvc5: a model asked for after new assertions")
        reply = self._call({"op": "values", "names": sorted(set(names.values()))}, 600.0)
        if self._gone(reply, None) is not None or "values" not in reply:
            raise RuntimeError(f"cvc5 gave no model: {reply}")
        vals = reply["values"]
        return [k for k, n in names.items() if vals.get(n)]

    def close(self) -> None:
        if self.proc.poll() is None:
            try:
                self.proc.stdin.write(json.dumps({"op": "quit"}) + "\n")
                self.proc.stdin.flush()
                self.proc.wait(timeout=2)
            except (BrokenPipeError, subprocess.TimeoutExpired, OSError):
                pass
        self._kill()


def make_backend(name: str, memory_mb: float | None):
    if name == "z3":
        return Z3Backend(memory_mb)
    if name == "cvc5":
        return Cvc5Backend(memory_mb)
    raise ValueError(f"unknown solver {name!r} (z3 or cvc5)")
