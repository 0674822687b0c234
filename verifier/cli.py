"""The ``verify`` command line (click).  Commands are thin: they parse, call the library in
:mod:`verifier` and print.  User errors print one line ``Error: ...`` and exit non-zero."""

from __future__ import annotations

import sys

import click

from . import interrupts
from .config import ConfigError, Configuration, parse_config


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


class OneLineErrors(click.Group):
    """A click group whose usage errors (missing argument, bad option value, unknown
    command) print a single line ``Error: ...`` instead of click's usage block."""

    def main(self, *args, **kwargs):
        kwargs["standalone_mode"] = False
        interrupts.install()
        try:
            rv = super().main(*args, **kwargs)
        except KeyboardInterrupt as exc:  # raised outside click's own handling
            _interrupted(exc)
        except click.UsageError as exc:
            hint = f" (see 'verify {exc.ctx.command_path.split(' ', 1)[1]} --help')" if exc.ctx and " " in exc.ctx.command_path else ""
            click.echo(f"Error: {exc.format_message()}{hint}", err=True)
            sys.exit(2)
        except click.ClickException as exc:
            exc.show()
            sys.exit(exc.exit_code)
        except click.Abort as exc:
            if isinstance(exc.__cause__, KeyboardInterrupt):
                _interrupted(exc.__cause__)
            click.echo("Aborted!", err=True)
            sys.exit(1)
        if isinstance(rv, int):  # --help / --version end with click's Exit code
            sys.exit(rv)
        return rv


def _interrupted(exc: KeyboardInterrupt) -> None:
    """Ctrl-C: one line saying what was kept, exit status 130 (never a verdict)."""
    msg = getattr(exc, "message", "") or "nothing was written"
    click.echo(f"Interrupted (Ctrl-C): {msg}.", err=True)
    sys.exit(interrupts.EXIT_STATUS)


@click.group(cls=OneLineErrors, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="minmax-verify")
def main() -> None:
    """Mechanical checks of the claims of 'Min-Max Gathering on Infinite Grid'."""


# Each command lives in its own module under verifier/commands; register it here.
from .commands import analyze as _analyze  # noqa: E402

main.add_command(_analyze.analyze)
from .commands import suite as _suite  # noqa: E402

main.add_command(_suite.run_all)
from .commands import export as _export  # noqa: E402

main.add_command(_export.export_cmd)
main.add_command(_export.figures_cmd)
from .commands import claims as _claims  # noqa: E402

for _cmd in _claims.CLAIM_COMMANDS + [_claims.claims]:
    main.add_command(_cmd)
from .commands import run as _run  # noqa: E402

for _cmd in (_run.run_cmd, _run.replay_cmd, _run.algorithm_cmd, _run.simulate_cmd):
    main.add_command(_cmd)
