"""What the checks produce for a reader: ``verify all``, the results files, pictures.

* :mod:`.catalogue`: the one module that imports ``specs/`` (configuration claims and
  algorithm claims) and hands them to :mod:`verifier.claims` and :mod:`verifier.modelcheck`;
* :mod:`.suite`: ``verify all``: the bounds of ``specs/bounds.toml``, every claim at its
  bound, the comparison with committed results;
* :mod:`.results`: the one results pipeline of ``verify all`` and ``verify claims --box``
  (records, merges, ``claims.json``, ``claims-by-box.json``, ``REPORT.md``,
  ``claims-by-box.md``, counterexample files, explanations of verdicts);
* :mod:`.ugaps`: the table of the configurations U misses (``verify u-gaps``, ``u-gaps.md``);
* :mod:`.export`: SVG, TikZ and ASCII pictures of configurations and traces;
* :mod:`.html`: one self-contained HTML page per counterexample, to step through a trace;
* :mod:`.figures`: the paper's missing figures, from configurations that meet their captions;
* :mod:`.cluster_runs`: ``verify claims --box B`` and ``verify all`` with ``--cluster``, one
  task per claim and bound, the claims sent by id.

Not a formalisation of the paper itself.  Imports :mod:`verifier.paper`,
:mod:`verifier.claims`, :mod:`verifier.modelcheck`, ``models`` and (in the catalogue alone)
``specs``.
"""
