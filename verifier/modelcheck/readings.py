"""Readings as a dimension of an algorithm verdict (issue 11, items 1 and 4).

Section 4 can be read in several ways; the model names each ambiguity as an option
(``verify options``).  :func:`check_readings` model-checks one initial configuration under
every combination of the options that *matter for it*, and says whether its verdict depends
on the reading.

Which options matter.  The model records every option its Compute step reads
(``consulted_options()``, :class:`models.gathering.RecordingOptions`).  An option that no
decision of an exploration read cannot have changed that exploration.  So the set S of
options varied is closed by iteration: start with S empty (the defaults), explore, add what
was read; explore every combination of values of S not yet explored, add what those read;
stop when no exploration reads an option outside S.  Then every combination of *all* the
options behaves as the combination of its values on S with the defaults elsewhere (the
exploration of the latter reads only options of S, on which the two agree), so the table
over S covers every combination.  An exploration cut short by the state bound (verdict
``unknown``) may not have read everything; the result then says ``closed: false`` for it.

The closed set is not small (the 3x3 square reads 11 options: 10,368 combinations), so a
combination is explored only when it behaves differently from every explored one on the
configurations that one reached (:func:`behaviour`, :func:`check_readings`): the 3x3 square
needs 24 explorations.  ``specs/algorithm.md`` section 13 has the argument and the figures.

Options fixed by the caller (``fixed``, from ``--option NAME=VALUE``) are held at their
value and never varied: the table answers "under every reading of the *other* options".

Summary (:func:`readings_summary`):

* ``robust``: a violation under every combination;
* ``verified``: no violation under any combination;
* ``reading-dependent``: a violation under some combination and none under another; the
  combinations without violation are listed (``saved_by``: the readings under which the
  configuration gathers with every property kept);
* ``unknown``: neither can be said, because some exploration hit the state bound.

``robust_properties``: the properties (and ``gathering:dead-end`` / ``gathering:fair-cycle``)
violated under every combination: a configuration can be robust (always some violation)
while the kind of violation depends on the reading.

:func:`counterexample_category` crosses this with the impossibility certificates of
:func:`verifier.paper.impossibility.ungatherable` (item 4): a violating configuration that has
a certificate cannot be gathered on a min-max node by any algorithm (a flaw of U, not of
Gathering()); one without is a failure of Gathering() itself.

Everything goes through :class:`verifier.modelcheck.engine.Checker` (or the ``make_checker``
handed in, with the same interface), so the engine behind it does not matter.
"""

from __future__ import annotations

import itertools
import time
from typing import Callable, Iterable

from .engine import Checker

#: the two modes of ``--readings``
READINGS_MODES = ("default", "all")

#: at most this many combinations in the table of one configuration (a guard: the product of
#: every option of Gathering() has 1,492,992; the closures seen in the 9-robot sweep, about 10^4)
MAX_COMBINATIONS = 100_000


class ReadingsError(ValueError):
    """Bad input to the readings check (one-line message)."""


def parse_readings_mode(text: str) -> str:
    """``all`` or ``default`` (case and surrounding blanks ignored); anything else raises
    :class:`ReadingsError`."""
    mode = (text or "").strip().lower()
    if mode not in READINGS_MODES:
        raise ReadingsError(f"--readings takes one of {', '.join(READINGS_MODES)}, not {text!r}")
    return mode


def option_values(model_name: str) -> dict[str, list]:
    """Every option of the model with its values, the default first (the order of the table
    rows)."""
    from models.registry import model_options

    out = {}
    for name, (default, values, _text) in model_options(model_name).items():
        vals = [default] + [v for v in values if v != default]
        out[name] = vals
    return out


def _key(assign: dict, values: dict[str, list]) -> tuple:
    """A combination by its non-default values: the same key whichever set of option names
    it was written over."""
    return tuple(sorted((k, str(v)) for k, v in assign.items() if v != values[k][0]))


def combinations(names: Iterable[str], values: dict[str, list]) -> list[dict]:
    """The product of the values of ``names`` (sorted by name), defaults first, in
    lexicographic order of the value indices: the defaults are the first combination."""
    names = sorted(names)
    return [dict(zip(names, combo)) for combo in itertools.product(*(values[n] for n in names))]


def violated_properties(result) -> dict[str, list[str]]:
    """property -> the kinds of its violations (``state``, ``dead-end``, ``fair-cycle``)."""
    out: dict = {}
    for v in result.violations:
        out.setdefault(v.property, [])
        if v.kind not in out[v.property]:
            out[v.property].append(v.kind)
    return out


