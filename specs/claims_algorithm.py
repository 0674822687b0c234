"""The algorithm's own claims (Lemmas 25-41 of Section 5) as properties for the model checker.

Each entry of :data:`ALGORITHM_CLAIMS` concerns the executions from the initial
configurations of one class (``hypothesis(C0)``) and states an invariant over the reachable
states.  The invariant refers to nodes of C(0) (``anchor(C0)``: the target the paper selects,
or the set the target must stay in); the checker carries them through its symmetry reduction.
``verify lemma 28 --robots 9 --box 5`` (the claims CLI) calls
:func:`verifier.modelcheck.sweep.check_algorithm_claim`, which runs the checker on every initial
configuration of the box meeting the hypothesis.

Readings shared by every entry
------------------------------
* **The target** is what the model reports (``Decision.target``, mapped to global
  coordinates) in a state where the robot could Look now (idle robots under ASYNC, every
  robot under SSYNC/FSYNC), over all 8 frames.  Robots whose decision carries no target
  (for example in U) are ignored.
* **The creating-multiplicity phase** is the set of reachable configurations without any
  multiplicity: Section 4 ends it with the creation of the multiplicity at the target.
  Alternative: the model's own ``Decision.phase``; we do not use it so that the reading does
  not depend on the model's labels.
* **"The target remains invariant"** (Lemmas 25, 28, 31, 39): every target reported in the
  phase is the node the paper selects in C(0) (the unique min-max node for I1, the central
  node of G_M for odd |V_M|, the centre of rotation for I4).
* **"No more target min-max nodes are created"** (Lemmas 29, 30, 32, 35, 36): every target
  reported in the phase lies in the candidate set of C(0) (the two central nodes, the four
  nodes of the four-cycle, the min-max nodes on the line of symmetry).  Alternative: the
  target may change within V_M(C(t)); we take the stronger reading tied to C(0), which is
  what the proofs argue (the target stays "between m1 and m2").
* **"A multiplicity is created at the target"** (Lemmas 26, 33, 37): every reachable
  configuration that holds a multiplicity holds one on a candidate target of C(0).
  Alternative (stronger): every multiplicity is on a target; we do not use it here because
  Section 4 allows other multiplicities in the rotational cases, and the stronger form for
  the other cases is property ``multiplicity`` of the checker.  That a multiplicity is
  created at all is the liveness property ``gathering``, not repeated here.
* **"The gathering is finalised at the target"** (Lemmas 27, 34, 38, 40): the claim's verdict
  is that of its location part, "every reachable final configuration (all robots on one
  node, all staying) is on a candidate target"; alone it would hold on an execution that
  never gathers.  Its liveness part, "every fair execution reaches a final configuration",
  is the checker's property ``gathering`` on the same initial configurations
  (:meth:`AlgorithmClaim.liveness_claim`), checked in the same pass and shown beside the
  verdict (``verify lemma 27``, the tables of REPORT.md, the summary of what fails), so a
  row never reads "holds" without saying whether the robots gather at all.  Alternative
  (not used): one verdict for the conjunction; we keep the two apart so that the row says
  which half fails (the location, or the gathering itself).  Theorem 3 is the conjunction
  already (properties ``gathering`` and ``optimality``).
* **Lemma 41**: no reachable configuration is in U (literal reading of Corollaries 2-4), for
  C(0) in I \\ U.
* Every hypothesis includes "C(0) is not in U" (literal reading) and the class of C(0);
  the paper assumes n >= 9 (``min_robots``).  ``AlgorithmClaim.cls`` names that class (None
  for Lemma 41 and Theorem 3); the sweep enumerates only the configurations of an I3 or I4
  claim's class, built from orbits of their symmetries (same verdicts as filtering the box).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from verifier.modelcheck.engine import StateProperty, StateView
from verifier.paper.classes import configuration_class
from verifier.paper.configuration import Configuration
from verifier.paper.definitions import central_nodes, gm_class, minmax_graph, minmax_nodes
from verifier.paper.symmetry import automorphisms


@dataclass(frozen=True)
class AlgorithmClaim:
    """One claim about the executions of Gathering() from a class of initial configurations."""

    id: str
    statement: str  # in our words
    concerns: str  # the class of initial configurations, in words
    hypothesis: Callable[[Configuration], bool]
    anchor: Callable[[Configuration], set]
    check: Callable[[StateView, tuple], str | None]
    reading: str = ""
    notes: tuple[str, ...] = ()
    min_robots: int = 9
    kind: str = "algorithm"
    section: str = "5"
    tags: tuple = field(default=())
    builtin: tuple = ()  # checker properties (verifier.modelcheck.engine.PROPERTY_NAMES) that make up the claim
    liveness: tuple = ()  # checker properties checked beside the claim on its configurations (see the docstring)
    cls: str | None = None  # the class of C(0) the hypothesis asks for (I1-I4), None for several; the sweep enumerates only it

    @property
    def only_builtin(self) -> bool:
        """Is the claim made of checker properties alone (``builtin``), with no state property of
        its own (its ``check`` never fires)?  Theorem 3 and the liveness parts are."""
        return bool(self.builtin) and self.check is _never

    def violated_by(self, prop: str) -> bool:
        """Does a violation of checker property ``prop`` refute this claim?"""
        return prop == self.id or prop in self.builtin

    def as_property(self) -> StateProperty:
        return StateProperty(self.id, self.check, anchor=self.anchor, description=self.statement)

    def liveness_claim(self) -> "AlgorithmClaim | None":
        """The liveness part checked beside this claim: the checker's ``liveness`` properties
        on the initial configurations of the claim's hypothesis (id ``"lemma 27 gathering"``),
        or None."""
        if not self.liveness:
            return None
        names = " and ".join(self.liveness)
        return AlgorithmClaim(
            f"{self.id} {'-'.join(self.liveness)}",
            f"{self.id.capitalize()}'s liveness part: every fair execution reaches a final configuration.",
            self.concerns, self.hypothesis, _no_anchor, _never,
            f"the checker's property {names} on the initial configurations of {self.id} ({self.concerns})",
            min_robots=self.min_robots, section=self.section, builtin=tuple(self.liveness), cls=self.cls)


# ---------------------------------------------------------------------------------------
# Classes of C(0)
# ---------------------------------------------------------------------------------------
def _cls(R: Configuration) -> str:
    return configuration_class(R)


def in_class(name: str, kind: str | None = None, parity: str | None = None) -> Callable[[Configuration], bool]:
    """C(0) in class ``name`` (not in U), with G_M of ``kind`` and |V_M| of ``parity``."""

    def hyp(R: Configuration) -> bool:
        # cheapest tests first: |V_M| (fast), then the kind of G_M, then the class
        vm = len(minmax_nodes(R))
        if name == "I1" and vm != 1:
            return False
        if name in ("I2", "I3", "I4") and vm < 2:
            return False
        if parity is not None and (vm % 2 == 1) != (parity == "odd"):
            return False
        if kind is not None and gm_class(R) != kind:
            return False
        return _cls(R) == name

    hyp.cls = name
    return hyp


def not_in_U(R: Configuration) -> bool:
    return _cls(R) != "U"


# ---------------------------------------------------------------------------------------
# Anchors: the nodes of C(0) the claims speak of
# ---------------------------------------------------------------------------------------
def unique_minmax(R: Configuration) -> set:
    """I1: the unique min-max node m."""
    return set(minmax_nodes(R))


def central(R: Configuration) -> set:
    """I2/I3 with a (disconnected) step-graph: the central node(s) of the path of min-max nodes."""
    return set(central_nodes(minmax_graph(R)))


def all_minmax(R: Configuration) -> set:
    """The four nodes of a four-cycle (every min-max node of C(0))."""
    return set(minmax_nodes(R))


def _reflection(R: Configuration):
    refl = [a for a in automorphisms(R) if a.kind == "reflection"]
    return refl[0] if len(refl) == 1 else None


def minmax_on_axis(R: Configuration) -> set:
    """I3: the min-max nodes on the single line of symmetry l (fixed by the reflection)."""
    phi = _reflection(R)
    if phi is None:
        return set()
    return {v for v in minmax_nodes(R) if phi(v) == v}


def i3_candidates(R: Configuration) -> set:
    """I3 targets: the nodes on l for a four-cycle, the central node(s) otherwise."""
    kind = gm_class(R)
    if kind == "four-cycle":
        return minmax_on_axis(R)
    if kind in ("step", "disconnected-step"):
        return central(R)
    return set(minmax_nodes(R))


def i2_candidates(R: Configuration) -> set:
    """I2 targets: the four-cycle's nodes, else the central node(s)."""
    kind = gm_class(R)
    if kind == "four-cycle":
        return all_minmax(R)
    if kind in ("step", "disconnected-step"):
        return central(R)
    return set(minmax_nodes(R))


