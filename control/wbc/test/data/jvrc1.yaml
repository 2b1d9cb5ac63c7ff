# Test data (wbc): contact frames of JVRC-1 of ../shared/robots for the
# whole-body controller's tests. The sole is 0.1 m below the ankle pitch
# axis, its centre 0.03 m ahead (the foot link's CoM offset); corners span a
# 0.22 m x 0.12 m foot.
schema_version: 1
robot: jvrc1
base: {link: base_link, floating: true}
frames:
  - name: l_sole
    link: L_ANKLE_P_S
    role: sole
    xyz: [0.03, 0.0, -0.1]
    contact_points: [[0.11, 0.06, 0.0], [0.11, -0.06, 0.0], [-0.11, -0.06, 0.0], [-0.11, 0.06, 0.0]]
  - name: r_sole
    link: R_ANKLE_P_S
    role: sole
    xyz: [0.03, 0.0, -0.1]
    contact_points: [[0.11, 0.06, 0.0], [0.11, -0.06, 0.0], [-0.11, -0.06, 0.0], [-0.11, 0.06, 0.0]]
  - name: torso
    link: WAIST_R_S
    role: torso
  - name: l_hand
    link: L_WRIST_Y_S
    role: hand
  - name: r_hand
    link: R_WRIST_Y_S
    role: hand
