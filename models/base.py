"""What a robot's Compute step may see and must return.

A robot is oblivious, anonymous and disoriented (Section 2).  Its Compute step receives a
:class:`Snapshot` and nothing else: the lambda-labelled occupied nodes (1 single robot,
2 multiplicity; never the true count) in the robot's own local coordinates, with the robot
at the origin and axes/handedness chosen by the adversary.  It returns a :class:`Decision`:
stay at (0, 0) or move to one of the four neighbours, in the same local coordinates, plus
what the model believes (class, phase, target, rule) for the checker's properties.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

from verifier.paper.configuration import Configuration
from verifier.paper.grid import Linear, Node, translate

STAY: Node = (0, 0)
MOVES: tuple[Node, ...] = ((0, 0), (1, 0), (0, 1), (-1, 0), (0, -1))


@dataclass(frozen=True)
class Snapshot:
    """The lambda-labelled occupied nodes ``(x, y, lam)`` in local coordinates; the
    observing robot is at (0, 0), so (0, 0) is always occupied."""

    cells: frozenset

    def configuration(self) -> Configuration:
        """A configuration with lambda as multiplicity (2 stands for "two or more")."""
        return Configuration({(x, y): lam for x, y, lam in self.cells})

    @staticmethod
    def take(config: Configuration, robot: Node, frame: Linear) -> "Snapshot":
        """The snapshot that a robot on node ``robot`` takes of ``config`` when its local
        frame is ``frame`` (local = frame(global - robot))."""
        cells = frozenset(
            (*frame((v[0] - robot[0], v[1] - robot[1])), config.lam(v)) for v in config.nodes
        )
        return Snapshot(cells)


def to_global(robot: Node, frame: Linear, local_move: Node) -> Node:
    """Map a destination in the robot's local frame back to global coordinates."""
    return translate(frame.inverse()(local_move), robot)


@dataclass(frozen=True, slots=True)
class Decision:
    """The result of Compute: ``move`` (local: (0,0) or a neighbour of it), and what the
    model believes: ``cls`` (I1..I4, U, or "final"/"gathered"), ``phase``, ``target`` (local
    coordinates or None) and ``rule`` (the name of the rule that fired, for coverage)."""

    move: Node = STAY
    cls: str | None = None
    phase: str | None = None
    target: Node | None = None
    rule: str = "stay"
    note: str = ""
    extra: dict = field(default_factory=dict, compare=False, hash=False)

    def __post_init__(self):
        if self.move not in MOVES:
            raise ValueError(f"a robot may only stay or move to a neighbour, not to {self.move}")


_MOVE_OBJECTS = {m: m for m in MOVES}


class LazyDecision(Decision):
    """A :class:`Decision` whose ``extra`` dict is built on first access, by
    ``build(*args)``: the checker reads only the move, class, phase, target and rule of most
    decisions, and a worker keeps millions of them, so building every extra dict would be
    wasted time and memory.  Compares and hashes as the :class:`Decision` with the same
    fields (``extra`` never takes part in either)."""

    __slots__ = ("_lazy", "_extra")

    @classmethod
    def make(cls, move: Node, dcls, phase, target, rule: str, note: str, build, args: tuple) -> "LazyDecision":
        if move not in MOVES:
            raise ValueError(f"a robot may only stay or move to a neighbour, not to {move}")
        obj = object.__new__(cls)
        put = object.__setattr__
        put(obj, "move", _MOVE_OBJECTS[move])  # one shared tuple per move
        put(obj, "cls", dcls)
        put(obj, "phase", phase)
        put(obj, "target", target)
        put(obj, "rule", rule)
        put(obj, "note", note)
        put(obj, "_lazy", (build,) + tuple(args))
        return obj

    @property
    def extra(self) -> dict:
        try:
            return self._extra
        except AttributeError:
            build, *args = self._lazy
            ex = build(*args)
            object.__setattr__(self, "_extra", ex)
            return ex

    @extra.setter
    def extra(self, value: dict) -> None:  # dataclasses.replace builds through __init__
        object.__setattr__(self, "_extra", value)

    def _fields(self) -> tuple:
        return (self.move, self.cls, self.phase, self.target, self.rule, self.note)

    def __eq__(self, other):
        if isinstance(other, Decision):
            return self._fields() == (other.move, other.cls, other.phase, other.target, other.rule, other.note)
        return NotImplemented

    def __hash__(self):
        return hash(self._fields())


class Model(Protocol):
    """An algorithm under verification."""

    name: str

    def compute(self, snapshot: Snapshot) -> Decision:  # pragma: no cover - protocol
        ...
