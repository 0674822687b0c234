"""The fast exploration engine (issue 10): the semantics and properties of
:mod:`verifier.modelcheck.engine` (the reference engine), explored with integer-encoded states,
cached canonical forms and Look outcomes cached per configuration up to symmetry.

* :mod:`.checker`: :class:`FastChecker`, a drop-in replacement for
  :class:`verifier.modelcheck.engine.Checker` (same results, same violation paths, same traces);
  its docstring says where its state space differs from the reference's (no travel counters)
  and why every reported property is unchanged.

Imports :mod:`verifier.paper`, ``models`` and :mod:`verifier.modelcheck.engine`.
"""
