"""Checking a registered claim in a bounded box: by enumeration, by SMT, or by both.

The bound: every set of robots on distinct nodes whose minimum enclosing rectangle fits in
a ``box x box`` box, with a number of robots in a range (``--robots``; never fewer than the
claim's ``min_robots``).

* :func:`check_enum` walks the configurations of :mod:`verifier.paper.enumeration` (each once up to
  the grid's automorphisms) in the order "fewest robots, then smallest box", so the first
  counterexample (or witness) it meets is a smallest one.
* :func:`check_smt_minimal` asks :func:`verifier.claims.smt.check_smt` (another module; used when it
  can be imported).  check_smt shrinks its counterexample itself (``Verdict.minimality``
  says so); for a solver that does not, this module shrinks it: first fewer robots, then a
  smaller box.
* :func:`check` dispatches (``method`` = ``enum``, ``smt`` or ``both``).  With ``both`` the
  two verdicts must agree; a disagreement raises :class:`MethodDisagreement` naming both.

Rules that every verdict obeys (see :mod:`verifier.claims.verdict`):

* every counterexample or witness, whichever method found it, is re-checked with the
  claim's own Python predicates (:func:`recheck`); an SMT model that fails the re-check
  raises :class:`verifier.claims.verdict.EncodingBug`;
* a universal claim whose hypothesis no configuration of the bound meets is ``vacuous``;
* a timeout, a memory cap or a solver ``unknown`` gives ``unknown``, never ``holds``;
* Ctrl-C is never a verdict: :class:`KeyboardInterrupt` goes up to the caller (the command
  line exits with status 130), so with ``both`` an interrupted SMT check cannot leave the
  enumeration's verdict standing alone (:mod:`verifier.interrupts`).

Reading chosen for "both fit": enumeration is run only when the number of subsets it would
look at is at most :data:`ENUM_LIMIT`; beyond that ``both`` runs SMT alone and says so in the
notes.  When one method answers ``unknown`` and the other decides, the decided verdict is
reported with a note (there is nothing to compare); two different decided verdicts are an
error.
"""

from __future__ import annotations

import sys
import threading
import time
from contextlib import contextmanager
from typing import Callable, Iterator

from . import interrupts
from ..paper.configuration import Configuration
from ..paper.grid import bounding_box
from .registry import Claim
from .verdict import EncodingBug, SolverDisagreement, Verdict
from ..paper import enumeration as en

METHODS = ("smt", "enum", "both")
ENUM_LIMIT = 3_000_000
"""Most subsets an enumeration may look at for ``--method both`` to include it."""

MAX_BOX = 64
"""Larger boxes are refused as absurd (the SMT encoding has one variable per cell)."""

SOLVERS = ("z3", "cvc5", "both")
DEFAULT_TIMEOUT = 180.0
"""Seconds per claim: one solver's whole check (building, queries, shrinking), or an enumeration."""
DEFAULT_MEMORY = 4096
"""Megabytes for the process while a solver checks a claim."""


class MethodDisagreement(AssertionError):
    """enum and smt gave different decided verdicts for the same claim and bound."""


class SMTUnavailable(RuntimeError):
    """verifier.claims.smt cannot be imported."""


# ---------------------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------------------
def mer_side(R: Configuration) -> int:
    """The longer side (in nodes) of the minimum enclosing rectangle of R."""
    xmin, ymin, xmax, ymax = bounding_box(R.nodes)
    return max(xmax - xmin, ymax - ymin) + 1


def robot_range(claim: Claim, box: int, robots: int | tuple[int, int] | None) -> tuple[int, int]:
    """The inclusive range of robot counts of the bound (lo > hi when it is empty)."""
    if isinstance(robots, int):
        robots = (robots, robots)
    return en.robot_counts(box, robots, claim.min_robots)


