"""The counterexample pages (verifier/report/html.py), read as HTML without a browser: self-
contained, one frame per event drawn by the SVG renderer with the configuration after that event,
the rule / phase / class / target of the trace, V_M by brute force, the violation at the end; the
configuration page re-evaluating the claim."""

from __future__ import annotations

import html
import json
import re
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from pathlib import Path

import pytest
from test_export import SVG

from models.reference import LineGatherModel
from verifier.modelcheck.engine import Checker
from verifier.modelcheck.trace import build_trace
from verifier.paper.configuration import ConfigError, Configuration
from verifier.paper.definitions import minmax_nodes_bruteforce
from verifier.report.html import NOT_RECORDED, page, page_from_text, reading_parts, trace_page

ROOT = Path(__file__).resolve().parents[2]
THEOREM3 = ROOT / "results" / "counterexamples" / "theorem-3.json"
FAIR_CYCLE = next((ROOT / "results" / "checker" / "traces-n9-b4").glob("I1-gathering-fair-cycle-*.json"))
LEMMA16 = ROOT / "results" / "counterexamples" / "lemma-16.json"
OBS2 = ROOT / "results" / "counterexamples" / "observation-2.json"


class Page(HTMLParser):
    """The parts of a page the tests read: every start tag with its attributes, the text of
    each element by id, and the inline SVG text of every frame."""

    def __init__(self, text: str):
        super().__init__(convert_charrefs=True)
        self.tags: list[tuple[str, dict]] = []
        self.frames: list[dict] = []
        self.svgs: list[str] = []
        self.details: dict[int, dict[str, str]] = {}
        self.items: list[tuple[dict, str]] = []
        self.by_id: dict[str, str] = {}
        self._open_ids: list[tuple[str, int, list[str]]] = []
        self._depth = 0
        self._detail: int | None = None
        self._row: list | None = None
        self._cell: list[str] | None = None
        self._li: tuple[dict, list[str]] | None = None
        self.text = text
        self.feed(text)
        for m in re.finditer(r'<figure class="frame"[^>]*>\s*(<svg.*?</svg>)\s*</figure>', text, re.S):
            self.svgs.append(m.group(1))

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        self.tags.append((tag, a))
        self._depth += 1
        if "id" in a:
            self._open_ids.append((a["id"], self._depth, []))
        if tag == "figure" and a.get("class") == "frame":
            self.frames.append(a)
        if tag == "div" and a.get("class") == "details":
            self._detail = int(a["id"].split("-")[1])
            self.details[self._detail] = {}
        if self._detail is not None and tag == "tr":
            self._row = []
        if self._row is not None and tag in ("th", "td"):
            self._cell = []
        if tag == "li":
            self._li = (a, [])

    def handle_endtag(self, tag):
        if self._open_ids and self._open_ids[-1][1] == self._depth:
            ident, _, buf = self._open_ids.pop()
            self.by_id[ident] = "".join(buf)
        self._depth -= 1
        if tag in ("th", "td") and self._cell is not None and self._row is not None:
            self._row.append("".join(self._cell).strip())
            self._cell = None
        if tag == "tr" and self._row is not None and self._detail is not None:
            if len(self._row) == 2:
                self.details[self._detail][self._row[0]] = self._row[1]
            self._row = None
        if tag == "div" and self._detail is not None and self._row is None:
            self._detail = None
        if tag == "li" and self._li is not None:
            self.items.append((self._li[0], "".join(self._li[1])))
            self._li = None

    def handle_startendtag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))

    def handle_data(self, data):
        for _, _, buf in self._open_ids:
            buf.append(data)
        if self._cell is not None:
            self._cell.append(data)
        if self._li is not None:
            self._li[1].append(data)


def assert_self_contained(text: str) -> None:
    p = Page(text)
    tags = {t for t, _ in p.tags}
    assert not tags & {"link", "img", "iframe", "object", "embed", "base"}, tags
    for tag, a in p.tags:
        assert "src" not in a, (tag, a)
        for k in ("href", "xlink:href", "action", "poster", "data"):
            assert k not in a or a[k].startswith("#"), (tag, a)
    # the only URL is the SVG namespace name (an identifier, never fetched)
    assert set(re.findall(r"https?://[^\s\"'<>)]+", text)) <= {"http://www.w3.org/2000/svg"}
    assert "@import" not in text and "@font-face" not in text
    assert set(re.findall(r"url\(([^)]*)\)", text)) <= {"#arrow"}
    assert text.count('id="arrow"') == 1  # the arrow head once for every inline SVG
    ids = [a["id"] for _, a in p.tags if "id" in a]
    assert len(ids) == len(set(ids)), "ids are unique"


