"""``verify lemma 12 --box 9`` (and theorem / corollary / observation / definition / remark)
and ``verify claims [--box B]``: check the registered claims in a bounded box.

Exit status: 0 whatever the verdict; 2 for bad input (one line); 3 when the two methods
disagree or an SMT model is not confirmed by the Python definitions (a loud error naming
both verdicts: a bug of one of the checkers, never a verdict).
"""

from __future__ import annotations

import json
import os
import re
import sys
import time
from pathlib import Path

import click

from ..analysis import picture
from ..checkers import (DEFAULT_MEMORY, DEFAULT_TIMEOUT, MAX_BOX, METHODS, SOLVERS, MethodDisagreement,
                        SMTUnavailable, check, mer_side, robot_range)
from ..config import Configuration
from ..definitions import gm_class, minmax_nodes
from ..registry import Claim, UnknownClaim, all_claims, get_claim
from ..symmetry import automorphisms
from ..interrupts import Interrupted
from ..verdict import EncodingBug, SolverDisagreement, Verdict

KIND_WORDS = ("lemma", "theorem", "corollary", "observation", "definition", "remark")
SECTION_TITLES = {
    "2": "Section 2 (model, views)",
    "3": "Section 3 (min-max nodes: observations)",
    "3.1": "Section 3.1 (characterisation of min-max nodes)",
    "3.2": "Section 3.2 (impossibility)",
    "4": "Section 4 (remarks used by the algorithm)",
}
LEGEND = "o robot, * min-max node, O robot on a min-max node"


# `verify claims --box B` keeps one column per run (method, box, robots) in these files;
# results/claims.json and REPORT.md belong to `verify all` (one record per claim and profile).
RUNS_JSON = "claims-by-box.json"
RUNS_MD = "claims-by-box.md"


def UserError(message: str) -> click.ClickException:
    """verifier.cli.UserError (one line, exit 2), imported late: verifier.cli imports this
    module at its end, so importing it at the top would be circular."""
    from ..cli import UserError as _UserError

    return _UserError(message)


class CheckerBug(click.ClickException):
    """The checkers contradict each other or an SMT model is not confirmed: exit 3."""

    exit_code = 3

    def format_message(self) -> str:
        return f"CHECKER DISAGREEMENT / ENCODING BUG: {self.message}"


# ---------------------------------------------------------------------------------------
# option parsing
# ---------------------------------------------------------------------------------------
def parse_robots(text: str | None) -> tuple[int, int] | None:
    """``N`` or ``A-B`` (inclusive) -> (lo, hi); None when not given."""
    if text is None:
        return None
    m = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?", text)
    if not m:
        raise UserError(f"bad --robots {text!r}: expected a number N or a range A-B")
    lo = int(m.group(1))
    hi = int(m.group(2)) if m.group(2) is not None else lo
    if lo < 1:
        raise UserError(f"bad --robots {text!r}: at least 1 robot")
    if lo > hi:
        raise UserError(f"bad --robots {text!r}: the range is empty ({lo} > {hi})")
    return lo, hi


def validate_box(box: int, robots: tuple[int, int] | None) -> None:
    if box < 1 or box > MAX_BOX:
        raise UserError(f"bad --box {box}: use a side between 1 and {MAX_BOX}")
    if robots is not None and robots[0] > box * box:
        raise UserError(f"bad --robots {robots[0]}-{robots[1]}: a {box}x{box} box holds at most {box * box} robots")


ENUM_SCAN_LIMIT = 10**9
"""An enumeration that would look at more subsets than this is refused (it cannot finish)."""


def validate_enum_size(claims: list[Claim], box: int, method: str, robots) -> None:
    if method != "enum":
        return
    from .. import enumerate as en

    worst = 0
    for c in claims:
        lo, hi = robot_range(c, box, robots)
        if lo <= hi:
            worst = max(worst, en.total_to_scan(box, lo, hi))
    if worst > ENUM_SCAN_LIMIT:
        raise UserError(f"enumeration at box {box} would look at {worst:.2e} sets; give a smaller --robots range "
                        f"or use --method smt")


