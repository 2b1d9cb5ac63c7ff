# walk_fast_1s with ODE's exact (converged) contact solver: the walks must not
# depend on the 20-iteration quickstep solver's soft, unconverged contacts
# (issue 8; docs/unmodelled-terrain.md, "A converged contact solver"). Before the
# late heel-strike threshold came down to 60 N this fell at 3.64 s (seeds 1-3).
name: walk_fast_1s_exact
description: "walk 6 steps of 0.3 m at 1.0 s per step, exact contact solver"
duration: 10
seed: 1
sim: {solver: exact}
terrain: {type: flat}
walk: {type: straight, steps: 6, step_length: 0.3, step_duration: 1.0, transfer_fraction: 0.2, apex: 0.05, start: 1.0}
