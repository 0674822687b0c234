"""The files of ``verify lemmas`` (:mod:`verifier.modelcheck.claims_sweep`) and how ``verify
all`` reads them back.

``write_lemma_sweep`` writes, beside the pass's JSON lines: a JSON summary (per claim its
verdict, counts and the file of its counterexample's trace), a Markdown table, and each
counterexample trace as JSON, SVG, TikZ and HTML (as ``verify lemma N --export`` does).

A bounds file entry ``[[extra_runs]]`` with ``sweep = "results/checker/....json"`` points at
such a summary (:func:`reread_sweep_run`):

* a counterexample is re-checked as every committed trace is: the trace must name the claim or
  one of its properties, be of the run's model and scheduler, start from a configuration of the
  bound that meets the claim's hypothesis, and replay;
* ``holds`` / ``vacuous`` / ``unknown`` cannot be re-checked without the hour the pass took; the
  verdict is read from the summary, and the record says so (``source = "committed sweep"``,
  with the command that made it and its counts), never presented as a re-run.
"""

from __future__ import annotations

import json
from pathlib import Path

from .results import ROOT, write_trace_files

SOURCE = "committed sweep"
RUN_DEFAULT_MAX_STATES = 200_000  # the default of `verify run --max-states` (verifier/cli/run.py; a test checks it)


