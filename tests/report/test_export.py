"""Tests of verifier/report/export.py and `verify export`: round trips, well-formed SVG with one
circle per occupied node at the right place, balanced TikZ that compiles (when pdflatex is
installed), traces, and one-line errors."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
from fractions import Fraction

import pytest
from click.testing import CliRunner
from hypothesis import given, settings
from strategies import configurations

from verifier.cli import main
from verifier.paper.configuration import ConfigError, Configuration, parse_config, render_ascii
from verifier.paper.definitions import intersection_of_meds_nodes, minmax_nodes, radius
from verifier.report.export import (
    Annotations,
    Panel,
    build_scene,
    config_json,
    export,
    load_export_input,
    svg_document,
    tex_label,
    tikz_document,
    tikz_picture,
    trace_from_data,
)

SVG = "{http://www.w3.org/2000/svg}"


def svg_root(text: str) -> ET.Element:
    return ET.fromstring(text.encode("utf-8"))


def robot_circles(root: ET.Element) -> list[ET.Element]:
    return [c for c in root.iter(SVG + "circle") if c.get("class") == "robot"]


def tikz_robot_coords(text: str) -> list[tuple[int, int]]:
    return [(int(x), int(y)) for x, y in re.findall(r"\\fill \((-?\d+),(-?\d+)\) circle", text)]


def assert_balanced_tikz(text: str) -> None:
    depth = 0
    for i, ch in enumerate(text):
        if ch == "{" and text[i - 1] != "\\":
            depth += 1
        elif ch == "}" and text[i - 1] != "\\":
            depth -= 1
            assert depth >= 0, "closing brace without an opening one"
    assert depth == 0
    stack: list[str] = []
    envs = re.findall(r"\\(begin|end)\{(\w+)\}", text)
    for kind, name in envs:  # properly nested: each \end closes the innermost open environment
        if kind == "begin":
            stack.append(name)
        else:
            assert stack and stack.pop() == name, (name, stack)
    assert envs and not stack, stack
    assert "usetikzlibrary" not in text
    assert text.count("[") == text.count("]")


# ------------------------------------------------------------------------------------------
# Round trips
# ------------------------------------------------------------------------------------------
@settings(max_examples=40)
@given(configurations(max_nodes=7, max_mult=3))
def test_json_round_trip(R):
    text = config_json(R, target=list(R.nodes[0]))
    assert parse_config(text) == R
    inp = load_export_input(text)
    assert inp.config == R and inp.target == R.nodes[0]


def test_panel_and_annotations_round_trip():
    R = Configuration([(0, 0), (2, 1), (2, 1), (-1, 3)])
    ann = Annotations(labels={(0, 0): "r1", (1, 1): "m1"}, points=[(0.5, 0.5, "O")],
                      lines=[((0, -1), (0, 4), "axis", "L1")], polygons=[([(0, 0), (1, 0), (1, 1)], "dashed", "T")])
    p = Panel(R, target=(1, 1), annotations=ann, title="t", arrows=[((0, 0), (1, 0))])
    q = Panel.from_json(json.loads(json.dumps(p.to_json())))
    assert q.config == R and q.target == (1, 1) and q.arrows == p.arrows and q.title == "t"
    assert q.annotations == ann
    # a figure file (panels) is read back by the export loader
    inp = load_export_input(json.dumps({"robots": [[0, 0]], "panels": [p.to_json(), p.to_json()]}))
    assert len(inp.panels) == 2 and inp.panels[1].config == R


@settings(max_examples=30)
@given(configurations(max_nodes=7, max_mult=3))
def test_ascii_round_trip(R):
    """The ASCII picture with marks removed reads back as R (up to translation), and the
    marks sit on the min-max nodes."""
    text = export(load_export_input(config_json(R)), "ascii")
    pic = text.split("\n\n")[0]
    assert pic == render_ascii(R, {v: "*" for v in minmax_nodes(R)}, margin=1)
    plain = pic.replace("*", ".").replace("O", "o")
    assert parse_config(plain).normalized() == R.normalized()
    rows = pic.splitlines()
    stars = sorted((x, len(rows) - 1 - y) for y, row in enumerate(rows) for x, ch in enumerate(row) if ch in "*O")
    xmin = min(v[0] for v in R.nodes + minmax_nodes(R)) - 1
    ymin = min(v[1] for v in R.nodes + minmax_nodes(R)) - 1
    # render_ascii keeps a multiplicity's digit, so a min-max node holding one is unmarked
    assert stars == sorted((x - xmin, y - ymin) for x, y in minmax_nodes(R) if R.multiplicity((x, y)) < 2)


# ------------------------------------------------------------------------------------------
# SVG
# ------------------------------------------------------------------------------------------
@settings(max_examples=40)
@given(configurations(max_nodes=8, max_mult=3))
def test_svg_circle_per_node_at_its_place(R):
    root = svg_root(export(load_export_input(config_json(R)), "svg"))
    circles = robot_circles(root)
    assert len(circles) == len(R.nodes)
    # positions: x grows right, y grows up, 30 px per grid unit
    centres = sorted((float(c.get("cx")), -float(c.get("cy"))) for c in circles)
    nodes = sorted(R.nodes)
    x0, y0 = nodes[0]
    cx0, cy0 = centres[0]
    assert [((cx - cx0) / 30, (cy - cy0) / 30) for cx, cy in centres] == [(x - x0, y - y0) for x, y in nodes]
    # one red square per min-max node; multiplicities written as numbers
    assert len([r for r in root.iter(SVG + "rect") if r.get("class") == "minmax"]) == len(minmax_nodes(R))
    mult = sorted(int(t.text) for t in root.iter(SVG + "text") if t.get("class") == "multiplicity")
    assert mult == sorted(c for _, c in R.items() if c > 1)


def test_svg_trace_panels_and_arrows():
    data = {"initial": [[0, 0], [4, 0], [2, 3]],
            "events": [{"kind": "look", "robot": [0, 0]},
                       {"kind": "move", "robot": [0, 0], "destination": [1, 0]},
                       {"from": [4, 0], "to": [3, 0], "configuration": [[1, 0], [3, 0], [2, 3]]}]}
    inp = load_export_input(json.dumps(data))
    root = svg_root(export(inp, "svg"))
    panels = [g for g in root.iter(SVG + "g") if g.get("class") == "panel"]
    assert len(panels) == 3  # the look event draws nothing
    assert [len([c for c in p.iter(SVG + "circle") if c.get("class") == "robot"]) for p in panels] == [3, 3, 3]
    single = svg_root(export(inp, "svg", single=True))
    assert len([ln for ln in single.iter(SVG + "line") if ln.get("class") == "move"]) == 2


# ------------------------------------------------------------------------------------------
# Scenes: the drawn diamonds are the definitions' objects
# ------------------------------------------------------------------------------------------
def _inside(poly, p) -> bool:
    """p inside or on the convex polygon (vertices in order; it may be degenerate)."""
    if not (min(a for a, _ in poly) <= p[0] <= max(a for a, _ in poly)
            and min(b for _, b in poly) <= p[1] <= max(b for _, b in poly)):
        return False
    signs = set()
    for (ax, ay), (bx, by) in zip(poly, poly[1:] + poly[:1]):
        cross = (bx - ax) * (p[1] - ay) - (by - ay) * (p[0] - ax)
        if cross:
            signs.add(cross > 0)
    return len(signs) <= 1


@settings(max_examples=25)
@given(configurations(min_nodes=2, max_nodes=6, span=5, max_mult=1))
def test_ir_outline_holds_exactly_the_literal_intersection(R):
    sc = build_scene(R, meds="all")
    (ir,) = [o for o, s in sc.diamonds if s == "ir"] or [[o for o, s in sc.diamonds if s == "med"][0]]
    xmin, ymin, xmax, ymax = sc.extent(margin=radius(R) + 1)
    drawn = {(x, y) for x in range(xmin, xmax + 1) for y in range(ymin, ymax + 1)
             if _inside([(Fraction(a).limit_denominator(2), Fraction(b).limit_denominator(2)) for a, b in ir], (x, y))}
    assert drawn == intersection_of_meds_nodes(R)


def test_target_selects_its_med():
    R = Configuration([(0, 0), (3, 0), (0, 3)])
    vm = minmax_nodes(R)
    assert len(vm) > 1
    sc = build_scene(R, target=vm[0])
    ((outline, style),) = sc.diamonds
    k = radius(R)
    assert style == "med"
    assert sorted(outline) == sorted([(vm[0][0] + k, vm[0][1]), (vm[0][0] - k, vm[0][1]),
                                      (vm[0][0], vm[0][1] + k), (vm[0][0], vm[0][1] - k)])
    assert sum(1 for r in svg_root(svg_document([sc])).iter(SVG + "rect") if r.get("class") == "target") == 2


# ------------------------------------------------------------------------------------------
# TikZ
# ------------------------------------------------------------------------------------------
@settings(max_examples=30)
@given(configurations(max_nodes=8, max_mult=3))
def test_tikz_balanced_one_disc_per_node(R):
    text = export(load_export_input(config_json(R, target=list(minmax_nodes(R)[0]))), "tikz")
    assert_balanced_tikz(text)
    assert text.count("\\begin{tikzpicture}") == 1
    assert sorted(tikz_robot_coords(text)) == sorted(R.nodes)


def test_tikz_trace_one_picture_per_step():
    data = {"initial": [[0, 0], [4, 0]], "target": [2, 0],
            "events": [{"from": [0, 0], "to": [1, 0]}, {"from": [4, 0], "to": [3, 0]}, {"from": [3, 0], "to": [2, 0]}]}
    inp = load_export_input(json.dumps(data))
    text = export(inp, "tikz")
    assert_balanced_tikz(text)
    # one picture, one frame (scope) per step, the step number under each
    assert text.count("\\begin{tikzpicture}") == 1 and text.count("\\begin{scope}") == 4
    assert re.findall(r"anchor=north, inner sep=1pt\] at \([^)]*\) \{([^}]*)\}", text) == [
        "C(0)", "step 1", "step 2", "step 3"]
    one = export(inp, "tikz", single=True)
    assert one.count("\\begin{tikzpicture}") == 1 and one.count("->, very thick") == 3
    assert sorted(tikz_robot_coords(text.split("\\end{scope}")[3])) == [(1, 0), (2, 0)]


def test_tex_labels():
    assert tex_label("m1") == "$m_{1}$"
    assert tex_label("A") == "$A$"
    assert tex_label("r1'") == "$r'_{1}$"
    assert tex_label("50%_x") == "50\\%\\_x"


def _pdflatex_class() -> str | None:
    if not shutil.which("pdflatex"):
        return None
    if shutil.which("kpsewhich"):
        found = subprocess.run(["kpsewhich", "elsarticle.cls"], capture_output=True, text=True).stdout.strip()
        if found:
            return "elsarticle"
    return "article"


def compile_tikz(pictures: list[str], tmp_path) -> None:
    """Compile the pictures in an elsarticle document (article when elsarticle.cls is not
    installed) with only \\usepackage{tikz}; skip when pdflatex is not installed."""
    cls = _pdflatex_class()
    if cls is None:
        pytest.skip("pdflatex is not installed")
    (tmp_path / "doc.tex").write_text(tikz_document(pictures, cls), encoding="utf-8")
    res = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "doc.tex"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stdout[-2000:]
    assert (tmp_path / "doc.pdf").exists()


def test_tikz_compiles(tmp_path):
    R = Configuration([(0, 0), (3, 1), (1, 4), (1, 4), (4, 3), (2, 2)])
    ann = Annotations(labels={(0, 0): "r1"}, points=[(0.5, 1.5, "O")], lines=[((1, -1), (1, 5), "axis", "L1")])
    pics = [tikz_picture(build_scene(R, annotations=ann)), tikz_picture(build_scene(R, target=minmax_nodes(R)[0]))]
    tr = {"initial": [[0, 0], [4, 0]], "events": [{"from": [0, 0], "to": [1, 0]}]}
    pics.append(export(load_export_input(json.dumps(tr)), "tikz", single=True))
    compile_tikz(pics, tmp_path)


# ------------------------------------------------------------------------------------------
# Traces and errors
# ------------------------------------------------------------------------------------------
def test_trace_reader_derives_configurations():
    tr = trace_from_data({"initial": [[0, 0], [0, 0], [5, 5]],
                          "events": [{"kind": "move", "robot": [0, 0], "destination": [0, 1]},
                                     {"kind": "move", "robot": [5, 5], "destination": [5, 5]}]})
    assert [s.config for s in tr.steps] == [Configuration([(0, 0), (0, 0), (5, 5)]),
                                             Configuration([(0, 0), (0, 1), (5, 5)])]
    assert tr.steps[1].moves == [((0, 0), (0, 1))]


@pytest.mark.parametrize("bad, msg", [
    ('{"initial": [[0, 0]], "events": [{"from": [3, 3], "to": [3, 4]}]}', "no robot"),
    ('{"initial": [[0, 0]], "events": 5}', "events"),
    ('{"initial": [[0, "a"]], "events": []}', "integers"),
    ('{"robots": [[0, 0]], "target": [1]}', "target"),
    ("{nope", "invalid JSON"),
])
def test_bad_input_is_a_config_error(bad, msg):
    with pytest.raises(ConfigError, match=msg):
        load_export_input(bad)


def test_cli_export(tmp_path):
    f = tmp_path / "c.json"
    f.write_text(config_json(Configuration([(0, 0), (2, 0), (1, 2)])), encoding="utf-8")
    runner = CliRunner()
    res = runner.invoke(main, ["export", str(f), "--format", "svg"])
    assert res.exit_code == 0 and len(robot_circles(svg_root(res.output))) == 3
    out = tmp_path / "c.tex"
    res = runner.invoke(main, ["export", str(f), "--format", "tikz", "--output", str(out)])
    assert res.exit_code == 0 and res.output == ""
    assert_balanced_tikz(out.read_text(encoding="utf-8"))
    res = runner.invoke(main, ["export", str(f), "--format", "ascii"])
    assert res.exit_code == 0 and "*" in res.output


@pytest.mark.parametrize("content", ['{"initial": [[0, 0]], "events": [{"from": [9, 9], "to": [9, 8]}]}',
                                     "[[0, 0], [1]]", ""])
def test_cli_export_errors_one_line(tmp_path, content):
    f = tmp_path / "bad.json"
    f.write_text(content, encoding="utf-8")
    res = CliRunner().invoke(main, ["export", str(f), "--format", "tikz"])
    assert res.exit_code == 2
    assert res.output.startswith("Error: ") and res.output.count("\n") == 1
    assert "Traceback" not in res.output


def test_cli_export_missing_file():
    res = CliRunner().invoke(main, ["export", "no-such-file", "--format", "svg"])
    assert res.exit_code == 2 and "no-such-file" in res.output and res.output.count("\n") == 1


def test_cli_export_inline_configuration():
    res = CliRunner().invoke(main, ["export", "0,0 2,0 1,1", "--format", "ascii"])
    assert res.exit_code == 0
    assert res.output.startswith(".....\n..o..\n.o*o.\n.....\n")  # (1, 0) is the only min-max node


def test_model_checker_trace_format():
    """The verifier.modelcheck.trace format: robots named by number, look events, rounds with
    activations, the configuration after every event."""
    data = {"format": "minmax-verify-trace/1", "initial": [[0, 0], [2, 0], [1, 3]], "loop_start": 1,
            "events": [
                {"step": 1, "kind": "look", "robot": 0, "node": [0, 0], "frame": "id", "destination": [1, 0],
                 "configuration": [[0, 0], [2, 0], [1, 3]]},
                {"step": 2, "kind": "move", "robot": 0, "node": [0, 0], "destination": [1, 0],
                 "configuration": [[1, 0], [2, 0], [1, 3]]},
                {"step": 3, "kind": "round", "activations": [
                    {"robot": 1, "node": [2, 0], "frame": "id", "destination": [1, 0]},
                    {"robot": 2, "node": [1, 3], "frame": "id", "destination": [1, 2]},
                    {"robot": 0, "node": [1, 0], "frame": "id", "destination": [1, 0]}],
                 "configuration": [[1, 0], [1, 0], [1, 2]]}]}
    tr = trace_from_data(data)
    assert [s.config for s in tr.steps] == [Configuration([(0, 0), (2, 0), (1, 3)]),
                                             Configuration([(1, 0), (2, 0), (1, 3)]),
                                             Configuration([(1, 0), (1, 0), (1, 2)])]
    assert tr.steps[2].moves == [((2, 0), (1, 0)), ((1, 3), (1, 2))]
    assert "loop" in tr.steps[1].note
    inp = load_export_input(json.dumps(data))
    text = export(inp, "tikz")
    assert_balanced_tikz(text)
    assert text.count("\\begin{scope}") == 3 and "step 2 (loop)" in text and "step 3}" in text
    assert export(inp, "tikz", single=True).count("->, very thick") == 3
    root = svg_root(export(inp, "svg"))
    assert len(robot_circles(root)) == 3 + 3 + 2
