"""The executor of a box-pushing run (``docs/simulation.md``, "The executor"): a plan
becomes jobs and attempts, the physics of :mod:`sim.physics` happens, events are
emitted and monitored.

Read :mod:`sim.executor.executor` first: the run and its step loop.  The records
it keeps are in :mod:`sim.executor.state` (the clock, the boxes, the robots'
motion, the tally, the log) and :mod:`sim.executor.jobs` (jobs, attempts, robots);
the attempt state machine is :mod:`sim.executor.phases` (one function per phase),
begun and ended by :mod:`sim.executor.attempts`; what is done around each step,
when something is due and when nothing can happen is in
:mod:`sim.executor.stepping`, :mod:`sim.executor.housekeeping` and
:mod:`sim.executor.skipping`; the robots' automata gate it
(:mod:`sim.executor.gating`) and the monitor reads its trace
(:mod:`sim.executor.monitor`).  A run's result is :mod:`sim.executor.result`.
"""
