# Unmodelled terrain: THOR's gait up a 5 deg ramp starting at x = 0.3 m
# (the plan assumes flat ground).
name: walk_slope
description: "walk 8 steps of 0.175 m up an unmodelled 5 deg ramp"
duration: 33
seed: 1
terrain: {type: slope, slope_deg: 5, start_x: 0.3}
# terrain_footholds, touchdown_force: docs/unmodelled-terrain.md.
walk: {type: straight, steps: 8, step_length: 0.175, step_duration: 3.5, transfer_fraction: 0.2, apex: 0.09, start: 1.0,
       terrain_footholds: true, touchdown_force: 30}
