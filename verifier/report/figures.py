"""The paper's missing figures: a configuration for every caption, found by search and
checked by the definitions (issue 4, ``verify figures``).

Every ``\\includegraphics`` of the paper is empty.  For each figure this module holds a
:class:`FigureSpec`: the caption in our own words, a *check* (a function stating in code
what a configuration must satisfy to show what the caption says, using only
:mod:`verifier.paper.definitions`, :mod:`verifier.paper.symmetry` and :mod:`verifier.paper.classes`) and a
*search* that finds the first configuration passing the check:

* ``enumerate``: configurations of n distinct robots in increasing n (from 3), then
  increasing MER (larger side, then area), then lexicographic choice of nodes in the MER;
* ``random``: a seeded random search (seed 0, 1, 2, ...; each seed draws one candidate),
  used for the examples with n >= 9 robots and for symmetric configurations, which are
  drawn as unions of orbits of a fixed grid symmetry.

Both are deterministic.  When a caption cannot be met the result says so with the reason
(status ``impossible``) and no configuration is invented.

Readability conditions added to some checks (stated in each check's docstring): labelled
min-max nodes are empty, so a label never hides a robot.
"""

from __future__ import annotations

import itertools
import random
import re
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable, Iterator

from ..paper.classes import algorithm_class, in_U_literal, ir_fixed_sides, rotations
from ..paper.configuration import Configuration
from ..paper.definitions import (
    Diamond,
    boundary,
    gm_class,
    intersection_rectangle,
    minmax_graph,
    minmax_nodes,
    path_order,
    radius,
)
from .export import Annotations, Panel, box_outline
from ..paper.grid import Node, manhattan, neighbours, rotated
from ..paper.symmetry import automorphisms, frame_strings, is_asymmetric, key_frames

ALGORITHM_MIN_ROBOTS = 9
"""Section 4: the algorithm is stated for configurations of at least nine robots."""


# ---------------------------------------------------------------------------------------
# Results and specs
# ---------------------------------------------------------------------------------------
@dataclass
class FigureResult:
    """The outcome of one figure's search.

    ``status``: ``found`` (panels hold the configuration(s), ``facts`` what the check
    computed), ``impossible`` (``reason`` says why no configuration can meet the caption) or
    ``not-found`` (the bounded search found nothing; not a proof of impossibility)."""

    status: str
    panels: list[Panel] = field(default_factory=list)
    facts: dict = field(default_factory=dict)
    reason: str = ""
    search: str = ""
    findings: list[str] = field(default_factory=list)


@dataclass
class FigureSpec:
    id: str
    paper_label: str  # the \label of the figure in the paper's source
    section: str
    caption: str  # our paraphrase of the caption
    algorithm: bool  # the caption concerns the algorithm (n >= 9 required)
    check: Callable[[list[Panel]], tuple[bool, dict]]
    search: Callable[[], FigureResult]

    @property
    def check_text(self) -> str:
        return " ".join((self.check.__doc__ or "").split())


def _pts(vs) -> list[list[int]]:
    return [[v[0], v[1]] for v in vs]


# ---------------------------------------------------------------------------------------
# Search helpers
# ---------------------------------------------------------------------------------------
def enumerate_configurations(n_min: int = 3, n_max: int = 6, side_max: int = 6) -> Iterator[Configuration]:
    """Configurations of n distinct robots, in increasing n, then increasing larger MER
    side, then area, then lexicographic choice of nodes; only those whose MER is exactly the
    w x h box (w >= h) at the origin, so each shape is met once per placement."""
    for n in range(n_min, n_max + 1):
        shapes = sorted(((w, h) for w in range(1, side_max + 1) for h in range(1, w + 1) if w * h >= n),
                        key=lambda s: (s[0], s[0] * s[1], s))
        for w, h in shapes:
            box = [(x, y) for x in range(w) for y in range(h)]
            for combo in itertools.combinations(box, n):
                xs = [v[0] for v in combo]
                ys = [v[1] for v in combo]
                if min(xs) == 0 and max(xs) == w - 1 and min(ys) == 0 and max(ys) == h - 1:
                    yield Configuration(combo)


def first_enumerated(pred: Callable[[Configuration], object], **bounds) -> tuple[Configuration, object] | None:
    """The first enumerated configuration for which ``pred`` returns a truthy witness."""
    for R in enumerate_configurations(**bounds):
        w = pred(R)
        if w:
            return R, w
    return None


def random_configuration(rng: random.Random, n: int, side: int) -> Configuration:
    """n distinct nodes drawn uniformly from the side x side box."""
    box = [(x, y) for x in range(side) for y in range(side)]
    return Configuration(rng.sample(box, n))


def symmetric_configuration(rng: random.Random, n: int, side: int, orbit: Callable[[Node], list[Node]]) -> Configuration | None:
    """A union of orbits of random nodes of the box [-side, side]^2 with exactly n nodes
    (None when the draw overshoots n)."""
    nodes: set[Node] = set()
    box = [(x, y) for x in range(-side, side + 1) for y in range(-side, side + 1)]
    rng.shuffle(box)
    for v in box:
        orb = set(orbit(v))
        if len(nodes | orb) <= n:
            nodes |= orb
        if len(nodes) == n:
            return Configuration(nodes)
    return None


def first_random(pred: Callable[[Configuration], object], draw: Callable[[random.Random], Configuration | None],
                 seeds: int = 4000) -> tuple[Configuration, object, int] | None:
    """Seeds 0, 1, ...: the first drawn configuration for which ``pred`` gives a witness."""
    for seed in range(seeds):
        R = draw(random.Random(seed))
        if R is None:
            continue
        w = pred(R)
        if w:
            return R, w, seed
    return None


def moves_towards(v: Node, m: Node) -> list[Node]:
    """The neighbours of v strictly closer to m: a move of a robot on v "towards m"
    (Section 3, Observations 2-3)."""
    d = manhattan(v, m)
    return [w for w in neighbours(v) if manhattan(w, m) == d - 1]


def labelled_minmax(R: Configuration) -> dict[Node, str]:
    """m1, m2, ... in path order (step-graph, disconnected step-graph) or sorted order."""
    vm = minmax_nodes(R)
    if len(vm) == 1:
        return {vm[0]: "m"}
    kind = gm_class(R)
    order = path_order(minmax_graph(R)) if kind in ("step", "disconnected-step") else vm
    return {v: f"m{i + 1}" for i, v in enumerate(order)}


