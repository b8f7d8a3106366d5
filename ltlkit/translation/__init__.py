"""LTL to automata: the TGBA/BA route and the task-automaton constructions.

See ``docs/translator.md`` and ``docs/task-automata.md``.
"""
