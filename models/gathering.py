"""A model of the paper's algorithm Gathering() (Section 4) as one robot's Compute step.

``GatheringModel.compute(snapshot)`` sees only the snapshot: lambda-labelled occupied nodes in
the robot's local frame, the robot at the origin.  Everything is decided from that snapshot:

1. the snapshot is moved to a canonical position (translation + one of the 8 symmetries,
   :func:`canonical_cells`, as :func:`verifier.paper.symmetry.canonical_transform`), a *plan* for the whole configuration is
   computed there (which robots move and their ranked steps; :func:`plan_configuration`), and
   the robot reads its own entry and maps it back to its frame.  Every choice in the plan
   uses frame-independent quantities (distances, min-max nodes, views of the key corner), so
   the plan is the same whoever looks; only a tie between *equivalent* steps (which no
   configuration quantity can break) is broken in the robot's own frame (+x, +y, -x, -y
   first), and the alternatives are reported in ``Decision.extra['alternatives']``.
2. The phase is recognised from the snapshot (robots are oblivious):
   * one occupied node: gathered, stay;
   * a multiplicity exists: finalisation towards it (Section 4, Finalisation paragraphs);
   * the configuration is in U (Corollaries 2-4, option ``u_reading``): stay;
   * otherwise the class I1-I4 of the *current* configuration selects the target and the
     creating-multiplicity rule.  The paper's sequential descriptions ("it stops at distance
     one", "then the next robot moves") are turned into stage rules on the current snapshot;
     see specs/algorithm.md.

The rule names that can fire are listed in :data:`RULES`; ``specs/algorithm.md`` maps each to
its paragraph of Section 4.
"""

from __future__ import annotations

from verifier.paper.classes import algorithm_class, in_U, in_U_of_key
from verifier.paper.configuration import Configuration
from verifier.paper.definitions import (
    Diamond,
    central_nodes,
    condition_c1,
    condition_c2,
    condition_c3,
    gm_class,
    minmax_graph,
    weber_minmax_nodes,
    weber_nodes,
)
from verifier.paper.grid import SYMMETRIES, Node, manhattan, neighbours
from verifier.paper.memo import trim_oldest

from .base import MOVES, STAY, Decision, LazyDecision, Snapshot
from .gathering_core import (
    Ctx,
    Plan,
    closest_robot_distance,
    group_by,
    i1_guard_sets,
    is_movable,
    move_towards,
    select,
)

# ---------------------------------------------------------------------------------------------
# Options: name -> (default, allowed values, one-line description)
# ---------------------------------------------------------------------------------------------
OPTIONS: dict[str, tuple] = {
    "step": ("safe", ["safe", "view", "frame"],
             "which of two steps towards the target: safe (free node, inside IR, aligned, min view), "
             "view (alignment then min view), frame (robot's own frame)"),
    "guard": ("max-view", ["max-view", "unique"],
              "movable robot: not the max-view robot of its boundary/side (definition) or not the only one (I1 C2 text)"),
    "corner": ("all", ["all", "any"],
               "a robot on two boundaries/sides is movable if free in all of them (default) or in any"),
    "c3_sides": ("per-side", ["per-side", "union"],
                 "C3: one guard per co-boundary side (default) or one for both sides together (literal)"),
    "stop_distance": (1, [1, 0],
                      "a unique interior robot approaches the target up to this distance before a boundary robot enters"),
    "stop_distance_i3": ("same", ["same", 1, 0],
                         "I3 Case 2: the distance at which the unique interior robot stops "
                         "(same = stop_distance; the I3 text only says it moves towards the target)"),
    "i1_sym_online": ("inside", ["inside", "literal"],
                      "I1 single line: a robot on l may step off l only if movable and staying in the MED (inside) or always (literal)"),
    "i1_sym_rank": ("line", ["line", "target", "line-literal"],
                    "I1 single line: robots chosen by distance to l, robots on l after every pair (line), by distance "
                    "to the target m (target, Lemmas 26-27) or by distance to l with robots on l first (line-literal)"),
    "i1_line_interior": ("step-off", ["step-off", "along-unique", "along"],
                         "I1 horizontal/vertical l: an interior robot on l steps off l (preamble), or moves along l "
                         "towards m when it is the only interior robot (along-unique, Case 1 text) or always (along)"),
    "i3_sym_break": ("none", ["none", "no-target"],
                     "I3: no symmetry-breaking step (text), or a movable robot on l steps off l inside IR when no "
                     "target can be chosen (no-target, the step Section 3 and the I1 rules use)"),
    "weber_set": ("candidates", ["candidates", "vm"],
                  "target tie-break 'unique Weber min-max node': minimum centrality among the candidates (default) "
                  "or over all of V_M (Definition 15)"),
    "fourcycle_min_interior": (2, [2, 3],
                               "I2 four-cycle Case 1 needs at least this many interior robots (text: 'more than two')"),
    "final_i2": ("interior-first", ["interior-first", "closest"],
                 "I2 finalisation: interior robots of IR first (text) or simply the closest robot"),
    "i4_final": ("all", ["all", "closest"],
                 "I4 finalisation: every robot moves (text) or the closest orbit only"),
    "u_reading": ("literal", ["literal", "partitive", "literal-parallel"],
                  "which reading of U (Corollaries 2-4) makes the robots stay"),
    "closest_robot": ("any", ["any", "off-node"],
                      "target tie-break 'distance to its closest robot': a robot on the node counts (any) or not"),
    "multi_target": ("weber", ["weber", "stay", "class-target"],
                     "several multiplicities: go to the unique Weber node if it is one of them (I4 text), or stay, "
                     "or as weber and else to the current class's target if it holds one (class-target, I3 text)"),
}

RULES: list[str] = [
    "gathered",
    "U-stay",
    # I1, asymmetric (Case 1-3 with their subcases)
    "I1-C1-sub1", "I1-C1-sub2", "I1-C1-sub3",
    "I1-C2-sub1", "I1-C2-sub2", "I1-C2-sub3",
    "I1-C3-sub1", "I1-C3-sub2",
    "I1-none",
    # I1, symmetric
    "I1-sym-robot-on-line", "I1-sym-HV", "I1-sym-diagonal", "I1-sym-rotation",
    # I2 (disconnected step-graph, step-graph, four-cycle), Cases 1-3
    "I2-ds-case1", "I2-ds-case2", "I2-ds-case3",
    "I2-step-case1", "I2-step-case2", "I2-step-case3",
    "I2-fc-case1", "I2-fc-case2", "I2-fc-case3",
    "I2-no-target",
    # I3
    "I3-ds-case1", "I3-ds-case2", "I3-ds-case3",
    "I3-step-case1", "I3-step-case2", "I3-step-case3",
    "I3-fc-case1", "I3-fc-case2", "I3-fc-case3",
    "I3-no-target", "I3-sym-robot-on-line",
    # I4
    "I4-create", "I4-no-centre",
    # finalisation
    "final-I1-asym", "final-I1-sym-line", "final-I1-rot",
    "final-I2", "final-I3", "final-I4", "final-I4-closest",
    "final-no-target",
]