def _minmax_empty(R: Configuration) -> bool:
    return not any(v in R for v in minmax_nodes(R))


def _single(panels: list[Panel]) -> Configuration:
    return panels[0].config


def _found(panels: list[Panel], check, search: str, findings=()) -> FigureResult:
    ok, facts = check(panels)
    assert ok, f"search returned a configuration its check rejects: {facts}"
    return FigureResult("found", panels, facts, search=search, findings=list(findings))


# ---------------------------------------------------------------------------------------
# Figure 1: the largest lexicographic string (Section 2, Configuration View)
# ---------------------------------------------------------------------------------------
FIGURE1_STRING = "01000100010100100000010001000101000"
"""The string s_CB the text of Section 2 gives for Figure 1 (a data value, not prose)."""


def figure1_corners(R: Configuration) -> dict[str, Node]:
    """The corners A, B, C, D of the MER named as in Section 2: C is the key corner, CB the
    string direction (the shorter side), CD the longer side and A opposite C.  Only for
    a configuration with a single key frame."""
    (f,) = key_frames(R)
    C = f.corner()
    inv = f.g.inverse()

    def back(x: int, y: int) -> Node:  # frame coordinates -> configuration coordinates
        p = inv((x - f.offset[0], y - f.offset[1]))
        return p

    width = len(f.string) // (f.height + 1) - 1
    return {"C": C, "B": back(0, f.height), "D": back(width, 0), "A": back(width, f.height)}


def check_figure1(panels: list[Panel]) -> tuple[bool, dict]:
    """The configuration's largest string over the MER corners and admissible string
    directions (Section 2) equals the string s_CB quoted for Figure 1, it is reached by
    exactly one frame (a unique key corner), the MER is not a square, the string runs
    along the shorter side from the key corner, and the labels A, B, C, D name the MER
    corners with C the key corner and B the far end of the first scanned line."""
    R = _single(panels)
    frames = key_frames(R)
    best = "".join(map(str, frames[0].string))
    facts = {"key_string": best, "paper_string": FIGURE1_STRING, "key_frames": len(frames)}
    if best != FIGURE1_STRING or len(frames) != 1:
        return False, facts
    xs = [v[0] for v in R.nodes]
    ys = [v[1] for v in R.nodes]
    w, h = max(xs) - min(xs), max(ys) - min(ys)
    corners = figure1_corners(R)
    labels = {t: v for v, t in panels[0].annotations.labels.items()}
    facts.update(mer_sides_edges=sorted([w, h]), corners={k: list(v) for k, v in corners.items()},
                 all_strings=sorted({"".join(map(str, f.string)) for f in frame_strings(R)}, reverse=True))
    ok = w != h and frames[0].height == min(w, h) and all(labels.get(k) == v for k, v in corners.items())
    ok = ok and manhattan(corners["C"], corners["B"]) == min(w, h) and manhattan(corners["C"], corners["D"]) == max(w, h)
    return ok, facts


