"""pytest set-up shared by every test file.

Hypothesis runs derandomized (the same examples on every run, so CI is reproducible) and
without per-example deadlines (the machine is shared; speed goals live in benchmarks/).
Set HYPOTHESIS_PROFILE=explore for a longer randomized run.
"""

from __future__ import annotations

import os
import sys

from hypothesis import HealthCheck, settings

sys.path.insert(0, os.path.dirname(__file__))  # so that `from strategies import ...` works

settings.register_profile(
    "default",
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
settings.register_profile(
    "explore",
    deadline=None,
    max_examples=2000,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "default"))