def slug(claim_id: str) -> str:
    return re.sub(r"[^a-z0-9.]+", "-", claim_id.lower()).strip("-")


def run_check(claim: Claim, box: int, method: str, robots, timeout, progress: bool, solver: str = "z3",
              memory=DEFAULT_MEMORY) -> Verdict:
    """check() with its library errors turned into CLI errors."""
    try:
        return check(claim, box, method=method, robots=robots, timeout=timeout, progress=progress, solver=solver,
                     memory=memory)
    except SMTUnavailable as exc:
        raise UserError(f"{exc}; use --method enum") from None
    except (MethodDisagreement, EncodingBug, SolverDisagreement) as exc:
        raise CheckerBug(str(exc)) from None
    except RuntimeError as exc:  # a solver that cannot be started (cvc5 missing)
        if "cvc5" in str(exc):
            raise UserError(str(exc)) from None
        raise


# ---------------------------------------------------------------------------------------
# pictures and files
# ---------------------------------------------------------------------------------------
def ascii_picture(R: Configuration) -> str:
    return picture(R)


def svg_picture(R: Configuration, title: str) -> str:
    """An SVG of R drawn by verifier.export (grid, robots, min-max nodes, MEDs)."""
    from ..export import build_scene, svg_document

    return svg_document([build_scene(R, title=title)], title)


def write_counterexample(v: Verdict, claim: Claim, directory: Path, robots=None) -> str | None:
    """Write the counterexample / witness of v as JSON and SVG; return the JSON path.
    ``robots``: the requested range, when given, is part of the file name."""
    if v.counterexample is None:
        return None
    directory.mkdir(parents=True, exist_ok=True)
    base = f"{slug(claim.id)}-box{v.box}-{v.method}" + (f"-robots{robots[0]}-{robots[1]}" if robots else "")
    R = v.counterexample
    data = {"claim": claim.id, "statement": claim.statement, "box": v.box, "method": v.method,
            "verdict": v.verdict, "robots": [[x, y] for x, y in R.robots()],
            "minmax_nodes": [[x, y] for x, y in minmax_nodes(R)], "detail": v.detail}
    jpath = directory / f"{base}.json"
    _atomic_write(jpath, json.dumps(data, indent=1, sort_keys=True, default=str) + "\n")
    title = f"{claim.id}: {v.verdict} ({R.n} robots, box {v.box}, {v.method})"
    _atomic_write(directory / f"{base}.svg", svg_picture(R, title))
    return str(jpath)


