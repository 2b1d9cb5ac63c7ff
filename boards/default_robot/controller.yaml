# Whole-body controller configuration of the default robot (schema:
# control/wbc/controller_config_yaml.hpp, docs/whole-body-controller.md).
# Data, not code: read on the host by wbc::whole_body::LoadControllerConfig and
# handed to the controller as a plain ControllerConfig.
controller:
  formulation: full            # full: Feng [q̈, τ, F]; reduced: Hopkins [q̈, ρ]
  priorities: weighted         # weighted | strict (cascade of QPs by level)
  strict_mode: equality
  dt: 0.001
  position_limit_horizon: 0.05 # T of Hopkins (14)
  safe_decay: 0.9
  contacts:
    - name: l_sole
      frame: l_sole            # corners: the model's contact points of l_sole (robot.yaml)
      model: surface
      friction: 0.7
      normal_force: [0, 1500]
      ramp_time: 0.1
      hard_no_acceleration: true
    - name: r_sole
      frame: r_sole
      model: surface
      friction: 0.7
      normal_force: [0, 1500]
      ramp_time: 0.1
      hard_no_acceleration: true
  tasks:
    - {name: com, type: com, weight: 100, kp: 50, kd: 14}
    - {name: torso, type: frame_orientation, frame: torso, weight: 10, kp: 50, kd: 14}
    - name: posture
      type: posture
      weight: 0.1
      kp: 20
      kd: 9
      joint_weight: {neck_yaw: 0.5, neck_pitch: 0.5}
    - {name: split, type: weight_distribution, contact: l_sole, contact_b: r_sole, weight: 0.001}
    - {name: l_hand, type: frame_position, frame: l_palm, weight: 1, kp: 40, kd: 12, enabled: false}
    - {name: r_hand, type: frame_position, frame: r_palm, weight: 1, kp: 40, kd: 12, enabled: false}
    - {name: l_cop, type: cop, contact: l_sole, weight: 0.001, enabled: false}
    - {name: r_cop, type: cop, contact: r_sole, weight: 0.001, enabled: false}
    - {name: angular_momentum, type: angular_momentum_rate, weight: 0.001, kd: 1, enabled: false}
    - {name: reg_qdd, type: regularize_acceleration, weight: 1.0e-6}
    - {name: reg_tau, type: regularize_torque, weight: 1.0e-9}
    - {name: reg_force, type: regularize_force, weight: 1.0e-9}
    - {name: torque_change, type: torque_change, weight: 1.0e-6, enabled: false}
