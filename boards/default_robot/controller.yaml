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
  # A tick whose QP the joint-limit bounds make infeasible against the hard
  # contacts: re-solved with those bounds soft (true), or the safe output
  # (false; measured better for push recovery: docs/whole-body-controller.md).
  relax_joint_limits: false
  joint_limit_soft_weight: 100
  safe_decay: 0.9
  # cop_margin: the QP's CoP box 10 mm inside each sole's corners. On the
  # edge itself a sole's own tracking error rolls it about that edge; with
  # the joints moving on between physics steps (robot.yaml sim.joint_motion)
  # both soles rode their edges in the final double supports and the walks
  # fell (docs/balance-walking.md, "The corrected actuators (session 12)").
  # normal_force: [min, max] N. The 20 N floor keeps a foot in contact
  # pressed on the ground: at 0 N a landed sole the DCM law did not need
  # yet hovered, tipped onto its toe edge and spun about its yaw
  # (walk_step_up: 3 of 10 seeds stood, 10 of 10 with the floor; 15 N: 4 of
  # 10, 25 N: 8 of 10). The ramp's bound clips it, so a foot still takes
  # off at 0 (docs/unmodelled-terrain.md, "A floor under the normal force
  # (session 14)").
  contacts:
    - name: l_sole
      frame: l_sole            # corners: the model's contact points of l_sole (robot.yaml)
      model: surface
      friction: 0.7
      normal_force: [20, 1500]
      ramp_time: 0.1
      hard_no_acceleration: true
      cop_margin: 0.01
    - name: r_sole
      frame: r_sole
      model: surface
      friction: 0.7
      normal_force: [20, 1500]
      ramp_time: 0.1
      hard_no_acceleration: true
      cop_margin: 0.01
  tasks:
    - {name: com, type: com, weight: 100, kp: 50, kd: 14}
    - {name: torso, type: frame_orientation, frame: torso, weight: 10, kp: 50, kd: 14}
    # Walking: the pelvis's own orientation (the plan's heading, upright),
    # enabled by the walk mode only; with the torso task alone the waist took
    # up the pelvis's pitch in single support (docs/balance-walking.md).
    - {name: pelvis, type: frame_orientation, frame: pelvis, weight: 10, kp: 50, kd: 14, enabled: false}
    - name: posture
      type: posture
      weight: 0.1
      kp: 20
      kd: 9
      joint_weight: {neck_yaw: 0.5, neck_pitch: 0.5}
    - {name: split, type: weight_distribution, contact: l_sole, contact_b: r_sole, weight: 0.001}
    - {name: l_hand, type: frame_position, frame: l_palm, weight: 1, kp: 40, kd: 12, enabled: false}
    - {name: r_hand, type: frame_position, frame: r_palm, weight: 1, kp: 40, kd: 12, enabled: false}
    # Walking (firmware/central/whole_body, walk mode): the swinging sole's
    # pose along the swing trajectory; the pipeline enables the task of the
    # swinging foot in single support only.
    - {name: l_swing, type: frame_pose, frame: l_sole, weight: 100, kp: 400, kd: 40, enabled: false}
    - {name: r_swing, type: frame_pose, frame: r_sole, weight: 100, kp: 400, kd: 40, enabled: false}
    - {name: l_cop, type: cop, contact: l_sole, weight: 0.001, enabled: false}
    - {name: r_cop, type: cop, contact: r_sole, weight: 0.001, enabled: false}
    # Balance by the time-varying DCM (firmware/central/whole_body): the DCM
    # tracker's linear momentum rate (Hopkins (19)) drives linear_momentum,
    # angular_momentum damps the angular momentum; the pipeline enables both
    # and keeps only the height row of com. The weight is 100 / m^2 of the
    # com task's: momentum rows are m times larger than CoM acceleration rows
    # (at 100 the factor's conditioning made the QP fail its KKT check).
    - {name: linear_momentum, type: linear_momentum_rate, weight: 0.03, kd: 0, enabled: false}
    # angular_momentum at 0.001. At 0.1 the QP keeps the contact CoP nearer
    # the DCM law's VRP (THOR's gait CoP tracking max 108 -> 93 mm, rms
    # 11.7 -> 10.0 mm) but the robot pays for it: CoP margin 21 -> 12 mm,
    # walk_fast DCM max 49 -> 56 mm, push 239 -> 233 N, and the 1 cm step
    # stands on 0 of 3 seeds instead of 2 (0.01: 1 of 3). Measured trade-off
    # in docs/balance-walking.md ("CoP tracking").
    - {name: angular_momentum, type: angular_momentum_rate, weight: 0.001, kd: 1, enabled: false}
    - {name: reg_qdd, type: regularize_acceleration, weight: 1.0e-6}
    - {name: reg_tau, type: regularize_torque, weight: 1.0e-9}
    # reg_force at 1e-6, not 1e-9: the split of the soles' tangential forces
    # and yaw moments between them is free in every task, and at 1e-9 the
    # solve left an arbitrary squeeze there (THOR's gait: 3.0 N rms, 8.3 N
    # at most, of fx pushed into one sole and out of the other in double
    # support; 0.0 at 1e-6). Where a sole lands on an edge that squeeze is
    # more than the edge holds: the unmodelled terrain's 54 runs stood 31
    # times at 1e-9 and 44 at 1e-6, the step family 39 / 43 of 46, though
    # 1e-7, which removes the squeeze too, does not do that: why is not shown.
    # Figures, the 2 cm step and the 5 deg slope down that it made worse:
    # docs/unmodelled-terrain.md, "The soles' squeeze (session 16)".
    - {name: reg_force, type: regularize_force, weight: 1.0e-6}
    - {name: torque_change, type: torque_change, weight: 1.0e-6, enabled: false}

