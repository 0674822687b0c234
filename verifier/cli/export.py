"""``verify export FILE`` and ``verify figures DIR`` (issue 4: pictures for the authors)."""

from __future__ import annotations

import json
import os
import re

import click

from .params import UserError
from ..paper.configuration import ConfigError
from ..report.export import (
    FORMATS,
    build_scene,
    export as export_text,
    load_export_input,
    share_extent,
    svg_document,
    tikz_picture,
)
from ..report.html import page_from_text


@click.command("export")
@click.argument("file")
@click.option("--format", "fmt", type=click.Choice(FORMATS + ("html",)), required=True,
              help="Output format (html: one self-contained page to step through in a browser).")
@click.option("--output", "-o", "output", type=click.Path(dir_okay=False, writable=True),
              help="Write to this file instead of standard output.")
@click.option("--single", is_flag=True, help="Trace: one picture of the start with every move as an arrow.")
@click.option("--meds", type=click.Choice(["auto", "all", "ir", "none"]), default="auto", show_default=True,
              help="Which minimal enclosing diamonds to draw when no target is given.")
def export_cmd(file: str, fmt: str, output: str | None, single: bool, meds: str) -> None:
    """Draw the configuration or trace in FILE as SVG, TikZ, ASCII or an HTML page.

    FILE holds a configuration (a JSON list of [x, y], an object with "robots", pairs or an
    ASCII grid), a figure file of `verify figures`, or a model-checker trace (an object with
    "initial" and "events").  TikZ output needs only \\usepackage{tikz}.  HTML is one page with
    no external resources: the frames, a slider, the events and what the model reported.
    """
    if os.path.isdir(file):
        raise UserError(f"{file} is a directory, not a configuration or trace file")
    if os.path.isfile(file):
        try:
            with open(file, encoding="utf-8") as fh:
                text = fh.read()
        except (OSError, UnicodeDecodeError) as exc:
            raise UserError(f"cannot read {file}: {exc}") from None
        where = f"{file}: "
    else:
        text, where = file, ""  # not a file: an inline configuration, as CONFIG arguments
    try:
        if fmt == "html":
            out = page_from_text(text)
        else:
            out = export_text(inp=load_export_input(text), fmt=fmt, single=single, meds=meds)
    except ConfigError as exc:
        raise UserError(f"{where}{exc}") from None
    if output:
        try:
            with open(output, "w", encoding="utf-8") as fh:
                fh.write(out)
        except OSError as exc:
            raise UserError(f"cannot write {output}: {exc.strerror}") from None
    else:
        click.echo(out, nl=False)


_INNER_LIST = re.compile(r"\[[^\[\]{}]*\]")


def compact_json(obj) -> str:
    """JSON with one item per line, except that lists of plain values (a node [x, y], a
    label [x, y, "m1"]) stay on one line."""
    text = json.dumps(obj, indent=1, sort_keys=True)

    def one_line(m: re.Match) -> str:
        g = m.group(0)
        if "\n" not in g:  # already on one line (or inside a string value): leave it
            return g
        return "[" + re.sub(r"\s*\n\s*", " ", g[1:-1]).strip() + "]"

    return _INNER_LIST.sub(one_line, text)


def figure_record(spec, result, captions: dict[str, str]) -> dict:
    """The JSON record of one figure (deterministic; the check is re-run on the panels)."""
    rec = {
        "id": spec.id,
        "paper_label": spec.paper_label,
        "section": spec.section,
        "caption": spec.caption,
        "check": spec.check_text,
        "check_function": f"verifier.report.figures.{spec.check.__name__}",
        "status": result.status,
        "search": result.search,
        "findings": result.findings,
    }
    if spec.paper_label in captions:
        rec["paper_caption"] = captions[spec.paper_label]
    if result.status == "found":
        ok, facts = spec.check(result.panels)
        rec["check_passed"] = ok
        rec["facts"] = facts
        rec["robots"] = [[x, y] for x, y in result.panels[0].config.robots()]
        rec["panels"] = [p.to_json() for p in result.panels]
    else:
        rec["reason"] = result.reason
    return rec


def _no_figure_tikz(spec, result) -> str:
    why = result.reason or "the bounded search found no configuration"
    return (f"% {spec.id}: no configuration ({result.status}). {why}\n"
            "\\begin{tikzpicture}\n"
            f"  \\node[draw, text width=6cm] {{No configuration meets this caption ({result.status}).}};\n"
            "\\end{tikzpicture}\n")


def _no_figure_svg(spec, result) -> str:
    from xml.sax.saxutils import escape

    why = escape(result.reason or "the bounded search found no configuration")
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="640" height="60" viewBox="0 0 640 60">\n'
            f"<title>{escape(spec.id)}: no configuration</title>\n"
            f'<text x="10" y="30" font-size="13" font-family="sans-serif">No configuration ({result.status}): '
            f"{why}</text>\n</svg>\n")


