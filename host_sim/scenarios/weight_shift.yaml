# Shift the weight over the left foot with equal hip-roll and ankle-roll
# angles (the pelvis translates sideways, the feet stay flat) and the
# feed-forward's support split moving to the left. The interim controller
# does this open loop in joint space; the CoP trace shows how far it got.
name: weight_shift
description: move the pelvis 6 cm over the left foot and back
duration: 7
seed: 1
terrain: {type: flat}
keyframes:
  - {time: 1.0, support_left: 0.8, joints: {l_hip_roll: -0.075, r_hip_roll: -0.075, l_ankle_roll: 0.075, r_ankle_roll: 0.075}}
  - {time: 4.0, support_left: 0.5, joints: {}}
