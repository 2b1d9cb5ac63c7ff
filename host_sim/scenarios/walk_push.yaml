# A push while walking: THOR's gait (3.5 s per step, 2.8 s swing), and a
# 195 N x 0.1 s shove at the back of the torso 0.8 s into the third swing
# (the right foot stands, the left swings). The stance sole cannot take the
# DCM error this leaves: the recovery step (walk.recovery, on by default)
# cuts the swing short and moves the foothold forward. Without it the robot
# falls (docs/balance-walking.md, "Pushes while walking (session 9)").
name: walk_push
description: "walk 4 steps of 0.175 m (THOR's gait) and take a 195 N x 0.1 s push in the third swing"
duration: 18
seed: 1
terrain: {type: flat}
walk: {type: straight, steps: 4, step_length: 0.175, step_duration: 3.5, transfer_fraction: 0.2, apex: 0.09, start: 1.0}
pushes:
  - {body: torso, time: 9.5, duration: 0.1, force: [195, 0, 0]}
