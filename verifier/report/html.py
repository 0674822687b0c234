"""Counterexamples an author can look at: one self-contained HTML page each (issue 15).

A page holds everything it shows (no network access, no external script, style sheet or
font): every frame as an inline SVG drawn by :mod:`verifier.report.export` (the one
renderer), a slider, previous/next buttons and the arrow keys to step through the frames, the
list of events with the current one highlighted, and a table of facts per frame.

* A model-checker trace (:mod:`verifier.modelcheck.trace`): one frame for C(0) and one after
  every event (looks included: a look changes no position but gives a robot its pending move).
  Each frame shows the configuration, the move the event made (solid arrow), the pending moves
  (dashed arrows), the robots that acted (ringed), the target the model reported (blue double
  square), the min-max nodes (Definition 9, red squares) and the MED(s) (Definition 8) of the
  configuration shown; its table gives the rule, phase, class and target the model reported
  (as the trace records them: traces older than these fields say "not recorded"), the pending
  moves, V_M and the MED.  The violated property and its message end the page and are
  highlighted at the last frame.
* A counterexample to a configuration claim (a record of ``verify all`` / ``verify claims``):
  one frame, with the claim's statement and its reading split into hypothesis and conclusion,
  each re-evaluated here by the plain definitions, so the page says which part fails.
* Anything else ``verify export`` reads (a configuration, a figure file, a simple trace): its
  pictures as frames.

Readings chosen: the "rule" of a move event is the rule of the look that gave the robot its
pending move (a move computes nothing); its target likewise.  A round's frame has a target
only when every activated robot reported the same one.  The MED drawn and listed is the target's
when the target is a min-max node of the configuration shown, otherwise the one MED when
|V_M| = 1, otherwise one per min-max node with their intersection IR (Definition 10), as in
:func:`verifier.report.export.build_scene`.
"""

from __future__ import annotations

import html
import json
from dataclasses import dataclass, field

from ..modelcheck.trace import FORMAT as TRACE_FORMAT
from ..modelcheck.trace import describe_event
from ..paper.analysis import analyze
from ..paper.configuration import ConfigError, Configuration
from ..paper.definitions import minmax_nodes, radius
from ..paper.grid import Node
from .export import (SVG_DEFS, ExportInput, Scene, _config, build_scene, load_export_input, scenes_for, share_extent,
                     svg_document)

NOT_RECORDED = "not recorded in this trace"


@dataclass
class Frame:
    """One frame of a page: its step number (the trace's number of the event after which it
    is drawn, 0 for C(0)), its scene, a one-line summary for the event list, the rule shown
    in the status line, and the rows of its table (name, HTML-escaped value)."""

    step: int
    scene: Scene
    summary: str
    rule: str = "-"
    facts: list[tuple[str, str]] = field(default_factory=list)
    css: str = ""


# ---------------------------------------------------------------------------------------
# small formatting helpers
# ---------------------------------------------------------------------------------------
def _e(text) -> str:
    return html.escape(str(text), quote=True)


def _pt(v) -> str:
    return f"({v[0]}, {v[1]})"


def _nodes(vs) -> str:
    return ", ".join(_pt(v) for v in vs) if vs else "none"


def reading_parts(reading: str) -> tuple[str, str]:
    """(hypothesis, conclusion) of a claim's reading ``A => B``; a reading without ``=>``
    has no hypothesis ('')."""
    if "=>" in reading:
        hyp, concl = reading.split("=>", 1)
        return hyp.strip(), concl.strip()
    return "", reading.strip()


def _reported(a: dict, key: str) -> str:
    if key not in a:
        return NOT_RECORDED
    v = a[key]
    if v is None:
        return "none"
    return _pt(v) if key == "target" else str(v)


def _med_text(config: Configuration, target: Node | None) -> tuple[str, str]:
    """(V_M text, MED text) of the configuration shown (Definitions 8-10)."""
    vm = minmax_nodes(config)
    k = radius(config)
    vm_text = f"{_nodes(vm)} (|V_M| = {len(vm)})"
    if target is not None and target in vm:
        med = f"centre {_pt(target)} (the target), radius {k}"
    elif len(vm) == 1:
        med = f"centre {_pt(vm[0])}, radius {k}"
    else:
        med = f"one per min-max node, radius {k}; their intersection IR dashed"
    return vm_text, med