def robots_drawn(svg: str) -> list[tuple[float, float, int]]:
    root = ET.fromstring(svg)
    mult = {(t.get("x"), t.get("y")): int(t.text) for t in root.iter(SVG + "text") if t.get("class") == "multiplicity"}
    out = []
    for c in root.iter(SVG + "circle"):
        if c.get("class") == "robot":
            x, y = float(c.get("cx")), float(c.get("cy"))
            n = next((v for (tx, ty), v in mult.items() if float(tx) == x and abs(float(ty) - 4 - y) < 1e-6), 1)
            out.append((x, y, n))
    return out


def expected_rules(trace: dict) -> list[str]:
    """The rule shown at each step, from the JSON: a look's own rule, a move's from that robot's
    last look, a round's rules in order without repeats; '-' for C(0)."""
    out, last = ["-"], {}
    for e in trace["events"]:
        if e["kind"] == "look":
            last[e["robot"]] = e.get("rule") or "-"
            out.append(e.get("rule") or "-")
        elif e["kind"] == "move":
            out.append(last.get(e["robot"], "-"))
        else:
            out.append(", ".join(dict.fromkeys(a.get("rule") or "-" for a in e["activations"])) or "-")
    return out


def fresh_trace() -> dict:
    """A trace built now (with class, phase and target): line-gather's dead end on 0,0 3,0 4,0."""
    model, R = LineGatherModel(), Configuration([(0, 0), (3, 0), (4, 0)])
    ch = Checker(model, "async")
    res = ch.run(R)
    return build_trace(res.violations[0], R, model, "async", {}, model.name, anchors=res.anchors, oracle=ch.oracle)


@pytest.mark.parametrize("source", ["theorem-3", "fair-cycle", "fresh"])
def test_trace_page(source):
    trace = fresh_trace() if source == "fresh" else json.loads((THEOREM3 if source == "theorem-3" else FAIR_CYCLE).read_text())
    text = trace_page(trace)
    assert_self_contained(text)
    p = Page(text)
    events = trace["events"]
    assert [int(f["data-step"]) for f in p.frames] == [0] + [e["step"] for e in events]
    assert [f["data-rule"] for f in p.frames] == expected_rules(trace)
    assert len(p.items) == len(events) + 1 and len(p.svgs) == len(events) + 1
    # the frames share one window: one affine map from grid to picture, fixed by C(0)
    configs = [trace["initial"]] + [e["configuration"] for e in events]
    pts0 = robots_drawn(p.svgs[0])
    xs, ys = [x for x, _ in configs[0]], [y for _, y in configs[0]]
    ax, ay = min(c[0] for c in pts0) - 30 * min(xs), max(c[1] for c in pts0) + 30 * min(ys)
    for svg, cfg in zip(p.svgs, configs):
        want = {}
        for x, y in cfg:
            want[(ax + 30 * x, ay - 30 * y)] = want.get((ax + 30 * x, ay - 30 * y), 0) + 1
        got = {(x, y): n for x, y, n in robots_drawn(svg)}
        assert got == want
        R = Configuration([tuple(q) for q in cfg])
        assert len([r for r in ET.fromstring(svg).iter(SVG + "rect") if r.get("class") == "minmax"]) == len(
            minmax_nodes_bruteforce(R))
    for i, e in enumerate(events, 1):
        d = p.details[i]
        R = Configuration([tuple(q) for q in e["configuration"]])
        vm = minmax_nodes_bruteforce(R)
        assert d["min-max nodes"] == ", ".join(f"({x}, {y})" for x, y in vm) + f" (|V_M| = {len(vm)})"
        assert d["step"] == f"{e['step']} of {events[-1]['step']}"
        if e["kind"] == "look":
            assert d["rule"] == e["rule"]
            for key in ("phase", "class", "target"):
                if key not in e:
                    assert d[key] == NOT_RECORDED
                elif e[key] is None:
                    assert d[key] == "none"
                else:
                    assert d[key] == (f"({e[key][0]}, {e[key][1]})" if key == "target" else e[key])
    assert trace["message"] in p.by_id["violation"] and trace["property"] in p.by_id["violation"]
    assert trace["message"] in p.details[len(events)]["violation"]
    if trace.get("loop_start") is not None:
        loop = [int(a["data-index"]) for a, _ in p.items if a.get("class") == "loop"]
        assert loop == list(range(trace["loop_start"] + 1, len(events) + 1))
        assert "the loop starts here" in p.items[trace["loop_start"] + 1][1]