# Feng V-A.3's desired-CoM offset, integrated from the CoP the soles'
# sensors measure while the stand is steady (control/behaviour/stand_behaviour):
# gain (1/s; 0: off), limit (m). It centres the true CoM over the feet when the
# model's CoM is wrong (a 6 cm torso CoM error: the measured CoP 11.8 mm -> 0.5 mm
# off the feet's middle in 4 s). Off: at 0.5 the weight shift turns the feet
# 4 deg, and the pushes survived are no larger (docs/balance-walking.md,
# "Feng's CoM offset integrator (session 8)").
stand: {com_offset_gain: 0, com_offset_limit: 0.03}

# Reactive toe-off (Hopkins IV-B.2; the step machine, control/behaviour/
# step_state_machine.hpp, and toe_off.hpp): in double support, a trailing
# knee or ankle pitch outside its soft range moves that sole's QP CoP box to
# a toe strip (toe_strip m), then, pivot_delay s later, the contact pivots
# about the toe edge; the pivot's rotation is damped to rest (hold_damping
# 1/s) at toe_pitch_critical rad. The soft ranges are this robot's (rad):
# the trailing knee straightens to 0.15-0.18 rad in the double supports of
# 0.3 m strides (walk_fast, walk_fast_1s), stands at 0.46-0.50 rad, stays
# above 0.25 in THOR's 3.5 s gaits; the trailing ankle stays in -0.38..-0.25.
# Off: better at 0.3-0.35 m strides, worse at 0.4 m (docs/balance-walking.md,
# "Reactive toe-off in the whole-body pipeline").
toe_off: {enabled: false, knee_soft: [0.25, 2.3], ankle_soft: [-0.8, 0.5], pivot_delay: 0.05, toe_pitch_critical: 0.4, toe_strip: 0.04, hold_damping: 20}

# A landing sole on its toe or heel edge (control/behaviour/edge_contact.hpp):
# within window s of its swing's end, a sole whose measured CoP is within
# edge_band m of its toe (heel) edge while it is pitched more than tilt rad
# toe (heel) down against its swing's landing orientation is a line contact
# at that edge until the other edge is down: the CoP on the edge, the
# rotation driven flat by a spring (stiffness 1/s^2, damping 1/s, at rest
# overshoot rad past flat); meanwhile the other sole's CoP keeps
# other_margin m off its toe and heel. Off: with it, heel_strike_force 40 N
# and the VRP bridge, THOR's gait tracks the CoP to 50 mm max instead of 95
# (rms 6.3 / 8.3 mm) and 1.5 s steps to 153 instead of 211 mm, but the 1.0 s
# steps lose 19.3 -> 23.7 mm rms (docs/balance-walking.md, "Landing on an edge").
edge_contact: {enabled: false, edge_band: 0.01, min_force: 20, tilt: 0.002, stiffness: 400, damping: 40, overshoot: 0.002, window: 0.15, other_margin: 0.04}