# ---------------------------------------------------------------------------------------
# frames of a model-checker trace
# ---------------------------------------------------------------------------------------
KIND_TEXT = {
    "state": "the state after the last event breaks the property",
    "dead-end": "after the last event no robot can move, and the robots are not gathered",
    "fair-cycle": "the events of the loop return to the state where it starts (up to a grid symmetry), "
                  "every robot completes a Look-Compute-Move cycle in it, and no configuration of it is final",
}


def _cfg(points, what: str) -> Configuration:
    """A configuration of a trace or record, read as ``verify export`` reads one (ConfigError)."""
    return _config(points, what)


def trace_frames(trace: dict) -> list[Frame]:
    """The frames of a model-checker trace: C(0), then one after every event."""
    events = trace.get("events") or []
    loop_start = trace.get("loop_start")
    initial = _cfg(trace["initial"], "the trace's 'initial'")
    vm_text, med = _med_text(initial, None)
    frames = [Frame(0, build_scene(initial, title="step 0: C(0)"), "C(0), the initial configuration", "-",
                    [("event", "none: the initial configuration C(0)"),
                     ("robots", f"{initial.n}, numbered 0 to {initial.n - 1} in the order of the trace"),
                     ("min-max nodes", _e(vm_text)), ("MED", _e(med))])]
    last_look: dict[int, tuple[int, dict]] = {}  # robot -> (step, its look record)
    for i, e in enumerate(events):
        step = e.get("step", i + 1)
        config = _cfg(e["configuration"], f"event {step}'s 'configuration'")
        pending = [(tuple(p["node"]), tuple(p["destination"])) for p in e.get("pending", [])]
        kind = e.get("kind")
        arrows: list[tuple[Node, Node]] = []
        acting: list[Node] = []
        rows: list[tuple[str, str]] = [("event", _e(f"{kind}: {describe_event(e)}"))]
        targets: list[Node | None] = []
        if kind == "look":
            acting = [tuple(e["node"])]
            last_look[e["robot"]] = (step, e)
            rule = e.get("rule") or "-"
            dest = tuple(e["destination"])
            rows += [("robot", _e(f"{e['robot']} on {_pt(e['node'])}, local frame {e.get('frame')}")),
                     ("rule", _e(rule)), ("phase", _e(_reported(e, "phase"))), ("class", _e(_reported(e, "class"))),
                     ("target", _e(_reported(e, "target"))),
                     ("decision", _e("null move: it stays" if dest == tuple(e["node"]) else f"pending move to {_pt(dest)}"))]
            targets.append(tuple(e["target"]) if e.get("target") else None)
        elif kind == "move":
            src, dst = tuple(e["node"]), tuple(e["destination"])
            arrows, acting = [(src, dst)], [dst]
            seen = last_look.get(e["robot"])
            look = seen[1] if seen else {}
            rule = look.get("rule") or "-"
            origin = f"at its look, step {seen[0]}" if seen else "its look is not in the trace"
            rows += [("rule", _e(f"{rule} ({origin})")), ("phase", _e(_reported(look, "phase") if seen else "-")),
                     ("class", _e(_reported(look, "class") if seen else "-")),
                     ("target", _e(_reported(look, "target") if seen else "-"))]
            targets.append(tuple(look["target"]) if look.get("target") else None)
        else:  # a round (SSYNC / FSYNC): every activated robot looks and moves at once
            acts = e.get("activations", [])
            rules = []
            for a in acts:
                src, dst = tuple(a["node"]), tuple(a["destination"])
                acting.append(dst)
                if src != dst:
                    arrows.append((src, dst))
                rules.append(a.get("rule") or "-")
                targets.append(tuple(a["target"]) if a.get("target") else None)
                rows.append((f"robot {a['robot']}", _e(
                    f"on {_pt(src)}, frame {a.get('frame')}: rule {a.get('rule') or '-'}, phase {_reported(a, 'phase')}, "
                    f"class {_reported(a, 'class')}, target {_reported(a, 'target')}, "
                    + ("stays" if src == dst else f"moves to {_pt(dst)}"))))
            rule = ", ".join(dict.fromkeys(rules)) or "-"
            rows.insert(1, ("rule", _e(rule)))
        target = targets[0] if targets and all(t == targets[0] for t in targets) else None
        rows.append(("pending moves", _e(", ".join(f"robot {p['robot']}: {_pt(p['node'])} -> {_pt(p['destination'])}"
                                                   for p in e.get("pending", [])) or "none")))
        vm_text, med = _med_text(config, target)
        rows += [("min-max nodes", _e(vm_text)), ("MED", _e(med))]
        css = ""
        if loop_start is not None and i >= loop_start:
            css = "loop"
            rows.append(("loop", _e(f"this event is in the loop (events {loop_start + 1} to {len(events)})")))
        summary = describe_event(e) + (f" [rule {rule}]" if kind != "look" and rule != "-" else "")
        if loop_start is not None and i == loop_start:
            summary += " (the loop starts here)"
        scene = build_scene(config, target, arrows=arrows, title=f"step {step}", pending=pending, highlight=acting)
        frames.append(Frame(step, scene, summary, rule, rows, css))
    share_extent([f.scene for f in frames])
    return frames