def rotation_centre(R: Configuration) -> set:
    """I4: the centre of rotation, when it is a node (and a min-max node)."""
    out = set()
    for a in automorphisms(R):
        if a.kind == "rotation" and a.center_kind == "node":
            c = (int(a.center[0]), int(a.center[1]))
            if c in set(minmax_nodes(R)):
                out.add(c)
    return out


# ---------------------------------------------------------------------------------------
# Checks (StateView, anchor nodes in the state's coordinates) -> message or None
# ---------------------------------------------------------------------------------------
def _phase_targets(view: StateView) -> set:
    return view.targets(idle_only=True)


def in_creating_phase(view: StateView) -> bool:
    return not any(c > 1 for c in view.counts.values())


def target_equals_anchor(view: StateView, anchor) -> str | None:
    """In the creating-multiplicity phase every reported target is the anchored node."""
    if not in_creating_phase(view):
        return None
    anc = set(map(tuple, anchor))
    bad = sorted(t for t in _phase_targets(view) if t not in anc)
    if bad:
        return f"a robot computes target {bad[0]}, not the target {sorted(anc)} selected in C(0)"
    return None


target_within_anchor = target_equals_anchor
"""Same check; the anchor is a set of candidates instead of a single node."""


def multiplicity_on_anchor(view: StateView, anchor) -> str | None:
    """A configuration holding multiplicities holds one on a candidate target (the first
    multiplicity is created there, and robots on the target never leave it)."""
    anc = set(map(tuple, anchor))
    mult = sorted(v for v, c in view.counts.items() if c > 1)
    if mult and not any(v in anc for v in mult):
        return f"multiplicities on {mult}, none on a target {sorted(anc)} of C(0)"
    return None


