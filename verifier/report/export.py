"""Pictures of configurations and traces for the authors: SVG, TikZ and ASCII (issue 4).

A picture is first described by a :class:`Scene` (what to draw, in grid coordinates), built
from the definitions of :mod:`verifier.paper.definitions`; the three renderers only translate a
scene.  A scene shows

* the grid lines over a window around everything drawn;
* the robots (filled circles), a multiplicity with its number of robots written inside;
* the min-max nodes V_M(R) (Definition 9), each framed by a red square and, when there are
  few, labelled m1, m2, ... in path order (Definitions 12-13) or sorted order;
* the minimal enclosing diamonds (Definition 8): the MED of the target when a target is
  given; otherwise the single MED when |V_M| = 1, or else every MED (dotted, when at most
  six) together with their intersection IR(R) (Definition 10) dashed;
* the target (when given) framed by a blue double square;
* optional annotations (labels at nodes, points such as a centre of rotation, lines such as
  an axis of symmetry), arrows for moves (solid), pending moves (dashed arrows: a robot that
  has looked and not yet moved) and rings around the robots that act in a trace's event.

A trace in TikZ is one picture per page of frames laid out in rows, the step number under
each frame (:func:`tikz_trace`), sized so that a frame keeps at least ``TIKZ_MIN_UNIT_MM``
per grid unit and a page of frames fits ``TIKZ_PAGE_MM`` (a 12-event trace on one page).

Reading chosen for "the minimal enclosing diamond(s)" when no target is given: draw all of
them and their intersection.  Alternative (``meds="ir"``): only IR; (``meds="none"``): none.

TikZ output uses only commands of plain TikZ/PGF (``grid``, ``circle``, ``rectangle``,
``->``, ``shorten``, ``dashed``, ``help lines``, xcolor mixes); no ``\\usetikzlibrary``.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Iterable, Sequence
from xml.sax.saxutils import escape as _xml_escape

from ..paper.configuration import ConfigError, Configuration, parse_config_text, render_ascii, to_json_list
from ..paper.definitions import (
    Diamond,
    RotatedBox,
    gm_class,
    intersection_rectangle,
    minmax_graph,
    minmax_nodes,
    path_order,
    radius,
)
from ..paper.grid import Node

Point = tuple[float, float]

FORMATS = ("svg", "tikz", "ascii")


# ---------------------------------------------------------------------------------------
# Scenes
# ---------------------------------------------------------------------------------------
@dataclass
class Annotations:
    """Extra marks for a figure (all optional, in grid coordinates).

    ``labels``: text written next to a node; ``points``: (x, y, text) marks at arbitrary
    points (a centre of rotation, a corner of IR); ``lines``: ((x1, y1), (x2, y2), style,
    text) with style ``solid``, ``dashed``, ``dotted`` or ``axis``; ``polygons``: closed
    outlines (list of points, style, text)."""

    labels: dict[Node, str] = field(default_factory=dict)
    points: list[tuple[float, float, str]] = field(default_factory=list)
    lines: list[tuple[Point, Point, str, str]] = field(default_factory=list)
    polygons: list[tuple[list[Point], str, str]] = field(default_factory=list)

    def to_json(self) -> dict:
        return {
            "labels": [[v[0], v[1], t] for v, t in sorted(self.labels.items())],
            "points": [[_num(x), _num(y), t] for x, y, t in self.points],
            "lines": [[[_num(a[0]), _num(a[1])], [_num(b[0]), _num(b[1])], s, t] for a, b, s, t in self.lines],
            "polygons": [[[[_num(x), _num(y)] for x, y in pts], s, t] for pts, s, t in self.polygons],
        }

    @staticmethod
    def from_json(d: dict | None) -> "Annotations":
        if not d:
            return Annotations()
        try:
            return Annotations(
                labels={(int(x), int(y)): str(t) for x, y, t in d.get("labels", [])},
                points=[(float(x), float(y), str(t)) for x, y, t in d.get("points", [])],
                lines=[((float(a[0]), float(a[1])), (float(b[0]), float(b[1])), str(s), str(t))
                       for a, b, s, t in d.get("lines", [])],
                polygons=[([(float(x), float(y)) for x, y in pts], str(s), str(t))
                          for pts, s, t in d.get("polygons", [])],
            )
        except (TypeError, ValueError) as exc:
            raise ConfigError(f"malformed annotations: {exc}") from None


@dataclass
class Scene:
    """Everything one picture shows (see the module docstring)."""

    config: Configuration
    minmax: list[Node]
    minmax_labels: dict[Node, str]
    diamonds: list[tuple[list[Point], str]]  # outline, style ("med", "med-all", "ir")
    target: Node | None = None
    annotations: Annotations = field(default_factory=Annotations)
    arrows: list[tuple[Node, Node]] = field(default_factory=list)
    title: str = ""
    window: tuple[int, int, int, int] | None = None  # fixed extent (shared by a figure's panels)
    pending: list[tuple[Node, Node]] = field(default_factory=list)  # pending moves (dashed arrows)
    highlight: list[Node] = field(default_factory=list)  # robots acting in the event (ringed)

    def extent(self, margin: int = 1) -> tuple[int, int, int, int]:
        """Integer window (xmin, ymin, xmax, ymax) holding everything drawn, plus margin
        (or the fixed ``window``)."""
        if self.window is not None:
            return self.window
        pts: list[Point] = [tuple(map(float, v)) for v in self.config.nodes]
        pts += [tuple(map(float, v)) for v in self.minmax]
        for outline, _ in self.diamonds:
            pts += outline
        pts += [(x, y) for x, y, _ in self.annotations.points]
        for a, b, _, _ in self.annotations.lines:
            pts += [a, b]
        for outline, _, _ in self.annotations.polygons:
            pts += outline
        for a, b in self.arrows + self.pending:
            pts += [a, b]
        if self.target is not None:
            pts.append(self.target)
        import math

        xs = [p[0] for p in pts]
        ys = [p[1] for p in pts]
        return (math.floor(min(xs)) - margin, math.floor(min(ys)) - margin,
                math.ceil(max(xs)) + margin, math.ceil(max(ys)) + margin)


def diamond_outline(M: Diamond) -> list[Point]:
    """The four corners v_c1 (right), v_c2 (top), v_c3 (left), v_c4 (bottom) of M."""
    cx, cy = M.center
    k = M.k
    return [(cx + k, cy), (cx, cy + k), (cx - k, cy), (cx, cy - k)]


def box_outline(B: RotatedBox) -> list[Point]:
    """The corners of a box in rotated coordinates, as points of the plane (x = (u+w)/2,
    y = (u-w)/2; they can be half-integers)."""
    out = []
    for u, w in ((B.u_hi, B.w_lo), (B.u_hi, B.w_hi), (B.u_lo, B.w_hi), (B.u_lo, B.w_lo)):
        out.append((float(Fraction(u + w, 2)), float(Fraction(u - w, 2))))
    return out


def minmax_labelling(R: Configuration) -> dict[Node, str]:
    """Labels m1, m2, ... for the min-max nodes: path order for a step-graph or disconnected
    step-graph (Definitions 12-13), sorted order otherwise; none when there are more than 9."""
    vm = minmax_nodes(R)
    if len(vm) > 9:
        return {}
    if len(vm) == 1:
        return {vm[0]: "m"}
    kind = gm_class(R)
    order = path_order(minmax_graph(R)) if kind in ("step", "disconnected-step") else vm
    return {v: f"m{i + 1}" for i, v in enumerate(order)}


def build_scene(
    R: Configuration,
    target: Node | None = None,
    meds: str = "auto",
    annotations: Annotations | None = None,
    arrows: Iterable[tuple[Node, Node]] = (),
    title: str = "",
    label_minmax: bool = True,
    pending: Iterable[tuple[Node, Node]] = (),
    highlight: Iterable[Node] = (),
) -> Scene:
    """The scene of configuration R.

    ``meds``: ``auto`` (module docstring), ``all`` (every MED and IR), ``ir`` (IR only),
    ``none``.  A target that is a min-max node selects its MED M_target."""
    if meds not in ("auto", "all", "ir", "none"):
        raise ValueError(f"unknown meds option {meds!r}")
    vm = minmax_nodes(R)
    k = radius(R)
    diamonds: list[tuple[list[Point], str]] = []
    if meds != "none":
        if target is not None and target in vm and meds == "auto":
            diamonds.append((diamond_outline(Diamond(target, k)), "med"))
        elif len(vm) == 1 and meds in ("auto", "all"):
            diamonds.append((diamond_outline(Diamond(vm[0], k)), "med"))
        else:
            if meds == "all" or (meds == "auto" and len(vm) <= 6):
                diamonds += [(diamond_outline(Diamond(c, k)), "med-all") for c in vm]
            diamonds.append((box_outline(intersection_rectangle(R)), "ir"))
    annotations = annotations or Annotations()
    # explicit labels (a figure's) replace the automatic m1, m2, ... so that names agree
    labels = minmax_labelling(R) if label_minmax and not annotations.labels else {}
    return Scene(
        config=R,
        minmax=vm,
        minmax_labels=labels,
        diamonds=diamonds,
        target=target,
        annotations=annotations,
        arrows=list(arrows),
        title=title,
        pending=list(pending),
        highlight=list(highlight),
    )


# ---------------------------------------------------------------------------------------
# Traces
# ---------------------------------------------------------------------------------------
@dataclass
class TraceStep:
    """One picture of a trace: the configuration after an event (the initial one for step 0)
    and the moves that event made."""

    config: Configuration
    moves: list[tuple[Node, Node]] = field(default_factory=list)
    note: str = ""
    step: int = 0  # the trace's number of the event (its "step"), 0 for the initial configuration
    pending: list[tuple[Node, Node]] = field(default_factory=list)  # pending moves after the event


@dataclass
class Trace:
    initial: Configuration
    steps: list[TraceStep]
    target: Node | None = None


def _node(p, what: str) -> Node:
    if isinstance(p, dict):  # e.g. {"x": 1, "y": 2}
        p = [p.get("x"), p.get("y")]
    if (not isinstance(p, (list, tuple)) or len(p) != 2
            or not all(isinstance(c, int) and not isinstance(c, bool) for c in p)):
        raise ConfigError(f"{what} is {json.dumps(p)}: expected [x, y] with integers")
    return (p[0], p[1])


def _config(v, what: str) -> Configuration:
    if isinstance(v, dict):
        for key in ("robots", "configuration", "nodes"):
            if key in v:
                v = v[key]
                break
    if not isinstance(v, list) or not v:
        raise ConfigError(f"{what} must be a non-empty list of [x, y]")
    return Configuration([_node(p, f"{what} entry {i}") for i, p in enumerate(v)])


def is_trace_data(data) -> bool:
    return isinstance(data, dict) and "events" in data and ("initial" in data or "start" in data)


def _event_move(ev: dict, i: int) -> tuple[Node | None, Node | None]:
    """(source, destination) of a look/move event; the robot may be named by a number
    (verifier.modelcheck.trace) or by its node."""
    src = next((ev[k] for k in ("from", "node", "source") if k in ev), None)
    if src is None and isinstance(ev.get("robot"), (list, dict)):
        src = ev["robot"]
    dst = next((ev[k] for k in ("to", "destination", "dest") if k in ev), None)
    src = _node(src, f"event {i} robot node") if src is not None else None
    dst = _node(dst, f"event {i} destination") if dst is not None else None
    return src, dst


def trace_from_data(data: dict) -> Trace:
    """Read a trace: the model checker's format (verifier.modelcheck.trace, ``minmax-verify-trace/1``)
    or a simpler one.

    ``{"initial": [[x, y], ...], "events": [...], "target": [x, y]?, "loop_start": i?}``.
    An event has ``kind`` ``look``, ``move`` (default) or ``round`` (with ``activations``,
    each ``{"node", "destination"}``); a look/move names the robot's node (``node``,
    ``from`` or ``robot`` as [x, y]) and ``destination`` / ``to``; ``configuration`` is the
    configuration after the event (computed from the move when absent).  Each event that
    changes the configuration becomes one step; a look changes nothing and is not drawn.
    """
    initial = _config(data.get("initial", data.get("start")), "trace 'initial'")
    events = data.get("events")
    if not isinstance(events, list):
        raise ConfigError("trace 'events' must be a list")
    target = data.get("target")
    target = _node(target, "trace 'target'") if target is not None else None
    loop_start = data.get("loop_start")
    steps = [TraceStep(initial, [], "initial configuration")]
    cur = initial
    for i, ev in enumerate(events):
        if not isinstance(ev, dict):
            raise ConfigError(f"trace event {i} is not an object")
        kind = ev.get("kind", "move")
        if kind == "look":
            continue  # (a loop starting at a look is marked on the next drawn step)
        after = next((ev[k] for k in ("configuration", "after", "config") if k in ev), None)
        if kind == "round":
            acts = ev.get("activations")
            if not isinstance(acts, list):
                raise ConfigError(f"event {i}: a round needs a list of 'activations'")
            moves = [m for m in (_event_move(a, i) for a in acts if isinstance(a, dict))
                     if m[0] is not None and m[1] is not None and m[0] != m[1]]
        else:
            src, dst = _event_move(ev, i)
            moves = [(src, dst)] if src is not None and dst is not None and src != dst else []
        if after is not None:
            nxt = _config(after, f"event {i} configuration")
        elif kind != "round" and moves:
            (src, dst), = moves
            if src not in cur:
                raise ConfigError(f"event {i}: no robot on {list(src)}")
            nxt = cur.move(src, dst)
        elif kind != "round" and src is not None and src == dst:
            nxt = cur  # a null move
        else:
            raise ConfigError(f"event {i} gives neither the configuration after it nor its move")
        if nxt == cur and not moves:
            continue
        if not moves:
            d = _diff_move(cur, nxt)
            moves = [d] if d else []
        t = ev.get("target")
        if t is not None and target is None:
            target = _node(t, f"event {i} target")
        number = ev.get("step", i + 1)
        note = f"event {number}"
        if loop_start is not None and i >= loop_start and not any("loop" in st.note for st in steps):
            note += " (the loop starts at or before this event)" if i > loop_start else " (the loop starts here)"
        steps.append(TraceStep(nxt, moves, note, number if isinstance(number, int) else i + 1,
                               _pending(ev.get("pending"), i)))
        cur = nxt
    return Trace(initial, steps, target)


def _pending(items, i: int) -> list[tuple[Node, Node]]:
    """The pending moves listed by an event (``[{"node", "destination"}, ...]``), if any."""
    if not isinstance(items, list):
        return []
    out = []
    for p in items:
        if isinstance(p, dict) and "node" in p and "destination" in p:
            a, b = _node(p["node"], f"event {i} pending node"), _node(p["destination"], f"event {i} pending destination")
            if a != b:
                out.append((a, b))
    return out


def _diff_move(a: Configuration, b: Configuration) -> tuple[Node, Node] | None:
    """The single robot move turning a into b, if there is exactly one."""
    lost = [v for v in set(a.nodes) | set(b.nodes) if a.multiplicity(v) > b.multiplicity(v)]
    won = [v for v in set(a.nodes) | set(b.nodes) if b.multiplicity(v) > a.multiplicity(v)]
    if len(lost) == 1 and len(won) == 1:
        return (lost[0], won[0])
    return None


# ---------------------------------------------------------------------------------------
# Loading an export input file
# ---------------------------------------------------------------------------------------
@dataclass
class Panel:
    """One picture of a multi-picture figure (for example before and after a move)."""

    config: Configuration
    target: Node | None = None
    annotations: Annotations = field(default_factory=Annotations)
    title: str = ""
    arrows: list[tuple[Node, Node]] = field(default_factory=list)
    meds: str = "auto"  # which diamonds to draw (build_scene)

    def to_json(self) -> dict:
        d = {"robots": to_json_list(self.config), "annotations": self.annotations.to_json(), "title": self.title,
             "arrows": [[list(a), list(b)] for a, b in self.arrows], "meds": self.meds}
        if self.target is not None:
            d["target"] = list(self.target)
        return d

    @staticmethod
    def from_json(d: dict, what: str = "panel") -> "Panel":
        if not isinstance(d, dict):
            raise ConfigError(f"{what} is not an object")
        t = d.get("target")
        arrows = []
        for i, ab in enumerate(d.get("arrows", [])):
            if not isinstance(ab, list) or len(ab) != 2:
                raise ConfigError(f"{what} arrow {i}: expected [[x, y], [x, y]]")
            arrows.append((_node(ab[0], f"{what} arrow {i}"), _node(ab[1], f"{what} arrow {i}")))
        return Panel(
            config=_config(d.get("robots"), f"{what} 'robots'"),
            target=_node(t, f"{what} 'target'") if t is not None else None,
            annotations=Annotations.from_json(d.get("annotations")),
            title=str(d.get("title", "")),
            arrows=arrows,
            meds=str(d.get("meds", "auto")) if d.get("meds", "auto") in ("auto", "all", "ir", "none") else "auto",
        )


@dataclass
class ExportInput:
    """A parsed FILE of ``verify export``: a configuration, a list of panels (a figure file
    of ``verify figures``) or a trace."""

    config: Configuration | None = None
    trace: Trace | None = None
    target: Node | None = None
    annotations: Annotations = field(default_factory=Annotations)
    title: str = ""
    panels: list[Panel] = field(default_factory=list)


def load_export_input(text: str) -> ExportInput:
    """Parse the text of a configuration, figure or trace file (raises ConfigError).

    A JSON object may carry ``target`` ([x, y]), ``annotations`` (see
    :class:`Annotations`) and ``title``; a trace is recognised by ``events``, a figure file
    by ``panels``.  Any other text is read by :func:`verifier.paper.configuration.parse_config_text`."""
    s = text.strip()
    if not s:
        raise ConfigError("the file is empty")
    if s.startswith("{"):
        try:
            data = json.loads(s)
        except json.JSONDecodeError as exc:
            raise ConfigError(f"invalid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}") from None
        ann = Annotations.from_json(data.get("annotations"))
        title = str(data.get("title", ""))
        if is_trace_data(data):
            tr = trace_from_data(data)
            return ExportInput(trace=tr, target=tr.target, annotations=ann, title=title)
        if isinstance(data.get("panels"), list) and data["panels"]:
            panels = [Panel.from_json(p, f"panel {i}") for i, p in enumerate(data["panels"])]
            return ExportInput(panels=panels, title=title)
        target = data.get("target")
        target = _node(target, "'target'") if target is not None else None
        return ExportInput(config=parse_config_text(s), target=target, annotations=ann, title=title)
    return ExportInput(config=parse_config_text(s))


# ---------------------------------------------------------------------------------------
# Number and label formatting
# ---------------------------------------------------------------------------------------
def _num(v: float) -> float | int:
    f = float(v)
    return int(f) if f.is_integer() else round(f, 4)


def _f(v: float) -> str:
    """Short deterministic number text: 3, -1.5, 0.25."""
    f = round(float(v), 4)
    if f == 0:
        f = 0.0
    s = f"{f:.4f}".rstrip("0").rstrip(".")
    return s if s != "-0" else "0"


_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


def _label_parts(text: str) -> tuple[str, str]:
    m = re.fullmatch(r"([A-Za-z]+)'?(\d*)('?)", text)
    if not m:
        return text, ""
    return m.group(1) + m.group(3), m.group(2)


def tex_label(text: str) -> str:
    """``m1`` -> ``$m_{1}$``, ``A`` -> ``$A$``; other text is escaped for LaTeX."""
    base, sub = _label_parts(text)
    if re.fullmatch(r"[A-Za-z]+'?", base):
        return f"${base}_{{{sub}}}$" if sub else f"${base}$"
    return re.sub(r"([#$%&_{}])", r"\\\1", text).replace("~", r"\textasciitilde{}")


def svg_label(text: str) -> str:
    base, sub = _label_parts(text)
    return base + sub.translate(_SUB)


# ---------------------------------------------------------------------------------------
# TikZ
# ---------------------------------------------------------------------------------------
_TIKZ_LINE_STYLE = {
    "solid": "thick, green!50!black",
    "dashed": "thick, dashed, green!50!black",
    "dotted": "thick, dotted, green!50!black",
    "axis": "thick, dash pattern=on 4pt off 2pt on 1pt off 2pt, orange!80!black",
    "arrow": "->, thick, green!50!black",
}
_TIKZ_DIAMOND_STYLE = {
    "med": "thick, blue!70!black",
    "med-all": "dotted, blue!60!black",
    "ir": "thick, dashed, violet",
}


def tikz_picture(scene: Scene, unit_mm: float = 5.0, comment: str = "") -> str:
    """One ``tikzpicture`` environment for the scene (plain TikZ only)."""
    L: list[str] = []
    if comment:
        L += [f"% {line}" for line in comment.splitlines()]
    L.append(f"\\begin{{tikzpicture}}[x={_f(unit_mm)}mm, y={_f(unit_mm)}mm]")
    L += ["  " + line for line in _tikz_body(scene, unit_mm)]
    L.append("\\end{tikzpicture}")
    return "\n".join(L) + "\n"


def _tikz_body(scene: Scene, unit_mm: float = 5.0) -> list[str]:
    """The drawing commands of one scene, in grid coordinates (robot discs and rings keep
    their size relative to a grid unit of ``unit_mm``)."""
    xmin, ymin, xmax, ymax = scene.extent()
    size = unit_mm / 5.0  # discs of 1.1 mm (1.6 mm for a multiplicity) at 5 mm per unit
    L: list[str] = []
    L.append(f"\\draw[help lines, gray!40] ({xmin},{ymin}) grid ({xmax},{ymax});")
    for outline, style in scene.diamonds:
        pts = " -- ".join(f"({_f(x)},{_f(y)})" for x, y in outline)
        L.append(f"\\draw[{_TIKZ_DIAMOND_STYLE[style]}] {pts} -- cycle;")
    for pts, style, text in scene.annotations.polygons:
        path = " -- ".join(f"({_f(x)},{_f(y)})" for x, y in pts)
        L.append(f"\\draw[{_TIKZ_LINE_STYLE.get(style, _TIKZ_LINE_STYLE['solid'])}] {path} -- cycle;")
        if text:
            x, y = pts[0]
            L.append(f"\\node[font=\\scriptsize, anchor=west] at ({_f(x)},{_f(y)}) {{{tex_label(text)}}};")
    for a, b, style, text in scene.annotations.lines:
        L.append(
            f"\\draw[{_TIKZ_LINE_STYLE.get(style, _TIKZ_LINE_STYLE['solid'])}] ({_f(a[0])},{_f(a[1])}) -- "
            f"({_f(b[0])},{_f(b[1])})"
            + (f" node[pos=1, anchor=south, font=\\scriptsize] {{{tex_label(text)}}}" if text else "")
            + ";"
        )
    gap = _f(1.3 * size) + "mm"
    for a, b in scene.arrows:
        L.append(f"\\draw[->, very thick, orange!90!black, shorten <={gap}, shorten >={gap}] "
                 f"({a[0]},{a[1]}) -- ({b[0]},{b[1]});")
    for a, b in scene.pending:
        L.append(f"\\draw[->, thick, dashed, orange!90!black, shorten <={gap}, shorten >={gap}] "
                 f"({a[0]},{a[1]}) -- ({b[0]},{b[1]});")
    for v, c in scene.config.items():
        r = _f((1.1 if c == 1 else 1.6) * size) + "mm"
        L.append(f"\\fill ({v[0]},{v[1]}) circle ({r});")
        if c > 1:
            L.append(f"\\node[white, font=\\tiny\\bfseries, inner sep=0pt] at ({v[0]},{v[1]}) {{{c}}};")
    for v in scene.highlight:
        L.append(f"\\draw[orange!90!black, thick] ({v[0]},{v[1]}) circle ({_f(2.2 * size)}mm);")
    for v in scene.minmax:
        L.append(f"\\draw[red, thick] ({_f(v[0] - 0.32)},{_f(v[1] - 0.32)}) rectangle "
                 f"({_f(v[0] + 0.32)},{_f(v[1] + 0.32)});")
    if scene.target is not None:
        tx, ty = scene.target
        for d in (0.42, 0.52):
            L.append(f"\\draw[blue, thick] ({_f(tx - d)},{_f(ty - d)}) rectangle ({_f(tx + d)},{_f(ty + d)});")
    labels = dict(scene.minmax_labels)
    labels.update(scene.annotations.labels)
    for v, text in sorted(labels.items()):
        L.append(f"\\node[font=\\scriptsize, anchor=south west, inner sep=1pt] at "
                 f"({_f(v[0] + 0.22)},{_f(v[1] + 0.22)}) {{{tex_label(text)}}};")
    for x, y, text in scene.annotations.points:
        L.append(f"\\fill[orange!80!black] ({_f(x)},{_f(y)}) circle (0.6mm);")
        if text:
            L.append(f"\\node[font=\\scriptsize, anchor=north west, inner sep=1pt] at ({_f(x)},{_f(y)}) "
                     f"{{{tex_label(text)}}};")
    return L


TIKZ_PAGE_MM = (120.0, 180.0)
"""Width and height (mm) that one picture of trace frames may take: inside the text block of
the ``article`` class (about 122 x 190 mm at 10pt) and of ``elsarticle``."""
TIKZ_MAX_UNIT_MM = 5.0
TIKZ_MIN_UNIT_MM = 3.0
_TIKZ_GAP_MM = 3.0  # between two frames of a row
_TIKZ_CAPTION_MM = 4.5  # the step number under a frame (\scriptsize, with its gap)


def trace_layout(frames: int, width: int, height: int, page: tuple[float, float] = TIKZ_PAGE_MM) -> tuple[int, int, float]:
    """(columns, rows per picture, mm per grid unit) for ``frames`` frames of ``width`` x
    ``height`` grid units: the largest unit (at most ``TIKZ_MAX_UNIT_MM``) at which all frames
    fit one page; when even ``TIKZ_MIN_UNIT_MM`` does not, that unit (smaller only if one frame
    is wider or taller than the page) and as many frames per page as fit."""
    import math

    W, H = page
    w, h = max(width, 1), max(height, 1)

    def unit_for(cols: int, rows: int) -> float:
        return min(TIKZ_MAX_UNIT_MM, (W - (cols - 1) * _TIKZ_GAP_MM) / (cols * w),
                   (H - rows * _TIKZ_CAPTION_MM - (rows - 1) * _TIKZ_GAP_MM) / (rows * h))

    best = max(((unit_for(c, math.ceil(frames / c)), c) for c in range(1, frames + 1)), default=(TIKZ_MAX_UNIT_MM, 1))
    if best[0] >= TIKZ_MIN_UNIT_MM:
        cols = best[1]
        return cols, math.ceil(frames / cols), best[0]
    u = min(TIKZ_MIN_UNIT_MM, W / w, (H - _TIKZ_CAPTION_MM) / h)
    cols = max(1, int((W + _TIKZ_GAP_MM) // (w * u + _TIKZ_GAP_MM)))
    rows = max(1, int((H + _TIKZ_GAP_MM) // (h * u + _TIKZ_CAPTION_MM + _TIKZ_GAP_MM)))
    return cols, rows, u


def tikz_trace(scenes: Sequence[Scene], captions: Sequence[str], comment: str = "",
               page: tuple[float, float] = TIKZ_PAGE_MM) -> str:
    """The frames of a trace in rows, ``captions[i]`` (the step number) under frame i: one
    ``tikzpicture`` per page of frames (:func:`trace_layout`), separated by blank lines so
    that LaTeX may break the page between them.  The scenes share one window
    (:func:`share_extent`)."""
    scenes = share_extent(list(scenes))
    xmin, ymin, xmax, ymax = scenes[0].extent()
    cols, rows, u = trace_layout(len(scenes), xmax - xmin, ymax - ymin, page)
    pitch_x = (xmax - xmin) + _TIKZ_GAP_MM / u
    pitch_y = (ymax - ymin) + (_TIKZ_CAPTION_MM + _TIKZ_GAP_MM) / u
    per_page = cols * rows
    pictures = []
    for first in range(0, len(scenes), per_page):
        L = [f"% {line}" for line in comment.splitlines()] if comment and not first else []
        L.append(f"\\begin{{tikzpicture}}[x={_f(u)}mm, y={_f(u)}mm]")
        for j, sc in enumerate(scenes[first:first + per_page]):
            r, c = divmod(j, cols)
            ox, oy = c * pitch_x, -r * pitch_y
            L.append(f"  % {sc.title or captions[first + j]}")
            L.append(f"  \\begin{{scope}}[shift={{({_f(ox)},{_f(oy)})}}]")
            L += ["    " + line for line in _tikz_body(sc, u)]
            L.append(f"    \\node[font=\\scriptsize, anchor=north, inner sep=1pt] at ({_f((xmin + xmax) / 2)},{ymin}) "
                     f"{{{tex_label(captions[first + j])}}};")
            L.append("  \\end{scope}")
        L.append("\\end{tikzpicture}")
        pictures.append("\n".join(L) + "\n")
    return "\n".join(pictures)


def tikz_document(pictures: Sequence[str], documentclass: str = "elsarticle") -> str:
    """A complete LaTeX document holding the pictures (for compilation tests)."""
    body = "\n\\medskip\n\n".join(pictures)
    return (
        f"\\documentclass{{{documentclass}}}\n\\usepackage{{tikz}}\n\\begin{{document}}\n"
        f"{body}\n\\end{{document}}\n"
    )


# ---------------------------------------------------------------------------------------
# SVG
# ---------------------------------------------------------------------------------------
_SVG_SCALE = 30
_SVG_PAD = 12
_SVG_TITLE_H = 22
_SVG_LINE_DASH = {"solid": None, "dashed": "6 4", "dotted": "2 3", "axis": "8 3 2 3", "arrow": None}
_SVG_DIAMOND = {
    "med": ('stroke="#1f4fa8" stroke-width="2"', "med"),
    "med-all": ('stroke="#3a63b8" stroke-width="1.2" stroke-dasharray="2 3"', "med"),
    "ir": ('stroke="#7b2a9e" stroke-width="2" stroke-dasharray="6 4"', "ir"),
}


def _svg_panel(scene: Scene, S: int = _SVG_SCALE) -> tuple[list[str], int, int]:
    """SVG elements of one scene, origin at the panel's top-left corner; (elements, w, h)."""
    xmin, ymin, xmax, ymax = scene.extent()
    top = _SVG_TITLE_H if scene.title else 0

    def P(x: float, y: float) -> tuple[str, str]:
        return _f((x - xmin) * S + _SVG_PAD), _f((ymax - y) * S + _SVG_PAD + top)

    w = max((xmax - xmin) * S + 2 * _SVG_PAD, int(len(scene.title) * 7.5) + 2 * _SVG_PAD)
    h = (ymax - ymin) * S + 2 * _SVG_PAD + top
    E: list[str] = []
    if scene.title:
        E.append(f'<text x="{_SVG_PAD}" y="{_SVG_PAD + 6}" font-size="14" font-family="sans-serif">'
                 f"{_xml_escape(scene.title)}</text>")
    E.append('<g class="grid" stroke="#d0d0d0" stroke-width="1">')
    for x in range(xmin, xmax + 1):
        (x1, y1), (x2, y2) = P(x, ymin), P(x, ymax)
        E.append(f'<line x1="{x1}" y1="{y1}" x2="{x2}" y2="{y2}"/>')
    for y in range(ymin, ymax + 1):
        (x1, y1), (x2, y2) = P(xmin, y), P(xmax, y)
        E.append(f'<line x1="{x1}" y1="{y1}" x2="{x2}" y2="{y2}"/>')
    E.append("</g>")

    def poly(points: list[Point]) -> str:
        return " ".join(",".join(P(x, y)) for x, y in points)

    for outline, style in scene.diamonds:
        attrs, cls = _SVG_DIAMOND[style]
        E.append(f'<polygon class="{cls}" points="{poly(outline)}" fill="none" {attrs}/>')
    for pts, style, text in scene.annotations.polygons:
        dash = _SVG_LINE_DASH.get(style)
        d = f' stroke-dasharray="{dash}"' if dash else ""
        E.append(f'<polygon class="annotation" points="{poly(pts)}" fill="none" stroke="#2e7d32" '
                 f'stroke-width="2"{d}/>')
        if text:
            x, y = P(*pts[0])
            E.append(_svg_text(x, y, text, "#2e7d32"))
    for a, b, style, text in scene.annotations.lines:
        (x1, y1), (x2, y2) = P(*a), P(*b)
        dash = _SVG_LINE_DASH.get(style)
        colour = "#c46200" if style == "axis" else "#2e7d32"
        d = f' stroke-dasharray="{dash}"' if dash else ""
        m = ' marker-end="url(#arrow)"' if style == "arrow" else ""
        E.append(f'<line class="annotation" x1="{x1}" y1="{y1}" x2="{x2}" y2="{y2}" stroke="{colour}" '
                 f'stroke-width="2"{d}{m}/>')
        if text:
            E.append(_svg_text(x2, _f(float(y2) - 4), text, colour))
    for a, b in scene.arrows:
        (x1, y1), (x2, y2) = P(*a), P(*b)
        E.append(f'<line class="move" x1="{x1}" y1="{y1}" x2="{x2}" y2="{y2}" stroke="#e07000" '
                 f'stroke-width="3" marker-end="url(#arrow)"/>')
    for a, b in scene.pending:
        (x1, y1), (x2, y2) = P(*a), P(*b)
        E.append(f'<line class="pending" x1="{x1}" y1="{y1}" x2="{x2}" y2="{y2}" stroke="#e07000" '
                 f'stroke-width="2" stroke-dasharray="5 3" marker-end="url(#arrow)"/>')
    for v, c in scene.config.items():
        x, y = P(*v)
        r = 6 if c == 1 else 9
        E.append(f'<circle class="robot" cx="{x}" cy="{y}" r="{r}" fill="black"/>')
        if c > 1:
            E.append(f'<text class="multiplicity" x="{x}" y="{_f(float(y) + 4)}" font-size="11" '
                     f'font-family="sans-serif" font-weight="bold" fill="white" text-anchor="middle">{c}</text>')
    for v in scene.highlight:
        x, y = P(*v)
        E.append(f'<circle class="active" cx="{x}" cy="{y}" r="12" fill="none" stroke="#e07000" stroke-width="2.5"/>')
    q = 0.32 * S
    for v in scene.minmax:
        x, y = P(*v)
        E.append(f'<rect class="minmax" x="{_f(float(x) - q)}" y="{_f(float(y) - q)}" width="{_f(2 * q)}" '
                 f'height="{_f(2 * q)}" fill="none" stroke="red" stroke-width="2"/>')
    if scene.target is not None:
        x, y = P(*scene.target)
        for d in (0.42, 0.52):
            e = d * S
            E.append(f'<rect class="target" x="{_f(float(x) - e)}" y="{_f(float(y) - e)}" width="{_f(2 * e)}" '
                     f'height="{_f(2 * e)}" fill="none" stroke="blue" stroke-width="1.5"/>')
    labels = dict(scene.minmax_labels)
    labels.update(scene.annotations.labels)
    for v, text in sorted(labels.items()):
        x, y = P(v[0] + 0.25, v[1] + 0.25)
        E.append(_svg_text(x, y, text, "#222"))
    for px, py, text in scene.annotations.points:
        x, y = P(px, py)
        E.append(f'<rect class="point" x="{_f(float(x) - 3)}" y="{_f(float(y) - 3)}" width="6" height="6" '
                 f'fill="#c46200"/>')
        if text:
            E.append(_svg_text(_f(float(x) + 4), _f(float(y) + 14), text, "#c46200"))
    return E, w, h


