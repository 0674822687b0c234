"""The claims on an executor (:mod:`verifier.modelcheck.executors`): ``verify claims --box B``
and ``verify all`` with ``--cluster``.

The independent units are one claim at one bound (a configuration claim: enumeration and z3
stay inside the task) and, for the algorithm claims, one task per bound (the claims sharing a
bound are checked in one pass over its initial configurations, as without a cluster).  A task
gets names and plain values only: the claim's id (the worker looks it up in the same
catalogue), the bound as a dict; it sends back the verdict, and the client alone writes the
records and counterexample files, as it does without a cluster.
"""

from __future__ import annotations

from typing import Iterable, Iterator

CLAIM_SOURCE = "verifier.report.cluster_runs:algorithm_claim_by_id"
"""How a worker finds an algorithm claim by its id (``claim_source`` of
:func:`verifier.modelcheck.sweep.check_algorithm_claim`)."""


def algorithm_claim_by_id(claim_id: str):
    """The algorithm claim ``claim_id`` of the catalogue, or the liveness part checked beside
    one (``lemma 27 gathering``)."""
    from .catalogue import algorithm_claim, algorithm_claims

    try:
        return algorithm_claim(claim_id)
    except KeyError:
        for c in algorithm_claims().values():
            beside = c.liveness_claim()
            if beside is not None and beside.id == claim_id:
                return beside
        raise


# ---------------------------------------------------------------------------------------
# verify claims --box B
# ---------------------------------------------------------------------------------------
def check_box_entry(claim, box: int, method: str, robots, timeout, memory, solver: str, progress: bool = False):
    """One configuration claim at box B: ``(verdict, error)``; a disagreement of the checkers is
    an ``unknown`` verdict with the error (what ``verify claims --box B`` records)."""
    from ..claims.dispatch import MethodDisagreement, check, robot_range
    from ..claims.verdict import EncodingBug, SolverDisagreement, Verdict

    try:
        return check(claim, box, method=method, robots=robots, timeout=timeout, progress=progress, solver=solver,
                     memory=memory), None
    except (MethodDisagreement, EncodingBug, SolverDisagreement) as exc:
        lo, hi = robot_range(claim, box, robots)
        return Verdict(claim=claim.id, box=box, method=method, verdict="unknown", seconds=0.0, robots=(lo, hi),
                       detail={"reason": f"checker error: {exc}"}), str(exc)


def box_entries(init: dict, ids: list) -> list:
    """Worker function (:mod:`verifier.modelcheck.executors`): each claim id at the bound of ``init``."""
    from .catalogue import get_claim

    rng = tuple(init["robots"]) if init.get("robots") else None
    return [check_box_entry(get_claim(cid), init["box"], init["method"], rng, init.get("timeout"), init.get("memory"),
                            init["solver"]) for cid in ids]


def claims_on_executor(executor, claims: list, box: int, method: str, robots, timeout, memory,
                       solver: str) -> Iterator[tuple[object, object, str | None]]:
    """``(claim, verdict, error)`` for each claim, in the order of ``claims`` (deterministic
    output), every claim a task of its own."""
    init = {"box": box, "method": method, "robots": list(robots) if robots else None, "timeout": timeout,
            "memory": memory, "solver": solver}
    results = executor.map(f"{__name__}:box_entries", init, [[c.id] for c in claims], ordered=True)
    try:
        for i, result in results:
            v, err = result[0]
            yield claims[i], v, err
    finally:
        results.close()


# ---------------------------------------------------------------------------------------
# verify all
# ---------------------------------------------------------------------------------------
def suite_units(init: dict, units: list) -> list:
    """Worker function of ``verify all``: a unit is ``["configuration", id]`` (its record's
    fields, counterexample and detail, or the error that stopped it) or ``["algorithm", ids]``
    (the results of those claims and their liveness parts at their shared bound)."""
    import time

    from ..modelcheck.sweep import check_algorithm_claims
    from .catalogue import algorithm_claim
    from .suite import _algo_key, bound_for, configuration_entries, run_configuration_claim

    prof = init["profile"]
    out = []
    for kind, what in units:
        if kind == "configuration":
            entry = next(e for e in configuration_entries() if e.id == what)
            bound = bound_for(prof, "configuration", what)
            t0 = time.time()
            try:
                out.append(("done", run_configuration_claim(entry, bound)))
            except AssertionError as exc:  # a checker bug: the client stops loudly, as without a cluster
                out.append(("bug", str(exc)))
            except Exception as exc:  # noqa: BLE001 - reported as unknown with the error, never "holds"
                out.append(("error", {"box": bound.get("box"), "method": bound.get("method", "?"),
                                      "verdict": "unknown", "seconds": round(time.time() - t0, 3),
                                      "error": f"{type(exc).__name__}: {exc}"}))
        else:
            robots, box, scheduler, model = _algo_key(bound_for(prof, "algorithm", what[0]))
            claims = [algorithm_claim(c) for c in what]
            claims += [c.liveness_claim() for c in claims if c.liveness_claim() is not None]
            out.append(("done", check_algorithm_claims(claims, robots=robots, box=box, scheduler=scheduler, model=model)))
    return out


def suite_on_executor(executor, entries: Iterable, prof: dict, groups: dict) -> Iterator[tuple[object, tuple]]:
    """``(entry, outcome)`` in entry order, every unit run as its own task: a configuration
    entry's outcome is ``("done", (fields, cex, detail))``, ``("error", fields)`` or
    ``("bug", message)``; an algorithm entry's is ``("batch", key, results)`` for the first
    entry of its bound (the results of its whole group) and ``("cached", key)`` after."""
    from .suite import _algo_key, bound_for

    entries = list(entries)
    units, first_of = [], {}
    for e in entries:
        if e.family == "configuration":
            units.append(["configuration", e.id])
        else:
            key = _algo_key(bound_for(prof, "algorithm", e.id))
            if key not in first_of:
                first_of[key] = e.id
                units.append(["algorithm", list(groups[key])])
    results = executor.map(f"{__name__}:suite_units", {"profile": prof}, [[u] for u in units], ordered=True)
    try:
        unit_results = iter(results)
        for e in entries:
            if e.family == "algorithm":
                key = _algo_key(bound_for(prof, "algorithm", e.id))
                if first_of[key] != e.id:
                    yield e, ("cached", key)
                    continue
                _, (res,) = next(unit_results)
                yield e, ("batch", key, res[1])
            else:
                _, (res,) = next(unit_results)
                yield e, res
    finally:
        results.close()


def run_suite_on(executor, **kwargs) -> list[dict]:
    """:func:`verifier.report.suite.run_suite` with every claim and bound a task of ``executor``."""
    from .suite import run_suite

    return run_suite(plan=lambda entries, prof, groups: suite_on_executor(executor, entries, prof, groups), **kwargs)