def final_on_anchor(view: StateView, anchor) -> str | None:
    if not view.is_gathered() or view.has_pending():
        return None
    (v,) = view.counts
    if not view.infos[v].stays_always:
        return None
    anc = set(map(tuple, anchor))
    if v not in anc:
        return f"the robots are gathered (final) on {v}, not on a target {sorted(anc)} of C(0)"
    return None


def never_in_U(view: StateView, anchor) -> str | None:
    from verifier.modelcheck.engine import never_u_check

    return never_u_check(view, anchor)


def _no_anchor(R: Configuration) -> set:
    return set()


# ---------------------------------------------------------------------------------------
# The registry
# ---------------------------------------------------------------------------------------
def _c(id, statement, concerns, hyp, anchor, check, reading, notes=(), liveness=()):
    return AlgorithmClaim(id, statement, concerns, hyp, anchor, check, reading, tuple(notes), liveness=liveness,
                          cls=getattr(hyp, "cls", None))


GATHERS = ("gathering",)
"""The liveness part of the lemmas that say the robots gather at the target (27, 34, 38, 40)."""


_CLAIMS = [
    _c("lemma 25", "From an I1 configuration the target stays the unique min-max node of C(0) while the multiplicity is created.",
       "I1 (one min-max node), not in U", in_class("I1"), unique_minmax, target_equals_anchor,
       "every target computed in a multiplicity-free reachable configuration is m"),
    _c("lemma 26", "From an I1 configuration the multiplicity is created at the target.",
       "I1, not in U", in_class("I1"), unique_minmax, multiplicity_on_anchor,
       "a reachable configuration with a multiplicity has one on m (creation itself: property gathering)"),
    _c("lemma 27", "From an I1 configuration the robots gather at the target.",
       "I1, not in U", in_class("I1"), unique_minmax, final_on_anchor,
       "every reachable final configuration is on m",
       liveness=GATHERS),
    _c("lemma 28", "I2 with a disconnected step-graph and odd |V_M|: the target (the central node) never changes while the multiplicity is created.",
       "I2, G_M a disconnected step-graph, |V_M| odd", in_class("I2", "disconnected-step", "odd"), central, target_equals_anchor,
       "every target computed in a multiplicity-free reachable configuration is the central node of G_M(C0)"),
    _c("lemma 29", "I2 with a disconnected step-graph and even |V_M|: the target stays one of the two central nodes.",
       "I2, G_M a disconnected step-graph, |V_M| even", in_class("I2", "disconnected-step", "even"), central, target_within_anchor,
       "every target computed in a multiplicity-free reachable configuration is one of the two central nodes of G_M(C0)"),
    _c("lemma 30", "I2 with a four-cycle: the target stays one of the four min-max nodes of C(0).",
       "I2, G_M a four-cycle", in_class("I2", "four-cycle"), all_minmax, target_within_anchor,
       "every target computed in a multiplicity-free reachable configuration is a node of the four-cycle of C0"),
    _c("lemma 31", "I2 with a step-graph and odd |V_M|: the target (the central node) never changes.",
       "I2, G_M a step-graph, |V_M| odd", in_class("I2", "step", "odd"), central, target_equals_anchor,
       "every target computed in a multiplicity-free reachable configuration is the central node of G_M(C0)",
       ["the lemma says 'during the execution'; we check the creating-multiplicity phase, "
        "after which the multiplicity itself names the target (lemma 33/34 check the rest)"]),
    _c("lemma 32", "I2 with a step-graph and even |V_M|: the target stays one of the two central nodes.",
       "I2, G_M a step-graph, |V_M| even", in_class("I2", "step", "even"), central, target_within_anchor,
       "every target computed in a multiplicity-free reachable configuration is one of the two central nodes"),
    _c("lemma 33", "From an I2 configuration the multiplicity is created at the target.",
       "I2, not in U", in_class("I2"), i2_candidates, multiplicity_on_anchor,
       "a reachable configuration with a multiplicity has one on a candidate target of C0 (central nodes / four-cycle)"),
    _c("lemma 34", "From an I2 configuration the robots gather at a target.",
       "I2, not in U", in_class("I2"), i2_candidates, final_on_anchor,
       "every reachable final configuration is on a candidate target of C0",
       liveness=GATHERS),
    _c("lemma 35", "I3 with a disconnected step-graph: no new target appears (the target stays a central node).",
       "I3, G_M a disconnected step-graph", in_class("I3", "disconnected-step"), central, target_within_anchor,
       "every target computed in a multiplicity-free reachable configuration is a central node of G_M(C0)"),
    _c("lemma 36", "I3 with a four-cycle: the target stays one of the min-max nodes on the line of symmetry.",
       "I3, G_M a four-cycle", in_class("I3", "four-cycle"), minmax_on_axis, target_within_anchor,
       "every target computed in a multiplicity-free reachable configuration is a min-max node of C0 on l"),
    _c("lemma 37", "From an I3 configuration the multiplicity is created at the target.",
       "I3, not in U", in_class("I3"), i3_candidates, multiplicity_on_anchor,
       "a reachable configuration with a multiplicity has one on a candidate target of C0"),
    _c("lemma 38", "From an I3 configuration the robots gather at a target.",
       "I3, not in U", in_class("I3"), i3_candidates, final_on_anchor,
       "every reachable final configuration is on a candidate target of C0",
       liveness=GATHERS),
    _c("lemma 39", "From an I4 configuration the target (the centre of rotation) never changes.",
       "I4, not in U", in_class("I4"), rotation_centre, target_equals_anchor,
       "every target computed in a multiplicity-free reachable configuration is the centre of rotation of C0",
       ["if the centre of C0 is not a node the anchor is empty and any reported target is a violation"]),
    _c("lemma 40", "From an I4 configuration the robots gather at the centre of rotation.",
       "I4, not in U", in_class("I4"), rotation_centre, final_on_anchor,
       "every reachable final configuration is on the centre of rotation of C0",
       liveness=GATHERS),
    _c("lemma 41", "From a configuration outside U the execution never reaches a configuration in U.",
       "I \\ U", not_in_U, _no_anchor, never_in_U,
       "no reachable configuration (t > 0) is in U, literal reading; see verifier.modelcheck.engine (u_scope)"),
]

def _never(view: StateView, anchor) -> str | None:
    return None


_CLAIMS.append(
    AlgorithmClaim(
        "theorem 3",
        "From every initial configuration outside U (n >= 9), Gathering() gathers all robots at a min-max node of C(0).",
        "I \\ U (literal U), n >= 9",
        not_in_U,
        _no_anchor,
        _never,
        "every fair execution reaches a final configuration (no dead end, no fair cycle avoiding final "
        "configurations) and no robot travels further than the radius k of C(0): the checker's "
        "properties 'gathering' and 'optimality'",
        ("Gathering at a min-max node of C(0) follows from optimality: a node within distance k of "
         "every robot of C(0) is a min-max node.",),
        builtin=("gathering", "optimality"),
    )
)

ALGORITHM_CLAIMS: dict[str, AlgorithmClaim] = {c.id: c for c in _CLAIMS}
