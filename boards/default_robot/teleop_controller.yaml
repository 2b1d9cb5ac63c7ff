# Teleoperation of the default robot (control/teleop; schema and meaning in
# docs/teleoperation.md). Data, not code: read on the host by
# wbc::teleop::LoadTeleopConfig into a plain TeleopSessionConfig. The robot
# side of the pipeline is controller.yaml's whole-body controller; this file
# adds the operator's stream, the retargeting, the ZMP correction and the
# state machine's task sets.
teleop:
  channel:
    max_rate_hz: 250          # sustained accepted rate (token bucket)
    burst: 5
    stale_timeout_s: 0.25     # no accepted message for this long: the robot holds its safe posture
  hold_blend_s: 1.0           # stale stream: blend to the safe posture over this time
  retarget:
    limit_margin_rad: 0.05
    human_half_foot_length_m: 0.13
    robot_half_sole_length_m: 0.12   # 0.24 m soles (robot.yaml)
    base_height_offset_m: [-0.15, 0.02]
    # Each robot joint follows one Euler angle (Y-X-Z: pitch, roll, yaw) of
    # the sum of the listed Xsens MVN joints, as a variation from the start.
    joints:
      - {robot: waist_pitch, human: [jL5S1, jL4L3, jL1T12, jT9T8], axis: pitch, group: torso}
      - {robot: waist_yaw, human: [jL5S1, jL4L3, jL1T12, jT9T8], axis: yaw, group: torso}
      - {robot: neck_yaw, human: [jT1C7, jC1Head], axis: yaw, group: head}
      - {robot: neck_pitch, human: [jT1C7, jC1Head], axis: pitch, group: head}
      - {robot: l_shoulder_pitch, human: [jLeftShoulder], axis: pitch, group: left_arm}
      - {robot: l_shoulder_roll, human: [jLeftShoulder], axis: roll, group: left_arm}
      - {robot: l_shoulder_yaw, human: [jLeftShoulder], axis: yaw, group: left_arm}
      - {robot: l_elbow_pitch, human: [jLeftElbow], axis: pitch, group: left_arm}
      - {robot: l_wrist_yaw, human: [jLeftWrist], axis: yaw, group: left_arm}
      - {robot: l_wrist_pitch, human: [jLeftWrist], axis: pitch, group: left_arm}
      - {robot: l_wrist_roll, human: [jLeftWrist], axis: roll, group: left_arm}
      - {robot: r_shoulder_pitch, human: [jRightShoulder], axis: pitch, group: right_arm}
      - {robot: r_shoulder_roll, human: [jRightShoulder], axis: roll, group: right_arm}
      - {robot: r_shoulder_yaw, human: [jRightShoulder], axis: yaw, group: right_arm}
      - {robot: r_elbow_pitch, human: [jRightElbow], axis: pitch, group: right_arm}
      - {robot: r_wrist_yaw, human: [jRightWrist], axis: yaw, group: right_arm}
      - {robot: r_wrist_pitch, human: [jRightWrist], axis: pitch, group: right_arm}
      - {robot: r_wrist_roll, human: [jRightWrist], axis: roll, group: right_arm}
  steps:
    lift_threshold_m: 0.025
    land_threshold_m: 0.01
    activation_displacement_m: 0.04
    min_step_m: 0.04
    human_step_m: [0.1, 0.7]    # a human foot's displacement over one step
    robot_step_m: [0.05, 0.25]  # the robot's feasible range
    settle_s: 1.0               # the operator stood still this long: the counted steps are walked
    transfer_s: 0.7
    swing_s: 2.8
    apex_m: 0.09
    final_transfer_s: 1.5
  zmp:
    enabled: true
    margin_m: 0.02              # the ZMP stays this far inside the support polygon
    com_margin_m: 0.05          # the LIPM capture point (the CoM at rest) this far
    tracking_time_s: 0.15
    max_com_speed_mps: 0.5
    capture_point: true
    com_height_m: 0.8           # until the robot's CoM height is measured
  # The stack of tasks per state (the slides': more mobility in double
  # support, more stability while walking). Tasks of controller.yaml; the
  # walk mode manages the momentum and swing tasks itself.
  task_sets:
    idle:
      - {task: com, weight: 100, level: 0}
      - {task: torso, weight: 10, level: 1}
      - {task: posture, weight: 0.1, level: 1}
    double_support:
      - {task: com, weight: 100, level: 0}
      - {task: torso, weight: 1, level: 1}
      - {task: posture, weight: 2, level: 1}
    walking:
      - {task: com, weight: 100, level: 0}
      - {task: torso, weight: 10, level: 1}
      - {task: posture, weight: 0.1, level: 1}
