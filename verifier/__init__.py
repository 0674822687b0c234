"""minmax-verify: mechanical checks of "Min-Max Gathering on Infinite Grid".

One package per stage of the pipeline, in the order the data flows:

* :mod:`verifier.paper`: Sections 2-3 made executable (the grid, configurations, the
  definitions, symmetry, the classes I1-I4 and U, ``analyze``) and the configurations of a
  bounded box up to symmetry.  Imports nothing of the project.
* :mod:`verifier.claims`: the claims about one configuration (Sections 2-4) checked in a
  bounded box, by enumeration or by z3; verdicts, vacuity, minimal counterexamples.
  Imports :mod:`verifier.paper`.
* :mod:`verifier.modelcheck`: the executions of Gathering() (the model of Section 2, the
  algorithm of Section 4, the claims of Section 5) explored by an explicit-state model
  checker; traces, replay, sweeps, simulation.  Imports :mod:`verifier.paper` and ``models``.
* :mod:`verifier.report`: ``verify all``, the results files and their Markdown, pictures and
  the paper's figures; its :mod:`~verifier.report.catalogue` is the one module that imports
  ``specs``.  Imports all of the above.
* :mod:`verifier.cli`: the ``verify`` command line: parse, call one library function, print.
  Imports everything (the claims through the catalogue).

Beside :mod:`verifier`: ``models`` (the algorithms under verification, a robot's Compute
step) imports :mod:`verifier.paper` only; ``specs`` (the claims and their formal readings)
imports :mod:`verifier.paper`, :mod:`verifier.claims` and :mod:`verifier.modelcheck`, and is
imported by :mod:`verifier.report.catalogue` alone.  No two modules of the project import
each other, directly or round a longer cycle.  ``tests/test_layout.py`` checks these rules.
"""

__version__ = "0.1.0"
