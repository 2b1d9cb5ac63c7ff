# Longer strides: 6 steps of 0.3 m at 1.5 s per step (0.3 s double support,
# 1.2 s swing), 0.05 m apex. (At 1.0 s per step the robot falls within
# 4-5 steps: docs/balance-walking.md, known limits.)
name: walk_fast
description: "walk 6 steps of 0.3 m at 1.5 s per step"
duration: 13
seed: 1
terrain: {type: flat}
walk: {type: straight, steps: 6, step_length: 0.3, step_duration: 1.5, transfer_fraction: 0.2, apex: 0.05, start: 1.0}