def _atomic_write(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


def _aut_text(a) -> str:
    d = a.describe()
    if a.kind == "reflection":
        return f"reflection in {d['equation']} ({a.axis} axis through {d['through']})"
    return f"rotation by {d['angle']} about ({d['center'][0]}, {d['center'][1]}) ({'an' if a.center_kind == 'edge' else 'a'} {a.center_kind})"


def describe(R: Configuration) -> str:
    """A short description of R in the paper's terms (for explanations)."""
    auts = automorphisms(R)
    sym = "asymmetric" if not auts else "symmetries: " + "; ".join(_aut_text(a) for a in auts)
    return f"|V_M| = {len(minmax_nodes(R))}, G_M is {gm_class(R)}, {sym}"


def diagnose(claim: Claim, R: Configuration) -> str:
    """What, computed from the definitions, breaks the conclusion on R (a clause, or '')."""
    from ..definitions import (BOUNDARY_NAMES, Diamond, intersection_rectangle, occupied_boundaries,
                               radius, weber_nodes)
    from ..grid import rotated
    from ..symmetry import is_partitive

    base = claim.id.split("/")[0]
    if base.startswith("observation 4"):
        ir = intersection_rectangle(R)
        outside = [v for v in R.nodes if not ir.contains(v)]
        empty = [name for name in ("u_lo", "u_hi", "w_lo", "w_hi")
                 if not any(rotated(v)[0 if name[0] == "u" else 1] == getattr(ir, name) for v in R.nodes)]
        parts = []
        if outside:
            parts.append(f"robots outside IR: {outside}")
        if empty:
            parts.append(f"IR = [{ir.u_lo}, {ir.u_hi}] x [{ir.w_lo}, {ir.w_hi}] in (u, w) = (x+y, x-y) has no robot "
                         f"on its side(s) {', '.join(empty)}")
        return "; ".join(parts)
    if claim.conclusion is not None and getattr(claim.conclusion, "__name__", "") == "partitive":
        auts = automorphisms(R)
        return ("no automorphism is partitive (" + "; ".join(
            f"{_aut_text(a)} {'is partitive' if is_partitive(a) else 'fixes a grid node'}" for a in auts) + ")")
    if claim.id == "remark rotation-weber":
        return f"the Weber nodes are {weber_nodes(R)}"
    if claim.id.startswith("remark i1-"):
        (m,) = minmax_nodes(R)
        occ = occupied_boundaries(R, Diamond(m, radius(R)))
        return (f"the MED centred at the min-max node {m} has robots only on the boundaries "
                f"{', '.join(b for b in BOUNDARY_NAMES if b in occ)}")
    return ""


def explain(v: Verdict, claim: Claim) -> str:
    """One sentence saying what a non-'holds' verdict means for this claim."""
    lo, hi = v.robots or (None, None)
    rng = f"{lo}-{hi} robots" if lo != hi else f"{lo} robots"
    d = v.detail if isinstance(v.detail, dict) else {}
    if v.verdict == "counterexample":
        R = v.counterexample
        small = "a smallest" if d.get("minimal") else "a"
        hyp = _hyp(claim)
        why = diagnose(claim, R)
        return (f"{small.capitalize()} counterexample has {R.n} robots in a box of side {mer_side(R)}: "
                + (f"it meets the hypothesis ({hyp}) and breaks the conclusion" if hyp else "it breaks the claim")
                + f"; {describe(R)}" + (f"; {why}" if why else "") + ".")
    if v.verdict == "vacuous":
        return (f"No configuration with {rng} inside a {v.box}x{v.box} box meets the hypothesis "
                f"({_hyp(claim) or claim.reading}), so the claim says nothing there.")
    if v.verdict == "witness":
        R = v.counterexample
        w = d.get("witness")
        small = "a smallest" if d.get("minimal") else "a (not proven smallest)"
        return (f"Existential claim, shown by {small} witness with {R.n} robots in a box of side "
                f"{mer_side(R)}; {describe(R)}" + (f"; witness: {json.dumps(w, default=str)}." if w else "."))
    if v.verdict == "no-witness":
        return f"No configuration with {rng} inside a {v.box}x{v.box} box is a witness."
    reason = d.get("reason") or "; ".join(v.notes) or "the method could not decide"
    return f"Undecided at box {v.box}: {reason}."


def _hyp(claim: Claim) -> str:
    """The hypothesis part of the reading ('' when the claim has none)."""
    r = claim.reading
    return r.split("=>")[0].strip() if "=>" in r else ""


# ---------------------------------------------------------------------------------------
# one claim
# ---------------------------------------------------------------------------------------
def show_verdict(claim: Claim, v: Verdict) -> None:
    click.echo(f"{claim.id}  (Section {claim.section}, {claim.kind})")
    click.echo(f"statement: {claim.statement}")
    click.echo(f"reading:   {claim.reading}")
    for n in claim.notes:
        click.echo(f"note:      {n}")
    if claim.alternatives:
        click.echo(f"other readings: {', '.join(claim.alternatives)}")
    lo, hi = v.robots or (0, 0)
    click.echo(f"bound:     box {v.box}x{v.box}, {lo}-{hi} robots on distinct nodes, method {v.method}")
    extra = []
    if v.configurations is not None:
        extra.append(f"{v.configurations} configurations examined")
    if v.hypothesis_met is not None:
        extra.append(f"hypothesis met by {v.hypothesis_met}")
    click.echo(f"verdict:   {v.verdict.upper()}  ({v.seconds:.2f} s{'; ' + ', '.join(extra) if extra else ''})")
    d = v.detail if isinstance(v.detail, dict) else {}
    if "enum" in d and "smt" in d:
        click.echo(f"methods:   enum {d['enum']['verdict']} ({d['enum']['seconds']:.2f} s), "
                   f"smt {d['smt']['verdict']} ({d['smt']['seconds']:.2f} s)"
                   + ("" if "unknown" in (d['enum']['verdict'], d['smt']['verdict']) else ": they agree"))
    for n in v.notes:
        click.echo(f"note:      {n}")
    if v.verdict == "unknown" and d.get("reason"):
        click.echo(f"why:       {d['reason']}")
    if v.counterexample is not None:
        R = v.counterexample
        what = "counterexample" if v.verdict == "counterexample" else "witness"
        click.echo(f"{what}: {R.n} robots, MER side {mer_side(R)}"
                   + (f" ({d['minimality']})" if d.get("minimality") else ""))
        click.echo(f"robots:    {' '.join(f'{x},{y}' for x, y in R.robots())}")
        if d.get("witness") is not None:
            click.echo(f"witness:   {json.dumps(d['witness'], default=str)}")
        click.echo(f"           {describe(R)}")
        click.echo("")
        click.echo(ascii_picture(R))
        click.echo(f"  ({LEGEND})")


def _cap_options(f):
    """--timeout, --memory and --solver (shared by `verify CLAIM` and `verify claims`)."""
    f = click.option("--solver", type=click.Choice(SOLVERS), default="z3", show_default=True,
                     help="SMT solver: z3, cvc5, or both on the same formulas (they must agree).")(f)
    f = click.option("--memory", type=click.IntRange(min=1), default=DEFAULT_MEMORY, show_default=True, metavar="MB",
                     help="Memory cap of a solver's check, in megabytes; past it the verdict is 'unknown' "
                          "(the JSON names the cap).")(f)
    f = click.option("--timeout", type=click.FloatRange(min=0, min_open=True), default=DEFAULT_TIMEOUT,
                     show_default=True, metavar="S",
                     help="Time cap in seconds of one claim's check by one solver (building, every query, the "
                          "shrinking) and of an enumeration; past it the verdict is 'unknown' (the JSON names the cap).")(f)
    return f


def _claim_options(f):
    f = click.option("--export", "export_dir", type=click.Path(file_okay=False), default=None,
                     help="Write the counterexample / witness as JSON and SVG into DIR.")(f)
    f = click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")(f)
    f = _cap_options(f)
    f = click.option("--robots", default=None, metavar="N|A-B", help="Number of robots, or an inclusive range.")(f)
    f = click.option("--method", type=click.Choice(METHODS), default="smt", show_default=True,
                     help="smt (the solver of --solver), enum (every configuration up to symmetry), or both (must agree).")(f)
    f = click.option("--box", type=int, default=None,
                     help="Side of the box (nodes); default 7, or 4 for the algorithm's claims.")(f)
    f = click.option("--scheduler", type=click.Choice(["async", "ssync", "fsync"]), default="async", show_default=True,
                     help="Algorithm claims (Lemmas 25-41, Theorem 3): the scheduler.")(f)
    f = click.option("--model", "model_name", default="gathering", show_default=True,
                     help="Algorithm claims: the model under verification (models/registry.py).")(f)
    f = click.option("--workers", type=click.IntRange(min=1), default=1, show_default=True,
                     help="Algorithm claims: worker processes.")(f)
    return f


def run_algorithm_command(cid: str, box, robots, scheduler, model_name, workers, as_json, export_dir) -> None:
    """``verify lemma 28 --robots 9 --box 5``: the model checker on every initial
    configuration of the box in the claim's class (verifier.sweep.check_algorithm_claim)."""
    from specs.claims_algorithm import ALGORITHM_CLAIMS

    from ..sweep import check_algorithm_claim

    claim = ALGORITHM_CLAIMS[cid]
    box = 4 if box is None else box
    rng = parse_robots(robots)
    if rng is not None and rng[0] != rng[1]:
        raise UserError("an algorithm claim takes a single number of robots (--robots 9)")
    n = rng[0] if rng else claim.min_robots
    if box < 1 or n < 1 or n > box * box:
        raise UserError(f"impossible bound: {n} robots on distinct nodes in a {box}x{box} box")
    try:
        from models.registry import load_model

        load_model(model_name, {})
    except Exception as exc:  # unknown model name
        raise UserError(f"cannot load model {model_name!r}: {exc}") from None
    res = check_algorithm_claim(cid, robots=n, box=box, scheduler=scheduler, model=model_name, workers=workers)
    path = None
    if export_dir and res.get("trace"):
        from ..export import export, load_export_input

        d = Path(export_dir)
        d.mkdir(parents=True, exist_ok=True)
        base = d / slug(cid)
        text = json.dumps(res["trace"], indent=1, sort_keys=True) + "\n"
        base.with_suffix(".json").write_text(text)
        inp = load_export_input(text)
        base.with_suffix(".svg").write_text(export(inp, "svg"))
        base.with_suffix(".tikz").write_text(export(inp, "tikz"))
        path = str(base.with_suffix(".json"))
    if as_json:
        out = {"claim": cid, "box": box, "method": "model-checker", "verdict": res["verdict"],
               "seconds": res["seconds"], "robots": n, "scheduler": scheduler, "model": model_name,
               "configurations": res["configurations"], "matching": res["matching"], "states": res["states"],
               "counterexample": ({"robots": res["counterexample"]["robots"], "message": res["counterexample"]["message"],
                                   "trace": res["trace"]} if res["counterexample"] else None),
               "statement": claim.statement, "reading": claim.reading, "exported": path}
        click.echo(json.dumps(out, sort_keys=True, default=str))
        return
    click.echo(f"{cid}: {claim.statement}")
    click.echo(f"reading:   {claim.reading}")
    click.echo(f"concerns:  {claim.concerns}; {n} robots in a {box}x{box} box, {scheduler}, model {model_name}")
    click.echo(f"checked:   {res['matching']} of {res['configurations']} initial configurations, {res['states']} states")
    click.echo(f"verdict:   {res['verdict']}  ({res['seconds']:.2f} s)")
    if res["counterexample"]:
        R = Configuration([tuple(p) for p in res["counterexample"]["robots"]])
        click.echo(f"initial configuration: {' '.join(f'{x},{y}' for x, y in R.robots())}")
        click.echo(ascii_picture(R))
        click.echo(f"violation: {res['counterexample']['message']} "
                   f"({len(res['trace']['events'])} events; confirmed by replay)")
    if path:
        click.echo(f"exported:  {path} (and .svg, .tikz; verify replay {path})")


def make_claim_command(word: str) -> click.Command:
    @click.command(name=word)
    @click.argument("number")
    @_claim_options
    def command(number, box, method, robots, timeout, as_json, export_dir, scheduler, model_name, workers, solver,
                memory):
        from specs.claims_algorithm import ALGORITHM_CLAIMS

        cid = " ".join(f"{word} {number}".lower().split())
        if cid in ALGORITHM_CLAIMS:
            run_algorithm_command(cid, box, robots, scheduler, model_name, workers, as_json, export_dir)
            return
        box = 7 if box is None else box
        try:
            claim = get_claim(f"{word} {number}")
        except UnknownClaim:
            raise UserError(f"unknown claim '{word} {number}'; 'verify claims' lists the registered ones") from None
        rng = parse_robots(robots)
        validate_box(box, rng)
        validate_enum_size([claim], box, method, rng)
        v = run_check(claim, box, method, rng, timeout, progress=not as_json, solver=solver, memory=memory)
        path = write_counterexample(v, claim, Path(export_dir)) if export_dir else None
        if as_json:
            out = v.to_json()
            out["statement"] = claim.statement
            out["reading"] = claim.reading
            out["exported"] = path
            click.echo(json.dumps(out, sort_keys=True, default=str))
            return
        show_verdict(claim, v)
        if path:
            click.echo(f"exported:  {path} (and .svg)")

    command.__doc__ = (f"Check {word} NUMBER of the paper in a bounded box.\n\nNUMBER as the paper "
                       f"numbers it ('12', '2.1'), with a reading suffix ('23/b') or a remark name "
                       f"('i4-shape'); 'verify claims' lists them.")
    command.help = command.__doc__
    return command


CLAIM_COMMANDS = [make_claim_command(w) for w in KIND_WORDS]


# ---------------------------------------------------------------------------------------
# every claim
# ---------------------------------------------------------------------------------------
def run_label(method: str, box: int, robots) -> str:
    return f"{method} box {box}" + (f" robots {robots[0]}-{robots[1]}" if robots else "")


def load_records(path: Path) -> list[dict]:
    if not path.exists():
        return []
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError):
        return []
    return list(data.get("records", [])) if isinstance(data, dict) else []