def _svg_text(x: str, y: str, text: str, colour: str) -> str:
    return (f'<text class="label" x="{x}" y="{y}" font-size="13" font-family="serif" font-style="italic" '
            f'fill="{colour}">{_xml_escape(svg_label(text))}</text>')


SVG_DEFS = ('<defs><marker id="arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="5" markerHeight="5" '
            'orient="auto"><path d="M 0 0 L 10 5 L 0 10 z" fill="#e07000"/></marker></defs>')
"""The arrow head every move refers to (``url(#arrow)``): once per SVG file, or once per page
holding several inline SVGs (:mod:`verifier.report.html`)."""


def svg_document(scenes: Sequence[Scene], title: str = "", standalone: bool = True) -> str:
    """One SVG showing the scenes stacked vertically: a standalone file, or (``standalone``
    False) an ``<svg>`` element to put inside an HTML page, without the XML declaration and
    without :data:`SVG_DEFS` (the page holds them once)."""
    blocks, widths, y = [], [], 0
    for sc in scenes:
        E, w, h = _svg_panel(sc)
        blocks.append((y, E))
        widths.append(w)
        y += h
    W, H = max(widths), y
    out = ['<?xml version="1.0" encoding="UTF-8"?>'] if standalone else []
    out += [
        f'<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="{W}" height="{H}" viewBox="0 0 {W} {H}">',
        f"<title>{_xml_escape(title or 'configuration')}</title>",
    ]
    out += [SVG_DEFS] if standalone else []
    out.append(f'<rect x="0" y="0" width="{W}" height="{H}" fill="white"/>')
    for i, (oy, E) in enumerate(blocks):
        ident = f' id="panel{i}"' if standalone else ""  # ids are unique within a page
        out.append(f'<g class="panel"{ident} transform="translate(0,{oy})">')
        out += E
        out.append("</g>")
    out.append("</svg>")
    return "\n".join(out) + "\n"