def _claim_rows_algorithm(claim_id: str, initial: Configuration) -> list[tuple[str, str]]:
    from .catalogue import algorithm_claim

    try:
        c = algorithm_claim(claim_id)
    except KeyError:
        return [("claim", _e(f"{claim_id} (not registered: its statement cannot be shown)"))]
    met = bool(c.hypothesis(initial))
    return [("claim", _e(f"{c.id}: {c.statement}")),
            ("hypothesis", _e(f"C(0) in {c.concerns}") + (" &mdash; <b>holds</b> for this C(0)" if met else
                                                          " &mdash; <b class=bad>does not hold</b> for this C(0)")),
            ("conclusion", _e(c.reading or c.statement) + " &mdash; <b class=bad>fails</b>: see the violation")]


def trace_page(trace: dict, title: str = "") -> str:
    """The page of a model-checker trace (:data:`verifier.modelcheck.trace.FORMAT`)."""
    missing = [f for f in ("initial", "events", "property", "kind") if f not in trace]
    if missing or not isinstance(trace["events"], list):
        raise ConfigError(f"the trace has no {missing[0]!r}" if missing else "the trace's 'events' is not a list")
    frames = trace_frames(trace)
    initial = frames[0].scene.config
    prop, kind, msg = trace.get("property", "?"), trace.get("kind", "?"), trace.get("message", "")
    claim = trace.get("claim")
    head = title or (f"{claim}: " if claim else "") + f"violation of {prop} ({kind})"
    opts = trace.get("options") or {}
    rows = [("model", _e(f"{trace.get('model')}" + (f", options {json.dumps(opts, sort_keys=True)}" if opts else ""))),
            ("scheduler", _e(trace.get("scheduler"))),
            ("C(0)", _e(f"{initial.n} robots: {' '.join(f'{x},{y}' for x, y in initial.robots())}; radius k = "
                        f"{trace.get('k', radius(initial))}")),
            ("events", _e(f"{len(trace.get('events') or [])}" + (
                f"; the loop is events {trace['loop_start'] + 1} to {len(trace['events'])}"
                if trace.get("loop_start") is not None else "")))]
    if claim:
        rows += _claim_rows_algorithm(claim, initial)
    cat = trace.get("category")
    if isinstance(cat, dict) and cat.get("label"):
        rows.append(("category", _e(cat["label"])))
    rd = trace.get("readings")
    if isinstance(rd, dict) and rd.get("summary"):
        saved = "; ".join(" ".join(f"{k}={v}" for k, v in sorted(c.items())) or "any reading"
                          for c in rd.get("saved_by") or [])
        rows.append(("readings", _e(f"{rd['summary']} over {rd.get('combinations')} combinations of "
                                    f"{', '.join(rd.get('varied') or []) or 'no option'}"
                                    + (f"; holds under: {saved}" if saved else ""))))
    violation = (f"<b>{_e(prop)}</b> ({_e(kind)}: {_e(KIND_TEXT.get(kind, kind))}): {_e(msg)}")
    frames[-1].facts.append(("violation", violation))
    return render_page(head, rows, frames, violation)


