"""The z3 (SMT) checker of the claims registry (issue 5).

* :mod:`.encoding` -- the literal encoding of the definitions over a B x B box;
* :mod:`.rotated` -- a faster encoding of the radius and V_M (rotated coordinates);
* :mod:`.encoders` -- ``ENCODERS``: every registry entry as z3 formulas;
* :mod:`.solve` -- :func:`check_smt`, building, solving, decoding and re-checking.
"""

from .solve import check_smt  # noqa: F401