def recheck(claim: Claim, R: Configuration, verdict: str, box: int, lo: int, hi: int, source: str):
    """Confirm a counterexample / witness with the plain Python predicates of the registry.

    Also checks that R is inside the bound (distinct nodes, lo..hi robots, MER within the
    box).  Raises :class:`EncodingBug` naming ``source`` when it is not confirmed; returns
    the witness description for an existential claim."""
    problems = []
    if R is None or len(R) == 0:
        raise EncodingBug(f"{claim.id}: {source} reported a {verdict} without a configuration")
    if R.has_multiplicity():
        problems.append("robots share a node")
    if not (lo <= R.n <= hi):
        problems.append(f"{R.n} robots, outside {lo}..{hi}")
    if mer_side(R) > box:
        problems.append(f"MER side {mer_side(R)} exceeds box {box}")
    witness = None
    if verdict == "counterexample":
        if claim.kind != "universal":
            problems.append("a counterexample for an existential claim")
        elif not claim.hypothesis(R):
            problems.append("the hypothesis is false on it")
        elif claim.conclusion(R):
            problems.append("the conclusion is true on it")
    elif verdict == "witness":
        if claim.kind != "existential":
            problems.append("a witness for a universal claim")
        else:
            witness = claim.witness(R)
            if witness is None:
                problems.append("the witness predicate rejects it")
    if problems:
        raise EncodingBug(
            f"{claim.id} box {box}: the {verdict} reported by {source} is not confirmed by the "
            f"Python definitions ({'; '.join(problems)}): robots {[list(v) for v in R.robots()]}"
        )
    return witness


def on_terminal() -> bool:
    """Progress is drawn only when both stdout and stderr are terminals (never into a pipe,
    a file or the JSON output)."""
    return sys.stdout.isatty() and sys.stderr.isatty()


@contextmanager
def stage_progress(enabled: bool, description: str, delay: float = 2.0) -> Iterator[Callable[[str], None]]:
    """A one-line status on stderr for a single long check (issue 18, item 11): the claim,
    the current stage (``say(text)``) and the time elapsed; it appears once the check has run
    ``delay`` seconds and vanishes when it ends.  Only on a terminal; yields ``say``."""
    if not enabled or not on_terminal():
        yield lambda text: None
        return
    from rich.console import Console
    from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    prog = Progress(SpinnerColumn(), TextColumn("[bold]{task.description}"), TextColumn("{task.fields[stage]}"),
                    TimeElapsedColumn(), console=Console(stderr=True), transient=True)
    with prog:
        task = prog.add_task(description, stage="", visible=False)
        timer = threading.Timer(delay, lambda: prog.update(task, visible=True))
        timer.daemon = True
        timer.start()
        try:
            yield lambda text: prog.update(task, stage=text)
        finally:
            timer.cancel()


@contextmanager
def _progress(enabled: bool, description: str, total: int) -> Iterator:
    """A rich progress bar on stderr (only when enabled and on a terminal); yields
    ``(advance(k), set_found(text))``."""
    if not enabled or total < 20_000 or not on_terminal():
        yield (lambda k: None), (lambda text: None)
        return
    from rich.console import Console
    from rich.progress import (BarColumn, MofNCompleteColumn, Progress, TextColumn,
                               TimeElapsedColumn, TimeRemainingColumn)

    prog = Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("sets"),
        TextColumn("{task.fields[found]}"),
        TimeElapsedColumn(),
        TextColumn("eta"),
        TimeRemainingColumn(),
        console=Console(stderr=True),
        transient=True,
    )
    with prog:
        task = prog.add_task(description, total=total, found="")
        yield (lambda k: prog.advance(task, k)), (lambda text: prog.update(task, found=text))


