"""Configurations: finite multisets of grid nodes (Section 2, "System Configuration").

The checker always knows the true number of robots on each node (``multiplicity``); a robot
only perceives the labelling lambda of Section 2 (0 empty, 1 one robot, 2 a multiplicity),
which :meth:`Configuration.lam` returns and :meth:`Configuration.weak` keeps.
"""

from __future__ import annotations

import json
import os
import re
import textwrap
from collections import Counter
from typing import Iterable, Mapping

from .grid import Linear, Node, bounding_box, translate


class ConfigError(ValueError):
    """A configuration given by the user could not be read; the message is one line."""


class Configuration:
    """An immutable multiset of robot positions on the infinite grid."""

    __slots__ = ("_mult", "_key", "_hash")

    def __init__(self, robots: Iterable[Node] | Mapping[Node, int] = ()):
        if isinstance(robots, Mapping):
            mult = {(int(v[0]), int(v[1])): int(c) for v, c in robots.items() if c}
            if any(c < 0 for c in mult.values()):
                raise ConfigError("a node cannot hold a negative number of robots")
        else:
            mult = dict(Counter((int(v[0]), int(v[1])) for v in robots))
        self._mult = mult
        self._key = tuple(sorted(mult.items()))
        self._hash = hash(self._key)

    # -- basic queries ---------------------------------------------------------------
    @property
    def nodes(self) -> list[Node]:
        """The occupied nodes (robot positions), sorted."""
        return [v for v, _ in self._key]

    @property
    def n(self) -> int:
        """The number of robots (with multiplicity)."""
        return sum(self._mult.values())

    def multiplicity(self, v: Node) -> int:
        """mu(v): the true number of robots on v."""
        return self._mult.get(v, 0)

    def lam(self, v: Node) -> int:
        """lambda(v) of Section 2: 0 if v is empty, 1 for a single robot, 2 for a multiplicity."""
        c = self._mult.get(v, 0)
        return 0 if c == 0 else (1 if c == 1 else 2)

    def items(self) -> list[tuple[Node, int]]:
        return list(self._key)

    def robots(self) -> list[Node]:
        """Every robot's position, with repetitions, sorted."""
        return [v for v, c in self._key for _ in range(c)]

    def weak(self) -> "Configuration":
        """What robots perceive: each multiplicity replaced by exactly 2 robots (lambda only).
        A configuration with no node above 2 is its own weak form (configurations are
        immutable, so it is returned itself)."""
        if all(c <= 2 for c in self._mult.values()):
            return self
        return Configuration({v: min(c, 2) for v, c in self._mult.items()})

    def has_multiplicity(self) -> bool:
        return any(c > 1 for c in self._mult.values())

    def multiplicity_nodes(self) -> list[Node]:
        return [v for v, c in self._key if c > 1]

    def __contains__(self, v: object) -> bool:
        return v in self._mult

    def __len__(self) -> int:
        return len(self._mult)

    def __iter__(self):
        return iter(self.nodes)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Configuration) and self._key == other._key

    def __hash__(self) -> int:
        return self._hash

    def __repr__(self) -> str:
        return f"Configuration({to_pairs_string(self)!r})"

    # -- transformations ---------------------------------------------------------------
    def map(self, g: Linear, t: Node = (0, 0)) -> "Configuration":
        """The image under the grid automorphism v -> g(v) + t."""
        return Configuration({translate(g(v), t): c for v, c in self._mult.items()})

    def shift(self, t: Node) -> "Configuration":
        return Configuration({translate(v, t): c for v, c in self._mult.items()})

    def move(self, src: Node, dst: Node) -> "Configuration":
        """One robot moves from ``src`` to ``dst``."""
        if self._mult.get(src, 0) == 0:
            raise ValueError(f"no robot on {src}")
        m = dict(self._mult)
        m[src] -= 1
        m[dst] = m.get(dst, 0) + 1
        return Configuration(m)

    def normalized(self) -> "Configuration":
        """Translated so that its minimum enclosing rectangle has lower-left corner (0, 0)."""
        if not self._mult:
            return self
        xmin, ymin, _, _ = bounding_box(self._mult)
        return self.shift((-xmin, -ymin))


