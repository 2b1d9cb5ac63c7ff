# Output-stage table of the default robot (schema: docs/ik-estimation-setpoints.md).
# Starting values in the spirit of Hopkins et al. 2015 (V-C, Table I), not
# tuned on hardware: the series-elastic legs run the ID torque with low-gain
# velocity feedback on the leaky-integrated setpoint (alpha = 75 1/s, gamma =
# 0.625, no position stiffness: compliance comes from the ID); the stiff
# upper body tracks the IK positions (alpha = 0: pure integral of q_ddot).
# Limits come from the generated model, not from here.
joint_output:
  defaults: {mode: impedance, stiffness: 80, damping: 4, leak_rate: 0, velocity_scale: 1, safe_damping: 2}
  joints:
    l_hip_yaw: {stiffness: 0, damping: 3, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    l_hip_roll: {stiffness: 0, damping: 3, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    l_hip_pitch: {stiffness: 0, damping: 3, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    l_knee_pitch: {stiffness: 0, damping: 3, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    l_ankle_pitch: {stiffness: 0, damping: 2, leak_rate: 75, velocity_scale: 0.625, safe_damping: 3}
    l_ankle_roll: {stiffness: 0, damping: 2, leak_rate: 75, velocity_scale: 0.625, safe_damping: 3}
    r_hip_yaw: {stiffness: 0, damping: 3, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    r_hip_roll: {stiffness: 0, damping: 3, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    r_hip_pitch: {stiffness: 0, damping: 3, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    r_knee_pitch: {stiffness: 0, damping: 3, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    r_ankle_pitch: {stiffness: 0, damping: 2, leak_rate: 75, velocity_scale: 0.625, safe_damping: 3}
    r_ankle_roll: {stiffness: 0, damping: 2, leak_rate: 75, velocity_scale: 0.625, safe_damping: 3}
    waist_yaw: {stiffness: 300, damping: 10, safe_damping: 5}
    waist_pitch: {stiffness: 400, damping: 12, safe_damping: 5}
    neck_yaw: {stiffness: 10, damping: 0.5, safe_damping: 0.5}
    neck_pitch: {stiffness: 10, damping: 0.5, safe_damping: 0.5}