def record_of(claim: Claim, v: Verdict, run: str, requested, cx_file: str | None) -> dict:
    d = v.detail if isinstance(v.detail, dict) else {}
    return {
        "claim": claim.id,
        "section": claim.section,
        "statement": claim.statement,
        "reading": claim.reading,
        "box": v.box,
        "method": v.method,
        "run": run,
        "robots_requested": list(requested) if requested else None,
        "robots": list(v.robots) if v.robots else None,
        "verdict": v.verdict,
        "seconds": round(v.seconds, 3),
        "configurations": v.configurations,
        "hypothesis_met": v.hypothesis_met,
        "counterexample": [[x, y] for x, y in v.counterexample.robots()] if v.counterexample else None,
        "counterexample_file": cx_file,
        "smallest": {k: d[k] for k in ("n", "mer_side", "minimal") if k in d} or None,
        "witness": d.get("witness"),
        "reason": d.get("reason"),
        "error": None,
        "explanation": explain(v, claim) if v.verdict != "holds" else None,
        "notes": v.notes,
    }


def merge_record(rec: dict, out: Path) -> None:
    """Put one record into OUT/claims-by-box.json (replacing the same claim and run) and rewrite
    claims.md; the file is re-read under a lock each time, so runs in parallel do not lose
    each other's records."""
    import fcntl
    import hashlib
    import tempfile

    tag = hashlib.sha1(str(out.resolve()).encode()).hexdigest()[:12]
    with open(Path(tempfile.gettempdir()) / f"minmax-claims-{tag}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        records = [r for r in load_records(out / RUNS_JSON)
                   if not (r["run"] == rec["run"] and r["claim"] == rec["claim"])]
        write_results(records + [rec], out)


