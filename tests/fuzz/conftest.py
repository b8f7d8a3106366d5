"""Hypothesis profiles of the fuzz suite: by default a few hundred examples in all
(CI); ``pytest tests/fuzz --hypothesis-profile=fuzz`` runs 10^5 per input kind."""

from __future__ import annotations

from hypothesis import HealthCheck, settings

settings.register_profile(
    "fuzz",
    max_examples=100_000,
    deadline=None,
    suppress_health_check=list(HealthCheck),
    print_blob=True,
)
