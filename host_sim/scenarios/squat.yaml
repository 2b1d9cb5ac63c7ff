# Squat down and back up in joint space: the interim controller follows
# posture keyframes (smoothstep between them), feet flat, weight centred.
name: squat
description: bend knees from 0.5 to 1.1 rad and back, twice
duration: 8
seed: 1
terrain: {type: flat}
keyframes:
  - {time: 1.0, com_height: -0.09, joints: {l_hip_pitch: -0.55, l_knee_pitch: 1.1, l_ankle_pitch: -0.55, r_hip_pitch: -0.55, r_knee_pitch: 1.1, r_ankle_pitch: -0.55}}
  - {time: 2.5, joints: {}}
  - {time: 4.0, com_height: -0.09, joints: {l_hip_pitch: -0.55, l_knee_pitch: 1.1, l_ankle_pitch: -0.55, r_hip_pitch: -0.55, r_knee_pitch: 1.1, r_ankle_pitch: -0.55}}
  - {time: 5.5, joints: {}}
