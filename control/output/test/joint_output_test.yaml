# Test input of output_yaml (not the robot's configuration).
joint_output:
  defaults: {mode: impedance, stiffness: 60, damping: 2, leak_rate: 0, velocity_scale: 1, safe_damping: 1}
  joints:
    l_knee_pitch: {mode: torque, damping: 4, leak_rate: 75, velocity_scale: 0.625}
    r_knee_pitch: {mode: torque, damping: 4, leak_rate: 75, velocity_scale: 0.625}