def _tags(violated: dict) -> set[str]:
    tags = set(violated)
    for kd in violated.get("gathering", []):
        tags.add(f"gathering:{kd}")
    return tags


def check_one_reading(R, options: dict, scheduler: str = "async", model: str = "gathering",
                      properties=None, claims=(), max_states: int = 200_000, checker_options: dict | None = None,
                      make_checker: Callable = Checker) -> tuple[dict, set[str], object]:
    """Explore R under one combination of the model's options; (row, options consulted, model).

    ``row``: the verdict, the violated properties with their kinds, the number of states
    and whether the exploration was complete."""
    from models.registry import load_model

    mobj = load_model(model, options)
    t0 = time.perf_counter()
    ch = make_checker(mobj, scheduler, properties=properties, claims=list(claims), max_states=max_states,
                      options={**options, **(checker_options or {})})
    res = ch.run(R)
    if not hasattr(mobj, "consulted_options") and getattr(mobj, "OPTIONS", None):
        raise ReadingsError(f"model {model!r} has options but does not record which it reads")
    consulted = mobj.consulted_options() if hasattr(mobj, "consulted_options") else set()
    row = {"verdict": res.verdict, "violated": violated_properties(res), "states": res.states,
           "complete": bool(res.complete), "seconds": round(time.perf_counter() - t0, 3)}
    return row, set(consulted), mobj


def behaviour(plan) -> tuple:
    """What the checker can observe of a plan: the class and phase reported, the target and
    the movers with their ranked steps (so the moves of every robot in every frame).  The
    rule name, the note and the extra fields only feed the rule coverage and the traces'
    annotations, never a transition or a property, so two plans with the same behaviour
    give the same verdict."""
    return (plan.cls, plan.phase, plan.target, tuple(sorted((v, tuple(map(tuple, g))) for v, g in plan.movers.items())))


class _Plans:
    """The :func:`behaviour` of the plan of a canonical configuration as a function of the
    options, evaluated lazily: each evaluation remembers the options it read and their
    values, and a later combination that agrees on those values gets the same behaviour
    without recomputing it (the plan is a deterministic function of the options it reads)."""

    def __init__(self, plan_with: Callable):
        self.plan_with = plan_with
        self.entries: dict[tuple, dict] = {}  # key -> {names read: {their values: behaviour}}
        self.read: set[str] = set()
        self.computed = 0

    def __call__(self, key: tuple, options: dict) -> tuple[tuple, tuple]:
        """(behaviour, the names of the options its computation read)."""
        by_names = self.entries.get(key)
        if by_names is not None:
            for names, table in by_names.items():
                beh = table.get(tuple([options[n] for n in names]))
                if beh is not None:
                    return beh, names
        plan, read = self.plan_with(key, options)
        beh = behaviour(plan)
        self.computed += 1
        self.read |= read
        names = tuple(sorted(read))
        self.entries.setdefault(key, {}).setdefault(names, {})[tuple(options[n] for n in names)] = beh
        return beh, names


_SHARED: dict[str, _Plans] = {}


def _shared_plans(model: str) -> _Plans | None:
    """One :class:`_Plans` per model for the whole process (a plan depends only on the
    configuration and the values of the options it read, so the configurations of a sweep
    share them); emptied beyond 100,000 configurations.  None for a model that cannot plan
    a configuration on its own (``plan_with``)."""
    from models.registry import load_model

    p = _SHARED.get(model)
    if p is None or len(p.entries) > 100_000:
        plan_with = getattr(load_model(model), "plan_with", None)
        if plan_with is None:
            return None
        p = _SHARED[model] = _Plans(plan_with)
    return p


class _Space:
    """The combinations of the varied options as the bits of a Python integer: combination i
    (in the order of :func:`combinations`) is bit i; ``eq[name][value]`` has the bits of the
    combinations giving the option that value."""

    def __init__(self, names: list[str], values: dict[str, list]):
        self.names = sorted(names)
        self.values = values
        self.combos = combinations(self.names, values)
        self.n = len(self.combos)
        self.all = (1 << self.n) - 1
        self.eq: dict[str, dict] = {}
        for name in self.names:
            bits: dict = {}
            for i, c in enumerate(self.combos):
                bits[c[name]] = bits.get(c[name], 0) | (1 << i)
            self.eq[name] = {str(v): b for v, b in bits.items()}

    def agreeing(self, combo: dict, names) -> int:
        """The combinations that agree with ``combo`` on the varied options among ``names``."""
        m = self.all
        for n in names:
            if n in self.eq:
                m &= self.eq[n][str(combo[n])]
        return m

    @staticmethod
    def lowest(mask: int) -> int:
        return (mask & -mask).bit_length() - 1

    @staticmethod
    def members(mask: int):
        while mask:
            low = mask & -mask
            yield low.bit_length() - 1
            mask ^= low


