# Issue 8's pace: 6 strides of 0.3 m at 1.0 s per step (0.2 s double support,
# 0.8 s swing), 0.05 m apex. The swing foot lags its trajectory (2-3 cm above
# the ground at the nominal touchdown, lands on its heel or toe edge), so the
# DCM plan waits for the late heel strike and a light edge landing counts
# once the swing is past its nominal end (docs/balance-walking.md). Without
# those two the walk falls after 4-5 steps (0 of 5 seeds).
name: walk_fast_1s
description: "walk 6 steps of 0.3 m at 1.0 s per step"
duration: 10
seed: 1
terrain: {type: flat}
walk: {type: straight, steps: 6, step_length: 0.3, step_duration: 1.0, transfer_fraction: 0.2, apex: 0.05, start: 1.0,
       hold_plan_while_late: true, late_heel_strike_force: 60}
