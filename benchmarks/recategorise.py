"""Recompute the certificate category of every violating line of committed sweeps, after the
categories of :func:`verifier.modelcheck.readings.certificate_category` change (the
frozen-axis category, issue 17), without re-running any exploration; rewrite the lines whose
category changed and the category table of the sweep's Markdown report beside it.

    python benchmarks/recategorise.py SWEEP.jsonl[.gz] [...] [--dry-run]

A line keeps its robustness (``readings``) and every other field; only ``category.certificate``
and ``category.label`` are recomputed.  Lines without a ``category`` (sweeps made before
categories existed) are left as they are.  The Markdown report ``SWEEP.md`` (without ``.jsonl``
and ``.gz``) gets its table "class | certificate | readings | violating configs" and the
paragraph under it rendered again from the new lines, and in its table "Every violating
configuration under every reading" the changed labels; the rest of the report is kept."""

from __future__ import annotations

import argparse
import gzip
import json
import re
import sys
from pathlib import Path

from verifier.modelcheck.readings import certificate_category
from verifier.modelcheck.sweep import open_text, render_categories, summarise
from verifier.paper.configuration import parse_config

TABLE_HEAD = "| class | certificate | readings | violating configs |"


def recategorise_lines(lines: list[dict]) -> tuple[list[dict], list[tuple[str, str, str]]]:
    """The lines with each category recomputed, and the changes (config, old, new)."""
    changes = []
    out = []
    for ln in lines:
        cat = ln.get("category")
        if cat and "certificate" in cat:
            new = certificate_category(parse_config(ln["config"]))
            if new != cat["certificate"]:
                changes.append((ln["config"], cat["certificate"], new))
                ln = {**ln, "category": {**cat, "certificate": new, "label": f"{new}; {cat['robustness']}"}}
        out.append(ln)
    return out, changes


def patch_report(text: str, lines: list[dict], changes: list[tuple[str, str, str]]) -> str:
    """The Markdown report with its category block rendered again from ``lines`` and the changed
    labels replaced in the rows of the per-configuration table."""
    if TABLE_HEAD in text:
        start = text.index(TABLE_HEAD)
        end = text.index("\n", text.index("'ungatherable, not in U'", start))
        block = render_categories(summarise(lines, []))
        text = text[:start] + block + text[end:]
    for config, old, new in changes:
        text = re.sub(rf"(\| `{re.escape(config)}` \| \w+ \| ){re.escape(old)};", rf"\g<1>{new};", text)
    return text


def write_lines(path: str, lines: list) -> None:
    """Write sweep lines (a dict is dumped with sorted keys, as the sweeps write them; a string
    is kept as it was read); a ``.gz`` file without a timestamp, so reruns give the same bytes."""
    body = "".join(ln if isinstance(ln, str) else json.dumps(ln, sort_keys=True) + "\n" for ln in lines)
    if path.endswith(".gz"):
        with open(path, "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", mtime=0, filename="") as fh:
            fh.write(body.encode("utf-8"))
    else:
        Path(path).write_text(body, encoding="utf-8")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweeps", nargs="+")
    ap.add_argument("--dry-run", action="store_true", help="print the changes, write nothing")
    a = ap.parse_args(argv)
    for path in a.sweeps:
        if not Path(path).exists():
            print(f"Error: no such sweep file: {path}", file=sys.stderr)
            return 2
        with open_text(path) as fh:
            raws = [raw for raw in fh if raw.strip()]
        lines, changes = recategorise_lines([json.loads(raw) for raw in raws])
        print(json.dumps({"sweep": path, "lines": len(lines), "changed": len(changes),
                          "by_change": sorted({f"{o} -> {n}" for _, o, n in changes})}))
        if a.dry_run:
            continue
        if changes:  # unchanged lines keep their bytes
            changed = {c for c, _, _ in changes}
            write_lines(path, [ln if ln["config"] in changed else raw for raw, ln in zip(raws, lines)])
        md = Path(re.sub(r"\.jsonl(\.gz)?$", ".md", path))
        if md.exists() and md != Path(path):
            old = md.read_text(encoding="utf-8")
            new = patch_report(old, lines, changes)
            if new != old:
                md.write_text(new, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
