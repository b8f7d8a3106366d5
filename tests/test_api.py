"""The root package's main flows compose: load, translate, check, write and read HOA."""

from __future__ import annotations

from pathlib import Path

import pytest

import ltlkit

SPECS = Path(__file__).resolve().parent.parent / "specs"


def test_root_exports_the_main_flows() -> None:
    for name in ("parse", "translate", "to_hoa", "from_hoa", "load_mission", "check",
                 "decompose", "task_automaton", "DecompositionReport", "TaskAutomaton"):
        assert name in ltlkit.__all__ and callable(getattr(ltlkit, name))


def test_check_takes_a_path_a_mission_or_a_task_input() -> None:
    from ltlkit.decomposition.task_input import load_task

    path = SPECS / "box_pushing.toml"
    by_path = ltlkit.check(path)
    by_mission = ltlkit.check(ltlkit.load_mission(path))
    by_input = ltlkit.check(load_task(path))
    assert by_path.decomposable and by_mission.decomposable and by_input.decomposable
    assert [s.states for s in by_path.subtasks] == [s.states for s in by_mission.subtasks]
    strict = ltlkit.check(SPECS / "tasks" / "observer_only.json", projection="nondeterministic")
    assert not strict.decomposable


def test_hoa_round_trip_from_the_root() -> None:
    aut = ltlkit.translate("G(a -> F b)")
    back = ltlkit.from_hoa(ltlkit.to_hoa(aut))
    assert back.num_states == aut.num_states and len(back.edges) == len(aut.edges)


def test_check_of_a_mission_without_a_task_names_the_key() -> None:
    from dataclasses import replace

    mission = replace(ltlkit.load_mission(SPECS / "box_pushing.toml"), task=None)
    with pytest.raises(ltlkit.LtlkitError, match=r"no \[task\]"):
        ltlkit.check(mission)


def test_the_root_translate_stays_a_function_after_its_module_is_imported() -> None:
    import importlib

    importlib.import_module("ltlkit.translation.translator")
    importlib.import_module("ltlkit.decomposition")
    assert callable(ltlkit.translate) and callable(ltlkit.check)
    assert ltlkit.translate("GFa").num_states == 1
