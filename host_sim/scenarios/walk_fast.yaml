# Longer strides: 6 steps of 0.3 m at 1.5 s per step (0.3 s double support,
# 1.2 s swing), 0.05 m apex (1.0 s per step: walk_fast_1s; both stand on 5 of
# 5 seeds, docs/balance-walking.md).
name: walk_fast
description: "walk 6 steps of 0.3 m at 1.5 s per step"
duration: 13
seed: 1
terrain: {type: flat}
walk: {type: straight, steps: 6, step_length: 0.3, step_duration: 1.5, transfer_fraction: 0.2, apex: 0.05, start: 1.0}
