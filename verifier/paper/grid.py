"""The infinite grid graph P x P (Section 2 of the paper) and its point symmetries.

Nodes are integer pairs ``(x, y)``; ``x`` grows to the right and ``y`` grows upwards,
so "up", "down", "left" and "right" in the paper's boundary names mean +y, -y, -x, +x.

The automorphisms of the grid that fix the origin form the dihedral group of order 8.
Every automorphism of the grid is one of these followed by a translation.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Iterator

Node = tuple[int, int]


@dataclass(frozen=True, order=True)
class Linear:
    """A grid automorphism fixing the origin: ``(x, y) -> (a x + b y, c x + d y)``.

    ``name`` is one of ``id``, ``rot90``, ``rot180``, ``rot270`` (counter-clockwise),
    ``flip_x`` (x -> -x: reflection in a vertical axis), ``flip_y`` (reflection in a
    horizontal axis), ``diag`` (swap x and y: the axis y = x) and ``anti`` (the axis y = -x).
    """

    name: str
    a: int
    b: int
    c: int
    d: int

    def __call__(self, v: Node) -> Node:
        x, y = v
        return (self.a * x + self.b * y, self.c * x + self.d * y)

    def compose(self, other: "Linear") -> "Linear":
        """``self o other`` (apply ``other`` first)."""
        a = self.a * other.a + self.b * other.c
        b = self.a * other.b + self.b * other.d
        c = self.c * other.a + self.d * other.c
        d = self.c * other.b + self.d * other.d
        return linear_from_matrix(a, b, c, d)

    def inverse(self) -> "Linear":
        # Orthogonal integer matrices: the inverse is the transpose.
        return linear_from_matrix(self.a, self.c, self.b, self.d)

    @property
    def is_rotation(self) -> bool:
        return self.a * self.d - self.b * self.c == 1

    @property
    def order(self) -> int:
        g, k = self, 1
        while g.name != "id":
            g, k = g.compose(self), k + 1
        return k


SYMMETRIES: tuple[Linear, ...] = (
    Linear("id", 1, 0, 0, 1),
    Linear("rot90", 0, -1, 1, 0),
    Linear("rot180", -1, 0, 0, -1),
    Linear("rot270", 0, 1, -1, 0),
    Linear("flip_x", -1, 0, 0, 1),
    Linear("flip_y", 1, 0, 0, -1),
    Linear("diag", 0, 1, 1, 0),
    Linear("anti", 0, -1, -1, 0),
)
"""The 8 symmetries of the grid about the origin (the dihedral group D4)."""

_BY_MATRIX = {(g.a, g.b, g.c, g.d): g for g in SYMMETRIES}
BY_NAME = {g.name: g for g in SYMMETRIES}
IDENTITY = SYMMETRIES[0]


def linear_from_matrix(a: int, b: int, c: int, d: int) -> Linear:
    return _BY_MATRIX[(a, b, c, d)]


def translate(v: Node, t: Node) -> Node:
    return (v[0] + t[0], v[1] + t[1])


def manhattan(u: Node, v: Node) -> int:
    """The Manhattan distance d_M(u, v) = |x_u - x_v| + |y_u - y_v| (Section 2, Notations).

    It is the length of a shortest path between u and v in the grid graph.
    """
    return abs(u[0] - v[0]) + abs(u[1] - v[1])


def neighbours(v: Node) -> list[Node]:
    """N(v) of Definition 3: the nodes at Manhattan distance exactly 1 from v."""
    x, y = v
    return [(x + 1, y), (x, y + 1), (x - 1, y), (x, y - 1)]


def diagonals(v: Node) -> list[Node]:
    """D(v) of Definition 2: the nodes at distance 2 from v sharing neither grid line with v.

    These are the four nodes (x +- 1, y +- 1).
    """
    x, y = v
    return [(x + 1, y + 1), (x - 1, y + 1), (x - 1, y - 1), (x + 1, y - 1)]


@dataclass(frozen=True)
class GridLine:
    """A grid line: ``kind`` "H" is the line Y = ``value``, "V" the line X = ``value``."""

    kind: str
    value: int

    def contains(self, v: Node) -> bool:
        return (v[1] if self.kind == "H" else v[0]) == self.value


def line_h(v: Node) -> GridLine:
    """L_H(v) of Definition 1: the horizontal grid line Y = y_v through v."""
    return GridLine("H", v[1])


def line_v(v: Node) -> GridLine:
    """L_V(v) of Definition 1: the vertical grid line X = x_v through v."""
    return GridLine("V", v[0])


def rotated(v: Node) -> tuple[int, int]:
    """Rotated coordinates (u, w) = (x + y, x - y).

    In them the Manhattan distance becomes the Chebyshev distance:
    d_M(p, q) = max(|u_p - u_q|, |w_p - w_q|), and a diamond is an axis-parallel square.
    A pair (u, w) is a grid node exactly when u and w have the same parity.
    """
    return (v[0] + v[1], v[0] - v[1])


def unrotated(u: int, w: int) -> Node:
    """Inverse of :func:`rotated`; requires u = w (mod 2)."""
    if (u - w) % 2:
        raise ValueError(f"({u}, {w}) is not a grid node in rotated coordinates")
    return ((u + w) // 2, (u - w) // 2)


def bounding_box(nodes: Iterable[Node]) -> tuple[int, int, int, int]:
    """(xmin, ymin, xmax, ymax) of a non-empty set of nodes."""
    xs, ys = [], []
    for x, y in nodes:
        xs.append(x)
        ys.append(y)
    if not xs:
        raise ValueError("bounding box of an empty set")
    return (min(xs), min(ys), max(xs), max(ys))


def box_nodes(xmin: int, ymin: int, xmax: int, ymax: int) -> Iterator[Node]:
    for y in range(ymin, ymax + 1):
        for x in range(xmin, xmax + 1):
            yield (x, y)