# ---------------------------------------------------------------------------------------
# a configuration counterexample
# ---------------------------------------------------------------------------------------
def _symmetry_text(d: dict) -> str:
    """An automorphism as :meth:`verifier.paper.symmetry.Automorphism.describe` gives it, in words."""
    if d["kind"] == "reflection":
        what = f"reflection in {d['equation']}"
    elif d["kind"] == "rotation":
        what = f"rotation by {d['angle']} about ({d['center'][0]}, {d['center'][1]}), a {d['center_kind']}"
    else:
        what = d["kind"]
    return what + (", partitive" if d.get("partitive") else ", not partitive")


def _yes(v: bool) -> str:
    return "<b>holds</b>" if v else "<b class=bad>fails</b>"


def configuration_page(payload: dict, title: str = "") -> str:
    """The page of a configuration claim's counterexample or witness (a record with
    ``claim`` and ``robots``): one frame, the claim's hypothesis and conclusion evaluated on it."""
    from ..claims.registry import UnknownClaim
    from .catalogue import get_claim

    R = _cfg(payload["robots"], "the record's 'robots'")
    cid = payload.get("claim")
    rows: list[tuple[str, str]] = []
    head = title
    if cid:
        try:
            c = get_claim(cid)
        except UnknownClaim:
            c = None
        statement = payload.get("statement") or (c.statement if c else "")
        reading = payload.get("reading") or (c.reading if c else "")
        rows.append(("claim", _e(f"{cid}: {statement}")))
        hyp, concl = reading_parts(reading)
        if c is None:
            rows.append(("reading", _e(reading) + " (the claim is not registered: not re-evaluated)"))
            head = head or f"{cid}: configuration"
        elif c.kind == "existential":
            w = c.witness(R)
            rows += [("reading", _e(reading)),
                     ("witness", "<b>this configuration is a witness</b>: " + _e(json.dumps(w, default=str))
                      if w is not None else "<b class=bad>the definitions find no witness here</b>")]
            head = head or f"{cid}: a witness"
        else:
            h, k = bool(c.hypothesis(R)), bool(c.conclusion(R))
            rows += [("hypothesis", _e(hyp or "none: the claim is about every configuration") + " &mdash; " + _yes(h)),
                     ("conclusion", _e(concl) + " &mdash; " + _yes(k))]
            if h and not k:
                verdict = "a counterexample: the hypothesis holds and the conclusion fails"
            elif not h:
                verdict = "NOT a counterexample: the hypothesis does not hold on this configuration"
            else:
                verdict = "NOT a counterexample: the conclusion holds on this configuration"
            rows.append(("by the definitions", f"<b>{_e(verdict)}</b>"))
            head = head or f"{cid}: a counterexample"
        detail = payload.get("detail") if isinstance(payload.get("detail"), dict) else {}
        extra = {k: v for k, v in detail.items() if k in ("n", "mer_side", "minimal", "minimality")}
        if payload.get("box") is not None:
            extra["box"] = payload["box"]
        if payload.get("method"):
            extra["method"] = payload["method"]
        if extra:
            rows.append(("search", _e(", ".join(f"{k}: {v}" for k, v in sorted(extra.items())))))
    head = head or f"configuration of {R.n} robots"
    a = analyze(R) if not R.has_multiplicity() else None
    frame_rows = [("robots", _e(f"{R.n}: {' '.join(f'{x},{y}' for x, y in R.robots())}"))]
    vm_text, med = _med_text(R, None)
    frame_rows += [("min-max nodes", _e(vm_text)), ("MED", _e(med))]
    if a is not None:
        frame_rows += [("G_M", _e(a["gm_class"])), ("class", _e(a["class"])),
                       ("symmetries", _e("; ".join(_symmetry_text(d) for d in a["symmetries"]) or "none (asymmetric)"))]
    scene = build_scene(R, title=head)
    frame = Frame(0, scene, "the configuration", "-", frame_rows)
    return render_page(head, rows, [frame], "")


def export_input_page(inp: ExportInput, title: str = "") -> str:
    """A page of whatever ``verify export`` reads: each of its pictures is a frame."""
    scenes = scenes_for(inp)
    frames = []
    for i, sc in enumerate(scenes):
        step = inp.trace.steps[i].step if inp.trace is not None else i
        vm_text, med = _med_text(sc.config, sc.target)
        frames.append(Frame(step, sc, sc.title or f"picture {i + 1}", "-",
                            [("min-max nodes", _e(vm_text)), ("MED", _e(med))]))
    return render_page(title or inp.title or (scenes[0].title if scenes else "picture"), [], frames, "")


