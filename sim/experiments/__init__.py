"""sim.experiments: seeded comparisons of allocation methods, and their reports.

Read :mod:`sim.experiments.paper` first (the seed paper's two comparisons as data and
the runner of seeded comparisons), then :mod:`sim.experiments.learning` (the fair test
over rounds, docs/simulation.md, "The learning experiment").  Re-exports nothing.
"""
