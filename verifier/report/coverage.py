"""``verify coverage``: which rules of the model of Section 4 the sweeps and a directed search
exercise, where, and what speaks of each (issue 13).

Input: the sweep files (``verify algorithm --out``, one JSON line per initial configuration,
``rules``: rule -> reachable states in which some robot's decision carries it; ``.gz``
accepted).  For every rule of the model's ``rules`` (``RULES`` of :mod:`models.gathering`):

* ``configurations`` and ``states``: in how many initial configurations of the sweeps it
  fired, in how many reachable states in all;
* ``witness``: the smallest initial configuration that fires it: fewest robots, then smallest
  MER side, then fewest states explored (so that re-running it is cheap);
* ``paragraph`` (of ``specs/algorithm.md``) and ``lemmas``: the claims of
  ``specs/claims_algorithm.py`` about that paragraph (Lemma 41 and Theorem 3 speak of every
  paragraph and are not repeated);
* for a rule no sweep fired: the result of :func:`directed_search`, or the argument of the
  model's ``unreachable`` table (``UNREACHABLE_RULES`` of :mod:`models.gathering`, checked by
  tests) that no configuration reaches it, or the bound searched and why the search stopped.

The directed search rests on one observation: every configuration without a multiplicity
that an execution reaches is itself an initial configuration (robots on distinct nodes), and
in an initial configuration every robot is idle and Looks, so a rule of the creating-
multiplicity phase fires in some reachable state of some execution if and only if it is the
rule of some initial configuration's own plan (``model.plan(C0).rule``).  So the search looks at
initial configurations only, cheaply, and the checker then confirms each hit (``verify run``).
Rules of the finalisation phase need a multiplicity and are found by the sweeps only.
"""

from __future__ import annotations

import gzip
import json
import random
import time
from dataclasses import dataclass, field
from typing import Callable, Iterable, Iterator

from ..modelcheck.engine import Checker
from ..paper.classes import configuration_class
from ..paper.configuration import Configuration, parse_config
from ..paper.enumeration import GENERATORS, burnside_counts, class_configurations

# ---------------------------------------------------------------------------------------
# What speaks of each rule
# ---------------------------------------------------------------------------------------
_I1 = ("lemma 25", "lemma 26", "lemma 27")
_PARAGRAPHS: list[tuple[str, str, tuple[str, ...]]] = [
    # rule prefix (or full name), paragraph of specs/algorithm.md, lemmas
    ("gathered", "0 (one occupied node: stay)", ("lemma 27", "lemma 34", "lemma 38", "lemma 40")),
    ("U-stay", "9 (U: the robots stay)", ()),
    ("I1-C", "4 (I1, asymmetric, Cases 1-3)", _I1),
    ("I1-none", "4 (I1, none of C1-C3)", _I1),
    ("I1-sym-robot-on-line", "5.1 (I1, single line, a robot on l)", _I1),
    ("I1-sym-HV", "5.2 (I1, single line, horizontal or vertical)", _I1),
    ("I1-sym-diagonal", "5.3 (I1, single line, diagonal)", _I1),
    ("I1-sym-rotation", "5.5 (I1, rotational symmetry)", _I1),
    ("I2-ds-case", "6.2 (I2, disconnected step-graph)", ("lemma 28", "lemma 29", "lemma 33", "lemma 34")),
    ("I2-step-case", "6.4 (I2, step-graph)", ("lemma 31", "lemma 32", "lemma 33", "lemma 34")),
    ("I2-fc-case", "6.3 (I2, four-cycle)", ("lemma 30", "lemma 33", "lemma 34")),
    ("I2-no-target", "6.1 (I2, target selection)", ("lemma 33", "lemma 34")),
    ("I3-ds-case", "7.2 (I3, disconnected step-graph)", ("lemma 35", "lemma 37", "lemma 38")),
    ("I3-fc-case", "7.2 (I3, four-cycle)", ("lemma 36", "lemma 37", "lemma 38")),
    ("I3-step-case", "7.2 (I3, step-graph)", ("lemma 37", "lemma 38")),
    ("I3-no-target", "7.1 (I3, target selection)", ("lemma 37", "lemma 38")),
    ("I3-sym-robot-on-line", "7.2b (I3, symmetry breaking, option i3_sym_break)", ("lemma 37", "lemma 38")),
    ("I4-create", "8.2 (I4, creating multiplicity)", ("lemma 39", "lemma 40")),
    ("I4-no-centre", "8.1 (I4, the centre is not a node)", ("lemma 39", "lemma 40")),
    ("final-I1", "5.4 / 5.5 / 4 (I1 finalisation)", ("lemma 27",)),
    ("final-I2", "6.5 (I2 finalisation)", ("lemma 34",)),
    ("final-I3", "7.4 (I3 finalisation)", ("lemma 38",)),
    ("final-I4", "8.3 (I4 finalisation)", ("lemma 40",)),
    ("final-no-target", "0 (several multiplicities, no target: stay)", ("lemma 27", "lemma 34", "lemma 38", "lemma 40")),
]
EVERY_PARAGRAPH = ("lemma 41", "theorem 3")
"""The claims about every execution from I \\ U, whatever paragraph runs."""


