"""Solving a claim's encoding with z3 and/or cvc5 and turning the answer into a :class:`Verdict`.

Separate steps, each testable alone:

* :func:`build` -- the encoding of the box and the claim's formulas (no solver involved);
* :func:`check_smt` -- the queries: for a universal claim ``hypothesis AND NOT conclusion``
  (sat: counterexample; unsat: then ``hypothesis`` alone, sat: holds, unsat: vacuous); for an
  existential claim the witness formula (sat: witness, unsat: no-witness).  A cap reached or a
  solver's ``unknown`` gives the verdict ``unknown``, never ``holds``;
* :func:`decode` and :func:`confirm` -- a model becomes a :class:`Configuration`, which the plain
  Python predicates of the registry must confirm, else :class:`EncodingBug` is raised.

Caps (issue 14).  Every check runs under a time cap (``timeout`` seconds for one claim and one
solver: building the encoding, every query and the shrinking together) and a memory cap
(``memory`` megabytes for the process; see :mod:`verifier.claims.smt.backends` for what each solver's
limit bounds).  Reaching one is the verdict ``unknown`` with ``detail["cap"]`` = ``time`` or
``memory`` and the cap's value; the caps in force are in ``Verdict.caps``.

Shrinking.  A counterexample (or witness) is then made small: fewest robots first (ask for
exactly n robots, n upwards from the least allowed, until sat), then the smallest side of the
MER with that many robots (sides upwards), incrementally on the same solver.  The shrinking is
under the same caps: when one stops it, the smallest configuration found so far is reported,
marked not proven minimal (``Verdict.minimality["proven"] = False`` with ``stopped_by``).

Solvers.  ``solver="z3"`` or ``"cvc5"`` (the same formulas, printed as SMT-LIB 2 for cvc5), or
``"both"``: the encoding is built once and checked by each solver in turn; two decided
verdicts that differ (or two proven-smallest counterexamples of different sizes) raise
:class:`SolverDisagreement` naming the claim, the box and both answers.

Interrupts.  Ctrl-C raises :class:`KeyboardInterrupt` out of :func:`check_smt` (never a verdict).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable

import z3

from .. import interrupts
from ...paper.configuration import Configuration
from ..registry import Claim
from ..verdict import EncodingBug, SolverDisagreement, Verdict
from .backends import Answer, CapReached, Z3MemoryCap, _text, is_out_of_memory, make_backend
from .encoders import ENCODERS, SYMMETRY_BREAKING, robots_needed
from .encoding import at_most, exactly
from .rotated import make_encoding

DEFAULT_ENCODING = "fast"
DEFAULT_TIMEOUT = 180.0
"""Seconds for one claim and one solver (building, queries, shrinking), unless --timeout says otherwise."""
DEFAULT_MEMORY = 4096
"""Megabytes for the process while it checks a claim, unless --memory says otherwise."""
SOLVER_CHOICES = ("z3", "cvc5", "both")


@dataclass
class Built:
    enc: object
    kind: str
    hypothesis: object  # universal
    conclusion: object  # universal
    witness: object  # existential


def build(claim: Claim, box: int, encoding: str = DEFAULT_ENCODING, deadline: float | None = None) -> Built:
    """The encoding of ``claim`` over a ``box`` x ``box`` grid (formulas only).  ``deadline``
    (a ``time.monotonic()`` value) stops a build that runs past the time cap (CapReached)."""
    if claim.id not in ENCODERS:
        raise KeyError(f"no SMT encoding for {claim.id!r}")
    enc = make_encoding(box, encoding)
    enc.deadline = deadline
    out = ENCODERS[claim.id](enc)
    if hasattr(enc, "lex_leader") and claim.id in SYMMETRY_BREAKING:
        enc.constraints.append(enc.lex_leader())
    if claim.kind == "existential":
        return Built(enc, claim.kind, None, None, out)
    hyp, concl = out
    return Built(enc, claim.kind, hyp, concl, None)


def decode(enc, backend) -> Configuration:
    """The configuration of the backend's model: one robot on each cell whose Boolean is true."""
    return Configuration(sorted(backend.true_keys(enc.r)))


def confirm(claim: Claim, R: Configuration, solver: str = "z3"):
    """Re-check a solver's answer with the registry's Python predicates.

    Returns the witness description for an existential claim (None for a universal one);
    raises :class:`EncodingBug` if the Python check does not confirm the model."""
    if claim.kind == "existential":
        w = claim.witness(R)
        if w is None:
            raise EncodingBug(f"{claim.id}: {solver} found a witness {R.robots()} that the Python check rejects")
        return w
    if not claim.is_counterexample(R):
        raise EncodingBug(
            f"{claim.id}: {solver} found a counterexample {R.robots()} that the Python check does not confirm "
            f"(hypothesis={bool(claim.hypothesis(R))}, conclusion={bool(claim.conclusion(R))})"
        )
    return None


