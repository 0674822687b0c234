"""``verify analyze CONFIG``."""

from __future__ import annotations

import json

import click

from ..paper.analysis import analyze as analyze_config, drawable, picture
from ..paper.configuration import Configuration
from .params import CONFIG

U_READINGS = ("literal: Corollaries 2-4 as stated; partitive: some automorphism fixes no grid node "
              "(Theorem 2's hypothesis); literal-parallel: as literal, with Corollary 4's 'fixed line' read as "
              "an axis parallel to the fixed sides of IR")
"""The three readings of U (verifier.paper.classes.in_U), in one line."""


def certificate_line(cert: dict) -> str:
    """One line naming the impossibility certificates of ``analyze``'s ``ungatherable`` field."""
    if not cert["partitive"] and not cert["minmax"]:
        return "impossibility certificates: none (no partitive automorphism, no automorphism fixing no robot and no min-max node)"

    def names(cs):
        return ", ".join(c["where"] for c in cs)

    part = f"partitive [{names(cert['partitive'])}] (Theorem 2: no gathering at all)" if cert["partitive"] else "partitive: none"
    same = [c["where"] for c in cert["minmax"]] == [c["where"] for c in cert["partitive"]]
    mm = f"min-max [{'the same' if same else names(cert['minmax'])}] (no gathering on a min-max node)" \
        if cert["minmax"] else "min-max: none"
    return f"impossibility certificates: {part}; {mm}"


# ignore_unknown_options: a CONFIG starting with a negative number ("-1,0 2,3") is an
# argument, not an unknown option.
@click.command(context_settings={"ignore_unknown_options": True})
@click.argument("config", type=CONFIG)
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
def analyze(config: Configuration, as_json: bool) -> None:
    """Show the min-max nodes, G_M, symmetries and class of CONFIG.

    CONFIG is "x,y x,y ..." (spaces or ';'), a JSON list of [x, y], an ASCII grid
    ('.' empty, 'o' a robot, 2-9 a multiplicity, top row first, rows split by newlines
    or '/'), or a file holding one of these.
    """
    info = analyze_config(config)
    if as_json:
        click.echo(json.dumps(info, sort_keys=True))
        return
    if drawable(config):
        click.echo(picture(config))
        click.echo("")
        click.echo("  o robot, digit multiplicity, * min-max node (O: a robot on a min-max node, "
                   "@: a multiplicity on a min-max node)")
    box = info["minmax_box"]

    def is_minmax(v) -> bool:
        u, w = v[0] + v[1], v[0] - v[1]
        return box["u"][0] <= u <= box["u"][1] and box["w"][0] <= w <= box["w"][1]

    click.echo(f"robots: {info['n']} on {len(config)} nodes")
    mult = [(v, c) for v, c in config.items() if c > 1]
    if mult:
        click.echo("multiplicities: " + ", ".join(
            f"{c} robots on {v}" + (" (a min-max node)" if is_minmax(v) else "") for v, c in mult))
    click.echo(f"radius k: {info['radius']}")
    if info["minmax_nodes"] is not None:
        click.echo(f"|V_M|: {info['num_minmax']}  V_M = {[tuple(v) for v in info['minmax_nodes']]}")
    else:
        click.echo(f"|V_M|: {info['num_minmax']}  V_M = the nodes with u = x + y in [{box['u'][0]}, {box['u'][1]}] "
                   f"and w = x - y in [{box['w'][0]}, {box['w'][1]}]")
    click.echo(f"G_M: {info['gm_class']}")
    if info["symmetries"]:
        for s in info["symmetries"]:
            if s["kind"] == "reflection":
                desc = f"reflection, {s['axis']} axis {s['equation']} through {s['through']}"
            else:
                cx, cy = s["center"]
                desc = f"rotation by {s['angle']} about ({cx}, {cy}) ({s['center_kind']})"
            click.echo(f"symmetry: {desc}{', partitive' if s['partitive'] else ''}")
    else:
        click.echo("symmetry: none (asymmetric)")
    u = info["in_U"]
    yes = {True: "yes", False: "no"}
    click.echo(f"class: {info['class']}  (I-class {info['algorithm_class']}; 'U' when in U by the literal reading)")
    click.echo(f"in U: literal {yes[u['literal']]}, partitive {yes[u['partitive']]}, "
               f"literal-parallel {yes[u['literal-parallel']]}  ({U_READINGS})")
    click.echo(certificate_line(info["ungatherable"]))
    fz = info.get("frozen_axis")
    if fz:
        nodes = " and ".join(f"({x}, {y})" for x, y in fz["fixed_robots"])
        who = f"the robot on {nodes}" if len(fz["fixed_robots"]) == 1 else f"the robots on {nodes}"
        click.echo(f"frozen-axis certificate: {fz['automorphism']}; {who} can never step off its fixed set "
                   f"({fz['states']} invariant states): no algorithm gathers on a min-max node within k with "
                   "multiplicities only where it gathers")
    conds = [c for c, v in info["conditions"].items() if v]
    click.echo(f"Lemma 8 conditions: {', '.join(conds) if conds else 'none of C1, C2, C3'}")
    wr = info["weber_rectangle"]
    if info["weber_nodes"] is not None:
        click.echo(f"Weber nodes: {[tuple(v) for v in info['weber_nodes']]}")
    else:
        click.echo(f"Weber nodes: the {wr['count']} nodes with x in [{wr['x'][0]}, {wr['x'][1]}] "
                   f"and y in [{wr['y'][0]}, {wr['y'][1]}]")
    if info["weber_minmax_nodes"] is not None:
        click.echo(f"Weber min-max nodes: {[tuple(v) for v in info['weber_minmax_nodes']]}")
    elif info["weber_minmax_segments"] is not None:
        click.echo("Weber min-max nodes: " + "; ".join(
            f"{s['count']} nodes from {tuple(s['from'])} to {tuple(s['to'])} in steps of {tuple(s['step'])}"
            for s in info["weber_minmax_segments"]))
    for what in info["omitted"]:
        click.echo(f"omitted: {what}")
