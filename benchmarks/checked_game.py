"""Ask every algorithm what the model checker asked of each failing configuration of committed
sweeps: does ANY algorithm gather it on a min-max node within the radius, with multiplicities
only where the robots gather (unless C(0) has a rotation)?  (`verify endgame CONFIG --checked`,
:func:`verifier.modelcheck.endgame.checked_question`.)

    python benchmarks/checked_game.py SWEEP.jsonl[.gz] [...] --out DIR [--scheduler pairs]
        [--max-states 400000] [--timeout 3600] [--only-uncertified]

Each violating line (``--only-uncertified``: only those whose category is "no certificate,
Gathering() fails") is decided once (a configuration met in several sweeps is asked once) and
written to DIR/checked-game.jsonl as it is answered, so an interrupted run resumes where it
stopped; DIR/checked-game.md tabulates the answers.  A ``no`` (under SSYNC or a sub-scheduler of
it, ``pairs`` by default) means no algorithm of the paper's model keeps every property the
checker demands, so no change of Gathering() can pass there; ``yes`` under ``pairs`` says
nothing about SSYNC or ASYNC; ``unknown``: a bound was hit."""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from pathlib import Path

from verifier.modelcheck import endgame as eg
from verifier.modelcheck.sweep import open_text
from verifier.paper.configuration import parse_config

UNCERTIFIED = "no certificate, Gathering() fails"


def failing_lines(paths: list[str], only_uncertified: bool) -> list[tuple[str, dict]]:
    """(sweep name, line) for every violating line, each configuration once, in the order given."""
    out, seen = [], set()
    for path in paths:
        with open_text(path) as fh:
            for raw in fh:
                if not raw.strip():
                    continue
                ln = json.loads(raw)
                if ln.get("verdict") != "violation" or ln["config"] in seen:
                    continue
                if only_uncertified and (ln.get("category") or {}).get("certificate") != UNCERTIFIED:
                    continue
                seen.add(ln["config"])
                out.append((Path(path).name, ln))
    return out


def ask(line: dict, scheduler: str, max_states: int, timeout_s: float) -> dict:
    """The checked question of one line, decided: a JSON record."""
    q = eg.checked_question(parse_config(line["config"]), scheduler)
    t0 = time.perf_counter()
    v = eg.decide(q, max_states=max_states, timeout_s=timeout_s, engine=False)
    return {"config": line["config"], "class": line.get("class"), "violations": sorted(line.get("violations", {})),
            "category": (line.get("category") or {}).get("certificate"), "scheduler": scheduler,
            "targets": [list(t) for t in q.targets], "budget": q.robots[0][2],
            "multiplicity_on_target": q.multiplicity_on_target, "answer": v.answer, "reason": v.reason,
            "states": v.states, "clauses": v.clauses, "max_states": max_states,
            "seconds": round(time.perf_counter() - t0, 1)}


def render(records: list[dict], command: str) -> str:
    """checked-game.md: one row per configuration, and the counts."""
    counts = Counter((r["class"], r["answer"]) for r in records)
    lines = [
        "# The checker's question, put to every algorithm: the failing configurations (issue 17)",
        "",
        f"Made by `{command}`.  For each configuration on which the model checker found a violation, "
        "`verify endgame CONFIG --checked` asks whether ANY algorithm of the paper's model (oblivious, "
        "anonymous, disoriented, global-weak multiplicity detection) gathers it on a min-max node with no "
        "robot walking more than the radius k and, unless C(0) has a rotation, with multiplicities only "
        "where the robots gather.  `no` (SSYNC, or its sub-scheduler `pairs`: one or two robots a round) "
        "holds under ASYNC too: no change of Gathering() can pass there.  `yes` under `pairs` says nothing "
        "about SSYNC or ASYNC.  `unknown`: the game's state bound or the solver's time was reached.",
        "",
        "| class | answer | configurations |",
        "|---|---|---|",
    ]
    lines += [f"| {c} | {a} | {n} |" for (c, a), n in sorted(counts.items())]
    lines += ["", "| configuration | class | violated | demand | scheduler | answer | game states | seconds |",
              "|---|---|---|---|---|---|---|---|"]
    for r in records:
        demand = "on the meeting node" if r["multiplicity_on_target"] else "none (rotation)"
        lines.append(f"| `{r['config']}` | {r['class']} | {', '.join(r['violations'])} | {demand} | "
                     f"{r['scheduler']} | **{r['answer']}** | {r['states']} | {r['seconds']} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweeps", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--scheduler", default="pairs", choices=["ssync", "pairs", "centralized"])
    ap.add_argument("--max-states", type=int, default=400_000)
    ap.add_argument("--timeout", type=float, default=3600.0)
    ap.add_argument("--only-uncertified", action="store_true")
    a = ap.parse_args(argv)
    for p in a.sweeps:
        if not Path(p).exists():
            print(f"Error: no such sweep file: {p}", file=sys.stderr)
            return 2
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    js = out / "checked-game.jsonl"
    done = {}
    if js.exists():
        for raw in js.read_text(encoding="utf-8").splitlines():
            r = json.loads(raw)
            done[(r["config"], r["scheduler"], r["max_states"])] = r
    todo = failing_lines(a.sweeps, a.only_uncertified)
    records = []
    try:
        for i, (name, ln) in enumerate(todo, 1):
            key = (ln["config"], a.scheduler, a.max_states)
            if key not in done:
                print(f"[{i}/{len(todo)}] {name}: {ln['config']}", file=sys.stderr, flush=True)
                done[key] = ask(ln, a.scheduler, a.max_states, a.timeout)
                with js.open("a", encoding="utf-8") as fh:
                    fh.write(json.dumps(done[key], sort_keys=True) + "\n")
                print(f"    {done[key]['answer']} ({done[key]['states']} states, {done[key]['seconds']} s)",
                      file=sys.stderr, flush=True)
            records.append(done[key])
    except KeyboardInterrupt:
        print(f"interrupted: {len(records)} of {len(todo)} answered, kept in {js}; run again to go on",
              file=sys.stderr)
        return 130
    command = "python benchmarks/checked_game.py " + " ".join(a.sweeps) + f" --out {a.out} --scheduler {a.scheduler}" \
        + f" --max-states {a.max_states}" + (" --only-uncertified" if a.only_uncertified else "")
    (out / "checked-game.md").write_text(render(records, command), encoding="utf-8")
    print(f"wrote {js} and {out / 'checked-game.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
