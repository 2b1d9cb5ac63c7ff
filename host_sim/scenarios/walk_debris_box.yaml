# Unmodelled terrain: THOR's gait over a 1 cm debris box, 0.4 m long, from
# x = 0.4 to 0.8 m (issue 8's "stepping onto a 1 cm debris box"): up onto
# it, one foothold on it, and down off it; the plan assumes flat ground.
name: walk_debris_box
description: "walk 8 steps of 0.175 m over an unmodelled 1 cm box, 0.4 m long"
duration: 34
seed: 1
terrain: {type: box, step_height: 0.01, step_depth: 0.4, start_x: 0.4}
# terrain_footholds, touchdown_force: docs/unmodelled-terrain.md.
walk: {type: straight, steps: 8, step_length: 0.175, step_duration: 3.5, transfer_fraction: 0.2, apex: 0.09, start: 1.0,
       terrain_footholds: true, touchdown_force: 30}
