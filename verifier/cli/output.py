"""Progress bars that keep standard output clean when it is not a terminal (issue 15).

A command's lines (table rows, verdicts, JSON) go to standard output through ``click.echo``
(or :meth:`ProgressBar.line` while a bar is shown): one line each, never wrapped, and with no
colour codes when the output is a pipe or a file.  The progress bar is drawn by rich:

* standard output is a terminal: on it, with the command's lines printed above the bar;
* standard output is not a terminal (``| cat``, ``> log``, CI): on standard error, and only
  when standard error is a terminal; otherwise not at all;
* ``enabled=False`` (``--json``): never.
"""

from __future__ import annotations

import sys

import click


class ProgressBar:
    """A :class:`rich.progress.Progress` placed as the module docstring says; use it as a
    context manager and call ``add_task`` / ``update`` / ``advance`` as on rich's."""

    def __init__(self, *columns, enabled: bool = True, transient: bool = False):
        from rich.console import Console
        from rich.progress import Progress

        on_terminal = sys.stdout.isatty()
        console = Console() if on_terminal else Console(stderr=True)
        self.shown = enabled and console.is_terminal
        self._above = on_terminal and self.shown
        # with the bar on the terminal's stdout, rich prints the command's lines above it; with the
        # bar on stderr, stdout is a pipe or a file and the lines go there untouched
        self.progress = Progress(*columns, console=console, transient=transient, disable=not self.shown,
                                 redirect_stdout=on_terminal, redirect_stderr=on_terminal)

    def __enter__(self) -> "ProgressBar":
        self.progress.__enter__()
        return self

    def __exit__(self, *exc) -> None:
        self.progress.__exit__(*exc)

    def line(self, text: str) -> None:
        """One line of the command's output: above the bar on a terminal (rich keeps the bar
        below it; no wrapping, no markup or highlighting), else plainly on standard output."""
        if self._above:
            self.progress.console.print(text, markup=False, highlight=False, soft_wrap=True)
        else:
            click.echo(text)

    def add_task(self, *args, **kwargs):
        return self.progress.add_task(*args, **kwargs)

    def update(self, *args, **kwargs) -> None:
        self.progress.update(*args, **kwargs)

    def advance(self, *args, **kwargs) -> None:
        self.progress.advance(*args, **kwargs)