UNREACHABLE_RULES: dict[str, str] = {
    "I1-C2-sub3": (
        "C2 puts a robot within distance 1 of the empty boundary B of the MED M (radius k, centre m). That robot "
        "is not on B, and it is in the closed M, so its distance to m is at most k; two nodes at the same distance "
        "k from m are an even distance apart (at least 2), so it is not at distance k either: it is at distance "
        "k - 1, an interior robot. Subcase 3 (no interior robot) never holds under C2."),
    "I1-C3-sub2": (
        "C3 leaves two opposite boundaries of M empty, each with a robot within distance 1 of it; as for "
        "I1-C2-sub3 both robots are interior. One robot within distance 1 of two opposite boundaries (say x + y = "
        "c + k and x + y = c - k) would need 2k <= 2, i.e. k <= 1, and a diamond of radius 1 holds at most 5 "
        "robots: with n >= 6 robots the two are distinct, so Subcase 1 (at least two interior robots) holds."),
    "I1-none": (
        "I1 has a unique min-max node m; its MED M (radius k) is, in the coordinates u = x + y, w = x - y, the "
        "square |u - u_m| <= k, |w - w_m| <= k, and a grid step moves a centre by 1 in u and by 1 in w. If some "
        "boundary of M is empty and so is one of the other coordinate (two adjacent empty boundaries), every robot "
        "has 1 to spare towards both, and the neighbour of m away from their corner is at distance <= k from every "
        "robot: a second min-max node. If an empty boundary, say u = u_m + k, has no robot within distance 1, every "
        "robot has u <= u_m + k - 2 (a node with u = u_m + k - 1 in M is within 1 of it), and the node with u - 2, "
        "w unchanged (m - (1, 1)) is at distance <= k from every robot: again a second min-max node. So the "
        "empty boundaries of M are at most the two of one coordinate, each with a robot within distance 1: four "
        "occupied is C1, three C2, two (then opposite) C3. One of C1-C3 holds for every I1 configuration."),
    "I2-no-target": (
        "I2 is asymmetric with |V_M| >= 2: by Theorem 1 G_M is a step-graph, a disconnected step-graph or a "
        "four-cycle (the configuration claim 'theorem 1', checked by z3 up to box 17), so the shape has a rule; "
        "and the tie-break ends without a target only when two candidates have equal views, which needs two key "
        "frames, while an asymmetric configuration has exactly one (Observation 5, a registered claim)."),
    "I3-sym-robot-on-line": (
        "only i3_symmetry_breaking returns it, and i3_creating_multiplicity calls that only under option "
        "i3_sym_break=no-target; the default (none) is the text, which has no such step."),
    "final-I4-closest": (
        "the I4 finalisation moves the closest orbit only under option i4_final=closest; under the default "
        "(i4_final=all, every robot moves) the rule is final-I4. Coverage is taken under the default options."),
}
"""The rules of :data:`RULES` that no configuration reaches (under the default options), with
the argument; ``tests/models/test_unreachable_rules.py`` checks each argument, and ``verify
coverage`` quotes it for a rule that no sweep fires."""

_SHAPE = {"disconnected-step": "ds", "step": "step", "four-cycle": "fc"}


