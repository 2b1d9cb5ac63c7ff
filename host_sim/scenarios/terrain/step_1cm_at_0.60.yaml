# Unmodelled terrain for the robustness sweeps (host_sim/terrain_sweep.sh,
# docs/unmodelled-terrain.md): the plan assumes flat ground; THOR's gait
# (0.175 m strides, 3.5 s steps, 0.09 m apex) with terrain footholds and the
# 30 N touchdown force unless said.
name: step_1cm_at_0.60
description: "THOR's gait onto a 1 cm step up whose edge is at x = 0.60 m"
duration: 26
seed: 1
terrain: {type: steps, step_height: 0.01, step_count: 1, start_x: 0.60}
walk: {type: straight, steps: 6, step_length: 0.175, step_duration: 3.5, transfer_fraction: 0.2, apex: 0.09, start: 1.0,
       terrain_footholds: true, touchdown_force: 30}