def search_figure1() -> FigureResult:
    """Reconstruction rather than search: the string fixes the picture.  Frames scan the
    MER column by column from the lower-left corner (verifier.paper.symmetry.Frame), so node
    (x, y) of the frame is character x*(h+1) + y of the string; h + 1 = 5 nodes per line
    (the shorter side CB) and 7 lines."""
    s = FIGURE1_STRING
    per_line = 5
    nodes = [(i // per_line, i % per_line) for i, ch in enumerate(s) if ch == "1"]
    R = Configuration(nodes)
    if len(key_frames(R)) != 1 or "".join(map(str, key_frames(R)[0].string)) != s:
        return FigureResult("impossible", reason="the quoted string is not the largest string of the "
                            "configuration it describes", search="reconstruction from s_CB")
    corners = figure1_corners(R)
    ann = Annotations(labels={v: k for k, v in corners.items()},
                      lines=[((corners["C"][0] - 0.6, corners["C"][1]), (corners["B"][0] - 0.6, corners["B"][1]),
                              "arrow", "")],
                      polygons=[([tuple(map(float, corners[k])) for k in "CDAB"], "solid", "")])
    return _found([Panel(R, annotations=ann, title="Figure 1: key corner C, string direction CB", meds="none")],
                  check_figure1, "reconstruction from the string s_CB of Section 2")


# ---------------------------------------------------------------------------------------
# Figure 2 (Observation 1): more than one min-max node
# ---------------------------------------------------------------------------------------
def check_figure2(panels: list[Panel]) -> tuple[bool, dict]:
    """V_M(R) (Definition 9) has exactly two nodes, labelled m1 and m2, and (readability)
    no robot stands on them."""
    R = _single(panels)
    vm = minmax_nodes(R)
    labels = panels[0].annotations.labels
    facts = {"minmax_nodes": _pts(vm), "radius": radius(R), "n": R.n}
    ok = len(vm) == 2 and _minmax_empty(R) and sorted(labels.get(v, "") for v in vm) == ["m1", "m2"]
    return ok, facts


def _simple_search(check, pred, title, bounds=None) -> FigureResult:
    bounds = bounds or {}
    hit = first_enumerated(pred, **bounds)
    if hit is None:
        return FigureResult("not-found", search=f"enumeration {bounds}")
    R, _ = hit
    return _found([Panel(R, annotations=Annotations(labels=labelled_minmax(R)), title=title)], check,
                  "enumeration: n >= 3, increasing n and MER, lexicographic")


def search_figure2() -> FigureResult:
    return _simple_search(check_figure2, lambda R: len(minmax_nodes(R)) == 2 and _minmax_empty(R),
                          "Figure 2: two min-max nodes")


# ---------------------------------------------------------------------------------------
# Figure 3 (Observation 2): a min-max node lost after robots move towards it
# ---------------------------------------------------------------------------------------
def check_figure3(panels: list[Panel]) -> tuple[bool, dict]:
    """Three panels R, R', R'': m1 and m2 are min-max nodes of R (m1 != m2); R' is R after
    the robot r1 moves to a neighbour strictly closer to m1, R'' is R' after a different
    robot r3 (a third robot r2 exists and does not move) moves to a neighbour strictly closer
    to m1; in R'' m1 is not a min-max node and V_M(R'') = {m2}.  Readability: no robot on
    m1 or m2 in R."""
    if len(panels) != 3:
        return False, {"panels": len(panels)}
    R, R1, R2 = (p.config for p in panels)
    lab = {t: v for v, t in panels[0].annotations.labels.items()}
    try:
        m1, m2, r1, r2, r3 = (lab[k] for k in ("m1", "m2", "r1", "r2", "r3"))
    except KeyError as exc:
        return False, {"missing label": str(exc)}
    if len(panels[1].arrows) != 1 or len(panels[2].arrows) != 1:
        return False, {"arrows": [len(p.arrows) for p in panels]}
    (a1, b1), = panels[1].arrows
    (a3, b3), = panels[2].arrows
    facts = {"V_M(R)": _pts(minmax_nodes(R)), "V_M(R')": _pts(minmax_nodes(R1)), "V_M(R'')": _pts(minmax_nodes(R2)),
             "m1": list(m1), "m2": list(m2), "moves": [[list(a1), list(b1)], [list(a3), list(b3)]]}
    ok = (
        m1 != m2 and {m1, m2} <= set(minmax_nodes(R))
        and len({r1, r2, r3}) == 3 and all(r in R for r in (r1, r2, r3))
        and a1 == r1 and b1 in moves_towards(r1, m1) and R1 == R.move(r1, b1)
        and a3 == r3 and b3 in moves_towards(r3, m1) and R2 == R1.move(r3, b3)
        and minmax_nodes(R2) == [m2] and m1 not in R and m2 not in R
    )
    return ok, facts


def search_figure3() -> FigureResult:
    def pred(R: Configuration):
        vm = minmax_nodes(R)
        if len(vm) < 2:
            return None
        for m1 in vm:
            if m1 in R:
                continue
            movers = [r for r in R.nodes if r != m1]
            for r1, r3 in itertools.permutations(movers, 2):
                for d1 in moves_towards(r1, m1):
                    R1 = R.move(r1, d1)
                    for d3 in moves_towards(r3, m1):
                        R2 = R1.move(r3, d3)
                        vm2 = minmax_nodes(R2)
                        if len(vm2) == 1 and vm2[0] != m1 and vm2[0] in vm and vm2[0] not in R:
                            others = [r for r in R.nodes if r not in (r1, r3)]
                            if others:
                                return (m1, vm2[0], r1, d1, r3, d3, others[0])
        return None

    hit = first_enumerated(pred, n_min=3, n_max=5, side_max=5)
    if hit is None:
        return FigureResult("not-found", search="enumeration n <= 5, MER side <= 5")
    R, (m1, m2, r1, d1, r3, d3, r2) = hit
    R1 = R.move(r1, d1)
    R2 = R1.move(r3, d3)
    lab = {m1: "m1", m2: "m2", r1: "r1", r2: "r2", r3: "r3"}
    panels = [
        Panel(R, annotations=Annotations(labels=lab), title="R: min-max nodes m1, m2"),
        Panel(R1, annotations=Annotations(labels={m1: "m1", m2: "m2", d1: "r1"}), arrows=[(r1, d1)],
              title="r1 moves towards m1"),
        Panel(R2, annotations=Annotations(labels={m1: "m1", m2: "m2", d3: "r3"}), arrows=[(r3, d3)],
              title="r3 moves towards m1: m2 is the only min-max node"),
    ]
    return _found(panels, check_figure3, "enumeration: n >= 3, increasing n and MER, lexicographic; "
                  "then min-max node m1, ordered pairs of robots and their moves towards m1")


# ---------------------------------------------------------------------------------------
# Figure 4 (Observation 3): a new min-max node created by a move
# ---------------------------------------------------------------------------------------
def check_figure4(panels: list[Panel]) -> tuple[bool, dict]:
    """Two panels R, R': m1 is a min-max node of R; R' is R after robot r1 moves to a
    neighbour strictly closer to m1; m2 is a min-max node of R' that is not one of R.
    Added condition (so that the new node is created rather than swapped in): m1 is still
    a min-max node of R'.  Readability: no robot on m1 in R, none on m2 in R'."""
    if len(panels) != 2:
        return False, {"panels": len(panels)}
    R, R1 = panels[0].config, panels[1].config
    lab = {t: v for v, t in panels[0].annotations.labels.items()}
    lab1 = {t: v for v, t in panels[1].annotations.labels.items()}
    m1, r1, m2 = lab.get("m1"), lab.get("r1"), lab1.get("m2")
    if len(panels[1].arrows) != 1:
        return False, {"arrows": len(panels[1].arrows)}
    (a, b), = panels[1].arrows
    facts = {"V_M(R)": _pts(minmax_nodes(R)), "V_M(R')": _pts(minmax_nodes(R1)), "move": [list(a), list(b)]}
    ok = (
        m1 is not None and r1 is not None and m2 is not None
        and m1 in minmax_nodes(R) and r1 in R and a == r1 and b in moves_towards(r1, m1)
        and R1 == R.move(r1, b) and m2 in minmax_nodes(R1) and m2 not in minmax_nodes(R)
        and m1 in minmax_nodes(R1) and m1 not in R and m2 not in R1
    )
    return ok, facts


def search_figure4() -> FigureResult:
    def pred(R: Configuration):
        vm = minmax_nodes(R)
        for m1 in vm:
            if m1 in R:
                continue
            for r1 in R.nodes:
                if r1 == m1:
                    continue
                for d in moves_towards(r1, m1):
                    R1 = R.move(r1, d)
                    vm1 = minmax_nodes(R1)
                    new = [v for v in vm1 if v not in vm]
                    if new and m1 in vm1 and not any(v in R1 for v in new):
                        return (m1, r1, d, new[0])
        return None

    hit = first_enumerated(pred, n_min=3, n_max=5, side_max=5)
    if hit is None:
        return FigureResult("not-found", search="enumeration n <= 5, MER side <= 5")
    R, (m1, r1, d, m2) = hit
    R1 = R.move(r1, d)
    panels = [
        Panel(R, annotations=Annotations(labels={m1: "m1", r1: "r1"}), title="R: m1 is a min-max node"),
        Panel(R1, annotations=Annotations(labels={m1: "m1", m2: "m2", d: "r1"}), arrows=[(r1, d)],
              title="after r1 moves towards m1: new min-max node m2"),
    ]
    return _found(panels, check_figure4, "enumeration: n >= 3, increasing n and MER, lexicographic; "
                  "then min-max node m1, robot r1 and its moves towards m1")


# ---------------------------------------------------------------------------------------
# Figures step, disconnected, Fourcycle (Section 3): the three shapes of G_M (Theorem 1)
# ---------------------------------------------------------------------------------------
def check_step(panels: list[Panel]) -> tuple[bool, dict]:
    """G_M(R) (Definition 11) is a step-graph (Definition 12) with exactly three nodes,
    labelled m1, m2, m3 in path order; (readability) no robot on them."""
    R = _single(panels)
    vm = minmax_nodes(R)
    ok = gm_class(R) == "step" and len(vm) == 3 and _minmax_empty(R)
    ok = ok and [panels[0].annotations.labels.get(v) for v in path_order(minmax_graph(R))] == ["m1", "m2", "m3"]
    return ok, {"minmax_nodes": _pts(vm), "gm_class": gm_class(R), "n": R.n}


def check_disconnected(panels: list[Panel]) -> tuple[bool, dict]:
    """G_M(R) is a disconnected step-graph (Definition 13) with exactly two nodes m1, m2;
    (readability) no robot on them."""
    R = _single(panels)
    vm = minmax_nodes(R)
    ok = gm_class(R) == "disconnected-step" and len(vm) == 2 and _minmax_empty(R)
    ok = ok and sorted(panels[0].annotations.labels.get(v, "") for v in vm) == ["m1", "m2"]
    return ok, {"minmax_nodes": _pts(vm), "gm_class": gm_class(R), "n": R.n}


def check_fourcycle(panels: list[Panel]) -> tuple[bool, dict]:
    """G_M(R) is a cycle of length four (Theorem 1, item 3) with nodes m1..m4; (readability)
    no robot on them."""
    R = _single(panels)
    vm = minmax_nodes(R)
    ok = gm_class(R) == "four-cycle" and _minmax_empty(R)
    ok = ok and sorted(panels[0].annotations.labels.get(v, "") for v in vm) == ["m1", "m2", "m3", "m4"]
    return ok, {"minmax_nodes": _pts(vm), "gm_class": gm_class(R), "n": R.n}


def search_step() -> FigureResult:
    return _simple_search(check_step, lambda R: len(minmax_nodes(R)) == 3 and gm_class(R) == "step"
                          and _minmax_empty(R), "step-graph m1, m2, m3")


def search_disconnected() -> FigureResult:
    return _simple_search(check_disconnected, lambda R: len(minmax_nodes(R)) == 2
                          and gm_class(R) == "disconnected-step" and _minmax_empty(R),
                          "disconnected step-graph m1, m2")


def search_fourcycle() -> FigureResult:
    return _simple_search(check_fourcycle, lambda R: gm_class(R) == "four-cycle" and _minmax_empty(R),
                          "four-cycle m1, m2, m3, m4")


# ---------------------------------------------------------------------------------------
# Lemma 19's figure: rotational symmetry and a four-cycle, centre O
# ---------------------------------------------------------------------------------------
def _ir_corner_labels(R: Configuration) -> list[tuple[float, float, str]]:
    """IR(R) = ABCD: A the top corner, then B, C, D clockwise (our naming; the paper does not
    fix which corner is A)."""
    pts = box_outline(intersection_rectangle(R))  # (u_hi,w_lo), (u_hi,w_hi), (u_lo,w_hi), (u_lo,w_lo)
    top = max(range(4), key=lambda i: (pts[i][1], -pts[i][0]))
    # box_outline runs: top-ish, right, bottom, left (clockwise in the plane); start at the top
    order = [pts[(top + j) % 4] for j in range(4)]
    return [(x, y, name) for (x, y), name in zip(order, "ABCD")]


def check_rot_fourcycle(panels: list[Panel]) -> tuple[bool, dict]:
    """R admits a rotation (an automorphism of the configuration, Section 2), G_M(R) is a
    four-cycle, and the marked point O is the rotation's centre, which is the centre of the
    unit square V_M(R) and the crossing of the diagonals AC and BD of IR(R) = ABCD (what the
    proof of Lemma 19 asserts); O is not a grid node, so the rotation is partitive."""
    R = _single(panels)
    rots = rotations(R)
    vm = minmax_nodes(R)
    pts = {t: (x, y) for x, y, t in panels[0].annotations.points}
    facts = {"minmax_nodes": _pts(vm), "rotations": [a.describe() for a in rots], "n": R.n}
    if gm_class(R) != "four-cycle" or not rots or "O" not in pts:
        return False, facts
    O = pts["O"]
    cx = Fraction(sum(v[0] for v in vm), 4)
    cy = Fraction(sum(v[1] for v in vm), 4)
    A, B, C, D = (pts[k] for k in "ABCD")
    mid_ac = ((A[0] + C[0]) / 2, (A[1] + C[1]) / 2)
    mid_bd = ((B[0] + D[0]) / 2, (B[1] + D[1]) / 2)
    ok = all(tuple(map(float, a.center)) == O and a.center_kind == "square" for a in rots)
    ok = ok and (float(cx), float(cy)) == O and mid_ac == O and mid_bd == O
    return ok, facts


def search_rot_fourcycle() -> FigureResult:
    def orbit90(v: Node) -> list[Node]:  # rotation by 90 degrees about (1/2, 1/2)
        x, y = v
        return [(x, y), (1 - y, x), (1 - x, 1 - y), (y, 1 - x)]

    def pred(R: Configuration):
        return gm_class(R) == "four-cycle" and bool(rotations(R)) and _minmax_empty(R)

    for n in (4, 8, 12):
        hit = first_random(pred, lambda rng: symmetric_configuration(rng, n, 3, orbit90), seeds=3000)
        if hit:
            break
    if not hit:
        return FigureResult("not-found", search="random unions of rot90 orbits about (1/2,1/2)")
    R, _, seed = hit
    rot = rotations(R)[0]
    O = tuple(map(float, rot.center))
    ann = Annotations(labels=labelled_minmax(R), points=_ir_corner_labels(R) + [(O[0], O[1], "O")])
    A, B, C, D = [(x, y) for x, y, _ in ann.points[:4]]
    ann.lines += [(A, C, "dotted", ""), (B, D, "dotted", "")]
    return _found([Panel(R, annotations=ann, title="rotation about O, V_M a four-cycle")], check_rot_fourcycle,
                  f"seeded random unions of orbits of the rotation by 90 degrees about (1/2, 1/2), n = {R.n}, "
                  f"seed {seed}",
                  findings=["A rotation can fix a four-cycle: its centre is the centre of the unit square "
                            "V_M(R), never a grid node, so Lemma 19's conclusion (partitive) holds here."])


# ---------------------------------------------------------------------------------------
# Lemma 20's figure: the reflections about L1 and L2 leave IR (disconnected step-graph)
# ---------------------------------------------------------------------------------------
def lemma20_geometry(R: Configuration) -> dict | None:
    """The objects of Lemma 20's proof for a disconnected step-graph G_M(R) whose nodes run
    from the upper left to the lower right (the proof's picture): m_1 ... m_p top to bottom,
    M_j the MED centred at m_j, IR = ABCD with BC on B_DR(M_1), DA on B_UL(M_p), CD on
    B_DL(M_p), AB on B_UR(M_{p-1}); L1 the vertical line through m_p, L2 through m_{p-1}.
    None if G_M(R) is not such a graph."""
    if gm_class(R) != "disconnected-step":
        return None
    ms = sorted(minmax_nodes(R), key=lambda v: (-v[1], v[0]))
    if any(rotated(v)[0] != rotated(ms[0])[0] for v in ms):
        return None  # nodes run lower-left to upper-right: mirror the configuration first
    ir = intersection_rectangle(R)
    k = radius(R)
    p = len(ms)
    cd = [v for v in R.nodes if rotated(v)[0] == ir.u_lo and ir.contains(v)]
    ab = [v for v in R.nodes if rotated(v)[0] == ir.u_hi and ir.contains(v)]
    # sanity: the sides are parts of the named boundaries
    assert all(v in boundary(Diamond(ms[-1], k), "DL") for v in cd)
    assert all(v in boundary(Diamond(ms[-2], k), "UR") for v in ab)
    return {"m": ms, "p": p, "k": k, "ir": ir, "CD": cd, "AB": ab, "L1": ms[-1][0], "L2": ms[-2][0]}


def _mirror_x(v: Node, axis_x: int) -> Node:
    return (2 * axis_x - v[0], v[1])


def check_lemma20(panels: list[Panel]) -> tuple[bool, dict]:
    """G_M(R) is a disconnected step-graph drawn as in Lemma 20's proof (see
    lemma20_geometry); robot r1 lies on the side CD of IR(R) and its mirror image in the
    vertical line L1 lies outside IR(R); robot r2 lies on the side AB and its mirror image in
    L2 lies outside IR(R).  The facts also record whether this holds for every robot of CD
    and of AB (the proof's general claim)."""
    R = _single(panels)
    g = lemma20_geometry(R)
    if g is None:
        return False, {"gm_class": gm_class(R)}
    lab = {t: v for v, t in panels[0].annotations.labels.items()}
    r1, r2 = lab.get("r1"), lab.get("r2")
    ir = g["ir"]
    facts = {"minmax_nodes": _pts(g["m"]), "k": g["k"], "L1": f"x = {g['L1']}", "L2": f"x = {g['L2']}",
             "robots_on_CD": _pts(g["CD"]), "robots_on_AB": _pts(g["AB"]),
             "every_CD_mirror_outside": all(not ir.contains(_mirror_x(v, g["L1"])) for v in g["CD"]),
             "every_AB_mirror_outside": all(not ir.contains(_mirror_x(v, g["L2"])) for v in g["AB"]),
             "n": R.n}
    ok = (r1 in g["CD"] and r2 in g["AB"] and not ir.contains(_mirror_x(r1, g["L1"]))
          and not ir.contains(_mirror_x(r2, g["L2"])))
    return ok, facts


def lemma20_hypothesis_unsatisfiable_reason() -> str:
    return ("V_M(R) is invariant under every automorphism of the configuration (eccentricities are), and a "
            "disconnected step-graph is a set of at least two nodes on one line of slope -1 or +1 (V_M is "
            "the node set of a box in (u, w) = (x+y, x-y) coordinates; it has no grid edge only when one "
            "side of the box is degenerate).  A vertical or horizontal reflection maps a line of slope -1 to "
            "one of slope +1, so it cannot map V_M onto itself: no configuration satisfies Lemma 20's "
            "hypothesis, and item 1 of Corollary 3 is vacuous.")


def lemma20_symmetric_dsg_count(half_width: int = 2, max_orbits: int = 4) -> tuple[int, int]:
    """Bounded check of the reason above: configurations symmetric about the vertical line
    x = 1/2 or x = 0 built from up to ``max_orbits`` orbits of the window; returns
    (configurations tried, those whose G_M is a disconnected step-graph)."""
    tried = hits = 0
    for c in (0, 1):  # axis x = c/2
        cells = [(x, y) for x in range(-half_width, half_width + 1) for y in range(0, 2 * half_width + 1)
                 if 2 * x >= c]
        orbits = sorted({tuple(sorted({(x, y), (c - x, y)})) for x, y in cells})
        for r in range(1, max_orbits + 1):
            for combo in itertools.combinations(orbits, r):
                R = Configuration({v for o in combo for v in o})
                if R.n < 2:
                    continue
                tried += 1
                if gm_class(R) == "disconnected-step":
                    hits += 1
    return tried, hits


def search_lemma20() -> FigureResult:
    def pred(R: Configuration):
        g = lemma20_geometry(R)
        if g is None or len(g["m"]) != 2:
            return None
        for r1 in g["CD"]:
            for r2 in g["AB"]:
                if r1 != r2 and not g["ir"].contains(_mirror_x(r1, g["L1"])) and \
                        not g["ir"].contains(_mirror_x(r2, g["L2"])):
                    return (g, r1, r2)
        return None

    hit = first_enumerated(pred, n_min=4, n_max=6, side_max=6)
    if hit is None:
        return FigureResult("not-found", search="enumeration n in 4..6")
    R, (g, r1, r2) = hit
    m = g["m"]
    labels = {m[0]: "m1", m[1]: "m2", r1: "r1", r2: "r2"}
    ys = [v[1] for v in R.nodes] + [v[1] for v in box_outline(g["ir"])]
    lo, hi = min(ys) - 1, max(ys) + 1
    pts = _ir_corner_labels_lemma20(g)
    pts += [(float(_mirror_x(r1, g["L1"])[0]), float(r1[1]), "r1'"),
            (float(_mirror_x(r2, g["L2"])[0]), float(r2[1]), "r2'")]
    ann = Annotations(labels=labels, points=pts,
                      lines=[((g["L1"], lo), (g["L1"], hi), "axis", "L1"), ((g["L2"], lo), (g["L2"], hi), "axis", "L2")])
    tried, hits = lemma20_symmetric_dsg_count()
    return _found([Panel(R, annotations=ann, title="Lemma 20: mirror images about L1, L2 leave IR")], check_lemma20,
                  "enumeration: n >= 4, increasing n and MER, lexicographic; first disconnected step-graph "
                  "(two nodes, upper left to lower right) with r1 on CD and r2 on AB as required",
                  findings=[lemma20_hypothesis_unsatisfiable_reason()
                            + f" Bounded check: {tried} configurations symmetric about a vertical axis "
                              f"(x = 0 or x = 1/2, up to 4 mirror orbits of a 5x5 window): {hits} with a "
                              "disconnected step-graph."])


def _ir_corner_labels_lemma20(g: dict) -> list[tuple[float, float, str]]:
    """A, B, C, D as in Lemma 20's proof: AB the u_hi side, BC the w_hi side (B_DR of M_1),
    CD the u_lo side, DA the w_lo side (B_UL of M_p)."""
    ir = g["ir"]

    def P(u, w):
        return (float(Fraction(u + w, 2)), float(Fraction(u - w, 2)))

    return [P(ir.u_hi, ir.w_lo) + ("A",), P(ir.u_hi, ir.w_hi) + ("B",), P(ir.u_lo, ir.w_hi) + ("C",),
            P(ir.u_lo, ir.w_lo) + ("D",)]


# ---------------------------------------------------------------------------------------
# Lemma 23's figure: a diagonal line through the fixed lines maps a robot outside IR
# ---------------------------------------------------------------------------------------
def _mirror_diag(v: Node, c: int) -> Node:
    """Mirror image in the line x - y = c (slope +1): (x, y) -> (y + c, x - c)."""
    return (v[1] + c, v[0] - c)


def _mirror_anti(v: Node, c: int) -> Node:
    """Mirror image in the line x + y = c (slope -1): (x, y) -> (c - y, c - x)."""
    return (c - v[1], c - v[0])


def lemma23_lines(R: Configuration) -> list[tuple[str, int]]:
    """The diagonal grid lines crossing both fixed lines of IR(R) (classes.ir_fixed_sides,
    reading "crosses"): for fixed sides u = const, the lines w = c (x - y = c) with c between
    the w-bounds of IR; for fixed sides w = const, the lines u = c (x + y = c)."""
    sides = ir_fixed_sides(R)
    ir = intersection_rectangle(R)
    out = []
    if "u_lo" in sides:
        out += [("diag", c) for c in range(ir.w_lo, ir.w_hi + 1)]
    if "w_lo" in sides:
        out += [("anti", c) for c in range(ir.u_lo, ir.u_hi + 1)]
    return out


def check_lemma23(panels: list[Panel]) -> tuple[bool, dict]:
    """G_M(R) is a step-graph with at least two nodes (here three, so that the fixed lines
    of IR are determined); the drawn line L is a diagonal line crossing both fixed lines of
    IR(R) (lemma23_lines); robot r1's mirror image r2 in L lies outside IR(R), so R is not
    symmetric about L (the contradiction the caption describes)."""
    R = _single(panels)
    lab = {t: v for v, t in panels[0].annotations.labels.items()}
    r1 = lab.get("r1")
    named = [ln for ln in panels[0].annotations.lines if ln[3] == "L"]
    if len(named) != 1:
        return False, {"lines named L": len(named)}
    (a, b, _, _), = named
    kind = "diag" if (b[0] - a[0]) * (b[1] - a[1]) > 0 else "anti"
    c = int(a[0] - a[1]) if kind == "diag" else int(a[0] + a[1])
    ir = intersection_rectangle(R)
    facts = {"minmax_nodes": _pts(minmax_nodes(R)), "fixed_sides": ir_fixed_sides(R),
             "L": f"x - y = {c}" if kind == "diag" else f"x + y = {c}", "n": R.n}
    mirror = _mirror_diag if kind == "diag" else _mirror_anti
    ok = (gm_class(R) == "step" and len(minmax_nodes(R)) == 3 and (kind, c) in lemma23_lines(R)
          and r1 in R and not ir.contains(mirror(r1, c)))
    if r1 is not None:
        facts["r2"] = list(mirror(r1, c))
    return ok, facts


def search_lemma23() -> FigureResult:
    def pred(R: Configuration):
        if gm_class(R) != "step" or len(minmax_nodes(R)) != 3:
            return None
        ir = intersection_rectangle(R)
        lines = lemma23_lines(R)
        if not lines:
            return None
        kind, c = lines[len(lines) // 2]
        mirror = _mirror_diag if kind == "diag" else _mirror_anti
        for r in sorted(R.nodes, key=lambda v: (not ir.on_boundary(v), v)):
            if not ir.contains(mirror(r, c)):
                return (kind, c, r)
        return None

    hit = first_enumerated(pred, n_min=4, n_max=6, side_max=6)
    if hit is None:
        return FigureResult("not-found", search="enumeration n in 4..6")
    R, (kind, c, r1) = hit
    mirror = _mirror_diag if kind == "diag" else _mirror_anti
    r2 = mirror(r1, c)
    xs = [v[0] for v in R.nodes] + [r2[0]]
    lo, hi = min(xs) - 1, max(xs) + 1
    if kind == "diag":
        line = ((lo, lo - c), (hi, hi - c))
    else:
        line = ((lo, c - lo), (hi, c - hi))
    labels = labelled_minmax(R)
    labels[r1] = "r1"
    ann = Annotations(labels=labels, points=[(float(r2[0]), float(r2[1]), "r2")], lines=[(line[0], line[1], "axis", "L")])
    return _found([Panel(R, annotations=ann, title="Lemma 23: the mirror image of r1 in L leaves IR")],
                  check_lemma23, "enumeration: n >= 4, increasing n and MER, lexicographic; first step-graph "
                  "of three nodes; L the middle diagonal line crossing the fixed lines",
                  findings=["Under the reading 'the axis crosses the fixed lines', no diagonal reflection of a "
                            "configuration whose G_M is a step-graph with at least two nodes has such an axis: the "
                            "reflection x - y = c maps w to 2c - w and must preserve the range of w over V_M, whose "
                            "length across the fixed lines is 1, so 2c would be odd.  Lemma 23's hypothesis is then "
                            "unsatisfiable (the lemma holds vacuously)."])


# ---------------------------------------------------------------------------------------
# Figures I1-I4 (Section 4): examples of the algorithm's classes, n >= 9
# ---------------------------------------------------------------------------------------
def _algo_facts(R: Configuration) -> dict:
    return {"n": R.n, "distinct": not R.has_multiplicity(), "minmax_nodes": _pts(minmax_nodes(R)),
            "gm_class": gm_class(R), "algorithm_class": algorithm_class(R), "in_U_literal": in_U_literal(R),
            "symmetries": [a.describe() for a in automorphisms(R)]}


def check_I1(panels: list[Panel]) -> tuple[bool, dict]:
    """An initial configuration (distinct positions) of n >= 9 robots, of class I1
    (|V_M| = 1, Section 4), not in U (Corollaries 2-4, literal), with its min-max node
    labelled m."""
    R = _single(panels)
    vm = minmax_nodes(R)
    ok = (R.n >= ALGORITHM_MIN_ROBOTS and not R.has_multiplicity() and algorithm_class(R) == "I1"
          and not in_U_literal(R) and panels[0].annotations.labels.get(vm[0]) == "m")
    return ok, _algo_facts(R)


def check_I2(panels: list[Panel]) -> tuple[bool, dict]:
    """An initial configuration of n >= 9 robots, asymmetric (Section 2), with exactly three
    min-max nodes m1, m2, m3: class I2, not in U."""
    R = _single(panels)
    vm = minmax_nodes(R)
    ok = (R.n >= ALGORITHM_MIN_ROBOTS and not R.has_multiplicity() and is_asymmetric(R) and len(vm) == 3
          and algorithm_class(R) == "I2" and not in_U_literal(R)
          and sorted(panels[0].annotations.labels.get(v, "") for v in vm) == ["m1", "m2", "m3"])
    return ok, _algo_facts(R)


def check_I3(panels: list[Panel]) -> tuple[bool, dict]:
    """An initial configuration of n >= 9 robots whose only non-trivial automorphism is one
    reflection with a diagonal axis (slope +1 or -1), with exactly two min-max nodes m1, m2:
    class I3, not in U."""
    R = _single(panels)
    vm = minmax_nodes(R)
    auts = automorphisms(R)
    ok = (R.n >= ALGORITHM_MIN_ROBOTS and not R.has_multiplicity() and len(auts) == 1
          and auts[0].kind == "reflection" and auts[0].axis in ("diagonal", "anti-diagonal")
          and len(vm) == 2 and algorithm_class(R) == "I3" and not in_U_literal(R)
          and sorted(panels[0].annotations.labels.get(v, "") for v in vm) == ["m1", "m2"])
    return ok, _algo_facts(R)


def check_I4(panels: list[Panel]) -> tuple[bool, dict]:
    """An initial configuration of n >= 9 robots with a rotational automorphism and exactly
    three min-max nodes m1, m2, m3: class I4, not in U.  (Such a rotation is by 180 degrees
    about m2: see i4_reason.)"""
    R = _single(panels)
    vm = minmax_nodes(R)
    ok = (R.n >= ALGORITHM_MIN_ROBOTS and not R.has_multiplicity() and bool(rotations(R)) and len(vm) == 3
          and algorithm_class(R) == "I4" and not in_U_literal(R)
          and sorted(panels[0].annotations.labels.get(v, "") for v in vm) == ["m1", "m2", "m3"])
    return ok, _algo_facts(R)


def i4_reason() -> str:
    return ("V_M(R) is invariant under the rotation.  A rotation by 90 degrees has orbits of size 1 (its centre) "
            "or 4 on grid nodes, so it cannot leave exactly three nodes invariant as a set; a rotation by 180 "
            "degrees can only if its centre is one of them.  Three min-max nodes form an L-shaped step-graph "
            "(no 180-degree rotation about one of its nodes maps it onto itself) or a disconnected step-graph on "
            "a diagonal line, which the half-turn about its middle node fixes.  So an I4 configuration with "
            "three min-max nodes exists, but only as a half-turn about m2 with G_M a disconnected step-graph; "
            "the centre is a min-max node, so it is not partitive and not in U (Corollary 3 item 2 needs an even "
            "number of min-max nodes).")


def symmetry_annotations(R: Configuration) -> tuple[list, list]:
    """Lines for the axes of the reflections of R and points for the centres of its
    rotations (drawn in the figures of symmetric configurations)."""
    xs = [v[0] for v in R.nodes]
    ys = [v[1] for v in R.nodes]
    x0, x1, y0, y1 = min(xs) - 1, max(xs) + 1, min(ys) - 1, max(ys) + 1
    lines, points = [], []
    for a in automorphisms(R):
        if a.kind == "reflection":
            tx, ty = a.t
            if a.axis == "vertical":
                seg = ((tx / 2, y0), (tx / 2, y1))
            elif a.axis == "horizontal":
                seg = ((x0, ty / 2), (x1, ty / 2))
            elif a.axis == "diagonal":  # x - y = tx
                lo, hi = min(x0, y0 + tx), max(x1, y1 + tx)
                seg = ((lo, lo - tx), (hi, hi - tx))
            else:  # x + y = tx
                lo, hi = min(x0, tx - y1), max(x1, tx - y0)
                seg = ((lo, tx - lo), (hi, tx - hi))
            lines.append((seg[0], seg[1], "axis", "L"))
        elif a.kind == "rotation":
            c = (float(a.center[0]), float(a.center[1]), "c")
            if c not in points:
                points.append(c)
    return lines, points


def _search_algo(check, pred, draw, title, search_text, findings=()) -> FigureResult:
    hit = first_random(pred, draw)
    if hit is None:
        return FigureResult("not-found", search=search_text)
    R, _, seed = hit
    lines, points = symmetry_annotations(R)
    ann = Annotations(labels=labelled_minmax(R), lines=lines, points=points)
    return _found([Panel(R, annotations=ann, title=title)], check, f"{search_text}, seed {seed}", findings)


def search_I1() -> FigureResult:
    return _search_algo(
        check_I1,
        lambda R: algorithm_class(R) == "I1" and not in_U_literal(R) and is_asymmetric(R),
        lambda rng: random_configuration(rng, ALGORITHM_MIN_ROBOTS, 7),
        "I1: one min-max node m", "seeded random: 9 distinct nodes of a 7x7 box, asymmetric")


def search_I2() -> FigureResult:
    return _search_algo(
        check_I2,
        lambda R: len(minmax_nodes(R)) == 3 and is_asymmetric(R) and not in_U_literal(R) and _minmax_empty(R),
        lambda rng: random_configuration(rng, ALGORITHM_MIN_ROBOTS, 7),
        "I2: asymmetric, min-max nodes m1, m2, m3", "seeded random: 9 distinct nodes of a 7x7 box")


def search_I3() -> FigureResult:
    def orbit(v: Node) -> list[Node]:  # reflection in the diagonal y = x
        return [v, (v[1], v[0])]

    return _search_algo(
        check_I3,
        lambda R: len(minmax_nodes(R)) == 2 and len(automorphisms(R)) == 1 and not in_U_literal(R)
        and _minmax_empty(R),
        lambda rng: symmetric_configuration(rng, ALGORITHM_MIN_ROBOTS, 3, orbit),
        "I3: diagonal axis, min-max nodes m1, m2",
        "seeded random unions of orbits of the reflection in y = x, 9 nodes in [-3, 3]^2")


def search_I4() -> FigureResult:
    def orbit(v: Node) -> list[Node]:  # half-turn about the origin
        return [v, (-v[0], -v[1])]

    return _search_algo(
        check_I4,
        lambda R: len(minmax_nodes(R)) == 3 and bool(rotations(R)) and not in_U_literal(R),
        lambda rng: symmetric_configuration(rng, ALGORITHM_MIN_ROBOTS, 3, orbit),
        "I4: rotational symmetry, min-max nodes m1, m2, m3",
        "seeded random unions of orbits of the half-turn about (0, 0), 9 nodes in [-3, 3]^2",
        findings=[i4_reason()])


# ---------------------------------------------------------------------------------------
# The registry
# ---------------------------------------------------------------------------------------
FIGURES: tuple[FigureSpec, ...] = (
    FigureSpec("figure1", "figure1", "2 (Configuration View)",
               "The strings read from the corners of the MER; the largest one, s_CB, fixes the key corner C.",
               False, check_figure1, search_figure1),
    FigureSpec("figure2", "figure2", "3 (Observation 1)",
               "A configuration with more than one min-max node (m1 and m2).", False, check_figure2, search_figure2),
    FigureSpec("figure3", "figure3", "3 (Observation 2)",
               "Moving robots towards a min-max node m1 can make it stop being one: after r1 and r3 move "
               "towards m1, only m2 is a min-max node.", False, check_figure3, search_figure3),
    FigureSpec("figure4", "figure4", "3 (Observation 3)",
               "A move of r1 towards the min-max node m1 creates a new min-max node m2.",
               False, check_figure4, search_figure4),
    FigureSpec("step", "step", "3 (Definition 12)",
               "G_M(R) is a step-graph on m1, m2, m3.", False, check_step, search_step),
    FigureSpec("disconnected", "disconnected", "3 (Definition 13)",
               "G_M(R) is a disconnected step-graph on m1, m2.", False, check_disconnected, search_disconnected),
    FigureSpec("fourcycle", "Fourcycle", "3 (Theorem 1)",
               "G_M(R) is a cycle of four min-max nodes m1..m4.", False, check_fourcycle, search_fourcycle),
    FigureSpec("lemma19", "fig:enter-label", "3 (Lemma 19)",
               "A configuration with a rotational symmetry of centre O whose min-max nodes form a four-cycle.",
               False, check_rot_fourcycle, search_rot_fourcycle),
    FigureSpec("lemma20", "fig:smmetry reflectional horizon vertical DSG", "3 (Lemma 20)",
               "Disconnected step-graph: the mirror image of a robot r1 on CD in L1, and of a robot r2 on AB in "
               "L2, lie outside IR(R).", False, check_lemma20, search_lemma20),
    FigureSpec("lemma23", "fig:diagonalimpo", "3 (Lemma 23)",
               "Step-graph: the mirror image r2 of a robot r1 in a diagonal line L through the fixed lines lies "
               "outside IR(R).", False, check_lemma23, search_lemma23),
    FigureSpec("I1", "I1", "4", "An I1 configuration: a single min-max node m.", True, check_I1, search_I1),
    FigureSpec("I2", "I2", "4", "An I2 configuration: asymmetric, three min-max nodes m1, m2, m3.",
               True, check_I2, search_I2),
    FigureSpec("I3", "I3", "4", "An I3 configuration: one diagonal line of symmetry, two min-max nodes m1, m2.",
               True, check_I3, search_I3),
    FigureSpec("I4", "I4", "4", "An I4 configuration: rotational symmetry, three min-max nodes m1, m2, m3.",
               True, check_I4, search_I4),
)

BY_ID = {f.id: f for f in FIGURES}


def _braced(text: str, start: int) -> str:
    """The text inside the braces opening at text[start] (balanced)."""
    depth = 0
    for i in range(start, len(text)):
        if text[i] == "{" and text[i - 1] != "\\":
            depth += 1
        elif text[i] == "}" and text[i - 1] != "\\":
            depth -= 1
            if depth == 0:
                return text[start + 1:i]
    return text[start + 1:]


def paper_captions(tex: str) -> dict[str, str]:
    """Map each \\label of a figure environment of the paper's source to its caption text
    (used to quote the caption in the figure files when the source is at hand)."""
    out = {}
    for body in re.findall(r"\\begin\{figure\}(.*?)\\end\{figure\}", tex, flags=re.S):
        cap = body.find("\\caption{")
        lab = re.search(r"\\label\{([^}]*)\}", body)
        if cap >= 0 and lab:
            out[lab.group(1)] = " ".join(_braced(body, cap + len("\\caption")).split())
    return out
