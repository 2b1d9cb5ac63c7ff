# Hopkins et al. 2015, Fig. 8: stand on a plank that rolls on a pivot under
# its centre. The whole-body controller (DCM balance) stays on it; the interim
# controller (--controller posture_hold) has no balance feedback and falls at
# 6.56 s (--duration 15).
name: balance_board
description: stand on a balance board pivoting side to side (THOR Fig. 8)
duration: 5
seed: 1
terrain: {type: balance_board, pivot_axis: x, pivot_height: 0.06, board_length: 0.6, board_width: 0.5, pivot_damping: 20}
# The exact solver on the plank (docs/simulator.md, "The world"): with
# 20 quickstep iterations (solver: quick) the CoP error reaches 28.8 mm, 1.7 mm with it.
sim: {solver: exact}
