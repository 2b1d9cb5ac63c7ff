# Issue 8's pace: 6 strides of 0.3 m at 1.0 s per step (0.2 s double support,
# 0.8 s swing), 0.05 m apex, with the default configuration (hold_plan_while_late
# stays off, late_heel_strike_force at its default 60 N, which a converged
# contact solver needs: docs/balance-walking.md).
name: walk_fast_1s
description: "walk 6 steps of 0.3 m at 1.0 s per step"
duration: 10
seed: 1
terrain: {type: flat}
walk: {type: straight, steps: 6, step_length: 0.3, step_duration: 1.0, transfer_fraction: 0.2, apex: 0.05, start: 1.0}
