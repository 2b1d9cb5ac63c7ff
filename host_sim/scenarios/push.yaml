# Stand, and take a shove at the torso: 60 N forward for 0.1 s (6 N s, about
# 0.1 m/s of CoM velocity for 61 kg). The interim posture-hold controller
# absorbs it through its joint stiffness; it does no stepping or CoM control.
name: push
description: stand and take a 60 N x 0.1 s push at the torso at t = 2 s
duration: 5
seed: 1
terrain: {type: flat}
pushes:
  - {body: torso, time: 2.0, duration: 0.1, force: [60, 0, 0]}
