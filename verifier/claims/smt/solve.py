"""Solving a claim's encoding with z3 and turning the answer into a :class:`Verdict`.

Three separate steps, each testable alone:

* :func:`build` -- the encoding of the box and the claim's formulas (no solver involved);
* :func:`check_smt` -- the queries: for a universal claim ``hypothesis AND NOT conclusion``
  (sat: counterexample; unsat: then ``hypothesis`` alone, sat: holds, unsat: vacuous); for an
  existential claim the witness formula (sat: witness, unsat: no-witness).  ``unknown`` or a
  timeout gives the verdict ``unknown``, never ``holds``;
* :func:`decode` and :func:`confirm` -- a model becomes a :class:`Configuration`, which the plain
  Python predicates of the registry must confirm, else :class:`EncodingBug` is raised.

A counterexample (or witness) is then made small: fewest robots first (ask for exactly n
robots, n upwards from the least allowed, until sat), then the smallest side of the MER with
that many robots (sides upwards).  Each step is a
query under the same time budget; if the budget runs out the smallest one found is reported
with a note that minimality was not established.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable

import z3

from ...paper.configuration import Configuration
from ..registry import Claim
from ..verdict import EncodingBug, Verdict
from .encoders import ENCODERS
from .rotated import make_encoding

DEFAULT_ENCODING = "fast"


@dataclass
class Built:
    enc: object
    kind: str
    hypothesis: object  # universal
    conclusion: object  # universal
    witness: object  # existential


def build(claim: Claim, box: int, encoding: str = DEFAULT_ENCODING) -> Built:
    """The encoding of ``claim`` over a ``box`` x ``box`` grid (formulas only)."""
    if claim.id not in ENCODERS:
        raise KeyError(f"no SMT encoding for {claim.id!r}")
    enc = make_encoding(box, encoding)
    out = ENCODERS[claim.id](enc)
    if claim.kind == "existential":
        return Built(enc, claim.kind, None, None, out)
    hyp, concl = out
    return Built(enc, claim.kind, hyp, concl, None)


def decode(enc, model) -> Configuration:
    """The configuration of a model: one robot on each cell whose Boolean is true."""
    return Configuration(enc.decode(model))


def confirm(claim: Claim, R: Configuration):
    """Re-check a solver's answer with the registry's Python predicates.

    Returns the witness description for an existential claim (None for a universal one);
    raises :class:`EncodingBug` if the Python check does not confirm the model."""
    if claim.kind == "existential":
        w = claim.witness(R)
        if w is None:
            raise EncodingBug(f"{claim.id}: z3 found a witness {R.robots()} that the Python check rejects")
        return w
    if not claim.is_counterexample(R):
        raise EncodingBug(
            f"{claim.id}: z3 found a counterexample {R.robots()} that the Python check does not confirm "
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


class _Budget:
    def __init__(self, timeout: float | None):
        self.start = time.monotonic()
        self.deadline = None if timeout is None else self.start + timeout

    def check(self, solver: z3.Solver, *assumptions, share: float = 1.0) -> z3.CheckSatResult:
        """solver.check within the time left (``share`` of it: the shrinking queries take half,
        so that a hard robot-count query leaves time for the MER side)."""
        if self.deadline is not None:
            left = self.deadline - time.monotonic()
            if left <= 0:
                return z3.unknown
            solver.set("timeout", max(1, int(left * share * 1000)))
        return solver.check(*assumptions)

    def elapsed(self) -> float:
        return time.monotonic() - self.start


def _side(R: Configuration) -> int:
    xs = [v[0] for v in R.nodes]
    ys = [v[1] for v in R.nodes]
    return max(max(xs) - min(xs), max(ys) - min(ys)) + 1


def _minimise(enc, solver, budget, claim, R, decoder, notes, lo, info=None):
    """Fewest robots, then the smallest MER side at that count (the MER is anchored, so side s
    means the cells [0, s-1]^2).  Both searches go upwards from the smallest candidate, so the
    first satisfiable query gives the minimum; the queries below it are unsat (small counts
    and small sub-boxes are the cheap ones)."""
    lits = [(b, 1) for b in enc.r.values()]
    best = R
    minimal = True
    for n in range(lo, R.n):
        solver.push()
        solver.add(z3.PbEq(lits, n))
        res = budget.check(solver, share=0.5)
        if res == z3.sat:
            best = decoder(enc, solver.model())
            confirm(claim, best)
        solver.pop()
        if res == z3.sat:
            break
        if res == z3.unknown:  # undecided: try the next count (smaller than R's, if found)
            minimal = False
    count_minimal = minimal
    side = _side(best)
    # then the smallest side at the robot count reached (even if that count is not proven least)
    first = 1
    while first * first < best.n:
        first += 1
    for s in range(first, side):
        solver.push()
        solver.add(z3.PbEq(lits, best.n))
        solver.add(z3.And([z3.Not(b) for v, b in enc.r.items() if v[0] >= s or v[1] >= s]))
        res = budget.check(solver)
        if res == z3.sat:
            cand = decoder(enc, solver.model())
            confirm(claim, cand)
            best = cand
        solver.pop()
        if res == z3.unknown:
            minimal = False
        if res != z3.unsat:
            break
    side = _side(best)
    notes.append(
        f"smallest found: {best.n} robots, MER side {side}"
        + ("" if minimal else " (minimality not established: time budget)")
    )
    if not count_minimal:
        notes.append(f"fewer than {best.n} robots: not decided within the time budget")
    if info is not None:
        info.update(n=best.n, mer_side=side, proven=minimal)
    return best


def check_smt(
    claim: Claim,
    box: int,
    robots=None,
    timeout: float | None = None,
    encoding: str = DEFAULT_ENCODING,
    minimise: bool = True,
    decoder: Callable | None = None,
) -> Verdict:
    """Check ``claim`` in the ``box`` x ``box`` grid with z3.

    ``robots``: None (any number), an int, or an inclusive (lo, hi) range; ``claim.min_robots``
    is always honoured.  ``timeout``: seconds for all the solver queries together (None: no
    limit; building the encoding is not counted, ``Verdict.seconds`` counts everything).
    ``encoding``: ``fast`` (rotated coordinates for k and V_M) or ``literal``.  ``decoder`` is a
    test hook replacing :func:`decode`.
    """
    decoder = decoder or decode
    t0 = time.monotonic()
    budget = _Budget(timeout)
    lo, hi = _robot_range(claim, box, robots)
    notes = [f"encoding: {encoding}", "configurations: robots on distinct nodes, MER anchored at the origin"]

    shrink: dict = {}

    def verdict(v, R=None, detail=None):
        return Verdict(claim=claim.id, box=box, method="smt", verdict=v, seconds=time.monotonic() - t0,
                       counterexample=R, detail=detail, robots=(lo, hi), notes=notes,
                       minimality=dict(shrink) if shrink else None)

    if lo > hi:
        notes.append(f"no robot count in range: the box holds at most {box * box} robots")
        return verdict("no-witness" if claim.kind == "existential" else "vacuous")

    b = build(claim, box, encoding)
    enc = b.enc
    budget = _Budget(timeout)  # the time limit is for solving; building is not counted
    bounds = enc.robots_between(lo, hi)
    solver = z3.Solver()
    solver.add(*enc.constraints)
    solver.add(bounds)

    if claim.kind == "existential":
        solver.add(b.witness)
        res = budget.check(solver)
        if res == z3.unknown:
            notes.append(f"z3: {solver.reason_unknown()}")
            return verdict("unknown", detail=solver.reason_unknown())
        if res == z3.unsat:
            return verdict("no-witness")
        R = decoder(enc, solver.model())
        confirm(claim, R)
        if minimise:
            R = _minimise(enc, solver, budget, claim, R, decoder, notes, lo, shrink)
        return verdict("witness", R, detail=confirm(claim, R))

    solver.push()
    solver.add(b.hypothesis, z3.Not(b.conclusion))
    res = budget.check(solver)
    if res == z3.unknown:
        notes.append(f"z3: {solver.reason_unknown()}")
        return verdict("unknown", detail=solver.reason_unknown())
    if res == z3.sat:
        R = decoder(enc, solver.model())
        confirm(claim, R)
        if minimise:
            R = _minimise(enc, solver, budget, claim, R, decoder, notes, lo, shrink)
        return verdict("counterexample", R)
    solver.pop()
    solver.add(b.hypothesis)
    res = budget.check(solver)
    if res == z3.unknown:
        notes.append(f"z3 (vacuity query): {solver.reason_unknown()}")
        return verdict("unknown", detail="no counterexample; vacuity query: " + solver.reason_unknown())
    if res == z3.unsat:
        return verdict("vacuous")
    return verdict("holds")