def check_readings(R, scheduler: str = "async", model: str = "gathering", fixed: dict | None = None,
                   properties=None, claims=(), max_states: int = 200_000, checker_options: dict | None = None,
                   mode: str = "all", make_checker: Callable = Checker,
                   max_combinations: int = MAX_COMBINATIONS, explore_all: bool = False) -> dict:
    """R under every combination of the options that matter for it (module docstring).

    ``fixed``: options held at the given values (not varied).  ``mode="default"``: the
    defaults (with ``fixed``) only, today's single verdict in the same format.

    Two combinations whose plans have the same :func:`behaviour` on every configuration that
    the exploration of the first reached explore the same states with the same moves and
    targets, so they get the same verdict and violations.  So a combination is explored only
    when it behaves differently from every explored one on that one's reached
    configurations (``explore_all``: explore every combination, the tests' brute force).
    The comparison is done for all combinations at once: per reached configuration, the
    combinations are split by the behaviour of their plan (a plan read only the options it
    read, so the combinations agreeing on those share it).  Returns a JSON-ready dict:
    ``varied`` (the option names of the table, sorted), ``fixed``, ``rows`` (one per
    combination: ``options``, the values of the varied options; ``class``, the index of its
    class; verdict, violated), ``classes`` (one per exploration: its combination, verdict,
    violated, states, complete, seconds, ``consulted``, ``combinations`` in the class),
    ``closed``, ``combinations``, ``explored`` and the summary of :func:`readings_summary`.
    """
    from models.registry import load_model

    mode = parse_readings_mode(mode)
    fixed = dict(fixed or {})
    values = option_values(model)
    bad = [k for k in fixed if k not in values]
    if bad:
        raise ReadingsError(f"unknown option {bad[0]!r} of model {model}")
    free = {k: v for k, v in values.items() if k not in fixed}
    defaults = {k: v[0] for k, v in values.items()}
    plans = None if explore_all else _shared_plans(model)
    t0 = time.perf_counter()
    varied: set[str] = set()
    runs: dict[tuple, dict] = {}  # combination (non-default values) -> its exploration
    closed = True
    while True:
        space = _Space(sorted(varied) if mode == "all" else [], free)
        if space.n > max_combinations:
            raise ReadingsError(f"{space.n} combinations of {', '.join(sorted(varied))} exceed the "
                                f"limit of {max_combinations}")
        parts: dict[tuple, dict] = {}  # reached key -> {behaviour: combinations}
        read: set[str] = set()

        def partition(k) -> dict:
            if k not in parts:
                out: dict = {}
                todo = space.all
                while todo:
                    c = space.combos[space.lowest(todo)]
                    beh, names = plans(k, {**defaults, **fixed, **c})
                    read.update(names)
                    m = todo & space.agreeing(c, names)
                    out[beh] = out.get(beh, 0) | m
                    todo &= ~m
                parts[k] = out
            return parts[k]

        classes: list[dict] = []
        todo = space.all
        while todo:
            i = space.lowest(todo)
            c = space.combos[i]
            ck = _key(c, free)
            run = runs.get(ck)
            if run is None:
                row, consulted, mobj = check_one_reading(R, {**fixed, **c}, scheduler, model, properties, claims,
                                                         max_states, checker_options, make_checker)
                keys = mobj.planned() if hasattr(mobj, "planned") else None
                reached = [(k, behaviour(mobj.planned_plan(k))) for k in keys] if keys else None
                run = runs[ck] = {"assign": c, **row, "consulted": sorted(consulted), "reached": reached}
            read.update(run["consulted"])
            if not run["complete"]:
                closed = False
            mask = 1 << i
            if plans is not None and run["reached"] is not None:
                mask = todo
                for k, beh in run["reached"]:
                    mask &= partition(k).get(beh, 0)
                    if mask == 1 << i:
                        break
                mask |= 1 << i
            mask &= todo
            classes.append({"run": run, "mask": mask})
            todo &= ~mask
        grew = {k for k in read if k in free and k not in varied}
        if mode == "default" or not grew:
            break
        varied |= grew
    rows: list = [None] * space.n
    out_classes = []
    for ci, cl in enumerate(classes):
        run = cl["run"]
        for i in space.members(cl["mask"]):
            rows[i] = {"options": space.combos[i], "class": ci, "verdict": run["verdict"], "violated": run["violated"]}
        full = {k: run["assign"].get(k, free[k][0]) for k in sorted(varied)}
        out_classes.append({"options": full, "combinations": cl["mask"].bit_count(),
                            **{k: v for k, v in run.items() if k not in ("assign", "reached")}})
    out = {"mode": mode, "model": model, "scheduler": scheduler, "fixed": fixed, "varied": sorted(varied),
           "combinations": len(rows), "explored": len(runs), "closed": closed, "rows": rows,
           "classes": out_classes,
           "seconds": round(time.perf_counter() - t0, 3)}
    out.update(readings_summary(rows, free))
    return out


