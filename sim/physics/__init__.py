"""The physics of a box-pushing run (``docs/simulation.md``, "Physics"): the pymunk
world, its bodies, the robots' drive and behaviours, and where things are.

Read :mod:`sim.physics.world` first: the world a run steps (boxes put down, taken
away and dozing, contacts, the step), built by :mod:`sim.physics.bodies` and read
once per step through :mod:`sim.physics.body_state`.  :mod:`sim.physics.layout`
says where the areas, homes and lanes are; :mod:`sim.physics.behaviours` is what a
robot does (go, dock, push, wait) and :mod:`sim.physics.routes` its way out from in
front of a box.  Nothing here knows about jobs, attempts or events: those are
:mod:`sim.executor`'s.
"""