def write_lemma_sweep(summary: dict, command: str, json_path: str, md_path: str | None = None,
                      export_dir: str | None = None, claims=(), compare_sweep: str | None = None) -> dict:
    """Write the summary JSON (and the Markdown table and the traces); returns the record.
    ``compare_sweep``: a ``verify algorithm`` results file of the same bound and model, compared
    with the pass where a claim is made of its properties (:func:`agreement_with_sweep`)."""
    from ..modelcheck.claims_sweep import _lines_only, render_claims_sweep, summary_record

    traces = {}
    if export_dir:
        for cid, r in summary["claims_results"].items():
            if r["counterexample"]:
                traces[cid] = write_trace_files(cid, r["counterexample"]["trace"], Path(export_dir))
    rec = summary_record(summary, traces, command)
    agreement_md = ""
    if compare_sweep:
        from ..modelcheck.sweep import read_done

        lines = [ln for ln in _lines_only(summary["out"]).values()]
        rows = agreement_with_sweep(claims, lines, list(read_done(compare_sweep).values()))
        rec["agreement"] = {"sweep": compare_sweep, "rows": rows}
        agreement_md = "\n" + render_agreement(rows, compare_sweep)
    p = Path(json_path)
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(json.dumps(rec, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    if md_path:
        Path(md_path).parent.mkdir(parents=True, exist_ok=True)
        Path(md_path).write_text(render_claims_sweep(summary, command, traces) + agreement_md, encoding="utf-8")
    return rec


def reproduce_command(cid: str, entry: dict, data: dict) -> str:
    """The command that checks one counterexample of a pass on its own: ``verify run`` of the
    initial configuration with the claim, under the pass's model, options and scheduler and the
    state bound its counterexample was found with (``counterexample_max_states`` of the claim's
    entry, else the pass's).  Seconds to a minute, where re-running the pass takes an hour."""
    pairs = " ".join(f"{x},{y}" for x, y in entry["robots"])
    parts = [f"verify run '{pairs}' --claim '{cid}'"]
    if data.get("model", "gathering") != "gathering":
        parts.append(f"--model {data['model']}")
    parts += [f"--option {k}={v}" for k, v in sorted((data.get("options") or {}).items())]
    if data.get("scheduler", "async") != "async":
        parts.append(f"--scheduler {data['scheduler']}")
    bound = entry.get("counterexample_max_states") or data.get("max_states")
    if bound and bound != RUN_DEFAULT_MAX_STATES:
        parts.append(f"--max-states {bound}")
    return " ".join(parts)


def reread_sweep_run(run: dict, reread_trace) -> dict:
    """The verdict at the bound of an extra run ``sweep = FILE`` (see the module docstring);
    ``reread_trace(run)`` re-checks a committed trace (``verify all`` passes
    :func:`verifier.report.suite.reread_extra_run`)."""
    cid, box = run["claim"], run["box"]
    out = {"box": box, "file": run["sweep"], "command": run["command"], "source": SOURCE}
    try:
        data = json.loads((ROOT / run["sweep"]).read_text(encoding="utf-8"))
        entry = data["claims"][cid]
    except (OSError, ValueError, KeyError, TypeError) as exc:
        return {**out, "verdict": "unknown", "reason": f"cannot read {cid} from {run['sweep']}: {exc}"}
    n = run.get("robots")
    if (data.get("box"), data.get("model"), data.get("scheduler")) != (box, run.get("model", "gathering"),
                                                                       run.get("scheduler", "async")) \
            or (n is not None and data.get("robots") != str(n)):
        return {**out, "verdict": "unknown",
                "reason": f"{run['sweep']} is of box {data.get('box')}, {data.get('robots')} robots, model "
                          f"{data.get('model')} under {data.get('scheduler')}, not the run's bound"}
    if entry["verdict"] == "counterexample":
        rec = reread_trace({k: v for k, v in run.items() if k != "sweep"} | {"file": entry["trace"]})
        out = {**rec, "source": SOURCE, "sweep": run["sweep"]}
        if rec.get("verdict") == "counterexample":
            out["reproduce"] = reproduce_command(cid, entry, data)
        return out
    counts = (f"read from {run['sweep']}, not re-run: {entry['matching']} initial configurations meet the "
              f"hypothesis, {entry['states']} states, at most {data.get('max_states')} each"
              + (f", {entry['incomplete']} past it" if entry.get("incomplete") else "")
              + (", the pass was partial" if data.get("partial") or data.get("checked") != data.get("configurations")
                 else ""))
    return {**out, "robots": [int(data["robots"])] * 2 if str(data.get("robots", "")).isdigit() else None,
            "method": f"model-checker ({data.get('scheduler')}, {data.get('model')})",
            "verdict": entry["verdict"], "reason": counts, "refuting": entry.get("refuting")}


def sweep_properties(claim) -> tuple:
    """The checker properties of ``verify algorithm``'s sweep that decide ``claim`` alone, if
    any: the liveness parts and Theorem 3 are made of them (``claim.builtin``, and no state
    property of their own), and Lemma 41's state property is the sweep's ``never-U``
    (``specs.claims_algorithm.never_in_U`` calls it).  Empty for the other claims."""
    if claim.id == "lemma 41":
        return ("never-U",)
    if claim.only_builtin:
        return tuple(claim.builtin)
    return ()


def agreement_with_sweep(claims, lines: list[dict], sweep_lines: list[dict]) -> list[dict]:
    """Where a claim is decided by the sweep's own properties, the configurations refuting it
    in the pass against those violating the properties in the sweep (two runs with other
    property sets, hence other anchors and state spaces): per claim, both counts and the
    configurations only one of them has.  Only configurations both runs checked are compared."""
    sweep = {ln["config"]: ln for ln in sweep_lines}
    out = []
    for c in claims:
        props = sweep_properties(c)
        if not props:
            continue
        meet = [ln for ln in lines if c.id in ln.get("claims", {}) and ln["config"] in sweep]
        in_pass = {ln["config"] for ln in meet if ln["claims"][c.id] == "violated"}
        in_sweep = {ln["config"] for ln in meet if any(p in (sweep[ln["config"]].get("violations") or {}) for p in props)}
        out.append({"claim": c.id, "properties": list(props), "compared": len(meet), "pass": len(in_pass),
                    "sweep": len(in_sweep), "only_pass": sorted(in_pass - in_sweep)[:5],
                    "only_sweep": sorted(in_sweep - in_pass)[:5],
                    "agree": in_pass == in_sweep})
    return out


def render_agreement(rows: list[dict], sweep_file: str) -> str:
    """The agreement table (:func:`agreement_with_sweep`) as Markdown."""
    lines = [f"Against the sweep of Gathering() (`{sweep_file}`), where a claim is made of the sweep's own "
             "properties: the configurations refuting it here and those violating the properties there.", "",
             "| claim | sweep properties | configurations compared | refute it here | violate them there | agree |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        diff = "" if r["agree"] else f" (only here: {r['only_pass']}; only there: {r['only_sweep']})"
        lines.append(f"| {r['claim']} | {', '.join(r['properties'])} | {r['compared']} | {r['pass']} | {r['sweep']} | "
                     f"{'yes' if r['agree'] else '**no**' + diff} |")
    return "\n".join(lines) + "\n"
