"""``python -m verifier.cli ARGS``: the ``verify`` command (what the suite runs to reproduce a
counterexample in a fresh process)."""

from . import main

main()
