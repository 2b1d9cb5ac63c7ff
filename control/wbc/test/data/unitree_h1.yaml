# Test data (wbc): contact frames of the Unitree H1 of ../shared/robots for
# the whole-body controller's tests. The sole is the bottom face of the foot
# collision box of the ankle link (box 0.28 x 0.03 x 0.024 at (0.05, 0, -0.05));
# its corners span 0.24 m x 0.06 m (a little wider than the box, as the real
# rubber sole is).
schema_version: 1
robot: unitree_h1
base: {link: pelvis, floating: true}
frames:
  - name: l_sole
    link: left_ankle_link
    role: sole
    xyz: [0.05, 0.0, -0.062]
    contact_points: [[0.12, 0.03, 0.0], [0.12, -0.03, 0.0], [-0.12, -0.03, 0.0], [-0.12, 0.03, 0.0]]
  - name: r_sole
    link: right_ankle_link
    role: sole
    xyz: [0.05, 0.0, -0.062]
    contact_points: [[0.12, 0.03, 0.0], [0.12, -0.03, 0.0], [-0.12, -0.03, 0.0], [-0.12, 0.03, 0.0]]
  - name: torso
    link: torso_link
    role: torso
  - name: l_hand
    link: left_elbow_link
    role: hand
    xyz: [0.3, 0.0, 0.0]
  - name: r_hand
    link: right_elbow_link
    role: hand
    xyz: [0.3, 0.0, 0.0]