class RecordingOptions(dict):
    """The resolved options of one model; remembers the name of every option read.

    Groundwork for the readings iteration (issue 11): the Compute step reads an option only on
    the code path that needs it (``ctx.opts[name]``), so the names read while exploring the
    executions from a configuration are the options that can matter for it.  Only reads
    through ``[]`` and ``get`` are recorded; never copy the mapping inside the model (a copy
    would read without recording)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.consulted: set[str] = set()

    def __getitem__(self, name):
        self.consulted.add(name)
        return super().__getitem__(name)

    def get(self, name, default=None):
        self.consulted.add(name)
        return super().get(name, default)


def resolve_options(options: dict | None, table: dict | None = None, model: str = "gathering") -> RecordingOptions:
    """Defaults of :data:`OPTIONS` (or of ``table``, another model's table of the same form)
    overridden by ``options`` (values may be strings, as from a command line: "0" becomes 0
    where the option takes integers).  Unknown names or values raise ValueError with a
    one-line message."""
    table = OPTIONS if table is None else table
    out = RecordingOptions({name: spec[0] for name, spec in table.items()})
    for name, value in (options or {}).items():
        if name not in table:
            raise ValueError(f"unknown option {name!r} of model {model} (known: {', '.join(table)})")
        _, allowed, _ = table[name]
        if isinstance(value, str) and value not in allowed and any(type(a) is int for a in allowed):
            try:
                value = int(value)
            except ValueError:
                pass
        if isinstance(value, bool) or value not in allowed:
            raise ValueError(f"option {name} takes one of {allowed}, not {value!r}")
        out[name] = value
    out.consulted.clear()
    return out


def _d(a: Node, b: Node) -> int:
    return manhattan(a, b)


def rule_of(ctx: Ctx, name: str, default):
    """The function a model uses for the named step of the algorithm: ``default`` (the paper's
    rule, defined in this module) unless the model replaces it (``ctx.overrides``, filled by a
    model built on this one, e.g. :mod:`models.gathering_repaired`).  The hook points are
    ``line_robot_may_step_off`` (:func:`line_robot_may_step_off`), ``interior_movers``
    (:func:`interior_movers`), ``unique_interior_approaches`` (:func:`unique_interior_approaches`),
    ``i3_no_target`` (:func:`i3_no_target`), ``final_select`` (:func:`final_select`),
    ``i1_sym_rank`` (:func:`i1_line_rank`), ``step_off_lands`` (:func:`step_off_lands`),
    ``boundary_enter_rank`` (:func:`boundary_enter_rank`), ``i1_rotational_movers``
    (:func:`i1_rotational_movers`), ``no_final_target`` (:func:`no_final_target`) and, in
    :func:`models.gathering_core.ranked_steps`, ``step_contest``."""
    return ctx.overrides.get(name, default)


def line_robot_may_step_off(ctx: Ctx, v: Node, m: Node) -> bool:
    """Whether robot v on l may take the symmetry-breaking step at all, before the
    movable-robot test (the symmetric-cases preamble: every robot on l may; the repaired
    model replaces this)."""
    return True


# =============================================================================================
# Target selection (Section 4, the "Target Min-Max Node Selection Phase" paragraphs)
# =============================================================================================
def tie_break_targets(ctx: Ctx, cands: list[Node]) -> tuple[Node | None, str]:
    """The common tie-break of I2 (two central nodes, four-cycle) and I3 (two nodes on l):

    1. the unique Weber min-max node among ``cands`` (weak centrality: the robots only see
       lambda, so a multiplicity counts once, as Section 3 says);
    2. else, among the Weber ones, the unique node of minimum distance to its closest robot;
    3. else the node of minimum view.  If the remaining nodes are equivalent (equal views), no
       snapshot quantity distinguishes them: returns (None, "equivalent").

    Which nodes are "Weber min-max nodes" (option ``weber_set``): ``candidates`` (default)
    minimises the centrality among ``cands`` only (the text compares "between m1 and m2");
    ``vm`` is Definition 15 as written, the min-max nodes of minimum centrality over all of
    V_M (:func:`weber_set_def15`).  The two differ when the Weber min-max node of V_M is not a
    candidate (an end of the path, a node of a four-cycle off l).
    """
    cands = sorted(set(cands))
    if not cands:
        return None, "none"
    if len(cands) == 1:
        return cands[0], "unique"
    if ctx.opts["weber_set"] == "vm":
        w = weber_set_def15(ctx, cands)
    else:
        w = weber_minmax_nodes(ctx.R, among=cands)
    if len(w) == 1:
        return w[0], "weber"
    dist = {c: closest_robot_distance(ctx, c) for c in w}
    best = min(dist.values())
    cs = [c for c in w if dist[c] == best]
    if len(cs) == 1:
        return cs[0], "closest-robot"
    cs.sort(key=ctx.view)
    if ctx.view(cs[0]) == ctx.view(cs[1]):
        return None, "equivalent"
    return cs[0], "view"


def weber_set_def15(ctx: Ctx, cands: list[Node]) -> list[Node]:
    """Step 1 of :func:`tie_break_targets` under Definition 15 (``weber_set=vm``): the
    candidates that are Weber min-max nodes of the whole V_M (minimum weak centrality over
    V_M).  If none is (the Weber min-max node lies elsewhere on V_M), the text's "otherwise"
    branch applies to all candidates: returns ``cands`` (reading; the alternative, no target,
    would make the robots stay)."""
    W = set(weber_minmax_nodes(ctx.R))
    return [c for c in cands if c in W] or list(cands)


def i1_target_selection(ctx: Ctx) -> Node:
    """I1, Target Min-Max Node Selection Phase: the unique min-max node m."""
    return ctx.vm[0]


def i2_target_selection(ctx: Ctx, shape: str) -> tuple[Node | None, str]:
    """I2, Target Min-Max Node Selection Phase.

    * disconnected step-graph or step-graph: the central node of the path of min-max nodes
      when |V_M| is odd; when even, :func:`tie_break_targets` on the two central nodes m1, m2
      (Weber, then distance to the closest robot, then minimum view);
    * four-cycle: :func:`tie_break_targets` on the four min-max nodes.
    """
    if shape in ("disconnected-step", "step"):
        cs = central_nodes(minmax_graph(ctx.R))
        if len(cs) == 1:
            return cs[0], "central"
        return tie_break_targets(ctx, cs)
    if shape == "four-cycle":
        return tie_break_targets(ctx, ctx.vm)
    return None, f"G_M is {shape}"


def i3_target_selection(ctx: Ctx, shape: str) -> tuple[Node | None, str]:
    """I3, Target Min-Max Node Selection Phase (a single line of symmetry l).

    * four-cycle: the two min-max nodes on l, by :func:`tie_break_targets`;
    * disconnected step-graph: the central node(s) of the path; two by the same tie-break
      (Reading: "the target is selected among m1 and m2 ... similarly as the four-cycle");
    * step-graph: the unique min-max node on l, or the two on l by the tie-break.
    When l is perpendicular to the path and |V_M| is even, m1 and m2 are mirror images and
    no tie-break separates them: (None, "equivalent").
    """
    phi = ctx.axis
    on_l = [c for c in ctx.vm if phi(c) == c]
    if shape == "four-cycle":
        return tie_break_targets(ctx, on_l)
    if shape == "disconnected-step":
        cs = central_nodes(minmax_graph(ctx.R))
        if len(cs) == 1:
            return cs[0], "central"
        return tie_break_targets(ctx, cs)
    if shape == "step":
        if len(on_l) == 1:
            return on_l[0], "on-line"
        return tie_break_targets(ctx, on_l)
    return None, f"G_M is {shape}"


def i4_target_selection(ctx: Ctx) -> Node | None:
    """I4, Target Min-Max Selection Phase: the centre of rotational symmetry c (the paper:
    also the central node of the odd path of min-max nodes and the unique Weber node).
    None when the centre is not a grid node."""
    return ctx.rotation_centre_node()


# =============================================================================================
# I1: creating multiplicity
# =============================================================================================
def i1_condition(ctx: Ctx, M: Diamond) -> str | None:
    """Which condition of Lemma 8 holds for the unique MED M (None if none does)."""
    if condition_c1(ctx.R, M):
        return "C1"
    if condition_c2(ctx.R, M):
        return "C2"
    if condition_c3(ctx.R, M):
        return "C3"
    return None


def i1_staged(ctx: Ctx, m: Node, M: Diamond, rank) -> tuple[list[Node], str]:
    """The snapshot form shared by every subcase of I1 (asymmetric and single-line).

    A robot is *ready* if it is on m or is an interior robot (strictly inside M) that is
    movable.  Then:
    * ``two-ready`` -- at least two ready robots: the ready robot(s) not on m minimising
      ``rank`` move towards m (Subcase 1: "the closest movable robot moves towards m; while it
      reaches m the next closest interior robot moves and creates the multiplicity");
    * ``approach`` -- exactly one ready robot r, not on m, farther than ``stop_distance``: r
      moves towards m (Subcase 2: "it stops moving at distance one from m");
    * ``enter`` -- otherwise (one ready robot at distance <= stop_distance or on m, or none):
      the movable boundary robot(s) minimising ``rank`` step inside (Subcases 2 and 3: "a
      movable robot on the boundary ... moves towards m; it becomes an interior robot").
    """
    gs = i1_guard_sets(ctx, M)
    k = ctx.k
    mov = {v: is_movable(ctx, v, gs) for v in ctx.nodes}
    ready = [v for v in ctx.nodes if _d(v, m) < k and (v == m or mov[v])]
    if len(ready) >= 2:
        return select([v for v in ready if v != m], rank), "two-ready"
    if len(ready) == 1 and ready[0] != m and _d(ready[0], m) > ctx.opts["stop_distance"]:
        return [ready[0]], "approach"
    cands = [v for v in ctx.nodes if _d(v, m) == k and mov[v]]
    return select(cands, rank), "enter"


def i1_case1_subcase1(ctx, m, M, rank):
    """I1 Case 1 (C1) Subcase 1, at least two interior robots: closest movable robot (min view)
    moves to m, then the next closest interior robot.  Snapshot form: :func:`i1_staged`."""
    return i1_staged(ctx, m, M, rank)


def i1_case1_subcase2(ctx, m, M, rank):
    """I1 Case 1 Subcase 2, a unique interior robot: it moves up to distance one from m, then
    the closest movable boundary robot of minimum view moves in.  Form: :func:`i1_staged`."""
    return i1_staged(ctx, m, M, rank)


def i1_case1_subcase3(ctx, m, M, rank):
    """I1 Case 1 Subcase 3, no interior robot: the movable boundary robot of minimum view
    steps inside; then Subcase 2.  Form: :func:`i1_staged`."""
    return i1_staged(ctx, m, M, rank)


def i1_case2_subcase1(ctx, m, M, rank):
    """I1 Case 2 (C2) Subcase 1, at least two interior robots: interior robots inside the
    co-boundary move as in Case 1; a single one stops at distance one, then a movable
    co-boundary robot, else a movable boundary robot, enters.  Reading: "inside the
    co-boundary" = interior and movable (ready).  Form: :func:`i1_staged`."""
    return i1_staged(ctx, m, M, rank)


def i1_case2_subcase2(ctx, m, M, rank):
    """I1 Case 2 Subcase 2, exactly one interior robot (the unmovable co-boundary guard): a
    movable boundary robot of minimum view moves up to distance one from m, then another
    boundary robot enters.  Form: :func:`i1_staged` (stage enter, approach, enter)."""
    return i1_staged(ctx, m, M, rank)


def i1_case2_subcase3(ctx, m, M, rank):
    """I1 Case 2 Subcase 3, no interior robot: impossible under C2 (the robot near the empty
    boundary is interior).  Kept so that the checker sees it if it happens."""
    return i1_staged(ctx, m, M, rank)


def i1_case3_subcase1(ctx, m, M, rank):
    """I1 Case 3 (C3) Subcase 1, at least two interior robots: as Case 2 Subcase 1 with two
    guarded co-boundary sides.  Form: :func:`i1_staged`."""
    return i1_staged(ctx, m, M, rank)


def i1_case3_subcase2(ctx, m, M, rank):
    """I1 Case 3 Subcase 2, at most one interior robot: impossible under C3 (two co-boundary
    sides hold robots).  Kept for the checker."""
    return i1_staged(ctx, m, M, rank)


_I1_SUBCASES = {
    ("C1", 1): i1_case1_subcase1, ("C1", 2): i1_case1_subcase2, ("C1", 3): i1_case1_subcase3,
    ("C2", 1): i1_case2_subcase1, ("C2", 2): i1_case2_subcase2, ("C2", 3): i1_case2_subcase3,
    ("C3", 1): i1_case3_subcase1, ("C3", 2): i1_case3_subcase2,
}


def i1_subcase_number(cond: str, n_interior: int) -> int:
    """The subcase of Section 4 by the number of interior robots (strictly inside the MED)."""
    if cond == "C3":
        return 1 if n_interior >= 2 else 2
    return 1 if n_interior >= 2 else (2 if n_interior == 1 else 3)


def i1_asymmetric(ctx: Ctx, m: Node, M: Diamond) -> Plan:
    """I1, asymmetric configuration: Cases 1-3 (conditions C1-C3) and their subcases."""
    cond = i1_condition(ctx, M)
    rank = lambda v: (_d(v, m), ctx.view(v))  # noqa: E731  "closest, then minimum view"
    n_int = sum(1 for v in ctx.nodes if _d(v, m) < ctx.k)
    if cond is None:
        sel, stage = i1_staged(ctx, m, M, rank)
        rule = "I1-none"
    else:
        sub = i1_subcase_number(cond, n_int)
        sel, stage = _I1_SUBCASES[(cond, sub)](ctx, m, M, rank)
        rule = f"I1-{cond}-sub{sub}"
    return Plan("I1", "creating-multiplicity", rule, m, move_towards(ctx, sel, m, "ir"),
                extra={"stage": stage, "condition": cond})


def i1_line_rank(ctx: Ctx, m: Node, final: bool = False):
    """The ranking of "the movable robots closest to l ... minimum views" (I1 Case 1 and 2
    of the symmetric cases, and with ``final`` the symmetric finalisation, whose target m is
    the multiplicity), by option ``i1_sym_rank``:

    * ``line`` (default): distance to l, but robots *on* l after every off-axis pair (the text
      speaks of pairs, "exactly two such robots"; a robot left on l is one that could not
      step off);
    * ``line-literal``: distance to l as written, so a robot on l (distance 0) comes first;
    * ``target``: distance to m (the wording of Lemmas 26-27).
    In the finalisation the distance to m breaks ties after the distance to l.  Every key ends
    with the view.  Hook point ``i1_sym_rank`` (:func:`rule_of`): the repaired model refines it."""
    mode = ctx.opts["i1_sym_rank"]
    if mode == "line":
        if final:
            return lambda v: (ctx.on_axis(v), ctx.dist_to_axis(v), _d(v, m), ctx.view(v))
        return lambda v: (ctx.on_axis(v), ctx.dist_to_axis(v), ctx.view(v))
    if mode == "line-literal":
        if final:
            return lambda v: (ctx.dist_to_axis(v), _d(v, m), ctx.view(v))
        return lambda v: (ctx.dist_to_axis(v), ctx.view(v))
    return lambda v: (_d(v, m), ctx.view(v))


def i1_keeps_line_robot(ctx: Ctx, v: Node, m: Node, interior: list[Node]) -> bool:
    """Whether robot v on l is exempt from the symmetry-breaking step because I1 Case 1 makes
    it move *along* l towards m (option ``i1_line_interior``).

    The preamble of the symmetric cases sends a movable robot on l off l; Case 1 (l horizontal
    or vertical) says that a unique interior robot lies on l and moves along l towards m.
    ``step-off`` (default): the preamble always wins.  ``along-unique``: v is exempt when it is
    the only interior robot (the sentence of Case 1).  ``along``: every interior robot on a
    horizontal or vertical l is exempt (it has no mirror image, so moving along l keeps the
    symmetry).  A diagonal l has no step along it: never exempt."""
    if ctx.axis.axis not in ("vertical", "horizontal") or v not in interior:
        return False
    mode = ctx.opts["i1_line_interior"]
    if mode == "along":
        return True
    if mode == "along-unique":
        return len(interior) == 1
    return False


def step_off_line(ctx: Ctx, may_move, may_land, dest_key) -> dict | None:
    """The symmetry-breaking step of a single line of symmetry l (Section 3 before Lemma 16;
    used by I1 and, as an option, by I3): among the robots v on l with ``may_move(v)`` that
    have a free neighbour w off l with ``may_land(w)``, the one of minimum view moves to such a
    neighbour, ranked by ``dest_key`` (the two mirror-image neighbours always tie: the robot's
    frame picks; ``step=frame`` drops the ranking).  Returns the plan's movers, or None."""
    phi = ctx.axis
    cand = {}
    for v in ctx.nodes:
        if phi(v) != v or not may_move(v):
            continue
        dests = [w for w in neighbours(v) if w not in ctx.occupied and phi(w) != w and may_land(w)]
        if dests:
            cand[v] = dests
    if not cand:
        return None
    v = min(cand, key=ctx.view)
    groups = [cand[v]] if ctx.opts["step"] == "frame" else group_by(cand[v], dest_key)
    return {v: groups}


def step_off_lands(ctx: Ctx, w: Node, m: Node, literal: bool) -> bool:
    """Whether the I1 symmetry-breaking step off l may land on the free node w (the
    symmetric-cases preamble): any such neighbour (``i1_sym_online=literal``), or one inside
    the MED, at most k from m (``inside``).  The repaired model replaces this."""
    return literal or _d(w, m) <= ctx.k


def i1_single_line(ctx: Ctx, m: Node, M: Diamond) -> Plan:
    """I1, a single line of symmetry l (Section 4, "Symmetric cases").

    1. If a robot on l is movable -- it has an empty neighbour off l (``i1_sym_online=literal``;
       ``inside`` also asks that the robot be movable in the sense of the I1 definition and the
       neighbour stay in the MED) -- the one of minimum view steps off l (the two mirror-image
       neighbours are equivalent: the robot's frame picks one).  Interior robots that Case 1
       moves along l instead are skipped (:func:`i1_keeps_line_robot`).
    2. Otherwise (m is on l) Case 1 (l horizontal/vertical) and Case 2 (l diagonal): the robots
       are chosen as in :func:`i1_staged` with the rank of :func:`i1_line_rank`; the chosen
       robot and its image move together.
    """
    phi = ctx.axis
    gs = i1_guard_sets(ctx, M)
    literal = ctx.opts["i1_sym_online"] == "literal"
    interior = [v for v in ctx.nodes if _d(v, m) < ctx.k]
    may_step_off = rule_of(ctx, "line_robot_may_step_off", line_robot_may_step_off)
    movers = step_off_line(
        ctx,
        lambda v: (may_step_off(ctx, v, m) and (literal or is_movable(ctx, v, gs))
                   and not i1_keeps_line_robot(ctx, v, m, interior)),
        lambda w: rule_of(ctx, "step_off_lands", step_off_lands)(ctx, w, m, literal),
        lambda w: (_d(w, m), ctx.view(w)),
    )
    if movers:
        return Plan("I1", "symmetry-breaking", "I1-sym-robot-on-line", m, movers,
                    extra={"axis": phi.axis})
    sel, stage = i1_staged(ctx, m, M, rule_of(ctx, "i1_sym_rank", i1_line_rank)(ctx, m))
    rule = "I1-sym-HV" if phi.axis in ("vertical", "horizontal") else "I1-sym-diagonal"
    return Plan("I1", "creating-multiplicity", rule, m, move_towards(ctx, sel, m, "ir"),
                extra={"stage": stage, "axis": phi.axis})


def i1_rotational_movers(ctx: Ctx, m: Node, M: Diamond) -> list[Node]:
    """The robots off m that I1's rotational case may move: the movable ones (the guard sets of
    the MED M, :func:`models.gathering_core.i1_guard_sets`; the repaired model replaces this)."""
    gs = i1_guard_sets(ctx, M)
    return [v for v in ctx.nodes if v != m and is_movable(ctx, v, gs)]


def i1_rotational(ctx: Ctx, m: Node, M: Diamond) -> Plan:
    """I1 with rotational symmetry: target c = m (the centre); the movable robots closest to m
    (minimum view; an orbit of two or four) move towards m."""
    cands = rule_of(ctx, "i1_rotational_movers", i1_rotational_movers)(ctx, m, M)
    sel = select(cands, lambda v: (_d(v, m), ctx.view(v)))
    return Plan("I1", "creating-multiplicity", "I1-sym-rotation", m, move_towards(ctx, sel, m, "ir"))


def i1_creating_multiplicity(ctx: Ctx) -> Plan:
    m = i1_target_selection(ctx)
    M = Diamond(m, ctx.k)
    sym = ctx.symmetry
    if sym == "asymmetric":
        return i1_asymmetric(ctx, m, M)
    if sym == "reflection":
        return i1_single_line(ctx, m, M)
    return i1_rotational(ctx, m, M)


# =============================================================================================
# I2 and I3: creating multiplicity (cases by the number of robots inside IR)
# =============================================================================================
def stop_distance(ctx: Ctx, cls: str) -> int:
    """How close a unique interior robot approaches the target before a boundary robot enters
    (option ``stop_distance``; for I3 ``stop_distance_i3`` overrides it unless ``same``: the
    I1 and I2 texts say it stops one move away, I3 Case 2 only that it moves towards the
    target)."""
    if cls == "I3":
        own = ctx.opts["stop_distance_i3"]
        if own != "same":
            return own
    return ctx.opts["stop_distance"]


def interior_movers(ctx: Ctx, t: Node, interior: list[Node]):
    """I2/I3 Case 1: the robots that may move towards t (the interior robots of IR not on t)
    and the order among them, "the robot closest to the target", minimum view in case of ties
    (the repaired model replaces this)."""
    return [v for v in interior if v != t], lambda v: (_d(v, t), ctx.view(v))


def unique_interior_approaches(ctx: Ctx, r: Node, t: Node, cls: str) -> bool:
    """I2/I3 Case 2: whether the unique interior robot r moves towards t (it does until it is
    within :func:`stop_distance` of t; the repaired model replaces this)."""
    return r != t and _d(r, t) > stop_distance(ctx, cls)


def boundary_enter_rank(ctx: Ctx, t: Node, rank_v):
    """I2/I3 Cases 2 and 3: the order among the movable boundary robots, one of which enters
    IR ("a movable boundary robot of minimum view"; the repaired model replaces this)."""
    return rank_v


def ir_staged(ctx: Ctx, t: Node, min_interior: int, interior_approaches: bool,
              cls: str = "I2") -> tuple[list[Node], str, int]:
    """The snapshot form of the I2/I3 cases.  Interior = strictly inside IR(R); a boundary
    robot of IR is movable unless it guards a side of IR (the robots of a side that must keep
    one robot; same ``guard``/``corner`` options as I1).  Returns (selected, stage, case).

    * Case 1 (at least ``min_interior`` interior robots): the interior robot(s) not on t
      closest to t (minimum view) move towards t;
    * Case 2 (fewer, at least one): with ``interior_approaches`` (disconnected step-graph,
      step-graph, all of I3) a unique interior robot farther than :func:`stop_distance`
      moves towards t; otherwise a movable boundary robot of minimum view enters;
    * Case 3 (none): a movable boundary robot of minimum view enters.
    In a symmetric configuration each selection is an orbit (robot and image).
    """
    interior = ctx.ir_interior()
    gs = ctx.ir_side_sets()
    rank_d = lambda v: (_d(v, t), ctx.view(v))  # noqa: E731
    rank_v = lambda v: (ctx.view(v),)  # noqa: E731
    if len(interior) >= min_interior:
        cands, rank = rule_of(ctx, "interior_movers", interior_movers)(ctx, t, interior)
        return select(cands, rank), "closest-interior", 1
    movable_boundary = [v for v in ctx.ir_boundary() if is_movable(ctx, v, gs)]
    enter_rank = rule_of(ctx, "boundary_enter_rank", boundary_enter_rank)(ctx, t, rank_v)
    if interior:
        if interior_approaches and len(interior) == 1:
            r = interior[0]
            if rule_of(ctx, "unique_interior_approaches", unique_interior_approaches)(ctx, r, t, cls):
                return [r], "approach", 2
        return select(movable_boundary, enter_rank), "enter", 2
    return select(movable_boundary, enter_rank), "enter", 3


def i2_creating_multiplicity(ctx: Ctx) -> Plan:
    """I2, Creating Multiplicity Phase: disconnected step-graph Cases 1-3, four-cycle Cases
    1-3 (the interior robot of Case 2 does not move; Case 1 needs ``fourcycle_min_interior``),
    step-graph "similarly as the disconnected step-graph"."""
    shape = gm_class(ctx.R)
    t, how = i2_target_selection(ctx, shape)
    if t is None:
        return Plan("I2", "creating-multiplicity", "I2-no-target", None, note=how)
    if shape == "four-cycle":
        sel, stage, case = ir_staged(ctx, t, ctx.opts["fourcycle_min_interior"], False)
    else:
        sel, stage, case = ir_staged(ctx, t, 2, True)
    rule = f"I2-{_SHAPE[shape]}-case{case}"
    return Plan("I2", "creating-multiplicity", rule, t, move_towards(ctx, sel, t, "ir"),
                extra={"stage": stage, "target_by": how, "shape": shape})


def i3_symmetry_breaking(ctx: Ctx) -> Plan | None:
    """The I3 symmetry-breaking step the text does not have (option ``i3_sym_break``).

    Section 3 (before Lemma 16) says a configuration with a single line of symmetry and a
    robot on it can be made asymmetric by moving that robot off the line, and the I1 rules
    do so; the I3 rules have no such step.  This is that step transposed to I3: a robot on l
    that is movable (the guard sets of the sides of IR, as in :func:`ir_staged`) and has a
    free neighbour off l inside the closed IR; the one of minimum view steps to the free
    neighbour of minimum view (no target is known; the two mirror-image neighbours have equal
    views, so they stay tied and the robot's frame picks).  None if no robot on l can."""
    gs = ctx.ir_side_sets()
    movers = step_off_line(ctx, lambda v: is_movable(ctx, v, gs), ctx.ir.contains, ctx.view)
    if movers is None:
        return None
    return Plan("I3", "symmetry-breaking", "I3-sym-robot-on-line", None, movers,
                extra={"axis": ctx.axis.axis})


def i3_no_target(ctx: Ctx, shape: str, how: str) -> Plan:
    """I3 when the target selection chooses no node (finding F1): the text has no move, so
    everybody stays; with ``i3_sym_break=no-target`` the symmetry-breaking step of
    :func:`i3_symmetry_breaking` where a robot on l can take it."""
    if ctx.opts["i3_sym_break"] == "no-target":
        plan = i3_symmetry_breaking(ctx)
        if plan is not None:
            plan.extra.update(target_by=how, shape=shape)
            return plan
    return Plan("I3", "creating-multiplicity", "I3-no-target", None, note=how,
                extra={"shape": shape})


def i3_creating_multiplicity(ctx: Ctx) -> Plan:
    """I3, Creating Multiplicity Phase: for every shape the disconnected-step Cases 1-3 (the
    text sends the four-cycle's Cases 2-3 and the step-graph there; four-cycle Case 1 is the
    same rule), with the robot and its symmetric image moving together.  Option
    ``i3_sym_break=no-target`` adds :func:`i3_symmetry_breaking` where the text has no move
    (no target can be chosen); the text has no such step (``none``).  Reading: the step is
    not taken before the target selection as the I1 preamble does, because then a robot
    standing on the target of a symmetric configuration steps off it again (on finding F1's
    9-robot example this cycles like finding F3)."""
    shape = gm_class(ctx.R)
    if shape not in _SHAPE:
        return Plan("I3", "creating-multiplicity", "I3-no-target", None, note=f"G_M is {shape}")
    t, how = i3_target_selection(ctx, shape)
    if t is None:
        return rule_of(ctx, "i3_no_target", i3_no_target)(ctx, shape, how)
    sel, stage, case = ir_staged(ctx, t, 2, True, "I3")
    rule = f"I3-{_SHAPE[shape]}-case{case}"
    return Plan("I3", "creating-multiplicity", rule, t, move_towards(ctx, sel, t, "ir"),
                extra={"stage": stage, "target_by": how, "shape": shape})


def i4_creating_multiplicity(ctx: Ctx) -> Plan:
    """I4, Creating Multiplicity Phase: the robots closest to the centre c (minimum view; an
    orbit of two or four) move towards c."""
    c = i4_target_selection(ctx)
    if c is None:
        return Plan("I4", "creating-multiplicity", "I4-no-centre", None,
                    note="the centre of rotation is not a grid node")
    sel = select([v for v in ctx.nodes if v != c], lambda v: (_d(v, c), ctx.view(v)))
    return Plan("I4", "creating-multiplicity", "I4-create", c, move_towards(ctx, sel, c, "ir"),
                extra={"centre_is_minmax": c in ctx.vm})


# =============================================================================================
# Finalisation
# =============================================================================================
def class_target(ctx: Ctx) -> tuple[Node | None, str]:
    """The target that the target-selection phase of the current configuration's class picks
    (I1: the unique min-max node; I2, I3: :func:`i2_target_selection`, :func:`i3_target_selection`;
    I4: the centre), recomputed on the current snapshot (lambda labels)."""
    cls = algorithm_class(ctx.R)
    if cls == "I1":
        return i1_target_selection(ctx), "I1"
    shape = gm_class(ctx.R)
    if cls == "I2":
        return i2_target_selection(ctx, shape)
    if cls == "I3":
        return i3_target_selection(ctx, shape)
    return i4_target_selection(ctx), "centre"


def finalisation_target(ctx: Ctx) -> tuple[Node | None, str]:
    """The node the robots gather at once a multiplicity exists: the unique multiplicity node
    (global-weak multiplicity detection).  With several, by option ``multi_target``:

    * ``weber`` (default): the unique Weber node (weak centrality, a multiplicity counts once)
      if it holds a multiplicity (the I4 finalisation and Lemma 27: "m is the unique Weber
      node"), else none;
    * ``class-target``: as ``weber``; else the target the current class selects
      (:func:`class_target`) if it holds a multiplicity (the I3 finalisation's "a multiplicity
      at the target");
    * ``stay``: none.
    With no target the robots stay (``final-no-target``)."""
    mults = [v for v in ctx.nodes if ctx.R.lam(v) == 2]
    if len(mults) == 1:
        return mults[0], "unique-multiplicity"
    mode = ctx.opts["multi_target"]
    if mode in ("weber", "class-target"):
        w = weber_nodes(ctx.R)
        if len(w) == 1 and w[0] in mults:
            return w[0], "weber"
    if mode == "class-target":
        t, _ = class_target(ctx)
        if t in mults:
            return t, "class-target"
    return None, "several multiplicities"


def final_select(ctx: Ctx, t: Node, pool: list[Node], rank) -> list[Node]:
    """The robots of ``pool`` that move towards t in the finalisation: those minimising the
    paragraph's ``rank`` (:func:`models.gathering_core.select`; the repaired model replaces
    this)."""
    return select(pool, rank)


def no_final_target(ctx: Ctx, cls: str, how: str) -> Plan:
    """The finalisation when :func:`finalisation_target` finds no target (several
    multiplicities, none of them the unique Weber node): everybody stays (the repaired model
    replaces this)."""
    return Plan(cls, "finalisation", "final-no-target", None, note=how)


def finalisation(ctx: Ctx) -> Plan:
    """The Finalisation paragraphs, by the class of the current configuration:

    * asymmetric I1: the robot not on m closest to m (minimum view) moves, one at a time;
    * asymmetric I2: the interior robots of IR first, closest first, then the others
      (``final_i2=interior-first``), or simply the closest (``closest``);
    * single line, I1: the robots closest to l (``i1_sym_rank=line``: robots on l last;
      ``line-literal``: robots on l first) or to m (``target``), with their images; the
      distance to m breaks ties before the view; single line, I3: interior robots of IR first, closest to m; both aligned first
      on a grid line through m (the step rule of :func:`alignment_penalty`);
    * rotation, I4: every robot not on m moves (``i4_final=all``) or the closest orbit;
      rotation, I1: the closest orbit.
    """
    t, how = finalisation_target(ctx)
    cls = algorithm_class(ctx.R)
    if t is None:
        return rule_of(ctx, "no_final_target", no_final_target)(ctx, cls, how)
    others = [v for v in ctx.nodes if v != t]
    final_sel = rule_of(ctx, "final_select", final_select)
    pick = lambda pool, rank: final_sel(ctx, t, pool, rank)  # noqa: E731
    rank_d = lambda v: (_d(v, t), ctx.view(v))  # noqa: E731
    sym = ctx.symmetry
    interior_first = [v for v in ctx.ir_interior() if v != t]
    if sym == "asymmetric":
        if cls == "I2":
            pool = interior_first if (ctx.opts["final_i2"] == "interior-first" and interior_first) else others
            sel, rule = pick(pool, rank_d), "final-I2"
        else:
            sel, rule = pick(others, rank_d), "final-I1-asym"
    elif sym == "reflection":
        if cls == "I1":
            rank = rule_of(ctx, "i1_sym_rank", i1_line_rank)(ctx, t, final=True)
            sel, rule = pick(others, rank), "final-I1-sym-line"
        else:
            sel, rule = pick(interior_first or others, rank_d), "final-I3"
    else:
        if cls == "I4" and ctx.opts["i4_final"] == "all":
            sel, rule = others, "final-I4"
        elif cls == "I4":
            sel, rule = pick(others, rank_d), "final-I4-closest"
        else:
            sel, rule = pick(others, rank_d), "final-I1-rot"
    return Plan(cls, "finalisation", rule, t, move_towards(ctx, sel, t, "none"), extra={"target_by": how})


# =============================================================================================
# The whole Compute step
# =============================================================================================
def plan_configuration(R: Configuration, opts: dict, overrides: dict | None = None, key: tuple | None = None) -> Plan:
    """What every robot does in configuration R (lambda labels only).  ``overrides``: the
    steps a model built on this one replaces (:func:`rule_of`); none for the paper's model.
    ``key``: R's canonical weak form when R is built from it (the U test is then memoised per
    key, :func:`verifier.paper.classes.in_U_of_key`, shared with the checker's never-U)."""
    if len(R) == 1:
        (v,) = R.nodes
        return Plan("gathered", "gathered", "gathered", v)
    ctx = Ctx(R, opts)
    ctx.overrides = dict(overrides or {})
    if R.has_multiplicity():
        return finalisation(ctx)
    reading = opts["u_reading"]
    if in_U_of_key(key, reading, R) if key is not None else in_U(R, reading):
        return Plan("U", "ungatherable", "U-stay", None)
    cls = algorithm_class(R)
    if cls == "I1":
        return i1_creating_multiplicity(ctx)
    if cls == "I2":
        return i2_creating_multiplicity(ctx)
    if cls == "I3":
        return i3_creating_multiplicity(ctx)
    return i4_creating_multiplicity(ctx)


class GatheringModel:
    """The paper's Gathering() as a Compute function on snapshots (see the module docstring)."""

    name = "gathering"
    rules = RULES
    unreachable = UNREACHABLE_RULES
    OPTIONS = OPTIONS  # name -> (default, allowed values, meaning): what --option NAME=VALUE sets
    OVERRIDES: dict = {}  # the steps of the algorithm a model built on this one replaces (rule_of)

    def __init__(self, options: dict | None = None):
        self.options = resolve_options(options, self.OPTIONS, self.name)
        self._plans: dict[tuple, Plan] = {}
        self._decisions: dict = {}
        self._canon_all: dict = {}
        self._cleared = False

    def frame_equivariant(self) -> bool:
        """Whether Compute commutes with the 8 grid symmetries on every snapshot without
        symmetry: Compute(g S) is g applied to Compute(S) (move and target mapped by g; class,
        phase, rule and note equal), so the checker may ask one frame instead of eight there.

        Why: the plan is computed on the canonical configuration from frame-independent
        quantities, and a snapshot without symmetry has one canonical transform, so the robot
        finds itself on the same canonical node in every frame.  The frame enters only where
        tied steps are broken in the robot's own frame: equivalent destinations (images of each
        other under a symmetry of the configuration, so not in a configuration without one),
        and every step under ``step=frame``.  tests/models/test_equivariance.py checks the
        declaration on random configurations.  (Reads the option without recording it: this
        is not a decision.)"""
        return dict.get(self.options, "step") != "frame"

    def consulted_options(self) -> set[str]:
        """The names of the options that the Compute step (or :meth:`plan`) has read since
        this model was created: an option never read cannot have changed any decision
        taken so far (see :class:`RecordingOptions`)."""
        return set(self.options.consulted)

    def plan(self, R: Configuration) -> Plan:
        """The plan of configuration R in R's own coordinates (no canonicalisation)."""
        return plan_configuration(R, self.options, self.OVERRIDES)

    def planned(self) -> list[tuple] | None:
        """The canonical keys of every configuration planned since this model was created, in
        the order first planned (every snapshot a Compute step answered maps to one of
        them), or None when the cache was cleared and some are missing.  With
        :meth:`plan_with`, what the readings check (``verifier.modelcheck.readings``) uses to
        tell that two option combinations decide alike on every configuration reached."""
        return None if self._cleared else list(self._plans)

    def planned_plan(self, key: tuple) -> Plan:
        """The plan this model computed for the canonical key (one of :meth:`planned`)."""
        return self._plans[key]

    @classmethod
    def plan_with(cls, key: tuple, options: dict) -> tuple[Plan, set[str]]:
        """The plan of the canonical configuration ``key`` under ``options`` (resolved as by
        the constructor, with this model's options and overridden steps), and the names of the
        options read to compute it."""
        opts = resolve_options(options, cls.OPTIONS, cls.name)
        plan = plan_configuration(Configuration({(x, y): lam for x, y, lam in key}), opts, cls.OVERRIDES)
        return plan, set(opts.consulted)

    def _canonical_plan(self, key: tuple) -> Plan:
        plan = self._plans.get(key)
        if plan is None:
            if len(self._plans) > 200_000:
                trim_oldest(self._plans, 100_000)
                self._cleared = True
            plan = plan_configuration(Configuration({(x, y): lam for x, y, lam in key}), self.options,
                                      self.OVERRIDES, key)
            self._plans[key] = plan
        return plan

    def compute(self, snapshot: Snapshot) -> Decision:
        dec = self._decisions.get(snapshot.cells)
        if dec is None:
            if len(self._decisions) > 400_000:
                trim_oldest(self._decisions, 200_000)
            dec = self._compute(snapshot)
            self._decisions[snapshot.cells] = dec
        return dec

    def _canonical_all(self, cells) -> tuple:
        """``(m, minimisers, key)``: :func:`canonical_cells_all` of the cells shifted by
        ``-m`` (m: their least x and least y), memoised up to translation.  The snapshots that
        the robots of one configuration take in one frame are translates of each other, with
        the same symmetries and key; only the translations move: cells = shifted + m, so for
        each (g, t0) of the shifted cells, t = t0 - g(m)."""
        mx = min(c[0] for c in cells)
        my = min(c[1] for c in cells)
        shifted = tuple(sorted((x - mx, y - my, lam) for x, y, lam in cells))
        hit = self._canon_all.get(shifted)
        if hit is None:
            if len(self._canon_all) > 400_000:
                trim_oldest(self._canon_all, 200_000)
            hit = self._canon_all[shifted] = canonical_cells_all(shifted)
        return (mx, my), hit[0], hit[1]

    def _canonical_cells(self, cells) -> tuple:
        """:func:`canonical_cells` (g, t, key), memoised up to translation (:meth:`_canonical_all`)."""
        m, minimisers, key = self._canonical_all(cells)
        g, t0 = minimisers[0]
        gx, gy = g(m)
        return g, (t0[0] - gx, t0[1] - gy), key

    def _compute(self, snapshot: Snapshot) -> Decision:
        g, t, key = self._canonical_cells(snapshot.cells)
        return self._decision(self._canonical_plan(key), g, t)

    def compute_frames(self, rel: tuple, frames: tuple) -> list[Decision]:
        """The decisions of one robot in each of the local ``frames`` (matrices ``(a, b, c,
        d)``), ``rel`` being what it sees in the global axes (sorted ``(x, y, lambda)`` with
        the robot at the origin): element f is exactly ``compute`` of the snapshot
        ``{(a x + b y, c x + d y, lambda)}``, at the cost of one canonicalisation instead of
        one per frame.

        Why it is the same decision: the snapshots of ``rel`` in the frames F are the images
        F(rel), and their images under the 8 symmetries are the images of rel, so they share
        the canonical key; the symmetries h with h(rel) least give, for F(rel), exactly the
        g = h F^-1 with g(F(rel)) least, with the same translation.  :func:`canonical_cells`
        takes the first such g in SYMMETRIES order; so does this."""
        (mx, my), minimisers, key = self._canonical_all(rel)
        plan = self._canonical_plan(key)
        # each minimiser h with its translation for the unshifted cells: t0 - h(m)
        hs = [(h.name, (t0[0] - (h.a * mx + h.b * my), t0[1] - (h.c * mx + h.d * my))) for h, t0 in minimisers]
        out = []
        for fr in frames:
            best = None
            for hn, t in hs:
                ig = _COMPOSE[hn, fr]  # (position in SYMMETRIES, g = h F^-1)
                if best is None or ig[0] < best[0][0]:
                    best = (ig, t)
            (_, _, ginv), t = best
            out.append(self._decision_inv(plan, ginv, t))
        return out

    def _decision(self, plan: Plan, g, t: Node) -> Decision:
        """The decision of the robot whose snapshot ``g`` maps, followed by the translation
        ``t``, onto the canonical configuration of ``plan`` (so the robot is on ``t``).  The
        extra fields (the plan's, with the selected robots and the robot's alternative steps
        in its own frame) are built on first access (:func:`_decision_extra`)."""
        return self._decision_inv(plan, g.inverse(), t)

    def _decision_inv(self, plan: Plan, ginv, t: Node) -> Decision:
        """:meth:`_decision` given the inverse of g."""
        a, b, c, d = ginv.a, ginv.b, ginv.c, ginv.d
        tx, ty = t
        move = STAY
        groups = plan.movers.get(t)  # t: the canonical image of the origin (the robot itself)
        if groups:
            move = min([(a * (x - tx) + b * (y - ty), c * (x - tx) + d * (y - ty)) for x, y in groups[0]],
                       key=MOVES.index)  # equivalent steps: the robot's own frame
        target = None
        if plan.target is not None:
            x, y = plan.target
            target = (a * (x - tx) + b * (y - ty), c * (x - tx) + d * (y - ty))
            target = _NODES.setdefault(target, target)  # one shared tuple per node (memory)
        return LazyDecision.make(move, plan.cls, plan.phase, target, plan.rule, plan.note, _decision_extra,
                                 (plan, ginv, t))


_NODES: dict = {}
"""Interned node tuples: a worker keeps millions of decisions, whose targets (relative
coordinates, a few hundred distinct ones) would otherwise each be a tuple of their own."""


def _decision_extra(plan: Plan, ginv, t: Node) -> dict:
    """The extra fields of :meth:`GatheringModel._decision`: the plan's own, ``selected`` (the
    robots that move, in the robot's frame), ``alternatives`` (every step of the robot's ranked
    groups) and ``tied`` (its preferred group holds several steps)."""

    def local(c: Node) -> Node:
        return ginv((c[0] - t[0], c[1] - t[1]))

    me = t
    alternatives: list[Node] = []
    if me in plan.movers:
        alternatives = [local(w) for grp in plan.movers[me] for w in grp]
    extra = dict(plan.extra)
    extra["selected"] = sorted(local(v) for v in plan.movers)
    extra["alternatives"] = alternatives
    extra["tied"] = len(plan.movers.get(me, [[None]])[0]) > 1
    return extra


def _matmul(m: tuple, n: tuple) -> tuple:
    """The product of two 2x2 matrices given as ``(a, b, c, d)`` (row by row)."""
    a, b, c, d = m
    e, f, g, h = n
    return (a * e + b * g, a * f + b * h, c * e + d * g, c * f + d * h)


_SYM_INDEX = {(g.a, g.b, g.c, g.d): (i, g) for i, g in enumerate(SYMMETRIES)}
"""matrix -> (position in SYMMETRIES, the symmetry)."""

_COMPOSE = {(h.name, (f.a, f.b, f.c, f.d)): _SYM_INDEX[_matmul((h.a, h.b, h.c, h.d), (f.a, f.c, f.b, f.d))]
            for h in SYMMETRIES for f in SYMMETRIES}
_COMPOSE = {hf: (i, g, g.inverse()) for hf, (i, g) in _COMPOSE.items()}
"""(name of h, matrix of a frame F) -> (position in SYMMETRIES, g = h F^-1, g^-1); frames are
orthogonal, so F^-1 is the transpose."""


def canonical_cells_all(cells) -> tuple:
    """``([(g, t), ...], key)``: every symmetry g (in SYMMETRIES order) that, followed by the
    translation t, maps the cells onto their canonical key (the least image, as in
    :func:`canonical_cells`); more than one when the cells are symmetric."""
    pts = list(cells)
    span = 1 + max(max(abs(x), abs(y)) for x, y, _ in pts) * 2
    best = None
    found: list = []
    for g in SYMMETRIES:
        a, b, c, d = g.a, g.b, g.c, g.d
        xs = [a * x + b * y for x, y, _ in pts]
        ys = [c * x + d * y for x, y, _ in pts]
        xmin = min(xs)
        ymin = min(ys)
        code = sorted([((X - xmin) * span + Y - ymin) * 4 + p[2] for X, Y, p in zip(xs, ys, pts)])
        if best is None or code < best:
            best, found = code, [(g, (-xmin, -ymin))]
        elif code == best:
            found.append((g, (-xmin, -ymin)))
    key = tuple((v // 4 // span, v // 4 % span, v % 4) for v in best)
    return found, key


def canonical_cells(cells) -> tuple:
    """(g, t, key): the canonical position of a snapshot's cells under the 8 symmetries and
    translations (the same choice as :func:`verifier.paper.symmetry.canonical_transform`: the
    lexicographically least sorted tuple of (x, y, lambda), first g in SYMMETRIES order), on
    plain tuples for speed.  v -> g(v) + t maps the snapshot onto ``key``.

    The images are compared as sorted lists of integers ``(x * span + y) * 4 + lambda``
    (0 <= y < span, 0 <= lambda < 4), whose order is the order of the (x, y, lambda) tuples, so
    only the least image is built as tuples."""
    found, key = canonical_cells_all(cells)
    g, t = found[0]
    return g, t, key
