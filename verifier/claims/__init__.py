"""The claims about one configuration (Sections 2-4: Lemmas 1-24, the observations,
corollaries and remarks) checked in a bounded box.

* :mod:`.registry`: the :class:`~.registry.Claim` type (a claim with its formal reading) and a
  :class:`~.registry.Registry` that is handed the claims;
* :mod:`.verdict`: the :class:`~.verdict.Verdict` of one check (holds, counterexample,
  vacuous, witness, no-witness, unknown; never a guess);
* :mod:`.dispatch`: ``check`` by enumeration (``check_enum``), by z3 (``check_smt_minimal``)
  or both, agreement of the methods, the re-check of every counterexample by the plain
  definitions, vacuity, minimal counterexamples;
* :mod:`.smt`: the z3 encodings of the definitions and of every claim.

Imports :mod:`verifier.paper` only.  The claims themselves (``specs/``) are handed over by
:mod:`verifier.report.catalogue`.
"""