def _robot_range(claim: Claim, box: int, robots) -> tuple[int, int]:
    if robots is None:
        lo, hi = 1, box * box
    elif isinstance(robots, int):
        lo = hi = robots
    else:
        lo, hi = robots
        lo = 1 if lo is None else lo
        hi = box * box if hi is None else hi
    return max(lo, claim.min_robots, 1), min(hi, box * box)


class Budget:
    """The time cap of one check: seconds left, and a deadline for the encoder."""

    def __init__(self, timeout: float | None):
        self.timeout = timeout
        self.start = time.monotonic()
        self.deadline = None if timeout is None else self.start + timeout

    def left(self, share: float = 1.0) -> float | None:
        """Seconds left (``share`` of them: a robot-count shrinking query takes half, so that a
        hard one leaves time for the MER side); None when there is no cap."""
        if self.deadline is None:
            return None
        return (self.deadline - time.monotonic()) * share


def _side(R: Configuration) -> int:
    xs = [v[0] for v in R.nodes]
    ys = [v[1] for v in R.nodes]
    return max(max(xs) - min(xs), max(ys) - min(ys)) + 1


def _ask(backend, extra: list, seconds, claim, enc, decoder):
    """One shrinking query: the solver's answer with ``extra`` asserted (then retracted), and
    the configuration of its model, re-checked, when it is sat."""
    backend.push()
    backend.add(*extra)
    ans = backend.check(seconds)
    cand = None
    if ans.status == "sat":
        cand = decoder(enc, backend)
        confirm(claim, cand, backend.name)
    backend.pop()
    return ans, cand


def _minimise(enc, backend, budget, claim, R, decoder, notes, lo, info, say):
    """Fewest robots, then the smallest MER side at that count (the MER is anchored, so side s
    means the cells [0, s-1]^2), incrementally on the same solver.

    Both searches go downwards: ask for one with fewer robots than the best so far (at most
    n - 1), and keep each answer, until the solver says unsat -- that proves the minimum -- or
    cannot decide.  Satisfiable queries are the easy ones, so a shrinking cut short by a cap
    still ends near the minimum; the best so far is kept and marked not proven minimal.  The
    robot count takes half of the time left, the MER side the rest."""
    cells = list(enc.r.values())
    best = R
    stopped = None
    count_proven = side_proven = False
    while best.n > lo:
        say(f"{backend.name}: shrinking, at most {best.n - 1} robots?")
        ans, cand = _ask(backend, [at_most(cells, best.n - 1)], budget.left(0.5), claim, enc, decoder)
        if ans.status != "sat":
            count_proven = ans.status == "unsat"
            stopped = ans.cap if ans.status == "unknown" else None
            break
        best = cand
    else:
        count_proven = True  # already the least count allowed
    side = _side(best)
    first = 1
    while first * first < best.n:
        first += 1
    while side > first and not (stopped == "memory"):
        say(f"{backend.name}: shrinking, {best.n} robots in a side-{side - 1} box?")
        outside = z3.And([z3.Not(b) for v, b in enc.r.items() if v[0] >= side - 1 or v[1] >= side - 1])
        ans, cand = _ask(backend, [exactly(cells, best.n), outside], budget.left(), claim, enc, decoder)
        if ans.status != "sat":
            side_proven = ans.status == "unsat"
            stopped = stopped or (ans.cap if ans.status == "unknown" else None)
            break
        best, side = cand, _side(cand)
    else:
        side_proven = True  # the least side that holds that many robots
    minimal = count_proven and side_proven
    why = f"{stopped} cap" if stopped else "a solver's unknown"
    notes.append(f"smallest found: {best.n} robots, MER side {side}"
                 + ("" if minimal else f" (minimality not established: shrinking stopped by the {why})"))
    if not count_proven:
        notes.append(f"fewer than {best.n} robots: not decided ({why})")
    info.update(n=best.n, mer_side=side, proven=minimal)
    if not minimal:
        info["stopped_by"] = why
    return best


def _unknown_detail(ans: Answer, caps: dict, query: str) -> dict:
    d = {"reason": ans.reason or "unknown", "cap": ans.cap, "query": query}
    if ans.cap == "time":
        d["reason"] = f"time cap of {caps['timeout_s']:g} s reached ({ans.reason})"
    elif ans.cap == "memory":
        d["reason"] = f"memory cap of {caps['memory_mb']} MB reached ({ans.reason})"
    return d