# ---------------------------------------------------------------------------------------
# ASCII
# ---------------------------------------------------------------------------------------
ASCII_LEGEND = "o robot, digit multiplicity, * min-max node (O: robot on one), T target"


def ascii_picture(scene: Scene, margin: int = 1) -> str:
    """verifier.paper.configuration.render_ascii with the min-max nodes marked ``*`` and the target ``T``."""
    marks = {v: "*" for v in scene.minmax}
    if scene.target is not None:
        marks[scene.target] = "T"
    if scene.window is not None:
        return render_ascii(scene.config, marks, extent=scene.window)
    return render_ascii(scene.config, marks, margin=margin)


# ---------------------------------------------------------------------------------------
# Public entry points
# ---------------------------------------------------------------------------------------
def share_extent(scenes: list[Scene]) -> list[Scene]:
    """Give every scene the union of their extents, so that panels line up."""
    if len(scenes) > 1:
        ext = [sc.extent() for sc in scenes]
        win = (min(e[0] for e in ext), min(e[1] for e in ext), max(e[2] for e in ext), max(e[3] for e in ext))
        for sc in scenes:
            sc.window = win
    return scenes


def scenes_for(inp: ExportInput, single: bool = False, meds: str = "auto") -> list[Scene]:
    """The scenes to draw for an input: one for a configuration; for a trace one per step,
    or (``single``) one picture of the initial configuration with every move as an arrow."""
    if inp.config is not None:
        return [build_scene(inp.config, inp.target, meds, inp.annotations, title=inp.title)]
    if inp.panels:
        return share_extent([build_scene(p.config, p.target, p.meds if meds == "auto" else meds, p.annotations,
                                         arrows=p.arrows, title=p.title) for p in inp.panels])
    tr = inp.trace
    assert tr is not None
    if single:
        arrows = [m for s in tr.steps for m in s.moves]
        return [build_scene(tr.initial, tr.target, meds, inp.annotations, arrows=arrows,
                            title=inp.title or "trace")]
    out = []
    for i, s in enumerate(tr.steps):
        head = "initial configuration" if i == 0 else step_caption(s)
        if s.moves:
            head += ": " + ", ".join(f"({a[0]},{a[1]}) -> ({b[0]},{b[1]})" for a, b in s.moves)
        ann = inp.annotations if i == 0 else Annotations()
        out.append(build_scene(s.config, tr.target, meds, ann, arrows=list(s.moves), title=head, pending=s.pending))
    return share_extent(out)