# Actuator inertia feed-forward (firmware/central/whole_body,
# WholeBodyRobotSetup::tau_per_qdd): the ID's model has no rotor inertia; the
# torque sent is tau_ID + c qdd_ID with c = J_r N^2 / (1 + force_loop_kp) on
# the series-elastic joints (their boards' force loop, robot.yaml
# sim.sea_force_loop kp, falls short by that while the rotor accelerates with
# the joint: 0.57 kg m^2 at a hip, more than the swinging leg's own inertia)
# and J_r N^2 on the rigid ones, each times the share given here.
# Force-loop lag compensation (control/output/torque_lead.hpp): that loop,
# with kd placed for force_loop_damping_ratio (robot.yaml sim.sea_force_loop),
# delivers a changing torque 2 zeta / w_n late, 12-19 ms on these legs: at
# 1.0 s/step a stance ankle 6 N m rms short, 1 cm of CoP. The torque sent
# is led by lag_compensation times that lag, through a low-pass of
# lag_filter s (high-frequency gain 1 + lead / lag_filter, 4.6-5.8 here; the
# boards' own 13-22 Hz roll-off takes the QP's tick jitter out again). 0.5
# (the boards' integrator makes up part of the lag, and all of it leads
# THOR's gait's DCM further off): CoP tracking at 1.0 s/step 18.0 -> 14.1 mm
# rms, single support 12.9 -> 8.1 (1 kHz rows), CoP margin 5 -> 28 mm; THOR's gait's
# DCM max 9.5 -> 11.3 mm (docs/balance-walking.md, "The walk's start and the
# force loops' lag (session 15)"). 0: off.
actuator_feedforward: {force_loop_kp: 8, series_elastic: 1.0, rigid: 1.0, force_loop_damping_ratio: 0.8, lag_compensation: 0.5, lag_filter: 0.002}

# The output stage's per-joint table (schema: control/output/joint_output_yaml.hpp,
# docs/ik-estimation-setpoints.md). Starting values in the spirit of Hopkins et
# al. 2015 (V-C, Table I), not tuned on hardware: the series-elastic legs run
# the ID torque with low-gain velocity feedback on the leaky-integrated
# setpoint (alpha = 75 1/s, gamma = 0.625, no position stiffness: compliance
# comes from the ID); the stiff upper body tracks its position references
# (alpha = 0: pure integral of q_ddot). Limits come from the generated model.
# The legs' damping (6 N m s/rad at hips and knees, 4 at the ankles) is twice
# what it was until session 12: the simulator's held joints had hidden a
# damping of their own, and without it a sole landing on the 1 cm step's edge
# rocked the stance leg (docs/balance-walking.md, "The corrected actuators").
joint_output:
  defaults: {mode: impedance, stiffness: 80, damping: 4, leak_rate: 0, velocity_scale: 1, safe_damping: 2}
  joints:
    l_hip_yaw: {stiffness: 0, damping: 6, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    l_hip_roll: {stiffness: 0, damping: 6, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    l_hip_pitch: {stiffness: 0, damping: 6, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    l_knee_pitch: {stiffness: 0, damping: 6, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    l_ankle_pitch: {stiffness: 0, damping: 4, leak_rate: 75, velocity_scale: 0.625, safe_damping: 3}
    l_ankle_roll: {stiffness: 0, damping: 4, leak_rate: 75, velocity_scale: 0.625, safe_damping: 3}
    r_hip_yaw: {stiffness: 0, damping: 6, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    r_hip_roll: {stiffness: 0, damping: 6, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    r_hip_pitch: {stiffness: 0, damping: 6, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    r_knee_pitch: {stiffness: 0, damping: 6, leak_rate: 75, velocity_scale: 0.625, safe_damping: 5}
    r_ankle_pitch: {stiffness: 0, damping: 4, leak_rate: 75, velocity_scale: 0.625, safe_damping: 3}
    r_ankle_roll: {stiffness: 0, damping: 4, leak_rate: 75, velocity_scale: 0.625, safe_damping: 3}
    waist_yaw: {stiffness: 300, damping: 10, safe_damping: 5}
    waist_pitch: {stiffness: 400, damping: 12, safe_damping: 5}
    neck_yaw: {stiffness: 10, damping: 0.5, safe_damping: 0.5}
    neck_pitch: {stiffness: 10, damping: 0.5, safe_damping: 0.5}
