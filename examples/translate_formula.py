"""Parse an LTL formula, translate it to a Büchi automaton, and print it in HOA.

Shows ``ltlkit.parse`` (Spot's syntax; the formula comes back normalised),
``ltlkit.translate`` (a state-based Büchi automaton, ``kind="ba"``, over
propositional valuations) and ``ltlkit.to_hoa``; then the same formula over events
(exactly one event per step), the reading that the decomposition checker uses.
"""

import ltlkit

formula = ltlkit.parse("G(request -> F grant)")
print("formula:", formula)

ba = ltlkit.translate(formula, kind="ba")
print(f"Büchi automaton: {ba.num_states} states, deterministic: {ba.is_deterministic}")
print(ltlkit.to_hoa(ba))

events = ltlkit.translate(formula, alphabet="events", events=["request", "grant", "idle"])
print(f"over events request, grant, idle: {events.num_states} states")
