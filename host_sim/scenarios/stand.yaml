# Stand still on flat ground: the default robot, the interim posture-hold
# controller, every joint board and the central firmware in the loop.
name: stand
description: stand still for 10 s on flat ground
duration: 10
seed: 1
terrain: {type: flat}