def cubes(combos: list[dict], values: dict[str, list]) -> list[dict]:
    """A set of combinations written shorter: partial assignments (an option left out takes
    every value) whose expansions are exactly ``combos``.  Options are merged one at a
    time in name order (correct, not always the shortest cover)."""
    if not combos:
        return []
    names = sorted(combos[0])
    cur = {tuple(c[n] for n in names) for c in combos}
    for i, n in enumerate(names):
        groups: dict = {}
        for t in cur:
            groups.setdefault(t[:i] + t[i + 1:], set()).add(t[i])
        nxt = set()
        full = set(values[n])
        for rest, vals in groups.items():
            if vals == full or (None in vals):
                nxt.add(rest[:i] + (None,) + rest[i:])
            else:
                for v in vals:
                    nxt.add(rest[:i] + (v,) + rest[i:])
        cur = nxt
    order = {n: {str(v): j for j, v in enumerate(values[n])} for n in names}
    out = [{n: v for n, v in zip(names, t) if v is not None} for t in cur]
    return sorted(out, key=lambda d: [(-1 if n not in d else order[n][str(d[n])]) for n in names])


def readings_summary(rows: list[dict], values: dict[str, list] | None = None) -> dict:
    """``summary`` (robust / reading-dependent / verified / unknown, see the module
    docstring), ``saved_by`` (the combinations without violation, when reading-dependent,
    written as :func:`cubes` when ``values`` is given), ``violating_under`` (how many
    combinations violate) and ``robust_properties``."""
    verdicts = [r["verdict"] for r in rows]
    viol = [r for r in rows if r["verdict"] == "violation"]
    ok = [r for r in rows if r["verdict"] == "verified"]
    if viol and len(viol) == len(rows):
        summary = "robust"
    elif viol and ok:
        summary = "reading-dependent"
    elif ok and len(ok) == len(rows):
        summary = "verified"
    else:
        summary = "unknown"
    robust_props: set[str] | None = None
    for r in rows:
        t = _tags(r["violated"])
        robust_props = t if robust_props is None else robust_props & t
    return {"summary": summary,
            "saved_by": ((cubes([r["options"] for r in ok], values) if values is not None else [r["options"] for r in ok])
                         if summary == "reading-dependent" else []),
            "violating_under": len(viol), "unknown_under": verdicts.count("unknown") + verdicts.count("error"),
            "robust_properties": sorted(robust_props or []) if summary == "robust" else []}


def non_default(options: dict, model: str = "gathering") -> dict:
    """The entries of ``options`` that differ from the model's defaults (how a saving
    combination is named in one line)."""
    values = option_values(model)
    return {k: v for k, v in options.items() if k in values and v != values[k][0]}


def cube_text(cube: dict) -> str:
    """A partial combination in one line, every value it fixes named (an option left out
    takes any value); ``any reading`` for the empty one."""
    return " ".join(f"{k}={v}" for k, v in sorted(cube.items())) or "any reading"


def reading_text(options: dict, model: str = "gathering") -> str:
    """One line naming a combination by its non-default values (``defaults`` when none)."""
    nd = non_default(options, model)
    return " ".join(f"{k}={v}" for k, v in sorted(nd.items())) or "defaults"


# ---------------------------------------------------------------------------------------
# Item 4: the category of a counterexample
# ---------------------------------------------------------------------------------------
UNGATHERABLE = "ungatherable, not in U"
IN_U = "ungatherable, in U"
FROZEN_AXIS = "frozen-axis certificate, no algorithm keeps every property"
ALGORITHM_FLAW = "no certificate, Gathering() fails"


