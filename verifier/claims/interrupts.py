"""Ctrl-C (SIGINT): an interrupt stops the command and never becomes a verdict.

Two things can lose an interrupt in a Python program that calls z3:

* z3 catches SIGINT itself while it solves and answers ``unknown`` with the reason
  "interrupted from keyboard" (the z3 backend of :mod:`verifier.claims.smt.backends` turns that
  answer back into :class:`KeyboardInterrupt`, see :func:`raise_now`);
* Python raises :class:`KeyboardInterrupt` at the next bytecode, and when that is inside a
  destructor (a z3 object's ``__del__``) the exception is printed ("Exception ignored in
  ...") and dropped: the program goes on as if nothing happened.

So :func:`install` (done by the command line, once) replaces the SIGINT handler by one that
remembers the signal before raising (and the hook for exceptions raised in destructors by one
that keeps a :class:`KeyboardInterrupt` there silent, since it is remembered, and prints every
other one as Python does), and :func:`checkpoint` -- called by the checkers between
solver queries and inside enumeration loops -- raises :class:`KeyboardInterrupt` again when
an interrupt was seen.  Library code never turns a :class:`KeyboardInterrupt` into a verdict;
the command line reports it in one line and exits with :data:`EXIT_STATUS`.
"""

from __future__ import annotations

import signal
import sys
import threading

EXIT_STATUS = 130
"""The exit status of a command stopped by SIGINT (128 + the signal's number, as shells do)."""

_seen = threading.Event()


class Interrupted(KeyboardInterrupt):
    """An interrupt with a one-line account of what was kept (e.g. the partial-results file)."""

    def __init__(self, message: str = ""):
        super().__init__(message)
        self.message = message


def _handler(signum, frame):
    _seen.set()
    raise KeyboardInterrupt


def _unraisable(info) -> None:
    """``sys.unraisablehook``: a KeyboardInterrupt raised inside a destructor (z3's ``__del__``)
    is remembered (:func:`checkpoint` raises it again) instead of printed with a traceback."""
    if isinstance(info.exc_value, KeyboardInterrupt):
        _seen.set()
        return
    if _seen.is_set():
        # the interrupt was raised inside a ctypes call's argument conversion, which wraps it
        # as ``ctypes.ArgumentError: argument 2: KeyboardInterrupt`` (seen in CI, in z3's
        # Z3_dec_ref): it is the remembered interrupt, not an error of its own
        return
    sys.__unraisablehook__(info)


def install() -> None:
    """Remember every SIGINT (then raise KeyboardInterrupt as Python's own handler does), also
    one that lands in a destructor (:func:`_unraisable`).  Only the main thread can install a
    handler; elsewhere this does nothing."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, _handler)
        sys.unraisablehook = _unraisable


def ignore_from_now() -> None:
    """The interrupt has been reported and the process is exiting: ignore any further SIGINT
    (a second Ctrl-C, or a signal z3 hands back to Python once its own handler is removed),
    which would otherwise raise KeyboardInterrupt at the next bytecode, possibly in a
    destructor run while the interpreter shuts down, when the hook of :func:`install` may be
    gone and Python prints "Exception ignored in ..." (seen once in CI after the one-line
    report).  Only the main thread can change the handler; elsewhere this does nothing."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)


def raise_now() -> None:
    """An interrupt reached us in another form (z3's "interrupted from keyboard"): remember it
    and raise KeyboardInterrupt."""
    _seen.set()
    raise KeyboardInterrupt


def checkpoint() -> None:
    """Raise KeyboardInterrupt if an interrupt was seen (and perhaps swallowed) before."""
    if _seen.is_set():
        raise KeyboardInterrupt


def seen() -> bool:
    return _seen.is_set()


def reset() -> None:
    """Forget a remembered interrupt (tests that simulate one in-process)."""
    _seen.clear()