# ---------------------------------------------------------------------------------------
# enumeration
# ---------------------------------------------------------------------------------------
def check_enum(
    claim: Claim,
    box: int,
    robots: int | tuple[int, int] | None = None,
    timeout: float | None = None,
    progress: bool = False,
) -> Verdict:
    """Check a claim on every configuration of the bound, fewest robots and smallest box first.

    Universal: the first configuration meeting the hypothesis and not the conclusion is
    the counterexample (a smallest one); if none and at least one meets the hypothesis,
    ``holds``; if none meets it, ``vacuous``.  Existential: the first witness, else
    ``no-witness``.  A timeout (seconds, wall clock) stops the walk: ``unknown``, with the
    number of configurations examined.  Ctrl-C raises KeyboardInterrupt (no verdict)."""
    lo, hi = robot_range(claim, box, robots)
    t0 = time.monotonic()
    examined = met = 0
    universal = claim.kind == "universal"
    found: Configuration | None = None
    found_n = found_s = None
    reason = None
    total = en.total_to_scan(box, lo, hi) if lo <= hi else 0
    with _progress(progress, f"{claim.id} box {box}", total) as (advance, show):
        for n, s, R in en.configurations(box, lo, hi, tick=advance):
            examined += 1
            if universal:
                if claim.hypothesis(R):
                    met += 1
                    if not claim.conclusion(R):
                        found, found_n, found_s = R, n, s
                        break
            elif claim.witness(R) is not None:
                found, found_n, found_s = R, n, s
                break
            if examined % 256 == 0:
                interrupts.checkpoint()
                show(f"{examined} configs, n={n}, hypothesis met {met}" if universal
                     else f"{examined} configs, n={n}")
                if timeout is not None and time.monotonic() - t0 > timeout:
                    reason = f"timeout after {timeout:g} s"
                    break
    seconds = time.monotonic() - t0
    common = dict(claim=claim.id, box=box, method="enum", seconds=seconds,
                  robots=(lo, hi), configurations=examined,
                  hypothesis_met=met if universal else None)
    if found is not None:
        word = "counterexample" if universal else "witness"
        witness = recheck(claim, found, word, box, lo, hi, "enumeration")
        detail = {"n": found_n, "mer_side": found_s, "minimal": True,
                  "minimality": "fewest robots, then smallest MER side (exhaustive order)"}
        if witness is not None:
            detail["witness"] = witness
        return Verdict(verdict=word, counterexample=found, detail=detail, **common)
    if reason is not None:
        return Verdict(verdict="unknown", detail={"reason": reason, "cap": "time", "timeout_s": timeout}, **common)
    notes = []
    if lo > hi:
        notes.append(f"no robot count in the bound (min_robots {claim.min_robots}, box {box} holds at most {box * box})")
    if universal:
        return Verdict(verdict="holds" if met else "vacuous", notes=notes, **common)
    return Verdict(verdict="no-witness", notes=notes, **common)


# ---------------------------------------------------------------------------------------
# SMT
# ---------------------------------------------------------------------------------------
def smt_available() -> bool:
    try:
        _smt()
    except SMTUnavailable:
        return False
    return True


def _smt():
    try:
        from .smt import check_smt  # type: ignore[attr-defined]
    except ImportError as exc:
        raise SMTUnavailable(f"the SMT checker (verifier.claims.smt) is not available: {exc}") from None
    return check_smt


def _smt_once(claim: Claim, box: int, lo: int, hi: int, timeout: float | None, **kw) -> Verdict:
    """One call of check_smt, its counterexample / witness re-checked.  ``kw``: solver, memory,
    progress, minimise (passed only when given, so a stand-in check_smt may ignore them)."""
    check_smt = _smt()
    v = check_smt(claim, box, robots=(lo, hi), timeout=timeout, **{k: x for k, x in kw.items() if x is not None})
    if not isinstance(v, Verdict):
        raise EncodingBug(f"{claim.id}: check_smt returned {type(v).__name__}, not a Verdict")
    if v.verdict in ("counterexample", "witness"):
        w = recheck(claim, v.counterexample, v.verdict, box, lo, hi, "the SMT encoding")
        if w is not None:
            v.detail = {"witness": w} if not isinstance(v.detail, dict) else {**v.detail, "witness": w}
    elif v.verdict in ("holds", "vacuous") and claim.kind != "universal":
        raise EncodingBug(f"{claim.id}: check_smt gave {v.verdict!r} for an existential claim")
    elif v.verdict in ("no-witness",) and claim.kind != "existential":
        raise EncodingBug(f"{claim.id}: check_smt gave {v.verdict!r} for a universal claim")
    return v


