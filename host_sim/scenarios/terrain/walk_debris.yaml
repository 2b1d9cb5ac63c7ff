# Unmodelled terrain for the robustness sweeps (host_sim/terrain_sweep.sh,
# docs/unmodelled-terrain.md): the plan assumes flat ground; THOR's gait
# (0.175 m strides, 3.5 s steps, 0.09 m apex) with terrain footholds and the
# 30 N touchdown force unless said.
# Here the default walk (no terrain footholds) on THOR's 10-step walk over
# six static debris boxes 5-15 mm high (terrain: debris, debris_size the
# mean height), laid out from the seed.
name: walk_debris
description: "THOR's gait, 10 steps, over six debris boxes 5-15 mm high"
duration: 42
seed: 1
terrain: {type: debris, debris_count: 6, debris_size: 0.01}
walk: {type: straight, steps: 10, step_length: 0.175, step_duration: 3.5, transfer_fraction: 0.2, apex: 0.09, start: 1.0}
