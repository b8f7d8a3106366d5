"""The executor of a box-pushing run (``docs/simulation.md``, "The executor"): a plan
becomes jobs and attempts, the physics of :mod:`sim.physics` happens, events are
emitted and monitored.

Read :mod:`sim.executor.executor` first: it makes the run's state and runs the step
loop, and its docstring names the module of each part.  The run's state is one
value, :class:`sim.executor.run.RunState`, made of the small records of
:mod:`sim.executor.state`; every other module holds plain functions of it.
"""