def write_figures(directory: str, only: tuple[str, ...] = (), paper: str | None = None, echo=click.echo) -> list[dict]:
    """Run every figure search and write DIR/<id>.json, .svg, .tex and DIR/README.md."""
    from ..report.figures import BY_ID, FIGURES, paper_captions

    unknown = [i for i in only if i not in BY_ID]
    if unknown:
        raise UserError(f"unknown figure {unknown[0]!r}; known: {', '.join(BY_ID)}")
    captions: dict[str, str] = {}
    if paper:
        try:
            with open(paper, encoding="utf-8") as fh:
                captions = paper_captions(fh.read())
        except OSError as exc:
            raise UserError(f"cannot read {paper}: {exc.strerror}") from None
    try:
        os.makedirs(directory, exist_ok=True)
    except OSError as exc:
        raise UserError(f"cannot create {directory}: {exc.strerror}") from None
    records = []
    specs = [f for f in FIGURES if not only or f.id in only]
    for i, spec in enumerate(specs, 1):
        result = spec.search()
        rec = figure_record(spec, result, captions)
        base = os.path.join(directory, spec.id)
        with open(base + ".json", "w", encoding="utf-8") as fh:
            fh.write(compact_json(rec) + "\n")
        if result.status == "found":
            scenes = share_extent([build_scene(p.config, p.target, p.meds, p.annotations, arrows=p.arrows,
                                               title=p.title) for p in result.panels])
            svg = svg_document(scenes, f"{spec.id}: {spec.caption}")
            pics = [tikz_picture(sc, comment=f"{spec.id} panel {j + 1}: {sc.title}") for j, sc in enumerate(scenes)]
            tikz = (f"% {spec.id} ({spec.section}): {spec.caption}\n% generated by `verify figures`; "
                    "needs only \\usepackage{tikz}\n" + "\\hfil\n".join(pics))
        else:
            svg, tikz = _no_figure_svg(spec, result), _no_figure_tikz(spec, result)
        with open(base + ".svg", "w", encoding="utf-8") as fh:
            fh.write(svg)
        with open(base + ".tex", "w", encoding="utf-8") as fh:
            fh.write(tikz)
        records.append(rec)
        verdict = "check passed" if rec.get("check_passed") else rec["status"]
        echo(f"[{i}/{len(specs)}] {spec.id}: {verdict}")
    with open(os.path.join(directory, "README.md"), "w", encoding="utf-8") as fh:
        fh.write(figures_index(records))
    return records


def figures_index(records: list[dict]) -> str:
    lines = [
        "# The paper's figures, regenerated",
        "",
        "Written by `verify figures DIR` (verifier/report/figures.py).  Every figure of the paper has an empty",
        "`\\includegraphics`; for each caption a deterministic search found a configuration, and the",
        "figure's check (stated in code, re-run when the files are written) confirms it shows what the",
        "caption says.  Each figure has a JSON record (caption, check, configuration, facts), an SVG and",
        "a TikZ file (`\\input` it inside a `figure`; it needs only `\\usepackage{tikz}`).",
        "",
        "Legend: black discs are robots (a number inside: a multiplicity), red squares the min-max nodes,",
        "dotted blue diamonds the minimal enclosing diamonds, the dashed violet outline their",
        "intersection IR, a solid blue diamond the single MED, orange lines axes or named lines.",
        "",
        "| figure | paper label | section | shows | n | check | files |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in records:
        n = len(r["robots"]) if "robots" in r else "-"
        check = "passed" if r.get("check_passed") else r["status"]
        files = f"[json]({r['id']}.json) [svg]({r['id']}.svg) [tikz]({r['id']}.tex)"
        lines.append(f"| {r['id']} | `{r['paper_label']}` | {r['section']} | {r['caption']} | {n} | {check} | {files} |")
    lines += ["", "## Findings", ""]
    any_f = False
    for r in records:
        for f in r.get("findings", []):
            lines.append(f"- **{r['id']}**: {f}")
            any_f = True
        if r["status"] != "found":
            lines.append(f"- **{r['id']}**: no configuration ({r['status']}): {r.get('reason', '')}")
            any_f = True
    if not any_f:
        lines.append("None.")
    lines.append("")
    return "\n".join(lines)


@click.command("figures")
@click.argument("directory", type=click.Path(file_okay=False))
@click.option("--only", multiple=True, help="Only this figure id (repeatable).")
@click.option("--paper", type=click.Path(exists=True, dir_okay=False),
              help="The paper's LaTeX source, to quote each caption in the JSON records.")
def figures_cmd(directory: str, only: tuple[str, ...], paper: str | None) -> None:
    """Find, check and export a configuration for every figure caption of the paper.

    Writes DIRECTORY/<id>.json, <id>.svg, <id>.tex and an index DIRECTORY/README.md.
    """
    records = write_figures(directory, only, paper)
    bad = [r["id"] for r in records if r["status"] == "found" and not r.get("check_passed")]
    if bad:
        raise UserError(f"check failed on the generated configuration of {', '.join(bad)}")
    click.echo(f"wrote {len(records)} figures to {directory}")