def check_smt_minimal(
    claim: Claim,
    box: int,
    robots: int | tuple[int, int] | None = None,
    timeout: float | None = DEFAULT_TIMEOUT,
    minimize: bool = True,
    solver: str | None = None,
    memory: float | None = DEFAULT_MEMORY,
    progress: Callable[[str], None] | None = None,
) -> Verdict:
    """check_smt over the bound, then (``minimize``) a smallest counterexample / witness.

    check_smt shrinks its own answer under its caps and says so (``Verdict.minimality``); for
    a stand-in that does not, this function shrinks: repeatedly ask for one with fewer robots
    than the best so far, then, at that number of robots, in a smaller box.  A query that ends
    ``unknown`` stops the shrinking and the result says that minimality is not proven.
    ``timeout`` (seconds) and ``memory`` (MB) are the caps of each check_smt call; ``solver``
    is z3, cvc5 or both.  Ctrl-C propagates (KeyboardInterrupt), it is never a verdict."""
    lo, hi = robot_range(claim, box, robots)
    t0 = time.monotonic()
    if lo > hi:
        word = "vacuous" if claim.kind == "universal" else "no-witness"
        return Verdict(claim=claim.id, box=box, method="smt", verdict=word, seconds=0.0, robots=(lo, hi),
                       notes=[f"no robot count in the bound (min_robots {claim.min_robots}, box {box} holds at most {box * box})"])
    extra = dict(solver=solver, memory=memory, progress=progress)
    if not minimize:
        extra["minimise"] = False
    v = _smt_once(claim, box, lo, hi, timeout, **extra)
    v.method, v.claim, v.box, v.robots = "smt", claim.id, box, (lo, hi)
    if v.verdict not in ("counterexample", "witness") or not minimize:
        v.seconds = time.monotonic() - t0
        return v
    best = v.counterexample
    proven = True
    queries = 1
    if v.minimality is not None:
        # check_smt shrank it itself (fewest robots, then smallest MER side, incrementally)
        # and says whether every smaller query was unsat
        proven = bool(v.minimality.get("proven"))
        witness = recheck(claim, best, v.verdict, box, lo, hi, "the SMT encoding")
        detail = dict(v.detail) if isinstance(v.detail, dict) else {}
        detail.update({"n": best.n, "mer_side": mer_side(best), "minimal": proven,
                       "minimality": ("fewest robots, then smallest MER side (check_smt's own shrinking, every smaller query unsat)"
                                      if proven else "not proven: the shrinking was stopped by "
                                      + str(v.minimality.get("stopped_by") or "an undecided query"))})
        if witness is not None:
            detail["witness"] = witness
        v.counterexample, v.detail = best, detail
        v.seconds = time.monotonic() - t0
        return v
    # fewer robots
    while best.n > lo:
        w = _smt_once(claim, box, lo, best.n - 1, timeout)
        queries += 1
        if w.verdict == v.verdict:
            best = w.counterexample
            continue
        if w.verdict == "unknown":
            proven = False
        break
    n = best.n
    # smaller box at that number of robots
    while proven and mer_side(best) > 1:
        side = mer_side(best) - 1
        if n > side * side:
            break
        w = _smt_once(claim, side, n, n, timeout)
        queries += 1
        if w.verdict == v.verdict:
            best = w.counterexample
            continue
        if w.verdict == "unknown":
            proven = False
        break
    witness = recheck(claim, best, v.verdict, box, lo, hi, "the SMT encoding")
    detail = {"n": best.n, "mer_side": mer_side(best), "minimal": proven, "queries": queries,
              "minimality": ("fewest robots, then smallest MER side (every smaller query unsat)" if proven
                             else "not proven: a shrinking query ended unknown")}
    if witness is not None:
        detail["witness"] = witness
    v.counterexample, v.detail = best, detail
    v.seconds = time.monotonic() - t0
    return v


# ---------------------------------------------------------------------------------------
# dispatch and agreement
# ---------------------------------------------------------------------------------------
def enum_fits(claim: Claim, box: int, robots=None) -> bool:
    lo, hi = robot_range(claim, box, robots)
    return lo > hi or en.total_to_scan(box, lo, hi) <= ENUM_LIMIT


