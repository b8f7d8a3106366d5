"""The fuzz suite: the real command line on generated input.

Every kind of input the command line reads (formulas, HOA files, TOML specs, JSON
tasks, ``[simulation]`` tables) is generated near-valid, and every answer must keep
the contract of :func:`tests.fuzz.inputs.contract_broken`.  A few hundred examples
in all by default; ``pytest tests/fuzz --hypothesis-profile=fuzz`` runs 10^5 per
kind, and ``bench/fuzz.py`` prints the tallies.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.fuzz.inputs import KINDS, Kind, check_text

#: Examples per kind in CI; the ``fuzz`` profile (10^5) takes over when it is loaded.
CI_EXAMPLES = {"formula": 120, "hoa": 60, "toml": 60, "json": 80, "simulate": 12}


def _settings(kind: Kind) -> settings:
    profile = settings.default
    examples = profile.max_examples if profile.max_examples > 1000 else CI_EXAMPLES[kind.name]
    return settings(
        max_examples=examples,
        database=None,
        suppress_health_check=[
            HealthCheck.too_slow,
            HealthCheck.data_too_large,
            HealthCheck.filter_too_much,
        ],
    )


@pytest.mark.parametrize("kind", KINDS, ids=[k.name for k in KINDS])
def test_the_command_line_keeps_its_contract(kind: Kind) -> None:
    @_settings(kind)
    @given(text=kind.strategy)
    def run(text: str) -> None:
        with tempfile.TemporaryDirectory() as folder:
            check_text(kind, text, Path(folder))

    run()


@given(st.data())
@settings(max_examples=1)
def test_the_strategies_reach_past_the_parsers(data: st.DataObject) -> None:
    """The unmutated inputs are good: each kind's commands accept them (exit 0 or 1)."""
    from tests.fuzz.inputs import SPEC_BASE, run_cli

    with tempfile.TemporaryDirectory() as folder:
        spec = Path(folder) / "tiny.toml"
        spec.write_text(SPEC_BASE, encoding="utf-8")
        assert run_cli(["check", str(spec)]).status == 0
        assert run_cli(["simulate", str(spec), "--no-failures"]).status in (0, 1)
