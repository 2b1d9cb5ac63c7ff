# Walk backwards: 6 steps of 0.15 m at 3.5 s per step.
name: walk_backwards
description: "walk 6 steps of 0.15 m backwards"
duration: 28
seed: 1
terrain: {type: flat}
walk: {type: straight, steps: 6, step_length: -0.15, step_duration: 3.5, transfer_fraction: 0.2, apex: 0.09, start: 1.0}