def rule_paragraph(rule: str) -> tuple[str, tuple[str, ...]]:
    """The paragraph of ``specs/algorithm.md`` that a rule implements and the lemmas about it
    (the longest matching prefix of the table)."""
    best = None
    for prefix, para, lemmas in _PARAGRAPHS:
        if rule == prefix or rule.startswith(prefix):
            if best is None or len(prefix) > len(best[0]):
                best = (prefix, para, lemmas)
    if best is None:
        return "?", ()
    return best[1], best[2]


def rule_class(rule: str) -> str | None:
    """The class of configuration in which a creating-multiplicity rule can fire (its
    prefix), None for the rules of the other phases."""
    for cls in ("I1", "I2", "I3", "I4"):
        if rule.startswith(cls + "-"):
            return cls
    return "U" if rule == "U-stay" else None


# ---------------------------------------------------------------------------------------
# The sweeps
# ---------------------------------------------------------------------------------------
def read_lines(path: str) -> Iterator[dict]:
    """The JSON lines of a sweep file (``.gz`` read as gzip); a torn line is skipped."""
    opener = gzip.open if str(path).endswith(".gz") else open
    with opener(path, "rt", encoding="utf-8") as fh:
        for raw in fh:
            raw = raw.strip()
            if raw:
                try:
                    yield json.loads(raw)
                except json.JSONDecodeError:
                    continue


def mer_side(R: Configuration) -> int:
    xs = [x for x, _ in R.nodes]
    ys = [y for _, y in R.nodes]
    return max(max(xs) - min(xs), max(ys) - min(ys)) + 1


@dataclass
class RuleCoverage:
    rule: str
    configurations: int = 0
    states: int = 0
    witness: dict | None = None  # config, robots, box, states, source
    status: str = "never"  # fired | found | unreachable | not-found
    argument: str | None = None
    searched: dict | None = None
    sources: set = field(default_factory=set)

    def offer(self, config: str, n: int, box: int, states: int, source: str):
        key = (n, box, states, config)
        w = self.witness
        if w is None or key < (w["robots"], w["box"], w["states"], w["config"]):
            self.witness = {"config": config, "robots": n, "box": box, "states": states, "source": source}


def sweep_coverage(paths: Iterable[str], rules: list[str]) -> dict[str, RuleCoverage]:
    """Aggregate the ``rules`` of every line of the sweep files (see the module docstring)."""
    cov = {r: RuleCoverage(r) for r in rules}
    for path in paths:
        for ln in read_lines(path):
            fired = ln.get("rules") or {}
            if not fired:
                continue
            R = parse_config(ln["config"])
            n, box = R.n, mer_side(R)
            for rule, states in fired.items():
                c = cov.setdefault(rule, RuleCoverage(rule))
                c.configurations += 1
                c.states += states
                c.sources.add(str(path))
                c.offer(ln["config"], n, box, ln.get("states", 0), str(path))
    for c in cov.values():
        if c.configurations:
            c.status = "fired"
    return cov


