# A small robot for the CAN-config tests: two buses, five joints.
can:
  format: native
  utilization_limit: 0.6
  board_period_us: 100
  buses:
    - name: leg
      nominal_bitrate: 1000000
      data_bitrate: 5000000
      rate_hz: 1000
      send_jitter_us: 20
      joints:
        - {name: hip, command_id: 0x101, state_id: 0x181}
        - {name: knee, command_id: 0x102, state_id: 0x182}
        - name: ankle
          command_id: 0x103
          state_id: 0x183
          mit_ranges: {position: [-4, 4], torque: [-30, 30]}
    - name: arm
      nominal_bitrate: 1000000
      data_bitrate: 2000000
      rate_hz: 500
      joints:
        - {name: shoulder, command_id: 0x201, state_id: 0x281}
        - {name: elbow, command_id: 0x202, state_id: 0x282}