def write_results(records: list[dict], out: Path) -> None:
    order = {cid: i for i, cid in enumerate(all_claims())}
    records.sort(key=lambda r: (order.get(r["claim"], 10**6), r["run"]))
    _atomic_write(out / RUNS_JSON, json.dumps({"records": records}, indent=1, sort_keys=True, default=str) + "\n")
    _atomic_write(out / RUNS_MD, render_markdown(records))


def render_markdown(records: list[dict]) -> str:
    claims = all_claims()
    runs = sorted({r["run"] for r in records}, key=lambda s: (s.split()[0] != "enum", s))
    by = {(r["claim"], r["run"]): r for r in records}
    lines = ["# Verdicts of the paper's configuration claims", "",
             "Generated by `verify claims --box B --method M` (one column per run). Each verdict comes from a "
             "check that can fail: enumeration of every configuration of the box up to the grid's symmetries "
             "(`enum`), the z3 encoding (`smt`), or both required to agree (`both`). Counterexamples are the "
             "smallest found (fewest robots, then smallest box) and are re-checked with the Python definitions; "
             "JSON and SVG files under `counterexamples/`. Robot counts start at each claim's `min_robots`.", ""]
    sections: dict[str, list[Claim]] = {}
    for c in claims.values():
        if any((c.id, run) in by for run in runs):
            sections.setdefault(c.section, []).append(c)
    for sec in sorted(sections, key=lambda s: [int(p) for p in s.split(".")]):
        lines += [f"## {SECTION_TITLES.get(sec, 'Section ' + sec)}", ""]
        lines.append("| claim | statement | " + " | ".join(runs) + " |")
        lines.append("|---|---|" + "---|" * len(runs))
        for c in sections[sec]:
            cells = []
            for run in runs:
                r = by.get((c.id, run))
                if r is None:
                    cells.append("")
                    continue
                cell = f"{r['verdict']} ({r['seconds']:.1f} s)"
                if r["verdict"] not in ("holds",):
                    cell = f"**{r['verdict']}** ({r['seconds']:.1f} s)"
                cells.append(cell)
            lines.append(f"| {c.id} | {c.statement.replace('|', '/')} | " + " | ".join(cells) + " |")
        lines.append("")
    lines += ["## Every verdict other than 'holds'", ""]
    from ..symmetry import canonical_form

    for cid in claims:
        recs = [r for r in records if r["claim"] == cid and r["verdict"] != "holds"]
        if not recs:
            continue
        c = claims[cid]
        lines += [f"### {cid}", "", f"*{c.statement}*  ", f"Reading: {c.reading}", ""]
        drawn: dict = {}
        recs.sort(key=lambda r: runs.index(r["run"]) if r["run"] in runs else 99)
        for r in recs:
            fig = ""
            text = r.get("explanation") or ""
            if r["counterexample"]:
                R = Configuration([tuple(p) for p in r["counterexample"]])
                key = canonical_form(R)
                if key not in drawn:
                    drawn[key] = len(drawn) + 1
                    fig = f" (figure {cid} #{drawn[key]} below)"
                else:
                    fig = ""
                    text = (f"The same {r['verdict']} as figure #{drawn[key]} (up to the grid's symmetries)"
                            + (", a smallest one." if (r.get("smallest") or {}).get("minimal") else "."))
            err = f" **Checker error:** {r['error']}." if r.get("error") else ""
            lines.append(f"- **{r['run']}: {r['verdict']}**{fig}. {text}{err}")
        lines.append("")
        shown: set = set()
        for r in recs:
            if not r["counterexample"]:
                continue
            R = Configuration([tuple(p) for p in r["counterexample"]])
            key = canonical_form(R)
            if key in shown:
                continue
            shown.add(key)
            lines += ["```", f"{cid} #{drawn[key]} ({r['run']}): robots {' '.join(f'{x},{y}' for x, y in R.robots())}",
                      picture(R), f"({LEGEND})", "```"]
            if r.get("counterexample_file"):
                f = r["counterexample_file"]
                lines.append(f"Files: `{os.path.relpath(f, 'results') if f.startswith('results') else f}` (and `.svg`).")
            lines.append("")
    return "\n".join(lines) + "\n"