# -- parsing ------------------------------------------------------------------------------
_PAIR = re.compile(r"^\s*\(?\s*(-?\d+)\s*,\s*(-?\d+)\s*\)?\s*$")


def parse_config(text: str) -> Configuration:
    """Read a configuration from any of the accepted forms.

    * pairs: ``"0,0 1,0 2,1"`` (separated by spaces or ``;``; repeats mean a multiplicity);
    * JSON: a list of ``[x, y]`` pairs, or an object with a ``"robots"`` list;
    * ASCII grid: ``.`` empty, ``o`` one robot, a digit 2-9 for that many robots; the first
      line is the top row; rows may be separated by newlines or ``/``;
    * a path to a file holding any of these.

    Raises :class:`ConfigError` with a one-line message on malformed input.
    """
    if text is None:
        raise ConfigError("no configuration given")
    stripped = text.strip()
    if not stripped:
        raise ConfigError("empty configuration")
    if "\n" not in stripped and os.path.isfile(stripped):
        try:
            with open(stripped, encoding="utf-8") as fh:
                content = fh.read()
        except OSError as exc:  # pragma: no cover - permissions etc.
            raise ConfigError(f"cannot read {stripped}: {exc.strerror}") from None
        if not content.strip():
            raise ConfigError(f"{stripped}: the file is empty")
        try:
            return parse_config_text(content)
        except ConfigError as exc:
            raise ConfigError(f"{stripped}: {exc}") from None
    return parse_config_text(text)


def parse_config_text(text: str) -> Configuration:
    s = text.strip()
    if s.startswith("[") or s.startswith("{"):
        return _parse_json(s)
    if "," in s:
        return _parse_pairs(s)
    # No comma: an ASCII grid (possibly holding only digits, e.g. "2" or "23/45"), or a grid
    # with a stray character (reported by the grid parser), or something else.
    visible = [ch for ch in s if not ch.isspace()]
    if sum(ch in ".o23456789/" for ch in visible) * 2 >= len(visible):
        return _parse_ascii(text)
    raise ConfigError(
        f"unrecognised configuration {s if len(s) <= 40 else s[:37] + '...'!r}: not an existing file, "
        "pairs 'x,y x,y', a JSON list of [x, y], or an ASCII grid"
    )


def _parse_pairs(s: str) -> Configuration:
    tokens = [t for t in re.split(r"[;\s]+", s) if t]
    # allow "0, 0" style with spaces after commas by re-joining dangling pieces
    merged: list[str] = []
    for t in tokens:
        if merged and (merged[-1].endswith(",") or t.startswith(",")):
            merged[-1] += t
        else:
            merged.append(t)
    nodes = []
    for t in merged:
        m = _PAIR.match(t)
        if not m:
            raise ConfigError(f"malformed pair {t!r}: expected two integers 'x,y'")
        nodes.append((int(m.group(1)), int(m.group(2))))
    if not nodes:
        raise ConfigError("empty configuration")
    return Configuration(nodes)


def _parse_json(s: str) -> Configuration:
    try:
        data = json.loads(s)
    except json.JSONDecodeError as exc:
        raise ConfigError(f"invalid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}") from None
    if isinstance(data, dict):
        for key in ("robots", "configuration", "initial"):
            if key in data:
                data = data[key]
                break
        else:
            raise ConfigError("JSON object has no 'robots' list")
        if isinstance(data, dict) and "robots" in data:
            data = data["robots"]
    if not isinstance(data, list):
        raise ConfigError("JSON configuration must be a list of [x, y] pairs")
    if not data:
        raise ConfigError("empty configuration")
    nodes = []
    for i, p in enumerate(data):
        if (
            not isinstance(p, (list, tuple))
            or len(p) != 2
            or not all(isinstance(c, int) and not isinstance(c, bool) for c in p)
        ):
            raise ConfigError(f"JSON entry {i} is {json.dumps(p)}: expected [x, y] with integers")
        nodes.append((p[0], p[1]))
    return Configuration(nodes)


