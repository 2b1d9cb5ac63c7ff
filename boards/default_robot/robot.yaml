# Robot configuration of the wbc default robot (schema: docs/readme-codegen.md).
# What the URDF (default_robot.urdf) does not say: the frames the controller
# uses, joint groups, and per-joint actuator data. Read by wbc-codegen; the
# top-level sections `can` and `rates` belong to the HAL and the firmware and
# are skipped by the generator.
schema_version: 1
robot: default_robot
base:
  link: pelvis
  floating: true

frames:
  # Soles: origin at the sole centre on the ground, z up; corners of the
  # 0.24 m x 0.12 m foot box.
  - name: l_sole
    link: l_sole
    role: sole
    contact_points: [[0.12, 0.06, 0.0], [0.12, -0.06, 0.0], [-0.12, -0.06, 0.0], [-0.12, 0.06, 0.0]]
  - name: r_sole
    link: r_sole
    role: sole
    contact_points: [[0.12, 0.06, 0.0], [0.12, -0.06, 0.0], [-0.12, -0.06, 0.0], [-0.12, 0.06, 0.0]]
  - name: l_hand
    link: l_palm
    role: hand
  - name: r_hand
    link: r_palm
    role: hand
  - name: torso
    link: torso
    role: torso
  - name: head
    link: head
    role: head
  - name: imu
    link: imu
    role: imu

joint_groups:
  left_leg: [l_hip_yaw, l_hip_roll, l_hip_pitch, l_knee_pitch, l_ankle_pitch, l_ankle_roll]
  right_leg: [r_hip_yaw, r_hip_roll, r_hip_pitch, r_knee_pitch, r_ankle_pitch, r_ankle_roll]
  waist: [waist_yaw, waist_pitch]
  left_arm: [l_shoulder_pitch, l_shoulder_roll, l_shoulder_yaw, l_elbow_pitch, l_wrist_yaw, l_wrist_pitch, l_wrist_roll]
  right_arm: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow_pitch, r_wrist_yaw, r_wrist_pitch, r_wrist_roll]
  neck: [neck_yaw, neck_pitch]

# gear_ratio: motor turns per joint turn; rotor_inertia: kg m^2 at the motor;
# spring_stiffness: N m/rad of the series-elastic spring (legs), 0 = rigid;
# torque_limit: N m, overrides the URDF effort limit where given.
actuators:
  l_hip_yaw: {gear_ratio: 100, rotor_inertia: 0.00012, spring_stiffness: 2500}
  l_hip_roll: {gear_ratio: 160, rotor_inertia: 0.0002, spring_stiffness: 4000}
  l_hip_pitch: {gear_ratio: 160, rotor_inertia: 0.0002, spring_stiffness: 4000}
  l_knee_pitch: {gear_ratio: 160, rotor_inertia: 0.0002, spring_stiffness: 5000}
  l_ankle_pitch: {gear_ratio: 120, rotor_inertia: 0.00015, spring_stiffness: 3000}
  l_ankle_roll: {gear_ratio: 120, rotor_inertia: 0.00015, spring_stiffness: 3000}
  r_hip_yaw: {gear_ratio: 100, rotor_inertia: 0.00012, spring_stiffness: 2500}
  r_hip_roll: {gear_ratio: 160, rotor_inertia: 0.0002, spring_stiffness: 4000}
  r_hip_pitch: {gear_ratio: 160, rotor_inertia: 0.0002, spring_stiffness: 4000}
  r_knee_pitch: {gear_ratio: 160, rotor_inertia: 0.0002, spring_stiffness: 5000}
  r_ankle_pitch: {gear_ratio: 120, rotor_inertia: 0.00015, spring_stiffness: 3000}
  r_ankle_roll: {gear_ratio: 120, rotor_inertia: 0.00015, spring_stiffness: 3000}
  waist_yaw: {gear_ratio: 120, rotor_inertia: 1.0e-4}
  waist_pitch: {gear_ratio: 160, rotor_inertia: 1.5e-4}
  l_shoulder_pitch: {gear_ratio: 120, rotor_inertia: 8e-05}
  l_shoulder_roll: {gear_ratio: 120, rotor_inertia: 8e-05}
  l_shoulder_yaw: {gear_ratio: 100, rotor_inertia: 6e-05}
  l_elbow_pitch: {gear_ratio: 100, rotor_inertia: 6e-05}
  l_wrist_yaw: {gear_ratio: 80, rotor_inertia: 3e-05}
  l_wrist_pitch: {gear_ratio: 80, rotor_inertia: 3e-05}
  l_wrist_roll: {gear_ratio: 80, rotor_inertia: 3e-05}
  r_shoulder_pitch: {gear_ratio: 120, rotor_inertia: 8e-05}
  r_shoulder_roll: {gear_ratio: 120, rotor_inertia: 8e-05}
  r_shoulder_yaw: {gear_ratio: 100, rotor_inertia: 6e-05}
  r_elbow_pitch: {gear_ratio: 100, rotor_inertia: 6e-05}
  r_wrist_yaw: {gear_ratio: 80, rotor_inertia: 3e-05}
  r_wrist_pitch: {gear_ratio: 80, rotor_inertia: 3e-05}
  r_wrist_roll: {gear_ratio: 80, rotor_inertia: 3e-05}
  neck_yaw: {gear_ratio: 80, rotor_inertia: 2.0e-5, torque_limit: 8}
  neck_pitch: {gear_ratio: 80, rotor_inertia: 2.0e-5, torque_limit: 8}

