# Unmodelled terrain for the robustness sweeps (host_sim/terrain_sweep.sh,
# docs/unmodelled-terrain.md): the plan assumes flat ground; THOR's gait
# (0.175 m strides, 3.5 s steps, 0.09 m apex) with terrain footholds and the
# 30 N touchdown force unless said.
# walk_debris_box's 1 cm box, 0.4 m long, moved 0.1 m closer: a sole lands
# across its near edge (5 cm behind the sole's centre) and one across its far
# edge (1.3 cm behind it), which tips toe down once the CoP passes the edge.
name: debris_box_at_0.30
description: "THOR's gait over an unmodelled 1 cm box 0.4 m long from x = 0.30 m: a sole across each of its edges"
duration: 34
seed: 1
terrain: {type: box, step_height: 0.01, step_depth: 0.4, start_x: 0.3}
walk: {type: straight, steps: 8, step_length: 0.175, step_duration: 3.5, transfer_fraction: 0.2, apex: 0.09, start: 1.0,
       terrain_footholds: true, touchdown_force: 30}