# ---------------------------------------------------------------------------------------
# The directed search
# ---------------------------------------------------------------------------------------
def config_key(R: Configuration) -> str:
    return " ".join(f"{x},{y}" for x, y in R.robots())


def boundary_sample(n: int, box: int, rng: random.Random, cls: str | None = None) -> Configuration | None:
    """A random configuration of n robots in the box that crowds the boundary of a random
    rotated rectangle (a diamond when its sides are equal): 0, 1 or 2 robots strictly inside
    it, the rest on its boundary.  The MED of I1 and the IR of I2/I3 are such rectangles, and
    their Subcases 2-3 (one or no interior robot) are what uniform samples almost never hit.
    With ``cls`` I3, I4 or U the set is closed under a symmetry of the box (a mirror line for
    I3, the half-turn for I4, either for U), so that the symmetric classes are reached."""
    cells = [(x, y) for x in range(box) for y in range(box)]
    us = [x + y for x, y in cells]
    ws = [x - y for x, y in cells]
    j = rng.choice((0, 1, 1, 2))
    for _ in range(20):  # a rectangle whose boundary inside the box holds the robots
        u0 = rng.randint(min(us), max(us) - 2)
        u1 = rng.randint(u0 + 2, max(us))
        w0 = rng.randint(min(ws), max(ws) - 2)
        w1 = rng.randint(w0 + 2, max(ws))
        inside = [c for c, u, w in zip(cells, us, ws) if u0 < u < u1 and w0 < w < w1]
        edge = [c for c, u, w in zip(cells, us, ws)
                if (u in (u0, u1) and w0 <= w <= w1) or (w in (w0, w1) and u0 <= u <= u1)]
        if len(edge) + min(j, len(inside)) >= n:
            break
    else:
        return None
    if cls in ("I3", "I4", "U"):
        half_turn = lambda c: (box - 1 - c[0], box - 1 - c[1])  # noqa: E731
        mirrors = [lambda c: (box - 1 - c[0], c[1]), lambda c: (c[1], c[0])]
        g = half_turn if cls == "I4" else rng.choice(mirrors + ([half_turn] if cls == "U" else []))
        orbit = lambda c: {c, g(c)}  # noqa: E731
        out: set = set()
        for pool in (rng.sample(inside, min(j, len(inside))), rng.sample(edge, len(edge))):
            for c in pool:
                if len(out) + len(orbit(c) - out) <= n:
                    out |= orbit(c)
        if len(out) != n:
            return None
        return Configuration(sorted(out))
    pick = rng.sample(inside, min(j, len(inside)))
    pick += rng.sample(edge, n - len(pick))
    return Configuration(pick)


def diamond_sample(n: int, box: int, rng: random.Random) -> Configuration | None:
    """A random configuration of n robots in the box on a diamond M (a random centre and
    radius k, a corner of M at most one step outside the box): the robots on three or four of
    its boundaries (a corner counts for both of its boundaries; only the nodes inside the box)
    and 0, 1 or 2 on its co-boundary (distance k - 1 from the centre), next to the empty
    boundary when there is one.  These are the
    shapes of the I1 Subcases 2-3 of Cases 1-2 (one or no interior robot), which
    :func:`boundary_sample` (a random rotated rectangle, seldom a diamond) rarely draws."""
    from ..paper.definitions import BOUNDARY_NAMES, Diamond, boundary, co_boundary_side

    def inside(cells):
        return sorted(c for c in cells if 0 <= c[0] < box and 0 <= c[1] < box)

    for _ in range(20):
        k = rng.randint(2, max(2, box - 2))
        if box - k < k - 1:
            continue
        cx, cy = rng.randint(k - 1, box - k), rng.randint(k - 1, box - k)  # a corner may stick out by one
        M = Diamond((cx, cy), k)
        empty = rng.choice((None,) + tuple(BOUNDARY_NAMES))
        sides = [s for s in BOUNDARY_NAMES if s != empty]
        edge = inside(set().union(*(boundary(M, s) for s in sides)) - (boundary(M, empty) if empty else set()))
        ring = inside(co_boundary_side(M, empty) if empty else
                      {v for v in ((cx + a, cy + b) for a in range(-k, k + 1) for b in range(-k, k + 1))
                       if abs(v[0] - cx) + abs(v[1] - cy) == k - 1})
        if any(not (boundary(M, s) & set(edge)) for s in sides):
            continue
        j = rng.choice((0, 1, 1, 2)) if empty is None else rng.choice((1, 1, 2))
        j = min(j, len(ring))
        if len(edge) + j < n or n - j < len(sides):
            continue
        pick = rng.sample(ring, j)
        # one robot on each remaining boundary first, so that exactly those boundaries are occupied
        for s in sides:
            own = sorted(boundary(M, s) & set(edge))
            if not (set(pick) & set(own)):
                pick.append(rng.choice(own))
        rest = [c for c in edge if c not in pick]
        if len(pick) > n or len(rest) < n - len(pick):
            continue
        pick += rng.sample(rest, n - len(pick))
        return Configuration(pick)
    return None