def page(data: dict, title: str = "") -> str:
    """The page of a trace, a counterexample record or any other input of ``verify export``
    given as its JSON object (raises ConfigError on what it cannot read)."""
    if not isinstance(data, dict):
        raise ConfigError("expected a JSON object")
    try:
        if data.get("format") == TRACE_FORMAT:
            return trace_page(data, title)
        if "robots" in data and "claim" in data:
            return configuration_page(data, title)
    except (KeyError, TypeError, IndexError, AttributeError) as exc:
        raise ConfigError(f"malformed {'trace' if 'events' in data else 'record'}: missing or bad {exc}") from None
    return export_input_page(load_export_input(json.dumps(data)), title)


def page_from_text(text: str, title: str = "") -> str:
    """``verify export FILE --format html``: the page of the text of FILE."""
    s = text.strip()
    if s.startswith("{"):
        try:
            data = json.loads(s)
        except json.JSONDecodeError as exc:
            raise ConfigError(f"invalid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}") from None
        return page(data, title)
    return export_input_page(load_export_input(text), title)


# ---------------------------------------------------------------------------------------
# the page
# ---------------------------------------------------------------------------------------
_CSS = """
body { font-family: sans-serif; margin: 1em 2em; color: #222; }
h1 { font-size: 1.3em; margin: 0 0 .4em; }
table { border-collapse: collapse; margin: .3em 0 .8em; }
th, td { text-align: left; vertical-align: top; padding: .15em .6em .15em 0; }
th { white-space: nowrap; color: #555; font-weight: normal; }
.bad { color: #b00020; }
#controls { display: flex; align-items: center; gap: .6em; margin: .6em 0; flex-wrap: wrap; }
#controls input[type=range] { flex: 1 1 20em; }
#status { font-weight: bold; min-width: 16em; }
#layout { display: flex; gap: 2em; align-items: flex-start; flex-wrap: wrap; }
#frames { flex: 0 1 34em; }
.frame { margin: 0; }
.frame svg { width: 34em; max-width: 100%; height: auto; border: 1px solid #ddd; }
#side { flex: 1 1 26em; min-width: 20em; }
#side h2 { font-size: 1.1em; margin: 0 0 .2em; }
#events { position: relative; max-height: 22em; overflow-y: auto; border: 1px solid #ddd; padding: .3em .3em .3em 3em; margin: 0; }
#events li { cursor: pointer; padding: .1em .3em; }
#events li.loop { color: #6a1b9a; }
#events li.current { background: #ffe9b3; font-weight: bold; }
#violation { border: 2px solid #b00020; padding: .4em .8em; margin: .8em 0; }
#violation.reached { background: #fde7ea; }
.legend { color: #555; font-size: .9em; }
"""

_JS = """
(function () {
  var frames = Array.prototype.slice.call(document.querySelectorAll('.frame'));
  var details = Array.prototype.slice.call(document.querySelectorAll('.details'));
  var items = Array.prototype.slice.call(document.querySelectorAll('#events li'));
  var slider = document.getElementById('slider');
  var prev = document.getElementById('prev'), next = document.getElementById('next');
  var violation = document.getElementById('violation');
  var last = frames.length - 1, cur = 0;
  function show(i) {
    cur = Math.max(0, Math.min(last, i));
    frames.forEach(function (f, j) { f.hidden = j !== cur; });
    details.forEach(function (d, j) { d.hidden = j !== cur; });
    items.forEach(function (li, j) {
      li.classList.toggle('current', j === cur);
      if (j === cur) { li.setAttribute('aria-current', 'step'); } else { li.removeAttribute('aria-current'); }
    });
    slider.value = String(cur);
    document.getElementById('step').textContent = frames[cur].getAttribute('data-step');
    document.getElementById('rule').textContent = frames[cur].getAttribute('data-rule');
    prev.disabled = cur === 0;
    next.disabled = cur === last;
    if (violation) { violation.classList.toggle('reached', cur === last); }
    var list = document.getElementById('events'), li = items[cur];
    if (list && li) {  /* keep the current event in view inside its list, without scrolling the page */
      if (li.offsetTop < list.scrollTop) { list.scrollTop = li.offsetTop; }
      else if (li.offsetTop + li.offsetHeight > list.scrollTop + list.clientHeight) {
        list.scrollTop = li.offsetTop + li.offsetHeight - list.clientHeight;
      }
    }
  }
  prev.addEventListener('click', function () { show(cur - 1); });
  next.addEventListener('click', function () { show(cur + 1); });
  slider.addEventListener('input', function () { show(parseInt(slider.value, 10)); });
  items.forEach(function (li, j) { li.addEventListener('click', function () { show(j); }); });
  document.addEventListener('keydown', function (e) {
    if (e.target === slider) { return; }  /* the slider moves itself and reports 'input' */
    if (e.key === 'ArrowLeft') { show(cur - 1); e.preventDefault(); }
    else if (e.key === 'ArrowRight') { show(cur + 1); e.preventDefault(); }
    else if (e.key === 'Home') { show(0); e.preventDefault(); }
    else if (e.key === 'End') { show(last); e.preventDefault(); }
  });
  var m = /^#step-(\\d+)$/.exec(window.location.hash);
  var start = 0;
  if (m) { frames.forEach(function (f, j) { if (f.getAttribute('data-step') === m[1]) { start = j; } }); }
  document.body.classList.add('js');
  show(start);
})();
"""