# CAN layout of the joint boards (schema: docs/readme-hal.md, read by
# firmware/protocol/can_config_yaml.cpp; skipped by wbc-codegen). Native
# protocol: CAN FD, 12-byte frames, bit-rate switch; one command from the
# central and one state reply per joint per period. Each leg has two buses
# (hip; knee and ankle) at 1 kHz, waist and neck share one at 1 kHz, each arm
# has one at 500 Hz; all 1 Mbit/s arbitration, 5 Mbit/s data. The schedule
# check (Davis et al. 2007) refuses a bus above utilization_limit or any frame
# past its period: one bus per leg at 1 kHz (64 % load at 8 Mbit/s data)
# fails it, because the last reply's worst case exceeds 1 ms. can7 carries
# the sensor boards (IMU, sole F/T) only.
can:
  format: native
  utilization_limit: 0.75
  board_period_us: 100
  buses:
    - name: can0
      nominal_bitrate: 1000000
      data_bitrate: 5000000
      rate_hz: 1000
      send_jitter_us: 20
      joints:
        - {name: l_hip_yaw, command_id: 0x101, state_id: 0x181}
        - {name: l_hip_roll, command_id: 0x102, state_id: 0x182}
        - {name: l_hip_pitch, command_id: 0x103, state_id: 0x183}
    - name: can1
      nominal_bitrate: 1000000
      data_bitrate: 5000000
      rate_hz: 1000
      send_jitter_us: 20
      joints:
        - {name: l_knee_pitch, command_id: 0x101, state_id: 0x181}
        - {name: l_ankle_pitch, command_id: 0x102, state_id: 0x182}
        - {name: l_ankle_roll, command_id: 0x103, state_id: 0x183}
    - name: can2
      nominal_bitrate: 1000000
      data_bitrate: 5000000
      rate_hz: 1000
      send_jitter_us: 20
      joints:
        - {name: r_hip_yaw, command_id: 0x101, state_id: 0x181}
        - {name: r_hip_roll, command_id: 0x102, state_id: 0x182}
        - {name: r_hip_pitch, command_id: 0x103, state_id: 0x183}
    - name: can3
      nominal_bitrate: 1000000
      data_bitrate: 5000000
      rate_hz: 1000
      send_jitter_us: 20
      joints:
        - {name: r_knee_pitch, command_id: 0x101, state_id: 0x181}
        - {name: r_ankle_pitch, command_id: 0x102, state_id: 0x182}
        - {name: r_ankle_roll, command_id: 0x103, state_id: 0x183}
    - name: can4
      nominal_bitrate: 1000000
      data_bitrate: 5000000
      rate_hz: 1000
      send_jitter_us: 20
      joints:
        - {name: waist_yaw, command_id: 0x101, state_id: 0x181}
        - {name: waist_pitch, command_id: 0x102, state_id: 0x182}
        - {name: neck_yaw, command_id: 0x103, state_id: 0x183}
        - {name: neck_pitch, command_id: 0x104, state_id: 0x184}
    - name: can5
      nominal_bitrate: 1000000
      data_bitrate: 5000000
      rate_hz: 500
      send_jitter_us: 20
      joints:
        - {name: l_shoulder_pitch, command_id: 0x101, state_id: 0x181}
        - {name: l_shoulder_roll, command_id: 0x102, state_id: 0x182}
        - {name: l_shoulder_yaw, command_id: 0x103, state_id: 0x183}
        - {name: l_elbow_pitch, command_id: 0x104, state_id: 0x184}
        - {name: l_wrist_yaw, command_id: 0x105, state_id: 0x185}
        - {name: l_wrist_pitch, command_id: 0x106, state_id: 0x186}
        - {name: l_wrist_roll, command_id: 0x107, state_id: 0x187}
    - name: can6
      nominal_bitrate: 1000000
      data_bitrate: 5000000
      rate_hz: 500
      send_jitter_us: 20
      joints:
        - {name: r_shoulder_pitch, command_id: 0x101, state_id: 0x181}
        - {name: r_shoulder_roll, command_id: 0x102, state_id: 0x182}
        - {name: r_shoulder_yaw, command_id: 0x103, state_id: 0x183}
        - {name: r_elbow_pitch, command_id: 0x104, state_id: 0x184}
        - {name: r_wrist_yaw, command_id: 0x105, state_id: 0x185}
        - {name: r_wrist_pitch, command_id: 0x106, state_id: 0x186}
        - {name: r_wrist_roll, command_id: 0x107, state_id: 0x187}
    # The sensor bus: the pelvis IMU board and the two sole F/T boards
    # (sensor frames: firmware/protocol/sensor_codec.hpp, docs/sensor-bus.md).
    # Each board sends one CAN FD frame per sample (IMU 64 bytes, F/T 48),
    # float32 values bit for bit, 4-bit counter, CRC-8, timestamp in ns; the
    # central refuses and counts a frame out of range, non-finite, out of
    # sequence or older than max_age_us. Ranges: the parts' full scale
    # (gyro 2000 deg/s, accelerometer 16 g; the F/T's rated load).
    - name: can7
      nominal_bitrate: 1000000
      data_bitrate: 5000000
      rate_hz: 1000
      send_jitter_us: 20
      sensors:
        - {name: imu, type: imu, id: 0x0A0, rate_hz: 1000, max_age_us: 3000,
           gyro_range_rad_per_s: 34.9, accel_range_m_per_s2: 156.9, quaternion_norm_tolerance: 0.01}
        - {name: left_ft, type: force_torque, sole: left, id: 0x0B0, rate_hz: 1000, max_age_us: 3000,
           force_range_N: 4000, torque_range_Nm: 300}
        - {name: right_ft, type: force_torque, sole: right, id: 0x0B1, rate_hz: 1000, max_age_us: 3000,
           force_range_N: 4000, torque_range_Nm: 300}