CLASS_ORDER = ("I1", "I2", "I3", "I4", "U")


@dataclass
class Stage:
    robots: int
    box: int
    cls: str
    method: str  # exhaustive | boundary-sample | uniform-sample
    looked: int = 0
    seconds: float = 0.0


def directed_search(missing: Iterable[str], model, robots=(9, 12), boxes=(4, 8), seed: int = 0,
                    exhaustive_limit: int = 3000, samples: int = 1500, deadline: float | None = None,
                    progress: Callable[[str], None] | None = None) -> tuple[dict[str, dict], list[Stage], str]:
    """Look for an initial configuration whose own plan is each missing creating-multiplicity
    rule (see the module docstring), in the order: robots, then box, then class (the class
    of the rule's prefix): the configurations of the class exhaustively when there are at
    most ``exhaustive_limit`` of them (built from orbits for I3, I4), then ``samples``
    boundary-crowding samples (:func:`boundary_sample`, seeded), for I1 ``samples`` diamond
    samples (:func:`diamond_sample`), and ``samples`` uniform ones.
    Returns (hits: rule -> witness, the stages looked at, why the search stopped)."""
    todo = {r for r in missing if rule_class(r) in CLASS_ORDER}
    hits: dict[str, dict] = {}
    stages: list[Stage] = []
    rng = random.Random(seed)

    def look(R: Configuration, st: Stage) -> None:
        st.looked += 1
        rule = model.plan(R).rule
        if rule in todo:
            todo.discard(rule)
            hits[rule] = {"config": config_key(R), "robots": R.n, "box": mer_side(R), "class": configuration_class(R),
                          "source": f"directed search ({st.method}, {st.robots} robots, box {st.box}, class {st.cls}, "
                                    f"seed {seed})"}
            if progress:
                progress(f"{rule}: {hits[rule]['config']}")

    for n in range(robots[0], robots[1] + 1):
        for box in range(boxes[0], boxes[1] + 1):
            for cls in CLASS_ORDER:
                if not any(rule_class(r) == cls for r in todo):
                    continue
                if deadline is not None and time.time() > deadline:
                    return hits, stages, "time budget reached"
                t0 = time.time()
                st = Stage(n, box, cls, "exhaustive")
                small = cls in GENERATORS or burnside_counts(box).get(n, 0) <= exhaustive_limit
                gen = class_configurations(box, cls, n, n) if small else None
                complete = False
                if gen is not None:
                    # orbits make the symmetric classes cheap (I1, I2: filtered, small boxes only)
                    for i, (_, s, R) in enumerate(gen):
                        if i >= exhaustive_limit:
                            break
                        if s == box:  # the smaller boxes were looked at already
                            look(R, st)
                    else:
                        complete = True
                    if not complete:
                        st.method = f"exhaustive (first {exhaustive_limit} of the class)"
                st.seconds = round(time.time() - t0, 2)
                if gen is not None:
                    stages.append(st)
                if complete or not any(rule_class(r) == cls for r in todo):
                    continue
                methods = ("boundary-sample",) + (("diamond-sample",) if cls == "I1" else ()) + ("uniform-sample",)
                for method in methods:
                    t0 = time.time()
                    st = Stage(n, box, cls, method)
                    cells = [(x, y) for x in range(box) for y in range(box)]
                    for _ in range(samples):
                        if method in ("boundary-sample", "diamond-sample"):
                            R = (boundary_sample(n, box, rng, cls) if method == "boundary-sample"
                                 else diamond_sample(n, box, rng))
                            if R is None:
                                continue
                        else:
                            R = Configuration(rng.sample(cells, n))
                        if configuration_class(R) != cls:
                            continue
                        look(R, st)
                    st.seconds = round(time.time() - t0, 2)
                    stages.append(st)
                    if not any(rule_class(r) == cls for r in todo):
                        break
            if not todo:
                return hits, stages, "every rule found"
    return hits, stages, f"bound reached ({robots[0]}-{robots[1]} robots, boxes {boxes[0]}-{boxes[1]})"