def step_caption(s: TraceStep) -> str:
    """``step N`` (the trace's number of the event after which the frame is drawn; ``C(0)``
    for the initial configuration), with ``(loop)`` where a fair cycle's loop starts."""
    if s.step == 0:
        return "C(0)"
    return f"step {s.step}" + (" (loop)" if "loop" in s.note else "")


def export(inp: ExportInput, fmt: str, single: bool = False, meds: str = "auto") -> str:
    """The text of the picture(s) of ``inp`` in format ``svg``, ``tikz`` or ``ascii``."""
    if fmt not in FORMATS:
        raise ValueError(f"unknown format {fmt!r}")
    scenes = scenes_for(inp, single, meds)
    if fmt == "svg":
        return svg_document(scenes, inp.title or (scenes[0].title if scenes else ""))
    if fmt == "tikz" and inp.trace is not None and not single:
        return tikz_trace(scenes, [step_caption(s) for s in inp.trace.steps],
                          comment=f"{inp.title or 'trace'}: {len(scenes)} frames, the step number under each; "
                                  "generated by verify export")
    if fmt == "tikz":
        parts = []
        for sc in scenes:
            parts.append(tikz_picture(sc, comment=(sc.title or "configuration") + "; generated by verify export"))
        return "\n".join(parts)
    blocks = []
    for sc in scenes:
        head = [sc.title] if sc.title else []
        if sc.arrows:
            head.append("moves: " + ", ".join(f"({a[0]},{a[1]})->({b[0]},{b[1]})" for a, b in sc.arrows))
        blocks.append("\n".join(head + [ascii_picture(sc)]))
    return "\n\n".join(blocks) + "\n\n" + ASCII_LEGEND + "\n"


def config_json(R: Configuration, **extra) -> str:
    """A configuration as JSON (``{"robots": [[x, y], ...], ...}``), readable back by
    :func:`verifier.paper.configuration.parse_config` and by :func:`load_export_input`."""
    d = {"robots": to_json_list(R)}
    d.update(extra)
    return json.dumps(d, indent=1, sort_keys=True)