# Loop rates of the firmware and the simulator (read by host_sim, skipped by
# wbc-codegen). The joint boards' rate is can.board_period_us above. Every
# rate must divide the board rate: one simulated clock in board periods.
rates:
  central_hz: 1000          # central cycle (CentralCycle::RunCycle)
  physics_hz: 1000          # ODE step 1 ms (see sim.solver)
  central_compute_s: 0.0002 # modelled compute time per central cycle (deadline check)
  stale_periods: 3

# The simulator's view of the robot (host_sim/, docs/simulator.md; skipped by
# wbc-codegen): contact model, actuator and sensor details the URDF does not
# carry, and the interim controller's standing posture and gains.
sim:
  contact:
    stiffness: 2.0e5        # N/m per contact point: 0.4 mm under 75 N (61 kg on 8 corners)
    damping: 2.0e3          # N s/m: about 0.6 of critical for a 15 kg share
    friction: 0.8           # Coulomb coefficient (dContactApprox1: a coefficient, not a force)
    max_contacts_per_pair: 8
  # exact = dWorldStep (Dantzig LCP, solved to convergence); quick =
  # dWorldQuickStep (projected Gauss-Seidel, quickstep_iterations sweeps). The
  # default is exact: with 20 sweeps the contacts do not converge, and the
  # figures the controller is judged by moved with the solver (stand: CoP
  # tracking 8.9 mm max with 20 sweeps, 3.0 with 40, 1.4 exact; walk_fast_1s
  # walked on 20 sweeps and fell on a converged solver before its 60 N late
  # heel strike). Exact costs 1.3-1.9x the CPU of 20 sweeps here (80 sweeps
  # agree with it within 0.5 mm and cost as much; docs/simulator.md, "Solver").
  solver: exact
  quickstep_iterations: 20  # used only with solver: quick
  motor_friction: 2.0       # N m s/rad viscous, at the gearbox output
  spring_damping: 2.0       # N m s/rad in parallel with each series-elastic spring
  # Between two physics steps (1 kHz) the joint boards (10 kHz) see the joints
  # move on at the velocity ODE last reported (move_on, what a real joint
  # does), or held where the step left them (hold). Held, every moving
  # series-elastic joint's spring winds up and jumps back each physics step,
  # its force loop chatters at the drive's limits, and the torque delivered
  # falls short by about half the reflected inertia times the joint's
  # acceleration (a swinging ankle: +0.35 N m for -0.4 asked; the swing
  # foot landed 0.02 rad toe-down). hold was the model until session 12; it
  # stays selectable to reproduce earlier figures (docs/simulator.md,
  # "Joints between physics steps").
  joint_motion: move_on
  # The joint boards' SEA force loop for these actuators (reflected inertia
  # 1.2 to 5.1 kg m^2, 17x the firmware default's test actuator): kp 8, kd
  # from a 0.8 damping ratio with the output held, and NO disturbance
  # observer: its nominal model assumes a held output, and with the body's
  # mass on the joint it drove a 7 Hz limit cycle (per-foot load swinging
  # 110..460 N); without it the load stays within 1 N.
  sea_force_loop: {kp: 8, ki: 30, damping_ratio: 0.8, dob_bandwidth: 0}
  joint_encoder_bits: 19
  noise:                    # standard deviations
    joint_position: 2.0e-5  # rad (about 1.7 LSB of the 19-bit encoder)
    joint_velocity: 2.0e-3  # rad/s
    gyro: 2.0e-3            # rad/s
    accelerometer: 2.0e-2   # m/s^2
    force: 0.5              # N
    torque: 0.05            # N m
  standing_posture:         # rad; unnamed joints stand at 0
    l_hip_pitch: -0.25
    l_knee_pitch: 0.5
    l_ankle_pitch: -0.25
    r_hip_pitch: -0.25
    r_knee_pitch: 0.5
    r_ankle_pitch: -0.25
    l_shoulder_roll: 0.15
    r_shoulder_roll: -0.15
    l_elbow_pitch: -0.4
    r_elbow_pitch: -0.4
  posture_gains:            # [stiffness N m/rad, damping N m s/rad] per joint group
    left_leg: [800, 20]
    right_leg: [800, 20]
    waist: [400, 10]
    left_arm: [60, 2]
    right_arm: [60, 2]
    neck: [10, 0.5]
