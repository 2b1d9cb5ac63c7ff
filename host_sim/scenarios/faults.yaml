# Every fault the simulator injects, one after another, on joints and buses
# whose loss the standing robot survives (arms, one knee's frames), each
# detected by the central firmware's fault monitor (summary.json lists what
# was injected and what was detected, with times).
name: faults
description: "stand while faults are injected (silent board, lost and corrupted frames, NaN sensors, stuck encoder, bus-off, IMU frames lost, corrupted and late)"
duration: 6
seed: 1
terrain: {type: flat}
faults:
  - {type: board_silent, joint: l_wrist_roll, time: 0.5}
  - {type: drop_frames, joint: r_elbow_pitch, time: 1.0, duration: 0.3, probability: 0.5}
  - {type: corrupt_frames, joint: r_knee_pitch, time: 1.5, duration: 0.2, probability: 0.2}
  - {type: sensor_nan, sensor: imu, time: 2.0, duration: 0.2}
  - {type: sensor_nan, sensor: left_ft, time: 2.5, duration: 0.2}
  - {type: sensor_nan, sensor: joint, joint: l_shoulder_yaw, time: 3.0}
  - {type: stuck_encoder, joint: r_wrist_pitch, time: 3.5}
  - {type: bus_off, bus: can6, time: 4.5}
  # The IMU board's frames on the sensor bus (can7): lost, corrupted, and
  # 10 ms late (older than the central's max_age: stale).
  - {type: drop_frames, sensor: imu, time: 5.0, duration: 0.2, probability: 0.5}
  - {type: corrupt_frames, sensor: imu, time: 5.25, duration: 0.1, probability: 0.3}
  - {type: delay_frames, sensor: imu, time: 5.4, duration: 0.1, delay_ms: 10}
