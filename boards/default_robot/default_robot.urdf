<?xml version="1.0"?>
<!--
  wbc default robot: a 1.84 m, 61 kg electric humanoid in the manner of THOR
  (Hopkins et al. 2015): series-elastic legs, stiff arms.

  30 actuated joints, pelvis as the floating base:
    legs  2 x 6  hip yaw, hip roll, hip pitch, knee pitch, ankle pitch, ankle roll (series-elastic)
    waist 2      yaw, pitch
    arms  2 x 7  shoulder pitch, roll, yaw, elbow pitch, wrist yaw, pitch, roll
    neck  2      yaw, pitch
  Frames (massless links on fixed joints): l_sole/r_sole (sole centre, on the ground when
  standing), l_ankle_ft/r_ankle_ft (6-axis force/torque sensors), l_palm/r_palm, imu (on the
  pelvis), head_camera.
  Conventions: x forward, y left, z up; zero joint angles = standing straight, arms down.
  Inertias are those of the collision primitives' solids, rounded: a plausible description
  for simulation and control development, not a measured machine.
  Actuator data (gear ratios, rotor inertias, spring stiffnesses) lives in robot.yaml.
-->
<robot name="wbc_default_robot">
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.0770667" ixy="0" ixz="0" iyy="0.0437333" iyz="0" izz="0.0866667"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.16"/></geometry>
    </collision>
  </link>
  <link name="imu">
  </link>
  <joint name="imu_mount" type="fixed">
    <parent link="pelvis"/>
    <child link="imu"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
  <link name="l_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000925" ixy="0" ixz="0" iyy="0.000925" iyz="0" izz="0.00125"/>
    </inertial>
  </link>
  <joint name="l_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="l_hip_yaw_link"/>
    <origin xyz="0 0.1 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.8" velocity="6" effort="90"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="l_hip_roll_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00172" ixy="0" ixz="0" iyy="0.00172" iyz="0" izz="0.00216"/>
    </inertial>
  </link>
  <joint name="l_hip_roll" type="revolute">
    <parent link="l_hip_yaw_link"/>
    <child link="l_hip_roll_link"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.6" velocity="6" effort="150"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="l_thigh">
    <inertial>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.079625" ixy="0" ixz="0" iyy="0.079625" iyz="0" izz="0.01225"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.21" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.38"/></geometry>
    </collision>
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <parent link="l_hip_roll_link"/>
    <child link="l_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.6" velocity="7" effort="200"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="l_shin">
    <inertial>
      <origin xyz="0 0 -0.17" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.045975" ixy="0" ixz="0" iyy="0.045975" iyz="0" izz="0.00375"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.21" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.38"/></geometry>
    </collision>
  </link>
  <joint name="l_knee_pitch" type="revolute">
    <parent link="l_thigh"/>
    <child link="l_shin"/>
    <origin xyz="0 0 -0.42" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" velocity="8" effort="220"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="l_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00032" ixy="0" ixz="0" iyy="0.00032" iyz="0" izz="0.00032"/>
    </inertial>
  </link>
  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_shin"/>
    <child link="l_ankle_pitch_link"/>
    <origin xyz="0 0 -0.42" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="0.7" velocity="8" effort="120"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="l_foot">
    <inertial>
      <origin xyz="0.03 0 -0.055" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00169" ixy="0" ixz="0" iyy="0.00601" iyz="0" izz="0.0072"/>
    </inertial>
    <collision>
      <origin xyz="0.03 0 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.24 0.12 0.03"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle_roll" type="revolute">
    <parent link="l_ankle_pitch_link"/>
    <child link="l_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" velocity="8" effort="60"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="l_ankle_ft">
  </link>
  <joint name="l_ankle_ft_mount" type="fixed">
    <parent link="l_foot"/>
    <child link="l_ankle_ft"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="l_sole">
  </link>
  <joint name="l_sole_mount" type="fixed">
    <parent link="l_foot"/>
    <child link="l_sole"/>
    <origin xyz="0.03 0 -0.08" rpy="0 0 0"/>
  </joint>
  <link name="r_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000925" ixy="0" ixz="0" iyy="0.000925" iyz="0" izz="0.00125"/>
    </inertial>
  </link>
  <joint name="r_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="r_hip_yaw_link"/>
    <origin xyz="0 -0.1 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.5" velocity="6" effort="90"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="r_hip_roll_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00172" ixy="0" ixz="0" iyy="0.00172" iyz="0" izz="0.00216"/>
    </inertial>
  </link>
  <joint name="r_hip_roll" type="revolute">
    <parent link="r_hip_yaw_link"/>
    <child link="r_hip_roll_link"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.5" velocity="6" effort="150"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="r_thigh">
    <inertial>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.079625" ixy="0" ixz="0" iyy="0.079625" iyz="0" izz="0.01225"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.21" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.38"/></geometry>
    </collision>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <parent link="r_hip_roll_link"/>
    <child link="r_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.6" velocity="7" effort="200"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="r_shin">
    <inertial>
      <origin xyz="0 0 -0.17" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.045975" ixy="0" ixz="0" iyy="0.045975" iyz="0" izz="0.00375"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.21" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.38"/></geometry>
    </collision>
  </link>
  <joint name="r_knee_pitch" type="revolute">
    <parent link="r_thigh"/>
    <child link="r_shin"/>
    <origin xyz="0 0 -0.42" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" velocity="8" effort="220"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="r_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00032" ixy="0" ixz="0" iyy="0.00032" iyz="0" izz="0.00032"/>
    </inertial>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_shin"/>
    <child link="r_ankle_pitch_link"/>
    <origin xyz="0 0 -0.42" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="0.7" velocity="8" effort="120"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="r_foot">
    <inertial>
      <origin xyz="0.03 0 -0.055" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00169" ixy="0" ixz="0" iyy="0.00601" iyz="0" izz="0.0072"/>
    </inertial>
    <collision>
      <origin xyz="0.03 0 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.24 0.12 0.03"/></geometry>
    </collision>
  </link>
  <joint name="r_ankle_roll" type="revolute">
    <parent link="r_ankle_pitch_link"/>
    <child link="r_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" velocity="8" effort="60"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="r_ankle_ft">
  </link>
  <joint name="r_ankle_ft_mount" type="fixed">
    <parent link="r_foot"/>
    <child link="r_ankle_ft"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="r_sole">
  </link>
  <joint name="r_sole_mount" type="fixed">
    <parent link="r_foot"/>
    <child link="r_sole"/>
    <origin xyz="0.03 0 -0.08" rpy="0 0 0"/>
  </joint>
  <link name="waist_yaw_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.0018"/>
    </inertial>
  </link>
  <joint name="waist_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="waist_yaw_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="4" effort="120"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="-0.01 0 0.22" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.2896" ixy="0" ixz="0" iyy="0.2084" iyz="0" izz="0.178"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <geometry><box size="0.22 0.36 0.4"/></geometry>
    </collision>
  </link>
  <joint name="waist_pitch" type="revolute">
    <parent link="waist_yaw_link"/>
    <child link="torso"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="0.9" velocity="4" effort="200"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="neck_yaw_link">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000216667" ixy="0" ixz="0" iyy="0.000216667" iyz="0" izz="0.000225"/>
    </inertial>
  </link>
  <joint name="neck_yaw" type="revolute">
    <parent link="torso"/>
    <child link="neck_yaw_link"/>
    <origin xyz="0 0 0.42" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" velocity="5" effort="10"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0.01 0 0.08" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.012"/>
    </inertial>
    <collision>
      <origin xyz="0.01 0 0.08" rpy="0 0 0"/>
      <geometry><sphere radius="0.1"/></geometry>
    </collision>
  </link>
  <joint name="neck_pitch" type="revolute">
    <parent link="neck_yaw_link"/>
    <child link="head"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.9" velocity="5" effort="10"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="head_camera">
  </link>
  <joint name="head_camera_mount" type="fixed">
    <parent link="head"/>
    <child link="head_camera"/>
    <origin xyz="0.09 0 0.08" rpy="0 0 0"/>
  </joint>
  <link name="l_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 0.03 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000925" ixy="0" ixz="0" iyy="0.000925" iyz="0" izz="0.00125"/>
    </inertial>
  </link>
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="torso"/>
    <child link="l_shoulder_pitch_link"/>
    <origin xyz="0 0.21 0.38" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="1.2" velocity="6" effort="80"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="l_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000925" ixy="0" ixz="0" iyy="0.000925" iyz="0" izz="0.00125"/>
    </inertial>
  </link>
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_shoulder_pitch_link"/>
    <child link="l_shoulder_roll_link"/>
    <origin xyz="0 0.06 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3" upper="2.8" velocity="6" effort="80"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="l_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0160125" ixy="0" ixz="0" iyy="0.0160125" iyz="0" izz="0.002025"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.24"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_yaw" type="revolute">
    <parent link="l_shoulder_roll_link"/>
    <child link="l_upper_arm"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="6" effort="50"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="l_forearm">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00724" ixy="0" ixz="0" iyy="0.00724" iyz="0" izz="0.00096"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="l_elbow_pitch" type="revolute">
    <parent link="l_upper_arm"/>
    <child link="l_forearm"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="0.1" velocity="7" effort="50"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="l_wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000143333" ixy="0" ixz="0" iyy="0.000143333" iyz="0" izz="0.00018"/>
    </inertial>
  </link>
  <joint name="l_wrist_yaw" type="revolute">
    <parent link="l_forearm"/>
    <child link="l_wrist_yaw_link"/>
    <origin xyz="0 0 -0.26" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" velocity="8" effort="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="l_wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/>
    </inertial>
  </link>
  <joint name="l_wrist_pitch" type="revolute">
    <parent link="l_wrist_yaw_link"/>
    <child link="l_wrist_pitch_link"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" velocity="8" effort="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="l_hand">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000866667" ixy="0" ixz="0" iyy="0.000666667" iyz="0" izz="0.000333333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.04 0.08 0.12"/></geometry>
    </collision>
  </link>
  <joint name="l_wrist_roll" type="revolute">
    <parent link="l_wrist_pitch_link"/>
    <child link="l_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="8" effort="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="l_palm">
  </link>
  <joint name="l_palm_mount" type="fixed">
    <parent link="l_hand"/>
    <child link="l_palm"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
  </joint>
  <link name="r_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 -0.03 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000925" ixy="0" ixz="0" iyy="0.000925" iyz="0" izz="0.00125"/>
    </inertial>
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="torso"/>
    <child link="r_shoulder_pitch_link"/>
    <origin xyz="0 -0.21 0.38" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="1.2" velocity="6" effort="80"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="r_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000925" ixy="0" ixz="0" iyy="0.000925" iyz="0" izz="0.00125"/>
    </inertial>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder_pitch_link"/>
    <child link="r_shoulder_roll_link"/>
    <origin xyz="0 -0.06 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.8" upper="0.3" velocity="6" effort="80"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0160125" ixy="0" ixz="0" iyy="0.0160125" iyz="0" izz="0.002025"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.24"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_yaw" type="revolute">
    <parent link="r_shoulder_roll_link"/>
    <child link="r_upper_arm"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="6" effort="50"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="r_forearm">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00724" ixy="0" ixz="0" iyy="0.00724" iyz="0" izz="0.00096"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="r_elbow_pitch" type="revolute">
    <parent link="r_upper_arm"/>
    <child link="r_forearm"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="0.1" velocity="7" effort="50"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="r_wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000143333" ixy="0" ixz="0" iyy="0.000143333" iyz="0" izz="0.00018"/>
    </inertial>
  </link>
  <joint name="r_wrist_yaw" type="revolute">
    <parent link="r_forearm"/>
    <child link="r_wrist_yaw_link"/>
    <origin xyz="0 0 -0.26" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" velocity="8" effort="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="r_wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000108" iyz="0" izz="0.000108"/>
    </inertial>
  </link>
  <joint name="r_wrist_pitch" type="revolute">
    <parent link="r_wrist_yaw_link"/>
    <child link="r_wrist_pitch_link"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" velocity="8" effort="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="r_hand">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000866667" ixy="0" ixz="0" iyy="0.000666667" iyz="0" izz="0.000333333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.04 0.08 0.12"/></geometry>
    </collision>
  </link>
  <joint name="r_wrist_roll" type="revolute">
    <parent link="r_wrist_pitch_link"/>
    <child link="r_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="8" effort="15"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="r_palm">
  </link>
  <joint name="r_palm_mount" type="fixed">
    <parent link="r_hand"/>
    <child link="r_palm"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
  </joint>
</robot>
