# Unmodelled terrain for the robustness sweeps (host_sim/terrain_sweep.sh,
# docs/unmodelled-terrain.md): the plan assumes flat ground; THOR's gait
# (0.175 m strides, 3.5 s steps, 0.09 m apex) with terrain footholds and the
# 30 N touchdown force unless said.
# Here issue 8's pace instead: 6 strides of 0.3 m at 1.0 s per step, 0.05 m
# apex, the default walk (no terrain footholds), onto a 1 cm step at 0.55 m.
name: fast_step_up
description: "0.3 m strides at 1.0 s per step onto a 1 cm step whose edge is at x = 0.55 m"
duration: 10
seed: 1
terrain: {type: steps, step_height: 0.01, step_count: 1, start_x: 0.55}
walk: {type: straight, steps: 6, step_length: 0.3, step_duration: 1.0, transfer_fraction: 0.2, apex: 0.05, start: 1.0}
