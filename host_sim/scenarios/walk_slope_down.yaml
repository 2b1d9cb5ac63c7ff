# Unmodelled terrain: THOR's gait down a 5 deg ramp. The robot starts on a
# plateau (8.7 cm up) whose edge is at x = 0.3 m; the ramp reaches the ground
# 1 m further (the plan assumes flat ground: the first feet on the ramp land
# late, the one across the plateau's edge on its heel, and the last one on
# the flat below it early).
name: walk_slope_down
description: "walk 8 steps of 0.175 m down an unmodelled 5 deg ramp"
duration: 33
seed: 1
terrain: {type: slope, slope_deg: -5, start_x: 0.3, ramp_length: 1.0}
# terrain_footholds, touchdown_force: docs/unmodelled-terrain.md.
walk: {type: straight, steps: 8, step_length: 0.175, step_duration: 3.5, transfer_fraction: 0.2, apex: 0.09, start: 1.0,
       terrain_footholds: true, touchdown_force: 30}
