# Unmodelled moving terrain: walk onto a seesaw. A 1.2 m plank pivots
# fore-aft (about y) on a rod under its centre, where the robot starts; as
# the CoM moves ahead of the pivot the plank tips forward (to its stop at
# 5.7 deg, where its front edge touches the ground) under the stance foot.
name: walk_balance_board
description: "walk 4 steps of 0.1 m across a seesaw plank (THOR's balance board, pivoting fore-aft)"
duration: 20
seed: 1
terrain: {type: balance_board, pivot_axis: y, pivot_height: 0.06, board_length: 1.2, board_width: 0.5, pivot_damping: 20}
# The plank is a second body between the robot and the world: 20
# quickstep iterations (solver: quick) leave the lateral DCM estimate chattering by 16 mm (sd)
# on it in single support, and the robot falls at 4.87 s; the exact solver
# does not (docs/simulator.md, "The world"; docs/balance-walking.md).
sim: {solver: exact}
# terrain_footholds, touchdown_force: docs/unmodelled-terrain.md.
walk: {type: straight, steps: 4, step_length: 0.1, step_duration: 3.5, transfer_fraction: 0.2, apex: 0.09, start: 1.0,
       terrain_footholds: true, touchdown_force: 30}
