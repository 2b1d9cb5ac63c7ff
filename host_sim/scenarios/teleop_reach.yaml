# The ZMP-correction experiment (the slides' simulation with and without the
# correction): a forward reach whose retargeted CoM goes past the robot's
# toes. With the correction (default) the commanded CoM stops inside the
# support polygon and the robot stands; with --zmp-correction off it follows
# the operator out of its support and falls.
#   wbc-teleop-motion -o reach.motion --sequence still:1,reach_forward:5:1:0.18,still:1
#   wbc-sim --scenario teleop_reach --motion reach.motion
#   wbc-sim --scenario teleop_reach --motion reach.motion --zmp-correction off
name: teleop_reach
description: "a reach past the toes: stands with the ZMP correction, falls without (--motion FILE)"
duration: 9
seed: 1
terrain: {type: flat}
