"""Traces as pictures (verifier/report/export.py): pending moves and acting robots drawn, TikZ
frames in rows with the step number under each, the row layout fitting a page."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import pytest
from hypothesis import given, strategies as st
from test_export import SVG, assert_balanced_tikz, svg_root, tikz_robot_coords

from verifier.paper.configuration import Configuration
from verifier.report.export import (
    TIKZ_MAX_UNIT_MM,
    TIKZ_MIN_UNIT_MM,
    TIKZ_PAGE_MM,
    _TIKZ_CAPTION_MM,
    _TIKZ_GAP_MM,
    build_scene,
    export,
    load_export_input,
    svg_document,
    tikz_picture,
    trace_layout,
)

ROOT = Path(__file__).resolve().parents[2]
THEOREM3 = ROOT / "results" / "counterexamples" / "theorem-3.json"
LEMMA40 = ROOT / "results" / "checker" / "i4-box5" / "lemma-40.json"


def test_pending_moves_and_rings_in_svg_and_tikz():
    R = Configuration([(0, 0), (2, 0), (1, 3)])
    sc = build_scene(R, arrows=[((0, 0), (1, 0))], pending=[((2, 0), (1, 0)), ((1, 3), (1, 2))], highlight=[(1, 3)])
    root = svg_root(svg_document([sc]))
    lines = {c: [ln for ln in root.iter(SVG + "line") if ln.get("class") == c] for c in ("move", "pending")}
    assert len(lines["move"]) == 1 and len(lines["pending"]) == 2
    assert all(ln.get("stroke-dasharray") for ln in lines["pending"])
    rings = [c for c in root.iter(SVG + "circle") if c.get("class") == "active"]
    robot = [c for c in root.iter(SVG + "circle") if c.get("class") == "robot"
             and (c.get("cx"), c.get("cy")) == (rings[0].get("cx"), rings[0].get("cy"))]
    assert len(rings) == 1 and len(robot) == 1  # the ring is around the robot on (1, 3)
    tikz = tikz_picture(sc)
    assert tikz.count("dashed, orange") == 2 and tikz.count("circle (2.2mm)") == 1


def test_svg_without_standalone_parts():
    sc = build_scene(Configuration([(0, 0), (1, 1)]))
    alone, inline = svg_document([sc]), svg_document([sc], standalone=False)
    assert alone.startswith("<?xml") and 'id="arrow"' in alone and 'id="panel0"' in alone
    assert inline.startswith("<svg") and "<marker" not in inline and " id=" not in inline
    assert len(svg_root(inline).findall(f".//{SVG}circle")) == 2


def test_model_checker_trace_pending_moves_drawn():
    data = json.loads(THEOREM3.read_text())
    inp = load_export_input(json.dumps(data))
    drawn = [e for e in data["events"] if e["kind"] != "look"]  # a look moves no robot
    root = svg_root(export(inp, "svg"))
    panels = [g for g in root.iter(SVG + "g") if g.get("class") == "panel"]
    assert len(panels) == 1 + len(drawn)
    for g, e in zip(panels[1:], drawn):
        pend = [ln for ln in g.iter(SVG + "line") if ln.get("class") == "pending"]
        assert len(pend) == len([p for p in e["pending"] if p["node"] != p["destination"]])


def _frames(tikz: str) -> list[str]:
    return re.findall(r"\\begin\{scope\}.*?\\end\{scope\}", tikz, re.S)


def test_tikz_trace_rows_with_step_numbers():
    data = json.loads(THEOREM3.read_text())
    tikz = export(load_export_input(json.dumps(data)), "tikz")
    assert_balanced_tikz(tikz)
    assert tikz.count("\\begin{tikzpicture}") == 1  # the 12-event trace fits one picture
    frames = _frames(tikz)
    moved = [e for e in data["events"] if e["kind"] != "look"]
    assert len(frames) == 1 + len(moved)
    captions = [re.search(r"anchor=north, inner sep=1pt\] at \([^)]*\) \{([^}]*)\}", f).group(1) for f in frames]
    assert captions == ["C(0)"] + [f"step {e['step']}" for e in moved]
    # each frame draws the configuration after its event
    for f, e in zip(frames[1:], moved):
        assert sorted(tikz_robot_coords(f)) == sorted({tuple(p) for p in e["configuration"]})
    # frames in rows: the shifts take few distinct values, and the first row is full
    shifts = [tuple(map(float, re.search(r"shift=\{\((-?[\d.]+),(-?[\d.]+)\)\}", f).groups())) for f in frames]
    xs, ys = sorted({x for x, _ in shifts}), sorted({y for _, y in shifts}, reverse=True)
    assert len(xs) > 1 and len(ys) > 1 and len(xs) * len(ys) >= len(frames)
    assert [s[1] for s in shifts[: len(xs)]] == [0.0] * len(xs)


def test_long_trace_split_into_pages():
    data = json.loads(LEMMA40.read_text())
    tikz = export(load_export_input(json.dumps(data)), "tikz")
    assert_balanced_tikz(tikz)
    pictures = tikz.count("\\begin{tikzpicture}")
    frames = 1 + len([e for e in data["events"] if e["kind"] != "look"])
    assert len(_frames(tikz)) == frames and 1 < pictures < frames
    units = {float(u) for u in re.findall(r"\\begin\{tikzpicture\}\[x=([\d.]+)mm", tikz)}
    assert units == {TIKZ_MIN_UNIT_MM}


@given(st.integers(1, 80), st.integers(1, 16), st.integers(1, 16))
def test_layout_fits_the_page(n, w, h):
    cols, rows, u = trace_layout(n, w, h)
    W, H = TIKZ_PAGE_MM
    assert cols >= 1 and rows >= 1 and 0 < u <= TIKZ_MAX_UNIT_MM
    used_w = cols * w * u + (cols - 1) * _TIKZ_GAP_MM
    used_h = rows * (h * u + _TIKZ_CAPTION_MM) + (rows - 1) * _TIKZ_GAP_MM
    assert used_w <= W + 1e-6 and used_h <= H + 1e-6
    if u > TIKZ_MIN_UNIT_MM:  # everything on one page, at the largest unit that allows it
        assert cols * rows >= n and rows == math.ceil(n / cols)
        for c in range(1, n + 1):  # no other column count gives a larger unit
            r = math.ceil(n / c)
            bigger = u + 1e-6
            assert not (c * w * bigger + (c - 1) * _TIKZ_GAP_MM <= W
                        and r * (h * bigger + _TIKZ_CAPTION_MM) + (r - 1) * _TIKZ_GAP_MM <= H
                        and bigger <= TIKZ_MAX_UNIT_MM)


@pytest.mark.parametrize("n", [7, 12, 13])
def test_a_12_event_trace_fits_one_page(n):
    """Up to 13 frames (C(0) and 12 events that each move a robot) of a 9-robot trace of box 4
    (window 8 x 8 with the MEDs) fit one page at a legible unit."""
    cols, rows, u = trace_layout(n, 8, 8)
    assert cols * rows >= n and u >= TIKZ_MIN_UNIT_MM
