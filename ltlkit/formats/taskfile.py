"""The old path of :mod:`ltlkit.decomposition.task_input`, kept while ``ltlkit/cli/check.py``
imports it here."""

from ltlkit.decomposition.task_input import TaskInput, load_task

__all__ = ["TaskInput", "load_task"]
