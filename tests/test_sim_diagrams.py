"""Diagrams of P_i and of the composition name states compactly
(numbers; the full set of states of A_S in the node's tooltip), so the box-pushing
P_1 stays narrow; A_S, whose names are short, keeps them."""

from __future__ import annotations

import re
from pathlib import Path

from ltlkit import formats
from ltlkit.decomposition import decompose
from ltlkit.decomposition.task_input import load_task

SPECS = Path(__file__).resolve().parents[1] / "specs"


def _report():
    item = load_task(SPECS / "box_pushing.toml")
    return decompose(item.task, item.local_event_sets, agents=item.agents)


def test_subtask_states_are_numbered_with_their_sets_as_tooltips() -> None:
    report = _report()
    p1 = report.subtasks[0].automaton
    dot = formats.to_dot(p1)
    nodes = re.findall(r"^  (\d+) \[(.*)\]$", dot, flags=re.M)
    assert len(nodes) == p1.num_states
    for q, attrs in nodes:
        label = re.search(r'label="([^"]*)"|label=<([^>]*)', attrs)
        assert label is not None and (label.group(1) or label.group(2)).startswith(q)
        tooltip = re.search(r'tooltip="([^"]*)"', attrs)
        assert tooltip is not None and tooltip.group(1) == f"{q}: {p1.state_label(int(q))}"
    assert any(len(p1.state_label(q)) > 40 for q in range(p1.num_states))  # sets, abbreviated


def test_the_composition_is_numbered_and_A_S_keeps_its_names() -> None:
    report = _report()
    comp = formats.to_dot(report.composition)
    assert "tooltip=" in comp and 'label="0"' in comp
    task = formats.to_dot(report.task)
    assert "tooltip=" not in task and 'label="q0.0.0"' in task