def certificate_category(R) -> str:
    """Whether R's failure is a flaw of U, of the problem's demands together, or of Gathering():

    * ``ungatherable, not in U``: R has an impossibility certificate (a partitive automorphism
      or a min-max certificate, :func:`verifier.paper.impossibility.ungatherable`: no algorithm
      gathers R on a min-max node) and is outside U (literal reading, Corollaries 2-4);
    * ``ungatherable, in U``: it has one and is in U (the paper claims nothing there);
    * ``frozen-axis certificate, no algorithm keeps every property``: no certificate of those
      two kinds, but a frozen-axis certificate (:func:`verifier.paper.frozen.frozen_axis_certificate`):
      no algorithm gathers R on a min-max node within the radius with every multiplicity on the
      meeting node (the checker's properties optimality and multiplicity taken together with
      gathering), so the failure is not one a change of Gathering()'s rules can remove;
    * ``no certificate, Gathering() fails`` otherwise (some algorithm might pass every property
      on R; this one does not).

    Reading: the frozen-axis test is made for initial configurations only (one robot per node;
    a configuration with a multiplicity gets no frozen-axis category), and an exploration
    stopped by its state bound counts as no certificate found (the category then says
    "no certificate", which the exploration did not refute: none of the committed sweeps has
    such a line)."""
    from ..paper.classes import in_U_literal
    from ..paper.frozen import frozen_axis_certificate_found
    from ..paper.impossibility import ungatherable

    u = ungatherable(R)
    if u["partitive"] or u["minmax"]:
        return IN_U if in_U_literal(R) else UNGATHERABLE
    if frozen_axis_certificate_found(R) is not None:
        return FROZEN_AXIS
    return ALGORITHM_FLAW


def counterexample_category(R, robustness: str | None) -> dict:
    """The category of a violating configuration: its certificate category
    (:func:`certificate_category`) crossed with its robustness (``robust``,
    ``reading-dependent``, ``unknown``, or ``defaults only`` when the readings were not
    checked).  ``label`` joins both in one line."""
    cert = certificate_category(R)
    rob = robustness or "defaults only"
    return {"certificate": cert, "robustness": rob, "label": f"{cert}; {rob}"}


def compact(res: dict) -> dict:
    """What a sweep line keeps of :func:`check_readings`: everything but the per-combination
    rows (the classes carry the verdicts and how many combinations each stands for)."""
    keep = ("summary", "varied", "fixed", "combinations", "explored", "closed", "saved_by", "violating_under",
            "unknown_under", "robust_properties", "seconds")
    out = {k: res[k] for k in keep}
    out["classes"] = [{"options": non_default(c["options"], res["model"]), "verdict": c["verdict"],
                       "violated": c["violated"], "combinations": c["combinations"], "states": c["states"]}
                      for c in res["classes"]]
    return out


def sweep_readings(R, readings: str, scheduler: str, model: str, options: dict, max_states: int) -> dict:
    """The fields a sweep adds to the line of a violating configuration: ``category``
    (:func:`counterexample_category`) and, with ``readings="all"``, ``readings``
    (:func:`compact` of :func:`check_readings`, the sweep's options held fixed)."""
    out: dict = {}
    robustness = None
    if readings == "all":
        try:
            res = check_readings(R, scheduler, model, fixed=options, max_states=max_states)
        except ReadingsError as exc:  # too many combinations: said in the line, the sweep goes on
            out["readings"] = {"summary": "unknown", "error": str(exc), "saved_by": [], "robust_properties": []}
            robustness = "unknown"
        else:
            out["readings"] = compact(res)
            robustness = res["summary"]
    out["category"] = counterexample_category(R, robustness)
    return out


def claim_readings(claim, R, scheduler: str = "async", model: str = "gathering", max_states: int = 2000) -> dict:
    """An algorithm claim's counterexample R under every reading: robust when the claim
    (``claim.violated_by``) fails under every combination, reading-dependent when it holds
    under some (``saved_by``: those, as :func:`cubes`).  The claim's own properties only
    (``claim.builtin`` and ``claim.as_property()``), each exploration bounded at
    ``max_states`` (a run cut short without the claim failing counts as unknown)."""
    res = check_readings(R, scheduler, model, properties=list(claim.builtin), claims=[claim.as_property()],
                         max_states=max_states)
    fails = [any(claim.violated_by(p) for p in r["violated"]) for r in res["rows"]]
    complete = {i: c["complete"] for i, c in enumerate(res["classes"])}
    holds = [not f and complete[r["class"]] for f, r in zip(fails, res["rows"])]
    if all(fails):
        summary = "robust"
    elif any(fails) and any(holds):
        summary = "reading-dependent"
    elif all(holds):
        summary = "verified"
    else:
        summary = "unknown"
    values = {k: v for k, v in option_values(model).items()}
    saved = [r["options"] for r, h in zip(res["rows"], holds) if h] if summary == "reading-dependent" else []
    return {"claim": claim.id, "summary": summary, "varied": res["varied"], "combinations": res["combinations"],
            "explored": res["explored"], "failing_under": sum(fails), "saved_by": cubes(saved, values),
            "max_states": max_states}
