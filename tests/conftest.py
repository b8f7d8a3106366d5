"""The test suite's one Hypothesis configuration.

Profile ``ltlkit`` (the default): no deadline (a translation may take a while on a
loaded machine), the slow-data health checks off, and ``LTLKIT_EXAMPLES`` examples per
property (150 unless set; a module that wants a share of it asks for
``settings().max_examples // k``, so the variable scales every property at once).
Profile ``fuzz``: 10^5 examples per input kind, for ``pytest tests/fuzz
--hypothesis-profile=fuzz``.
"""

from __future__ import annotations

import os

from hypothesis import HealthCheck, settings

settings.register_profile(
    "ltlkit",
    max_examples=int(os.environ.get("LTLKIT_EXAMPLES", "150")),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
settings.register_profile(
    "fuzz",
    max_examples=100_000,
    deadline=None,
    suppress_health_check=list(HealthCheck),
    print_blob=True,
)
settings.load_profile("ltlkit")