def agree(claim: Claim, ve: Verdict, vs: Verdict) -> Verdict:
    """Combine the enum and smt verdicts of one claim and bound; raise
    :class:`MethodDisagreement` when both decide and differ (also on the size of a smallest
    counterexample when both proved minimality)."""
    words = f"enum says {ve.verdict!r}, smt says {vs.verdict!r}"
    base = dict(claim=claim.id, box=ve.box, method="both", seconds=ve.seconds + vs.seconds,
                robots=ve.robots, configurations=ve.configurations, hypothesis_met=ve.hypothesis_met)
    both = {"enum": _short(ve), "smt": _short(vs)}
    if ve.verdict == "unknown" and vs.verdict == "unknown":
        return Verdict(verdict="unknown", detail=both, **base)
    if ve.verdict == "unknown" or vs.verdict == "unknown":
        decided, other = (vs, "enum") if ve.verdict == "unknown" else (ve, "smt")
        return Verdict(verdict=decided.verdict, counterexample=decided.counterexample,
                       detail={**both, **_minimal(decided)},
                       notes=[f"{other} answered unknown; verdict from {decided.method} alone"], **base)
    if ve.verdict != vs.verdict:
        raise MethodDisagreement(f"{claim.id} box {ve.box} robots {ve.robots}: {words}")
    if ve.verdict in ("counterexample", "witness"):
        de, ds = ve.detail or {}, vs.detail or {}
        if ds.get("minimal") and (de.get("n"), de.get("mer_side")) != (ds.get("n"), ds.get("mer_side")):
            raise MethodDisagreement(
                f"{claim.id} box {ve.box}: both find a {ve.verdict} but the smallest differs: enum "
                f"{de.get('n')} robots side {de.get('mer_side')}, smt {ds.get('n')} robots side {ds.get('mer_side')}"
            )
    return Verdict(verdict=ve.verdict, counterexample=ve.counterexample,
                   detail={**both, **_minimal(ve)}, notes=list(ve.notes), **base)


def _minimal(v: Verdict) -> dict:
    d = v.detail if isinstance(v.detail, dict) else {}
    return {k: d[k] for k in ("n", "mer_side", "minimal", "minimality", "witness") if k in d}


def _short(v: Verdict) -> dict:
    return {"verdict": v.verdict, "seconds": round(v.seconds, 3),
            "counterexample": [list(p) for p in v.counterexample.robots()] if v.counterexample else None,
            "detail": v.detail}


def check(
    claim: Claim,
    box: int,
    method: str = "smt",
    robots: int | tuple[int, int] | None = None,
    timeout: float | None = DEFAULT_TIMEOUT,
    progress: bool = False,
    minimize: bool = True,
    solver: str = "z3",
    memory: float | None = DEFAULT_MEMORY,
) -> Verdict:
    """Check ``claim`` in a ``box x box`` box with ``method`` (``smt``, ``enum`` or ``both``).

    ``solver`` (z3, cvc5 or both) and ``memory`` (MB) concern the SMT check; ``timeout``
    (seconds, None: no cap) is the cap of one solver's check and of the enumeration.
    ``progress`` draws a status line / progress bar on a terminal.

    Raises :class:`SMTUnavailable` if SMT is asked and verifier.claims.smt is missing,
    :class:`EncodingBug` for an unconfirmed SMT model, :class:`MethodDisagreement` when the
    two methods decide differently, :class:`SolverDisagreement` when z3 and cvc5 do;
    KeyboardInterrupt on Ctrl-C."""
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}; choose one of {', '.join(METHODS)}")
    if solver not in SOLVERS:
        raise ValueError(f"unknown solver {solver!r}; choose one of {', '.join(SOLVERS)}")
    if not (1 <= box <= MAX_BOX):
        raise ValueError(f"box must be between 1 and {MAX_BOX}, not {box}")
    if method == "enum":
        return check_enum(claim, box, robots, timeout, progress)

    def smt() -> Verdict:
        with stage_progress(progress, f"{claim.id} box {box} ({solver})") as say:
            return check_smt_minimal(claim, box, robots, timeout, minimize, solver=solver, memory=memory,
                                     progress=say if progress else None)

    if method == "smt":
        return smt()
    vs = smt()
    if not enum_fits(claim, box, robots):
        vs.method = "both"
        vs.notes.append(f"enum skipped: more than {ENUM_LIMIT} sets to scan at box {box}; verdict from smt alone")
        return vs
    ve = check_enum(claim, box, robots, timeout, progress)
    return agree(claim, ve, vs)