def rerender(out: Path) -> int:
    """Recompute every record's explanation from its stored counterexample and rewrite
    claims-by-box.json / claims-by-box.md (after a change of the wording; verdicts are not recomputed)."""
    records = load_records(out / RUNS_JSON)
    registry = all_claims()
    for r in records:
        c = registry.get(r["claim"])
        if c is None or r["verdict"] == "holds":
            continue
        R = Configuration([tuple(p) for p in r["counterexample"]]) if r["counterexample"] else None
        detail = {"minimal": (r.get("smallest") or {}).get("minimal"), "witness": r.get("witness"),
                  "reason": r.get("reason")}
        v = Verdict(claim=c.id, box=r["box"], method=r["method"], verdict=r["verdict"], seconds=r["seconds"],
                    counterexample=R, detail=detail, robots=tuple(r["robots"]) if r["robots"] else None,
                    notes=list(r.get("notes") or []))
        r["explanation"] = explain(v, c)
    write_results(records, out)
    return len(records)


@click.command(name="claims")
@click.option("--box", type=int, default=None, help="Run every entry at this box and write the results.")
@click.option("--method", type=click.Choice(METHODS), default="smt", show_default=True)
@click.option("--robots", default=None, metavar="N|A-B", help="Number of robots, or an inclusive range.")
@_cap_options
@click.option("--only", "only", multiple=True, metavar="ID",
              help="Run only these entries (repeatable), e.g. --only 'lemma 12'.")