def _check_one(claim, box, b: Built, lo, hi, budget, caps, solver_name, minimise, decoder, notes, say) -> dict:
    """The queries of one claim on one solver; returns the fields of the Verdict."""
    enc = b.enc
    backend = make_backend(solver_name, caps["memory_mb"])
    shrink: dict = {}
    try:
        say(f"{solver_name}: loading the encoding")
        backend.add(*enc.constraints)
        backend.add(enc.robots_between(lo, hi))
        if claim.kind == "existential":
            backend.add(b.witness)
            say(f"{solver_name}: looking for a witness")
            ans = backend.check(budget.left())
            if ans.status == "unknown":
                return dict(verdict="unknown", detail=_unknown_detail(ans, caps, "witness"))
            if ans.status == "unsat":
                return dict(verdict="no-witness")
            R = decoder(enc, backend)
            confirm(claim, R, solver_name)
            if minimise:
                R = _minimise(enc, backend, budget, claim, R, decoder, notes, lo, shrink, say)
            return dict(verdict="witness", counterexample=R, detail=confirm(claim, R, solver_name),
                        minimality=shrink or None)
        backend.push()
        backend.add(b.hypothesis, z3.Not(b.conclusion))
        say(f"{solver_name}: looking for a counterexample")
        ans = backend.check(budget.left())
        if ans.status == "unknown":
            return dict(verdict="unknown", detail=_unknown_detail(ans, caps, "counterexample"))
        if ans.status == "sat":
            R = decoder(enc, backend)
            confirm(claim, R, solver_name)
            if minimise:
                R = _minimise(enc, backend, budget, claim, R, decoder, notes, lo, shrink, say)
            return dict(verdict="counterexample", counterexample=R, minimality=shrink or None)
        backend.pop()
        backend.add(b.hypothesis)
        say(f"{solver_name}: no counterexample; is the hypothesis ever met?")
        ans = backend.check(budget.left())
        if ans.status == "unknown":
            d = _unknown_detail(ans, caps, "vacuity")
            d["reason"] = "no counterexample; vacuity query: " + d["reason"]
            return dict(verdict="unknown", detail=d)
        return dict(verdict="vacuous" if ans.status == "unsat" else "holds")
    finally:
        backend.close()


def check_smt(
    claim: Claim,
    box: int,
    robots=None,
    timeout: float | None = DEFAULT_TIMEOUT,
    encoding: str = DEFAULT_ENCODING,
    minimise: bool = True,
    decoder: Callable | None = None,
    memory: float | None = DEFAULT_MEMORY,
    solver: str = "z3",
    progress: Callable[[str], None] | None = None,
) -> Verdict:
    """Check ``claim`` in the ``box`` x ``box`` grid with z3, cvc5 or both.

    ``robots``: None (any number), an int, or an inclusive (lo, hi) range; ``claim.min_robots``
    is always honoured.  ``timeout``: seconds for one solver's whole check (None: no limit);
    ``memory``: megabytes for the process (None: no limit).  ``encoding``: ``fast`` (rotated
    coordinates) or ``literal``.  ``progress(text)`` is told each stage.  ``decoder`` is a test
    hook replacing :func:`decode`.
    """
    if solver not in SOLVER_CHOICES:
        raise ValueError(f"unknown solver {solver!r}; choose one of {', '.join(SOLVER_CHOICES)}")
    if solver == "both":
        return _check_both(claim, box, robots, timeout, encoding, minimise, decoder, memory, progress)
    return _check(claim, box, robots, timeout, encoding, minimise, decoder, memory, solver, progress)


