# Turn in place by 90 deg to the left in steps of at most 23 deg (0.4 rad),
# THOR's timing (3.5 s per step).
name: walk_turn
description: "turn in place by 90 deg"
duration: 36
seed: 1
terrain: {type: flat}
walk: {type: turn, turn_angle_deg: 90, max_turn_step_deg: 23, step_duration: 3.5, transfer_fraction: 0.2, apex: 0.09, start: 1.0}
