# Four steps of THOR's published gait (Hopkins et al. 2015, V-B): 0.175 m
# stride, 3.5 s steps (0.7 s transfer + 2.8 s swing), 0.09 m apex.
footstep_plan:
  final_transfer_duration: 1.5
  defaults: {transfer_duration: 0.7, swing_duration: 2.8, swing_apex: 0.09}
  steps:
    - {foot: left, position: [0.175, 0.1, 0.0], yaw: 0.0}
    - {foot: right, position: [0.35, -0.1, 0.0], yaw: 0.0}
    - {foot: left, position: [0.525, 0.1, 0.0], rpy: [0.0, 0.0, 0.0]}
    - foot: right
      position: [0.525, -0.1, 0.0]
      quaternion: [0.0, 0.0, 0.0, 1.0]
      swing_duration: 2.0
