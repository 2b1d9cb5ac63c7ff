# Side-step to the left: 3 pairs of 0.1 m steps at 3.5 s per step.
name: walk_sideways
description: "side-step 3 x 0.1 m to the left"
duration: 26
seed: 1
terrain: {type: flat}
walk: {type: sideways, steps: 3, step_length: 0.1, step_duration: 3.5, transfer_fraction: 0.2, apex: 0.09, start: 1.0}
