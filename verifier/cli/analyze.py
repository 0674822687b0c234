"""``verify analyze CONFIG``."""

from __future__ import annotations

import json

import click

from ..paper.analysis import analyze as analyze_config, picture
from ..paper.configuration import Configuration
from .params import CONFIG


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
    click.echo(picture(config))
    click.echo("")
    click.echo("  o robot, digit multiplicity, * min-max node (O: robot on a min-max node)")
    click.echo(f"robots: {info['n']} on {len(config)} nodes")
    click.echo(f"radius k: {info['radius']}")
    click.echo(f"|V_M|: {info['num_minmax']}  V_M = {[tuple(v) for v in info['minmax_nodes']]}")
    click.echo(f"G_M: {info['gm_class']}")
    if info["symmetries"]:
        for s in info["symmetries"]:
            if s["kind"] == "reflection":
                desc = f"reflection, {s['axis']} axis {s['equation']} through {s['through']}"
            else:
                desc = f"rotation by {s['angle']} about {tuple(s['center'])} ({s['center_kind']})"
            click.echo(f"symmetry: {desc}{', partitive' if s['partitive'] else ''}")
    else:
        click.echo("symmetry: none (asymmetric)")
    u = info["in_U"]
    click.echo(f"class: {info['class']}  (I-class {info['algorithm_class']}; in U: literal={u['literal']}, "
               f"partitive={u['partitive']}, literal-parallel={u['literal-parallel']})")
    conds = [c for c, v in info["conditions"].items() if v]
    click.echo(f"Lemma 8 conditions: {', '.join(conds) if conds else 'none of C1, C2, C3'}")
    click.echo(f"Weber min-max nodes: {[tuple(v) for v in info['weber_minmax_nodes']]}")
