"""``verify lemma 12 --box 9`` (and theorem / corollary / observation / definition / remark)
and ``verify claims [--box B]``: check the registered claims in a bounded box.

Exit status: 0 whatever the verdict; 2 for bad input (one line); 3 when the two methods
disagree or an SMT model is not confirmed by the Python definitions (a loud error naming
both verdicts: a bug of one of the checkers, never a verdict).
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import click

from ..paper.analysis import picture
from ..claims.dispatch import (DEFAULT_MEMORY, DEFAULT_TIMEOUT, MAX_BOX, METHODS, SOLVERS, MethodDisagreement,
                               SMTUnavailable, check, mer_side, robot_range)
from ..paper.configuration import Configuration
from ..claims.registry import Claim, UnknownClaim
from ..claims.verdict import EncodingBug, SolverDisagreement, Verdict
from ..claims import interrupts
from ..claims.interrupts import Interrupted
from ..report.catalogue import (algorithm_claim, algorithm_claims, all_claims, get_claim, is_algorithm_claim,
                                 unknown_claim_hint)
from ..report.results import (DEFAULT_RESULTS, LEGEND, RUNS_JSON, RUNS_MD, box_record, describe, merge_box_record, read_records,
                              rerender_box, run_label, write_box_counterexample, write_trace_files)
from ..report.suite import trace_fails
from ..report.cluster_runs import CLAIM_SOURCE, check_box_entry, claims_on_executor
from ..modelcheck.select import DEFAULT_ENGINE, ENGINES
from .params import (SCHEDULER, SCRATCH_DIR, CheckerBug, UserError, cluster_option, export_option, open_executor,
                     parse_robots)

KIND_WORDS = ("lemma", "theorem", "corollary", "observation", "definition", "remark")


# ---------------------------------------------------------------------------------------
# option parsing
# ---------------------------------------------------------------------------------------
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
    from ..paper import enumeration as en

    worst = 0
    for c in claims:
        lo, hi = robot_range(c, box, robots)
        if lo <= hi:
            worst = max(worst, en.total_to_scan(box, lo, hi))
    if worst > ENUM_SCAN_LIMIT:
        raise UserError(f"enumeration at box {box} would look at {worst:.2e} sets; give a smaller --robots range "
                        f"or use --method smt")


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


def ascii_picture(R: Configuration) -> str:
    return picture(R)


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
        for part in (claim.failing_parts(R) if v.verdict == "counterexample" else []):
            click.echo(f"fails:     {part['part']}: {part['text']}")
        if d.get("witness") is not None:
            click.echo(f"witness:   {json.dumps(d['witness'], default=str)}")
        click.echo(f"           {describe(R)}")
        click.echo("")
        click.echo(ascii_picture(R))
        click.echo(f"  ({LEGEND})")


def _cap_option_list() -> list:
    """--timeout, --memory and --solver, in the order --help lists them (shared by
    `verify CLAIM` and `verify claims`)."""
    return [
        click.option("--timeout", type=click.FloatRange(min=0, min_open=True), default=DEFAULT_TIMEOUT,
                     show_default=True, metavar="S",
                     help="Time cap in seconds of one claim's check by one solver (building, every query, the "
                          "shrinking) and of an enumeration; past it the verdict is 'unknown' (the JSON names the cap)."),
        click.option("--memory", type=click.IntRange(min=1), default=DEFAULT_MEMORY, show_default=True, metavar="MB",
                     help="Memory cap of a solver's check, in megabytes; past it the verdict is 'unknown' "
                          "(the JSON names the cap)."),
        click.option("--solver", type=click.Choice(SOLVERS), default="z3", show_default=True,
                     help="SMT solver: z3, cvc5, or both on the same formulas (they must agree)."),
    ]


def _cap_options(f):
    """Apply :func:`_cap_option_list` to a command."""
    for opt in reversed(_cap_option_list()):
        f = opt(f)
    return f


def _claim_options(f):
    """The options of ``verify lemma N`` (and the other kinds), in the order --help lists them
    (decorators apply last first)."""
    options = [
        click.option("--box", type=int, default=None,
                     help="Side of the box (nodes); default 7, or 4 for an algorithm claim."),
        click.option("--robots", default=None, metavar="N|A-B",
                     help="Number of robots, or an inclusive range."),
        click.option("--method", type=click.Choice(METHODS), default="smt", show_default=True,
                     help="smt (the solver of --solver), enum (every configuration up to symmetry), or both (must agree)."),
        *_cap_option_list(),
        click.option("--scheduler", type=SCHEDULER, default="async", show_default=True, help="The scheduler."),
        click.option("--model", "model_name", default="gathering", show_default=True,
                     help="The model under verification (models/registry.py)."),
        click.option("--workers", type=click.IntRange(min=1), default=1, show_default=True,
                     help="Worker processes."),
        cluster_option(),
        click.option("--engine", type=click.Choice(ENGINES), default=DEFAULT_ENGINE, show_default=True,
                     help="Model-checking engine: fast, or reference (the original checker; same verdicts)."),
        click.option("--max-states", type=click.IntRange(min=1), default=200_000, show_default=True,
                     help="States explored per initial configuration; past it that configuration is 'unknown'."),
        click.option("--json", "as_json", is_flag=True, help="Print one JSON object."),
        export_option("the counterexample / witness (JSON and SVG; a trace also as TikZ)"),
    ]
    for opt in reversed(options):
        f = opt(f)
    return f


def run_algorithm_command(cid: str, box, robots, scheduler, model_name, workers, as_json, export_dir,
                          cluster: str | None = None, engine: str = "fast", max_states: int = 200_000) -> None:
    """``verify lemma 28 --robots 9 --box 5``: the model checker on every initial
    configuration of the box in the claim's class (verifier.modelcheck.sweep.check_algorithm_claim;
    ``--robots A-B`` a range of robot counts)."""
    from ..modelcheck.sweep import check_algorithm_claim, check_algorithm_claims, robots_text

    claim = algorithm_claim(cid)
    box = 4 if box is None else box
    rng = parse_robots(robots) or (claim.min_robots, claim.min_robots)
    if box < 1 or rng[0] > box * box:
        raise UserError(f"impossible bound: {rng[0]} robots on distinct nodes in a {box}x{box} box")
    rng = (rng[0], min(rng[1], box * box))
    n = rng[0] if rng[0] == rng[1] else rng
    try:
        from models.registry import load_model

        load_model(model_name, {})
    except Exception as exc:  # unknown model name
        raise UserError(f"cannot load model {model_name!r}: {exc}") from None
    beside = claim.liveness_claim()
    kw = dict(robots=n, box=box, scheduler=scheduler, model=model_name, engine=engine, max_states=max_states)
    if cluster:  # the configurations spread over the cluster, the claims sent by name
        with open_executor(workers, cluster) as ex:
            kw.update(executor=ex, claim_source=CLAIM_SOURCE)
            res = check_algorithm_claim(claim, **kw)
            res_b = check_algorithm_claim(beside, **kw) if beside is not None else None
    elif workers > 1 or beside is None:
        res = check_algorithm_claim(claim, workers=workers, **kw)
        res_b = check_algorithm_claim(beside, workers=workers, **kw) if beside is not None else None
    else:  # the claim and its liveness part in one pass, as verify all does
        both = check_algorithm_claims([claim, beside], **kw)
        res, res_b = both[claim.id], both[beside.id]
        res["seconds"] = res_b["seconds"] = res["batch_seconds"]
    path = None
    if export_dir and res.get("trace"):
        path = write_trace_files(cid, res["trace"], Path(export_dir))
    path_b = None
    if export_dir and res_b is not None and res_b.get("trace"):
        path_b = write_trace_files(beside.id, res_b["trace"], Path(export_dir))

    def cx_json(r):
        return ({"robots": r["counterexample"]["robots"], "message": r["counterexample"]["message"],
                 "trace": r["trace"]} if r["counterexample"] else None)

    if as_json:
        out = {"claim": cid, "box": box, "method": "model-checker", "verdict": res["verdict"],
               "seconds": res["seconds"], "robots": n, "scheduler": scheduler, "model": model_name, "engine": engine,
               "max_states": max_states, "class": claim.cls, "enumerated": res.get("enumerated"),
               "configurations": res["configurations"], "matching": res["matching"], "states": res["states"],
               "incomplete": res.get("incomplete"),
               "counterexample": cx_json(res),
               "statement": claim.statement, "reading": claim.reading, "exported": path,
               "fails": trace_fails(res["trace"]) if res["counterexample"] else None,
               "beside": ({"claim": beside.id, "property": ", ".join(beside.builtin), "reading": beside.reading,
                           "verdict": res_b["verdict"], "counterexample": cx_json(res_b), "exported": path_b,
                           "fails": trace_fails(res_b["trace"]) if res_b["counterexample"] else None}
                          if res_b is not None else None)}
        click.echo(json.dumps(out, sort_keys=True, default=str))
        return
    click.echo(f"{cid}: {claim.statement}")
    click.echo(f"reading:   {claim.reading}")
    click.echo(f"concerns:  {claim.concerns}; {robots_text(n)} robots in a {box}x{box} box, {scheduler}, "
               f"model {model_name}, engine {engine}, at most {max_states} states per configuration")
    click.echo(f"checked:   {res['matching']} of {res['configurations']} initial configurations ({res.get('enumerated')}), "
               f"{res['states']} states" + (f"; {res['incomplete']} past the state bound" if res.get("incomplete") else ""))
    click.echo(f"verdict:   {res['verdict']}  ({res['seconds']:.2f} s)")
    if res["counterexample"]:
        R = Configuration([tuple(p) for p in res["counterexample"]["robots"]])
        click.echo(f"initial configuration: {' '.join(f'{x},{y}' for x, y in R.robots())}")
        click.echo(ascii_picture(R))
        click.echo(f"violation: {res['counterexample']['message']} "
                   f"({len(res['trace']['events'])} events; confirmed by replay)")
    if path:
        click.echo(f"exported:  {path} (and .svg, .tikz, .html; verify replay {path})")
    if res_b is not None:
        click.echo(f"liveness:  {res_b['verdict']}  (checked beside the verdict: every fair execution reaches a final "
                   f"configuration, the checker's property {', '.join(beside.builtin)})")
        if res_b["counterexample"]:
            R = Configuration([tuple(p) for p in res_b["counterexample"]["robots"]])
            click.echo(f"           from {' '.join(f'{x},{y}' for x, y in R.robots())}: "
                       f"{res_b['counterexample']['message']} ({len(res_b['trace']['events'])} events; confirmed by replay)")
        if path_b:
            click.echo(f"exported:  {path_b} (and .svg, .tikz, .html; verify replay {path_b})")


FAMILY_OPTIONS = {
    "configuration": ("method", "timeout", "memory", "solver"),
    "algorithm": ("scheduler", "model_name", "workers", "cluster", "engine", "max_states"),
}
"""The options that apply to one family of claims only (the others apply to both)."""

FAMILY_WORDS = {
    "configuration": "configuration claims (enumeration or z3)",
    "algorithm": "algorithm claims (Lemmas 25-41, Theorem 3: the model checker)",
}


def claim_family(claim_id: str) -> str | None:
    """``algorithm``, ``configuration``, or None for an id that is not registered."""
    if is_algorithm_claim(claim_id):
        return "algorithm"
    try:
        get_claim(claim_id)
    except UnknownClaim:
        return None
    return "configuration"


def refuse_other_family(ctx: click.Context, claim_id: str, family: str) -> None:
    """A one-line error for an option of the other family given on the command line."""
    from click.core import ParameterSource

    other = "algorithm" if family == "configuration" else "configuration"
    given = [p for p in FAMILY_OPTIONS[other]
             if ctx.get_parameter_source(p) in (ParameterSource.COMMANDLINE, ParameterSource.ENVIRONMENT)]
    if given:
        opt = "--" + given[0].replace("model_name", "model")
        mine = ", ".join("--" + p.replace("model_name", "model") for p in FAMILY_OPTIONS[family])
        raise UserError(f"{opt} applies to {FAMILY_WORDS[other]}; {claim_id} is one of the {FAMILY_WORDS[family]}, "
                        f"whose own options are {mine} (see 'verify {claim_id} --help')")


class ClaimCommand(click.Command):
    """``verify lemma NUMBER``: its --help lists the options that apply to the claim named
    first (when NUMBER is given), then those of the other family; without NUMBER, the options
    of configuration claims first."""

    def parse_args(self, ctx, args):
        try:
            number = self.make_parser(ctx).parse_args(args=list(args))[0].get("number")
        except Exception:  # a usage error is reported by the real parse below
            number = None
        ctx.meta["claim_id"] = f"{self.name} {number}" if number else None
        return super().parse_args(ctx, args)

    def format_options(self, ctx, formatter):
        cid = ctx.meta.get("claim_id")
        family = claim_family(cid) if cid else None
        first = family or "configuration"
        second = "algorithm" if first == "configuration" else "configuration"
        records = {"configuration": [], "algorithm": [], "both": []}
        for p in self.get_params(ctx):
            rec = p.get_help_record(ctx) if isinstance(p, click.Option) else None
            if rec is None:
                continue
            fam = next((f for f, names in FAMILY_OPTIONS.items() if p.name in names), "both")
            records[fam].append(rec)
        title = (f"Options for {cid}, one of the {FAMILY_WORDS[first]}" if family
                 else f"Options for {FAMILY_WORDS[first]}")
        with formatter.section(title):
            formatter.write_dl(records[first] + records["both"])
        title = (f"Options of {FAMILY_WORDS[second]}, refused for {cid}" if family
                 else f"Options for {FAMILY_WORDS[second]}")
        with formatter.section(title):
            formatter.write_dl(records[second])


def make_claim_command(word: str) -> click.Command:
    @click.command(name=word, cls=ClaimCommand)
    @click.argument("number")
    @_claim_options
    @click.pass_context
    def command(ctx, number, box, method, robots, timeout, as_json, export_dir, scheduler, model_name, workers, solver,
                memory, cluster, engine, max_states):
        cid = " ".join(f"{word} {number}".lower().split())
        family = claim_family(cid)
        if family is None:
            raise UserError(unknown_claim_hint(cid))
        refuse_other_family(ctx, cid, family)
        if family == "algorithm":
            run_algorithm_command(cid, box, robots, scheduler, model_name, workers, as_json, export_dir, cluster, engine,
                                  max_states)
            return
        box = 7 if box is None else box
        claim = get_claim(cid)
        rng = parse_robots(robots)
        validate_box(box, rng)
        validate_enum_size([claim], box, method, rng)
        v = run_check(claim, box, method, rng, timeout, progress=not as_json, solver=solver, memory=memory)
        path = write_box_counterexample(v, claim, Path(export_dir)) if export_dir else None
        if as_json:
            out = v.to_json()
            out["statement"] = claim.statement
            out["reading"] = claim.reading
            out["exported"] = path
            out["fails"] = claim.failing_parts(v.counterexample) if v.verdict == "counterexample" else None
            click.echo(json.dumps(out, sort_keys=True, default=str))
            return
        show_verdict(claim, v)
        if path:
            click.echo(f"exported:  {path} (and .svg)")

    command.__doc__ = (f"Check {word} NUMBER of the paper in a bounded box.\n\nNUMBER as the paper "
                       f"numbers it ('12', '2.1'), with a reading suffix ('23/b') or a remark name "
                       f"('i4-shape'); 'verify claims' lists them.  'verify {word} NUMBER --help' lists "
                       f"the options of that claim first.")
    command.help = command.__doc__
    return command


CLAIM_COMMANDS = [make_claim_command(w) for w in KIND_WORDS]


# ---------------------------------------------------------------------------------------
# every claim
# ---------------------------------------------------------------------------------------
@click.command(name="claims")
@click.option("--box", type=int, default=None, help="Run every entry at this box and write the results.")
@click.option("--method", type=click.Choice(METHODS), default="smt", show_default=True)
@click.option("--robots", default=None, metavar="N|A-B", help="Number of robots, or an inclusive range.")
@_cap_options
@click.option("--only", "only", multiple=True, metavar="ID",
              help="Run only these entries (repeatable), e.g. --only 'lemma 12'.")
@click.option("--render-only", is_flag=True, help="Only rewrite the explanations and claims-by-box.md from claims-by-box.json.")
@click.option("--resume", is_flag=True, help="Skip the entries this run (same method, box, robots) already decided.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), default=None,
              help=f"Directory of claims-by-box.json, claims-by-box.md and counterexamples/ "
                   f"[default: ./{SCRATCH_DIR}].")
@click.option("--write-results", is_flag=True,
              help="Write into the repository's committed results/ (what regenerates results/claims-by-box.*).")
@cluster_option()
@click.option("--workers", type=click.IntRange(min=1), default=1, show_default=True,
              help="Worker processes of --cluster local.")
def claims(box, method, robots, only, render_only, resume, out_dir, write_results, timeout, memory, solver, cluster,
           workers):
    """List every registered claim, or (with --box) check them all and write the results.

    Results are merged into OUT/claims-by-box.json and OUT/claims-by-box.md after every entry (a record
    per claim and run; an interrupted run keeps what is done), counterexamples go to
    OUT/counterexamples/.  OUT is ./verify-out unless --out or --write-results says otherwise:
    an exploratory run never touches the committed results/."""
    if write_results and out_dir is not None:
        raise UserError("give --out DIR or --write-results, not both")
    if workers > 1 and cluster != "local":
        raise UserError("--workers K is the size of --cluster local here (the claims run one after another without it)")
    out_dir = str(DEFAULT_RESULTS) if write_results else (out_dir or SCRATCH_DIR)
    registry = all_claims()
    if render_only:
        n = rerender_box(Path(out_dir))
        click.echo(f"rewrote {n} records' explanations and {Path(out_dir) / RUNS_MD}")
        return
    if box is None:
        for c in registry.values():
            click.echo(f"{c.id:32s} {c.statement}")
        for c in algorithm_claims().values():
            click.echo(f"{c.id:32s} {c.statement} [model checker]")
        return
    rng = parse_robots(robots)
    validate_box(box, rng)
    selected = list(registry.values())
    if only:
        selected = []
        for i in only:
            cid = " ".join(i.lower().split())
            family = claim_family(cid)
            if family is None:
                raise UserError(unknown_claim_hint(cid))
            if family == "algorithm":
                raise UserError(f"{cid} is an algorithm claim, checked by the model checker: 'verify claims --box B' "
                                f"runs the configuration claims only; run it with 'verify {cid} --robots 9 --box 4' "
                                f"or 'verify all --family algorithm --only \"{cid}\"'")
            selected.append(get_claim(cid))
    validate_enum_size(selected, box, method, rng)
    if method in ("smt", "both"):
        from ..claims.dispatch import smt_available

        if not smt_available():
            raise UserError("the SMT checker (verifier.claims.smt) is not available; use --method enum")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    run = run_label(method, box, rng)
    if resume:
        done = {r["claim"] for r in read_records(out / RUNS_JSON)
                if r["run"] == run and r["verdict"] != "unknown" and not r.get("error")}
        selected = [c for c in selected if c.id not in done]
        click.echo(f"resuming {run}: {len(done)} entries already done, {len(selected)} to go")
    failures = []
    t0 = time.monotonic()
    written = 0
    c = None
    runnable = [c for c in selected if robot_range(c, box, rng)[0] <= robot_range(c, box, rng)[1]]
    position = {c.id: i for i, c in enumerate(selected, 1)}
    executor = open_executor(workers, cluster) if cluster else None
    if executor is not None:  # one task per claim, the verdicts taken in the order of the claims
        remote = claims_on_executor(executor, runnable, box, method, rng, timeout, memory, solver)
        outcomes = (next(remote) if c in runnable else (c, None, None) for c in selected)
    else:
        outcomes = ((c, *check_box_entry(c, box, method, rng, timeout, memory, solver, progress=True))
                    if c in runnable else (c, None, None) for c in selected)
    try:
        for c, v, err in outcomes:
            i = position[c.id]
            if v is None:
                click.echo(f"[{i:2d}/{len(selected)}] {c.id:30s} skipped: needs at least {c.min_robots} robots, "
                           f"the bound allows {rng[1] if rng else box * box}")
                continue
            if err is not None:
                failures.append(err)
                click.secho(f"CHECKER DISAGREEMENT / ENCODING BUG: {err}", fg="red", bold=True, err=True)
            cx = write_box_counterexample(v, c, out / "counterexamples", rng) if v.counterexample is not None else None
            rec = box_record(c, v, run, rng, cx)
            rec["error"] = err
            merge_box_record(rec, out)
            written += 1
            mark = "" if v.verdict == "holds" else "  <--"
            click.echo(f"[{i:2d}/{len(selected)}] {c.id:30s} {v.verdict:15s} {v.seconds:8.2f} s{mark}")
    except (KeyboardInterrupt, Exception) as exc:
        if not isinstance(exc, KeyboardInterrupt) and not interrupts.seen():
            raise
        # an interrupt, also one that surfaced as another error (inside a z3 call through ctypes)
        raise Interrupted(f"stopped at {c.id if c else 'the start'}; the {written} entries checked before it "
                          f"are in {out / RUNS_JSON}") from None
    finally:
        if executor is not None:
            executor.close()
    click.echo(f"wrote {out / RUNS_JSON} and {out / RUNS_MD} ({time.monotonic() - t0:.1f} s)")
    if failures:
        raise CheckerBug(f"{len(failures)} entries: " + " | ".join(failures))