def ascii_rows(text: str) -> list[str]:
    """The rows of an ASCII grid, top row first.

    Rows are separated by newlines or ``/``.  Indentation common to every line is removed
    (a grid pasted indented from a file), as are spaces around a ``/`` and at the end of a
    line; blank rows are skipped.  Any other space is inside a row and is an error: dropping
    it would shift the nodes after it by one column.
    """
    rows: list[str] = []
    for line in textwrap.dedent(text.expandtabs()).split("\n"):
        line = line.rstrip()
        pieces = [p.strip() for p in line.split("/")] if "/" in line else [line]
        rows.extend(p for p in pieces if p)
    for i, row in enumerate(rows):
        for x, ch in enumerate(row):
            if ch.isspace():
                raise ConfigError(
                    f"ASCII grid row {i + 1} has a space at column {x + 1}: a row is a run of '.', 'o' and "
                    "digits 2-9 without spaces (use '.' for an empty node)"
                )
    return rows


def _parse_ascii(text: str) -> Configuration:
    rows = ascii_rows(text)
    mult: dict[Node, int] = {}
    height = len(rows)
    for i, row in enumerate(rows):
        y = height - 1 - i
        for x, ch in enumerate(row):
            if ch == ".":
                continue
            if ch == "o":
                mult[(x, y)] = 1
            elif ch in "23456789":
                mult[(x, y)] = int(ch)
            else:
                raise ConfigError(
                    f"ASCII grid row {i + 1} has {ch!r} at column {x + 1}: use '.', 'o' or a digit 2-9"
                )
    if not mult:
        raise ConfigError("the ASCII grid holds no robot")
    return Configuration(mult)


# -- rendering ----------------------------------------------------------------------------
def to_pairs_string(config: Configuration) -> str:
    return " ".join(f"{x},{y}" for x, y in config.robots())


def to_json_list(config: Configuration) -> list[list[int]]:
    return [[x, y] for x, y in config.robots()]


def render_ascii(
    config: Configuration,
    marks: Mapping[Node, str] | None = None,
    margin: int = 0,
    extent: tuple[int, int, int, int] | None = None,
    marked_multiplicity: str | None = None,
) -> str:
    """An ASCII picture, top row first, in the input format (``.``, ``o``, digits).

    ``marks`` maps nodes to a one-character mark drawn where the node is empty (for example
    ``*`` for a min-max node); an occupied marked node is drawn in upper case (``O``) or, for
    a multiplicity, keeps its digit unless ``marked_multiplicity`` gives the character to draw
    there instead (so that the mark is not lost).  The picture covers the MER of the robots
    and the marks, grown by ``margin``, or ``extent`` = (xmin, ymin, xmax, ymax) when given.
    """
    marks = dict(marks or {})
    pts = list(config.nodes) + list(marks)
    if extent is None:
        if not pts:
            return ""
        xmin, ymin, xmax, ymax = bounding_box(pts)
        xmin, ymin, xmax, ymax = xmin - margin, ymin - margin, xmax + margin, ymax + margin
    else:
        xmin, ymin, xmax, ymax = extent
    lines = []
    for y in range(ymax, ymin - 1, -1):
        row = []
        for x in range(xmin, xmax + 1):
            c = config.multiplicity((x, y))
            if c >= 2:
                if marked_multiplicity is not None and (x, y) in marks:
                    row.append(marked_multiplicity)
                else:
                    row.append(str(c) if c <= 9 else "#")
            elif c == 1:
                row.append("O" if (x, y) in marks else "o")
            else:
                row.append(marks.get((x, y), "."))
        lines.append("".join(row))
    return "\n".join(lines)
