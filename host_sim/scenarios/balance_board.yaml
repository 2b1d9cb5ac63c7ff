# Hopkins et al. 2015, Fig. 8: stand on a plank that rolls on a pivot under
# its centre. The interim controller has no balance feedback (no CoP/DCM
# control): expect it to ride the board to a stop or to fall; the summary
# says which. A test bed for the whole-body balance controller.
name: balance_board
description: stand on a balance board pivoting side to side (THOR Fig. 8)
placeholder: the interim PostureHoldController has no balance feedback; this scenario is for the whole-body controller
duration: 5
seed: 1
terrain: {type: balance_board, pivot_axis: x, pivot_height: 0.06, board_length: 0.6, board_width: 0.5, pivot_damping: 20}
