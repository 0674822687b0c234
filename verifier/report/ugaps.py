"""The table of the configurations that U misses (``verify u-gaps``, ``results/u-gaps.md``).

:func:`verifier.paper.impossibility.u_gaps` counts, in a box, the configurations that admit an
impossibility certificate and those of them outside U (the counterexamples of the claim
``remark u-complete``), by MER side, number of robots and kind.  This module turns that result
into Markdown (:func:`render_markdown`) and writes both files (:func:`write_u_gaps`).
"""

from __future__ import annotations

from pathlib import Path

from .results import write_json, write_text

COLUMNS = (
    ("configurations", "configurations"),
    ("symmetric", "symmetric"),
    ("certified", "with a certificate"),
    ("partitive", "partitive"),
    ("in_U", "in U"),
    ("in_U_without_certificate", "in U, no certificate"),
    ("gaps", "**missed by U**"),
)


def kind_labels(result: dict) -> dict[str, str]:
    """Short labels K1, K2, ... for the kinds, most frequent first (then by name)."""
    totals = kind_totals(result, result["box"])
    order = sorted(totals, key=lambda k: (-totals[k], k))
    return {k: f"K{i + 1}" for i, k in enumerate(order)}


def kind_totals(result: dict, box: int) -> dict[str, int]:
    """Missed configurations per kind, over the MER sides up to ``box``."""
    out: dict[str, int] = {}
    for r in result["rows"]:
        if r["side"] <= box:
            for k, c in r["by_kind"].items():
                out[k] = out.get(k, 0) + c
    return out


def _totals(result: dict, box: int) -> dict[str, int]:
    return {key: sum(r[key] for r in result["rows"] if r["side"] <= box) for key, _ in COLUMNS}


def render_markdown(result: dict, command: str) -> str:
    """The Markdown of a :func:`verifier.paper.impossibility.u_gaps` result."""
    B = result["box"]
    lo, hi = result["robots"]
    labels = kind_labels(result)
    lines = [
        "# Configurations that U misses",
        "",
        f"Made by `{command}`.",
        "",
        "Every configuration of robots on distinct nodes whose minimum enclosing rectangle fits in the box, "
        "counted once up to translations and the 8 grid symmetries. A *certificate* is a partitive automorphism "
        "(Theorem 2: no gathering at all) or a min-max certificate, a non-identity automorphism fixing no robot and "
        "no min-max node (no gathering on a min-max node; the argument is in `specs/impossibility.md`). U is the set "
        "of Corollaries 2-4 as stated (`in_U_literal`). The configurations with a certificate that are not in U are the "
        "counterexamples of the claim `remark u-complete`: no algorithm gathers them on a min-max node, yet Theorem 3 "
        "asks Gathering() to. Configurations without automorphisms have no certificate and are never in U; the total "
        "per box comes from Burnside's lemma.",
        "",
    ]
    if not result["complete"]:
        done = ", ".join(map(str, result["sides_done"])) or "none"
        lines += [f"**Incomplete** (interrupted): MER sides counted in full: {done}.", ""]
    lines += [f"Robots: {lo} to {hi}.", "", "## By box", "",
              "| box | " + " | ".join(t for _, t in COLUMNS) + " |",
              "|---|" + "---:|" * len(COLUMNS)]
    for b in range(1, B + 1):
        t = _totals(result, b)
        lines.append(f"| {b}x{b} | " + " | ".join(str(t[key]) for key, _ in COLUMNS) + " |")
    lines += ["", "## Kinds of the missed configurations", "",
              "The kind is the shape of G_M (for a step-graph: two nodes, or more, the threshold of Corollary 4's "
              "item 1) and the kinds of all the configuration's certificates (270 degrees counted as 90; vertical and "
              "horizontal axes together, diagonal and anti-diagonal together). The example is the smallest "
              "configuration of the kind (fewest robots, then smallest box); `verify analyze` shows it.", "",
              "| | kind | " + " | ".join(f"{b}x{b}" for b in range(1, B + 1)) + " | example |",
              "|---|---|" + "---:|" * B + "---|"]
    per_box = [kind_totals(result, b) for b in range(1, B + 1)]
    for kind, label in labels.items():
        ex = " ".join(f"{x},{y}" for x, y in result["examples"].get(kind, []))
        lines.append(f"| {label} | {kind} | " + " | ".join(str(t.get(kind, 0)) for t in per_box) + f" | `{ex}` |")
    lines += ["", "## By MER side and number of robots", "",
              "Each configuration counted once, at the longer side s of its minimum enclosing rectangle (the "
              "smallest box it fits in); rows without a certificate left out.", "",
              "| side | robots | configurations | with a certificate | in U | missed | "
              + " | ".join(labels.values()) + " |",
              "|---:|---:|---:|---:|---:|---:|" + "---:|" * len(labels)]
    for r in result["rows"]:
        if not r["certified"] and not r["in_U"]:
            continue
        lines.append(f"| {r['side']} | {r['robots']} | {r['configurations']} | {r['certified']} | {r['in_U']} | "
                     f"{r['gaps']} | " + " | ".join(str(r["by_kind"].get(k, 0)) for k in labels) + " |")
    lines.append("")
    return "\n".join(lines)


def write_u_gaps(result: dict, prefix: str | Path, command: str) -> tuple[Path, Path]:
    """Write ``PREFIX.json`` (the result, the command and the kind labels) and ``PREFIX.md``."""
    prefix = Path(prefix)
    if prefix.parent and not prefix.parent.exists():
        prefix.parent.mkdir(parents=True)
    js = prefix.with_name(prefix.name + ".json")
    md = prefix.with_name(prefix.name + ".md")
    write_json(js, {"command": command, "labels": kind_labels(result), **result})
    write_text(md, render_markdown(result, command))
    return js, md
