"""The executions of a robot algorithm, explored exhaustively: the Look-Compute-Move model of
Section 2 under ASYNC, SSYNC and FSYNC, the algorithm Gathering() of Section 4 (from
``models``), and its correctness claims of Section 5 (Lemmas 25-41, Theorem 3).

* :mod:`.engine`: the explicit-state model checker, its semantics and its properties;
* :mod:`.trace`: counterexample traces (format, rendering) and their replay;
* :mod:`.sweep`: every initial configuration of a box, and the algorithm claims over it;
* :mod:`.simulate`: random fair schedules, for sizes beyond exhaustive search;
* :mod:`.endgame`: whether *any* algorithm of the paper's model gathers a given state (an exact
  game solver; strategies re-checked through :mod:`.engine`);
* :mod:`.executors`: where the batches of a sweep run (this process, a local pool), by name;
* :mod:`.cluster`: the same on a Dask cluster (``--cluster ADDRESS|local``).

Imports :mod:`verifier.paper` and ``models``.  The algorithm claims (``specs/``) are handed
over as parameters by :mod:`verifier.report.catalogue`.
"""
