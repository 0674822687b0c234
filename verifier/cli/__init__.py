"""The ``verify`` command line (click): the ``main`` group and its commands.

Commands are thin: they parse (:mod:`.params`), call one function of the library and print.
User errors print one line ``Error: ...`` and exit non-zero.  The command modules import
:mod:`.params`, never this module, so the group can import them without a cycle.

May import every package of :mod:`verifier` and :mod:`models`; the claims of ``specs/``
come through :mod:`verifier.report.catalogue`.
"""

from __future__ import annotations

import sys

import click

from ..claims import interrupts
from . import analyze, claims, coverage, endgame, export, lemmas, mechanisms, run, suite, ugaps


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
        except Exception:
            # a KeyboardInterrupt raised inside a ctypes call's argument conversion (z3) comes out
            # as ``ctypes.ArgumentError: ... KeyboardInterrupt``; once a SIGINT was seen, any
            # error is its consequence, reported as the interrupt (never a verdict)
            if interrupts.seen():
                _interrupted(KeyboardInterrupt())
            raise
        if isinstance(rv, int):  # --help / --version end with click's Exit code
            sys.exit(rv)
        return rv


def _interrupted(exc: KeyboardInterrupt) -> None:
    """Ctrl-C: one line saying what was kept, exit status 130 (never a verdict)."""
    interrupts.ignore_from_now()
    msg = getattr(exc, "message", "") or "nothing was written"
    click.echo(f"Interrupted (Ctrl-C): {msg}.", err=True)
    sys.exit(interrupts.EXIT_STATUS)


@click.group(cls=OneLineErrors, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="minmax-verify")
def main() -> None:
    """Mechanical checks of the claims of 'Min-Max Gathering on Infinite Grid'."""


# Each command lives in its own module of this package; register it here.
main.add_command(analyze.analyze)
main.add_command(suite.run_all)
main.add_command(ugaps.u_gaps_cmd)
main.add_command(coverage.coverage_cmd)
main.add_command(mechanisms.failures_cmd)
main.add_command(lemmas.lemmas_cmd)
main.add_command(endgame.endgame_cmd)
main.add_command(export.export_cmd)
main.add_command(export.figures_cmd)
for _cmd in claims.CLAIM_COMMANDS + [claims.claims]:
    main.add_command(_cmd)
for _cmd in (run.run_cmd, run.replay_cmd, run.algorithm_cmd, run.simulate_cmd, run.options_cmd):
    main.add_command(_cmd)