@click.option("--render-only", is_flag=True, help="Only rewrite the explanations and claims-by-box.md from claims-by-box.json.")
@click.option("--resume", is_flag=True, help="Skip the entries this run (same method, box, robots) already decided.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), default="results", show_default=True,
              help="Directory of claims-by-box.json, claims-by-box.md and counterexamples/.")
def claims(box, method, robots, only, render_only, resume, out_dir, timeout, memory, solver):
    """List every registered claim, or (with --box) check them all and write the results.

    Results are merged into OUT/claims-by-box.json and OUT/claims-by-box.md after every entry (a record
    per claim and run; an interrupted run keeps what is done), counterexamples go to
    OUT/counterexamples/."""
    registry = all_claims()
    if render_only:
        n = rerender(Path(out_dir))
        click.echo(f"rewrote {n} records' explanations and {Path(out_dir) / RUNS_MD}")
        return
    if box is None:
        from specs.claims_algorithm import ALGORITHM_CLAIMS

        for c in registry.values():
            click.echo(f"{c.id:32s} {c.statement}")
        for c in ALGORITHM_CLAIMS.values():
            click.echo(f"{c.id:32s} {c.statement} [model checker]")
        return
    rng = parse_robots(robots)
    validate_box(box, rng)
    selected = list(registry.values())
    if only:
        try:
            selected = [get_claim(i) for i in only]
        except UnknownClaim as exc:
            raise UserError(str(exc.args[0])) from None
    validate_enum_size(selected, box, method, rng)
    if method in ("smt", "both"):
        from ..checkers import smt_available

        if not smt_available():
            raise UserError("the SMT checker (verifier.smt) is not available; use --method enum")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    run = run_label(method, box, rng)
    if resume:
        done = {r["claim"] for r in load_records(out / RUNS_JSON)
                if r["run"] == run and r["verdict"] != "unknown" and not r.get("error")}
        selected = [c for c in selected if c.id not in done]
        click.echo(f"resuming {run}: {len(done)} entries already done, {len(selected)} to go")
    failures = []
    t0 = time.monotonic()
    written = 0
    c = None
    try:
        for i, c in enumerate(selected, 1):
            lo, hi = robot_range(c, box, rng)
            if lo > hi:
                click.echo(f"[{i:2d}/{len(selected)}] {c.id:30s} skipped: needs at least {c.min_robots} robots, "
                           f"the bound allows {rng[1] if rng else box * box}")
                continue
            try:
                v = check(c, box, method=method, robots=rng, timeout=timeout, progress=True, solver=solver,
                          memory=memory)
                err = None
            except (MethodDisagreement, EncodingBug, SolverDisagreement) as exc:
                err = str(exc)
                v = Verdict(claim=c.id, box=box, method=method, verdict="unknown", seconds=0.0,
                            robots=(lo, hi), detail={"reason": f"checker error: {err}"})
                failures.append(err)
                click.secho(f"CHECKER DISAGREEMENT / ENCODING BUG: {err}", fg="red", bold=True, err=True)
            cx = write_counterexample(v, c, out / "counterexamples", rng) if v.counterexample is not None else None
            rec = record_of(c, v, run, rng, cx)
            rec["error"] = err
            merge_record(rec, out)
            written += 1
            mark = "" if v.verdict == "holds" else "  <--"
            click.echo(f"[{i:2d}/{len(selected)}] {c.id:30s} {v.verdict:15s} {v.seconds:8.2f} s{mark}")
    except KeyboardInterrupt:
        raise Interrupted(f"stopped at {c.id if c else 'the start'}; the {written} entries checked before it "
                          f"are in {out / RUNS_JSON}") from None
    click.echo(f"wrote {out / RUNS_JSON} and {out / RUNS_MD} ({time.monotonic() - t0:.1f} s)")
    if failures:
        raise CheckerBug(f"{len(failures)} entries: " + " | ".join(failures))
