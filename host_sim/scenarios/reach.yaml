# Reach forward with both hands (shoulders forward, elbows opening) and back.
name: reach
description: both arms reach forward and return
duration: 6
seed: 1
terrain: {type: flat}
keyframes:
  - {time: 1.0, joints: {l_shoulder_pitch: -0.8, r_shoulder_pitch: -0.8, l_elbow_pitch: -0.2, r_elbow_pitch: -0.2}}
  - {time: 3.5, joints: {}}