def rule_fires(model, R: Configuration, rule: str, scheduler: str = "async", max_states: int = 200_000) -> bool:
    """Does some reachable state of some execution from R carry ``rule`` (the checker's rule
    counts, what ``verify run`` reports)?"""
    res = Checker(model, scheduler, properties=[], max_states=max_states).run(R)
    return rule in res.rule_counts


# ---------------------------------------------------------------------------------------
# The whole table
# ---------------------------------------------------------------------------------------
def coverage(sweeps: list[str], model_name: str = "gathering", options: dict | None = None, search: bool = True,
             seed: int = 0, robots=(9, 12), boxes=(4, 8), samples: int = 1500, exhaustive_limit: int = 3000,
             budget_seconds: float = 1200.0, progress: Callable[[str], None] | None = None) -> dict:
    """The coverage table (see the module docstring) as a JSON-ready dict."""
    from models.registry import load_model

    model = load_model(model_name, dict(options or {}))
    rules = list(getattr(model, "rules", []) or [])
    unreachable = dict(getattr(model, "unreachable", {}) or {})
    cov = sweep_coverage(sweeps, rules)
    missing = [r for r in rules if cov[r].status != "fired"]
    search_info = None
    if search and missing:
        t0 = time.time()
        hits, stages, why = directed_search([r for r in missing if r not in unreachable], model, robots, boxes, seed,
                                            exhaustive_limit, samples, t0 + budget_seconds, progress)
        for rule, w in hits.items():
            R = parse_config(w["config"])
            if not rule_fires(model, R, rule, max_states=1):
                raise AssertionError(f"{rule}: the checker does not fire it from {w['config']}")
            cov[rule].status = "found"
            cov[rule].witness = {**w, "states": None}
        search_info = {"robots": list(robots), "boxes": list(boxes), "seed": seed, "samples": samples,
                       "exhaustive_limit": exhaustive_limit, "budget_seconds": budget_seconds, "stopped": why,
                       "seconds": round(time.time() - t0, 1),
                       "stages": [st.__dict__ for st in stages]}
    for r in rules:
        c = cov[r]
        if c.status in ("fired", "found"):
            continue
        if r in unreachable:
            c.status, c.argument = "unreachable", unreachable[r]
        else:
            c.status = "not-found"
            if rule_class(r) not in CLASS_ORDER:
                c.searched = {"bound": "the sweeps only (a finalisation rule needs a multiplicity: not searched "
                                       "from initial configurations)", "stopped": "not searched"}
            elif search_info is None:
                c.searched = {"bound": "the sweeps only", "stopped": "no directed search was run (--no-search)"}
            else:
                c.searched = {"bound": f"{robots[0]}-{robots[1]} robots, boxes {boxes[0]}-{boxes[1]} (class {rule_class(r)})",
                              "stopped": search_info["stopped"]}
    table = []
    for r in rules:
        c = cov[r]
        para, lemmas = rule_paragraph(r)
        table.append({"rule": r, "status": c.status, "configurations": c.configurations, "states": c.states,
                      "witness": c.witness, "paragraph": para, "lemmas": list(lemmas), "argument": c.argument,
                      "searched": c.searched})
    counts = {s: sum(1 for t in table if t["status"] == s) for s in ("fired", "found", "unreachable", "not-found")}
    return {"model": model_name, "options": dict(options or {}), "sweeps": list(sweeps), "rules": table,
            "counts": counts, "every_paragraph": list(EVERY_PARAGRAPH), "search": search_info}