LEGEND = ("black discs: robots (a number: a multiplicity); red squares: min-max nodes; blue diamond: the MED "
          "(dotted: one per min-max node, dashed violet: their intersection IR); blue double square: the target "
          "the model reported; solid orange arrow: the move of this event; dashed orange arrows: pending moves; "
          "orange ring: the robot(s) acting in this event.")


def _table(rows: list[tuple[str, str]], cls: str = "") -> str:
    body = "".join(f'<tr class="fact-{_e(k.replace(" ", "-"))}"><th>{_e(k)}</th><td>{v}</td></tr>' for k, v in rows)
    return f'<table class="{cls}">{body}</table>'


def render_page(title: str, head_rows: list[tuple[str, str]], frames: list[Frame], violation: str) -> str:
    """The HTML text of a page: its header table, its frames, and (when given) the violation."""
    n = len(frames) - 1
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{_e(title)}</title>",
        f"<style>{_CSS}</style></head><body>",
        f"<h1>{_e(title)}</h1>",
        _table(head_rows, "header") if head_rows else "",
        f'<div id="violation"><b>Violated:</b> {violation}</div>' if violation else "",
        '<svg width="0" height="0" style="position:absolute" aria-hidden="true">' + SVG_DEFS + "</svg>",
        '<div id="controls"' + (' style="display:none"' if n == 0 else "") + ">",
        '<button id="prev" type="button" title="previous step (left arrow key)">&#9664; previous</button>',
        f'<input id="slider" type="range" min="0" max="{n}" value="0" step="1" aria-label="step">',
        '<button id="next" type="button" title="next step (right arrow key)">next &#9654;</button>',
        f'<span id="status">step <span id="step">{frames[0].step}</span> of {frames[-1].step}, '
        f'rule <span id="rule">{_e(frames[0].rule)}</span></span>',
        "</div>",
        '<div id="layout"><div id="frames">',
    ]
    for i, f in enumerate(frames):
        parts.append(f'<figure class="frame" id="frame-{i}" data-index="{i}" data-step="{f.step}" '
                     f'data-rule="{_e(f.rule)}">')
        parts.append(svg_document([f.scene], f.scene.title, standalone=False))
        parts.append("</figure>")
    parts.append('</div><div id="side">')
    for i, f in enumerate(frames):
        heading = f"Step {f.step}" if n else "The configuration"
        parts.append(f'<div class="details" id="details-{i}" data-step="{f.step}">'
                     f"<h2>{heading}</h2>{_table(([('step', f'{f.step} of {frames[-1].step}')] if n else []) + f.facts)}</div>")
    parts.append("<h2>Events</h2>" if n else "")
    parts.append('<ol id="events" start="0">')
    for i, f in enumerate(frames):
        cls = f' class="{f.css}"' if f.css else ""
        parts.append(f'<li{cls} data-index="{i}" data-step="{f.step}">{_e(f.summary)}</li>')
    parts.append("</ol></div></div>")
    parts.append(f'<p class="legend">{_e(LEGEND)}</p>')
    parts.append(f"<script>{_JS}</script>")
    parts.append("</body></html>")
    return "\n".join(p for p in parts if p) + "\n"