def _check(claim, box, robots, timeout, encoding, minimise, decoder, memory, solver, progress,
           built: Built | None = None) -> Verdict:
    decoder = decoder or decode
    say = progress or (lambda text: None)
    t0 = time.monotonic()
    budget = Budget(timeout)
    caps = {"timeout_s": timeout, "memory_mb": memory}
    lo, hi = _robot_range(claim, box, robots)
    notes = [f"encoding: {encoding}", "configurations: robots on distinct nodes, MER anchored at the origin"]
    fields: dict = {}

    def verdict():
        return Verdict(claim=claim.id, box=box, method="smt", verdict=fields.pop("verdict"),
                       seconds=time.monotonic() - t0, robots=(lo, hi), notes=notes, solver=solver, caps=caps,
                       **fields)

    if lo > hi:
        notes.append(f"no robot count in range: the box holds at most {box * box} robots")
        fields["verdict"] = "no-witness" if claim.kind == "existential" else "vacuous"
        return verdict()
    need = robots_needed(claim.id, lo, hi)
    if need is not None and need < hi:
        notes.append(f"searched {lo}-{need} robots: this claim depends on R only through its rotated extremes, "
                     f"which {need} of its robots always realise (so larger sets add no case)")
    qhi = hi if need is None else min(hi, need)
    with Z3MemoryCap(memory):
        try:
            b = built
            if b is None:
                say("building the encoding")
                b = build(claim, box, encoding, deadline=budget.deadline)
            interrupts.checkpoint()
            fields.update(_check_one(claim, box, b, lo, qhi, budget, caps, solver, minimise, decoder, notes, say))
        except CapReached as exc:
            fields.update(verdict="unknown", detail=_unknown_detail(Answer("unknown", str(exc), exc.cap), caps, "build"))
        except (z3.Z3Exception, MemoryError) as exc:
            if not is_out_of_memory(exc):
                raise
            fields.update(verdict="unknown", detail=_unknown_detail(Answer("unknown", _text(exc), "memory"), caps, "build"))
    d = fields.get("detail")
    if fields["verdict"] == "unknown" and isinstance(d, dict):
        notes.append(f"{solver}: {d['reason']}")
    return verdict()


def _short(v: Verdict) -> dict:
    return {"verdict": v.verdict, "seconds": round(v.seconds, 3),
            "counterexample": [list(p) for p in v.counterexample.robots()] if v.counterexample else None,
            "minimality": v.minimality, "detail": v.detail}


def compare_solvers(claim: Claim, box: int, vz: Verdict, vc: Verdict) -> None:
    """Raise SolverDisagreement when z3 and cvc5 decide differently (or both prove smallest
    counterexamples of different sizes)."""
    if "unknown" in (vz.verdict, vc.verdict):
        return
    if vz.verdict != vc.verdict:
        raise SolverDisagreement(f"{claim.id} box {box}: z3 says {vz.verdict!r}, cvc5 says {vc.verdict!r}")
    mz, mc = vz.minimality or {}, vc.minimality or {}
    if mz.get("proven") and mc.get("proven") and (mz.get("n"), mz.get("mer_side")) != (mc.get("n"), mc.get("mer_side")):
        raise SolverDisagreement(
            f"{claim.id} box {box}: both find a {vz.verdict} but the proven smallest differ: z3 {mz.get('n')} robots "
            f"side {mz.get('mer_side')}, cvc5 {mc.get('n')} robots side {mc.get('mer_side')}")


def _check_both(claim, box, robots, timeout, encoding, minimise, decoder, memory, progress) -> Verdict:
    """The same encoding checked by z3 and by cvc5 (each under the caps); they must agree."""
    t0 = time.monotonic()
    lo, hi = _robot_range(claim, box, robots)
    built = None
    if lo <= hi:
        budget = Budget(timeout)
        try:
            with Z3MemoryCap(memory):
                (progress or (lambda t: None))("building the encoding")
                built = build(claim, box, encoding, deadline=budget.deadline)
        except CapReached:
            built = None  # each solver run then reports the cap itself
    vz = _check(claim, box, robots, timeout, encoding, minimise, decoder, memory, "z3", progress, built)
    vc = _check(claim, box, robots, timeout, encoding, minimise, decoder, memory, "cvc5", progress, built)
    compare_solvers(claim, box, vz, vc)
    decided = vz if vz.verdict != "unknown" or vc.verdict == "unknown" else vc
    notes = list(decided.notes)
    if vz.verdict == "unknown" and vc.verdict != "unknown":
        notes.append("z3 answered unknown; verdict from cvc5 alone")
    elif vc.verdict == "unknown" and vz.verdict != "unknown":
        notes.append("cvc5 answered unknown; verdict from z3 alone")
    elif "unknown" not in (vz.verdict, vc.verdict):
        notes.append("z3 and cvc5 agree")
    detail = {"z3": _short(vz), "cvc5": _short(vc)}
    if isinstance(decided.detail, dict):
        detail.update({k: v for k, v in decided.detail.items() if k not in ("z3", "cvc5")})
    elif decided.detail is not None:
        detail["witness"] = decided.detail
    return Verdict(claim=claim.id, box=box, method="smt", verdict=decided.verdict, seconds=time.monotonic() - t0,
                   counterexample=decided.counterexample, detail=detail, robots=decided.robots, notes=notes,
                   minimality=decided.minimality, solver="both", caps=decided.caps)
