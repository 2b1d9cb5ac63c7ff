# Unmodelled terrain: THOR's gait onto a 1 cm platform whose edge is at
# x = 0.4 m (the plan assumes flat ground: the feet that land on it strike
# early, the one across its edge lands on the edge).
name: walk_step_up
description: "walk 6 steps of 0.175 m up onto an unmodelled 1 cm step"
duration: 26
seed: 1
terrain: {type: steps, step_height: 0.01, step_count: 1, start_x: 0.4}
# terrain_footholds, touchdown_force: docs/unmodelled-terrain.md.
walk: {type: straight, steps: 6, step_length: 0.175, step_duration: 3.5, transfer_fraction: 0.2, apex: 0.09, start: 1.0,
       terrain_footholds: true, touchdown_force: 30}
