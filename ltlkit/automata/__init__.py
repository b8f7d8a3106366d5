"""Automata: the one automaton type, its alphabets, and one module per algorithm.

An :class:`~ltlkit.automata.automaton.Automaton` is either an ω-automaton over a
propositional alphabet (the translator's TGBA and BA) or an event automaton over an
:class:`~ltlkit.automata.alphabet.Events` alphabet with ``semantics="finite"`` (marked
states: ``state_marks[q] & 1``).  Every function returns a new automaton; the fast
event-automaton algorithms work on the array view :class:`~ltlkit.automata.lts.LTS`.

The package re-exports nothing: several modules share their function's name
(``compose``, ``determinize``, ``minimize``, ``project``, ``trim``), so each is
imported from its module.
"""