def test_fresh_trace_reports_the_middle_as_target():
    p = Page(trace_page(fresh_trace()))
    looks = [i for i, (a, t) in enumerate(p.items) if " looks " in t]
    assert looks
    for i in looks:  # hand-computed: line-gather's target on 0,0 3,0 4,0 is the middle node (2, 0)
        assert p.details[i]["target"] == "(2, 0)" and p.details[i]["class"] == "line"
        assert p.details[i]["phase"] == "creating-multiplicity"


def header_row(text: str, name: str) -> str:
    """The text of a row of the page's header table (tags dropped, entities decoded)."""
    m = re.search(rf'<table class="header">.*?<th>{re.escape(name)}</th><td>(.*?)</td>', text, re.S)
    assert m, name
    return html.unescape(re.sub(r"<[^>]+>", "", m.group(1)))


def test_configuration_page_counterexample():
    rec = json.loads(LEMMA16.read_text())
    text = page(rec)
    assert_self_contained(text)
    p = Page(text)
    assert len(p.frames) == 1
    hyp, concl = reading_parts(rec["reading"])
    assert hyp and concl and hyp + " => " + concl == rec["reading"]
    assert header_row(text, "claim") == f"lemma 16: {rec['statement']}"
    assert header_row(text, "hypothesis") == f"{hyp} \u2014 holds"
    assert header_row(text, "conclusion") == f"{concl} \u2014 fails"
    assert header_row(text, "by the definitions") == "a counterexample: the hypothesis holds and the conclusion fails"
    assert {(x, y) for x, y, _ in robots_drawn(p.svgs[0])} and len(robots_drawn(p.svgs[0])) == len(rec["robots"])
    R = Configuration([tuple(q) for q in rec["robots"]])
    vm = minmax_nodes_bruteforce(R)
    assert p.details[0]["min-max nodes"] == ", ".join(f"({x}, {y})" for x, y in vm) + f" (|V_M| = {len(vm)})"


@pytest.mark.parametrize("robots, claim, says", [
    ([[0, 0], [1, 0]], "lemma 16", "NOT a counterexample: the hypothesis does not hold"),
    ([[0, 0], [2, 1], [1, 3]], "lemma 3", "NOT a counterexample: the conclusion holds"),
])
def test_configuration_page_says_when_it_is_no_counterexample(robots, claim, says):
    assert header_row(page({"claim": claim, "robots": robots}), "by the definitions").startswith(says)


def test_witness_page():
    rec = json.loads(OBS2.read_text())
    text = page(rec)
    assert_self_contained(text)
    assert "this configuration is a witness" in text


def test_text_is_escaped():
    text = page({"claim": "lemma 16", "statement": "<script>alert(1)</script>", "robots": [[0, 0], [1, 0]]})
    assert "<script>alert" not in text and "&lt;script&gt;alert(1)&lt;/script&gt;" in text
    assert text.count("<script>") == 1  # the page's own


def test_other_inputs_become_frames():
    text = page_from_text("0,0 2,0 1,3")
    assert_self_contained(text)
    assert len(Page(text).frames) == 1
    simple = {"initial": [[0, 0], [4, 0]], "events": [{"from": [0, 0], "to": [1, 0]}, {"from": [4, 0], "to": [3, 0]}]}
    p = Page(page(simple))
    assert [f["data-step"] for f in p.frames] == ["0", "1", "2"]


@pytest.mark.parametrize("bad, says", [
    ("{", "invalid JSON"),
    ("[1, 2]", "expected [x, y] with integers"),
    ('{"format": "minmax-verify-trace/1", "initial": [[0, 0]]}', "the trace has no 'events'"),
    ('{"format": "minmax-verify-trace/1", "initial": [[0, 0]], "events": [{"kind": "move"}], "property": "p", '
     '"kind": "state"}', "malformed trace"),
    ('{"claim": "lemma 16", "robots": [[0, "a"]]}', "the record's 'robots' entry 0 is [0, \"a\"]"),
    ('{"format": "minmax-verify-trace/1", "initial": [[0, 0]], "events": [7], "property": "p", "kind": "state"}',
     "malformed trace"),
])
def test_bad_input_is_a_config_error(bad, says):
    with pytest.raises(ConfigError, match=re.escape(says)):
        page_from_text(bad)
