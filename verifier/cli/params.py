"""What the commands of :mod:`verifier.cli` share: the one-line user error, the error of a
checker bug, the CONFIG parameter type and the option parsers used by more than one
command."""

from __future__ import annotations

import re

import click

from ..modelcheck.engine import SCHEDULERS
from ..paper.configuration import ConfigError, Configuration, parse_config


class UserError(click.ClickException):
    """A one-line error about the user's input; exit status 2."""

    exit_code = 2


class ConfigParam(click.ParamType):
    """A CONFIG argument: pairs, JSON, ASCII grid or a file holding one of them."""

    name = "config"

    def convert(self, value, param, ctx) -> Configuration:
        if isinstance(value, Configuration):
            return value
        try:
            return parse_config(value)
        except ConfigError as exc:
            raise UserError(f"bad configuration: {exc}") from None


CONFIG = ConfigParam()


class CheckerBug(click.ClickException):
    """The checkers contradict each other or an SMT model is not confirmed: exit 3."""

    exit_code = 3

    def format_message(self) -> str:
        return f"CHECKER DISAGREEMENT / ENCODING BUG: {self.message}"


SCHEDULER = click.Choice(SCHEDULERS)

SCRATCH_DIR = "verify-out"
"""Where exploratory runs write (relative to the current directory) unless told otherwise:
``verify claims --box B`` (``--out``), ``--export`` without a directory, ``verify algorithm``
(``--out``).  Only ``verify all`` writes the committed ``results/`` by default; ``verify claims
--write-results`` does when asked."""


def export_option(what: str):
    """``--export [DIR]``: write ``what`` into DIR, or into ./verify-out when DIR is left out."""
    return click.option("--export", "export_dir", is_flag=False, flag_value=SCRATCH_DIR, default=None,
                        metavar="[DIR]", type=click.Path(file_okay=False),
                        help=f"Write {what} into DIR (just --export: ./{SCRATCH_DIR}).")


RUN_EXTENT_LIMIT = 200
"""The model checker and the simulator look at the whole minimum enclosing rectangle (every
robot's snapshot, the pictures): they take configurations up to this many nodes a side."""


def check_extent(config: Configuration, command: str) -> None:
    """A one-line error for a configuration whose MER is larger than RUN_EXTENT_LIMIT a side."""
    xs = [x for x, _ in config.nodes]
    ys = [y for _, y in config.nodes]
    w, h = max(xs) - min(xs) + 1, max(ys) - min(ys) + 1
    if max(w, h) > RUN_EXTENT_LIMIT:
        raise UserError(f"the configuration spans {w} x {h} nodes; {command} takes configurations within "
                        f"{RUN_EXTENT_LIMIT} x {RUN_EXTENT_LIMIT} nodes (it looks at the whole box); "
                        "'verify analyze' takes any size")


def parse_robots(text: str | None) -> tuple[int, int] | None:
    """``N`` or ``A-B`` (inclusive) -> (lo, hi); None when not given."""
    if text is None:
        return None
    m = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?", text)
    if not m:
        raise UserError(f"bad --robots {text!r}: expected a number N or a range A-B")
    lo = int(m.group(1))
    hi = int(m.group(2)) if m.group(2) is not None else lo
    if lo < 1:
        raise UserError(f"bad --robots {text!r}: at least 1 robot")
    if lo > hi:
        raise UserError(f"bad --robots {text!r}: the range is empty ({lo} > {hi})")
    return lo, hi


def cluster_option():
    """``--cluster ADDRESS|local``: run the independent units on a Dask cluster."""
    return click.option("--cluster", default=None, metavar="ADDRESS|local",
                        help="Run on a Dask scheduler (tcp://HOST:8786) or, with 'local', on a LocalCluster of "
                             "--workers processes (README 'On a cluster').")


def open_executor(workers: int, cluster: str | None):
    """The executor of ``--workers`` / ``--cluster`` (a one-line error when there is no cluster)."""
    from ..modelcheck.cluster import ClusterError, make_executor

    try:
        return make_executor(workers, cluster)
    except ClusterError as exc:
        raise UserError(str(exc)) from None