def never_fired_notes(cov: dict, heading: str) -> list[str]:
    """Markdown lines: under ``heading``, each rule of the coverage document ``cov`` that never
    fired, with its argument (unreachable) or the bound searched and why the search stopped."""
    notes = [t for t in cov["rules"] if t["status"] in ("unreachable", "not-found")]
    if not notes:
        return []
    out = ["", heading, ""]
    for t in notes:
        if t["status"] == "unreachable":
            out.append(f"- `{t['rule']}`, unreachable: {t['argument']}")
        else:
            s = t.get("searched") or {}
            out.append(f"- `{t['rule']}`, not found: searched {s.get('bound', '?')}; stopped: {s.get('stopped', '?')}.")
    return out


STATUS_WORDS = {
    "fired": "fired in a sweep",
    "found": "found by the directed search (fires in C(0))",
    "unreachable": "unreachable (argument)",
    "not-found": "not found",
}


def render_coverage(cov: dict, command: str = "") -> str:
    """coverage.md."""
    out = ["# Rule coverage of the model of Section 4", ""]
    if command:
        out += [f"Made by `{command}`.", ""]
    c = cov["counts"]
    out += [f"Model `{cov['model']}`, options {cov['options'] or 'defaults'}; {len(cov['rules'])} rules: "
            f"{c['fired']} fired in the sweeps, {c['found']} found by the directed search, "
            f"{c['unreachable']} unreachable by an argument, {c['not-found']} not found.", "",
            "Sweeps read: " + ", ".join(f"`{s}`" for s in cov["sweeps"]) + ".", "",
            "`configurations` and `states`: initial configurations of the sweeps in which the rule fired and reachable "
            "states carrying it. The witness is the smallest initial configuration that fires it (fewest robots, "
            "then smallest box, then fewest states); `verify run WITNESS` shows it in its rule coverage "
            "(tests/report/test_coverage.py re-runs every witness). Lemma 41 and Theorem 3 speak of every paragraph.",
            "",
            "| rule | status | configurations | states | witness (robots, box) | paragraph of specs/algorithm.md | lemmas |",
            "|---|---|---|---|---|---|---|"]
    for t in cov["rules"]:
        w = t["witness"]
        wit = f"`{w['config']}` ({w['robots']}, {w['box']})" if w else "-"
        out.append(f"| `{t['rule']}` | {STATUS_WORDS[t['status']]} | {t['configurations']} | {t['states']} | {wit} | "
                   f"{t['paragraph']} | {', '.join(t['lemmas']) or '-'} |")
    out += never_fired_notes(cov, "## Rules that never fired")
    s = cov.get("search")
    if s:
        out += ["", "## Directed search", "",
                f"Robots {s['robots'][0]}-{s['robots'][1]}, boxes {s['boxes'][0]}-{s['boxes'][1]}, seed {s['seed']}, "
                f"{s['samples']} samples per stage and method, classes exhaustively up to {s['exhaustive_limit']} "
                f"configurations; {s['seconds']} s; stopped: {s['stopped']}.", "",
                "| robots | box | class | method | configurations looked at | seconds |", "|---|---|---|---|---|---|"]
        for st in s["stages"]:
            out.append(f"| {st['robots']} | {st['box']} | {st['cls']} | {st['method']} | {st['looked']} | {st['seconds']} |")
    return "\n".join(out) + "\n"


def write_coverage(cov: dict, prefix: str, command: str = "") -> tuple[str, str]:
    """Write PREFIX.json and PREFIX.md; returns both paths."""
    import os

    os.makedirs(os.path.dirname(prefix) or ".", exist_ok=True)
    js, md = prefix + ".json", prefix + ".md"
    with open(js, "w", encoding="utf-8") as fh:
        json.dump({"command": command, **cov}, fh, indent=1, sort_keys=True)
        fh.write("\n")
    with open(md, "w", encoding="utf-8") as fh:
        fh.write(render_coverage(cov, command))
    return js, md
