# Unmodelled terrain, harder than issue 8's 1 cm: THOR's gait onto a 2 cm
# platform whose edge is at x = 0.4 m. The second right foothold (0.35 m)
# puts the sole across the edge: it lands on its heel and the box's edge,
# tilted, and rocks onto the box whenever the commanded CoP passes the
# edge, until the partial foothold's pivot rule keeps the CoP behind it
# (docs/unmodelled-terrain.md, "The pivot rule and the ground under a sole
# on an edge").
name: walk_step_up_2cm
description: "walk 6 steps of 0.175 m up onto an unmodelled 2 cm step"
duration: 26
seed: 1
terrain: {type: steps, step_height: 0.02, step_count: 1, start_x: 0.4}
walk: {type: straight, steps: 6, step_length: 0.175, step_duration: 3.5, transfer_fraction: 0.2, apex: 0.09, start: 1.0,
       terrain_footholds: true, touchdown_force: 30}
