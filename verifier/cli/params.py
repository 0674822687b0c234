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
