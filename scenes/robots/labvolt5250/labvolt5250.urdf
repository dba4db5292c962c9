<?xml version="1.0"?>
<!--
  Lab-Volt (Festo) 5250 Servo Robot System: five revolute axes plus a two-pad gripper.

  Source of every number: docs in ../shared/labvolt5250.md (PathLab research notes). Tags as there:
  [H] high confidence, [M] medium, [EST] estimate, not sourced.

  Kinematics [H]: Lab-Volt's own RoboCIM 5250 model (standard D-H, metres)
      (a, d, alpha) = (0.003, 0.3835, 90deg) (0.361, 0, 0) (0.2278, 0, 0) (0, 0, 90deg) (0, 0.165, 0)
  rewritten here as REP-103 joint origins (x forward, z up). The zero pose is the arm stretched
  horizontally forward along +x: shoulder, elbow and pitch axes at height 0.3835 m, tool axis = +x.
  Joints 2-4 turn about -y so that positive angles raise the arm, as in RoboCIM. Mapping from RoboCIM's
  joint values theta1..theta5 (rad) to this file:
      q_base = theta1, q_shoulder = theta2, q_elbow = theta3, q_wrist_pitch = theta4 - pi/2, q_wrist_roll = theta5
  (RoboCIM's theta4 = 0 points the tool down, ours points it along the forearm.) The tests check this
  mapping against all 65 points stored in RoboCIM's 5250 workcell (tests/data/robocim_5250_points.tsv).
  The real controller reports shoulder/elbow/pitch relative to the ground; a driver converts with
      q_shoulder = phi_sh, q_elbow = phi_el - phi_sh, q_wrist_pitch = phi_wp - phi_el.

  Geometry: no CAD of the 5250 is public, so visual and collision shapes are primitives sized as envelopes
  of the real links [EST]. Two constraints fix them: the kinematic lengths above, and the paper's scenes,
  whose obstacles stand at >= ~0.15 m from the base axis at heights 0.11-0.43 m, so base and turret stay
  within r = 0.11 m of the base axis. At the zero pose only adjacent links (parent/child) touch or
  overlap; siblings and every other pair are separated. Collision shapes are one or two per link to keep
  a full validity check cheap; visuals use the same shapes so what is drawn is what is checked.

  Masses and inertias are [EST] (doc section 3: base 5 kg, turret 3, upper arm 2, forearm 1.2,
  wrist + gripper 0.6), computed as solid boxes/cylinders of the collision shapes. Efforts are [EST] and
  unused by PathLab (URDF requires the attribute).

  pathlab:acceleration (rad/s^2) is a PathLab extension attribute of <limit>; other URDF readers ignore
  it. Without it PathLab assumes 2 x velocity per second (full speed in 0.5 s). The values below are
  exactly that default, written out: no acceleration figure for the 5250 was found [EST].
-->
<robot name="labvolt5250" xmlns:pathlab="urn:pathlab:urdf">

  <!-- Colours are for display only (no reference photo in the sources). -->
  <material name="labvolt_dark"><color rgba="0.18 0.19 0.21 1.0"/></material>
  <material name="labvolt_grey"><color rgba="0.62 0.64 0.67 1.0"/></material>
  <material name="labvolt_blue"><color rgba="0.13 0.33 0.62 1.0"/></material>
  <material name="labvolt_orange"><color rgba="0.93 0.52 0.13 1.0"/></material>
  <material name="pad_black"><color rgba="0.05 0.05 0.05 1.0"/></material>

  <!-- Frame at the mounting surface, on the base axis. Base housing: r 0.11 m, 0.10 m high [EST]. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="5.0"/>
      <inertia ixx="0.01929" ixy="0" ixz="0" iyy="0.01929" iyz="0" izz="0.03025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.11" length="0.10"/></geometry>
      <material name="labvolt_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.11" length="0.10"/></geometry>
    </collision>
  </link>

  <!-- Base (waist), vertical axis. Limits: +-155 deg = the real arm's limit switches (LV, +-102266
       counts) [H], inside RoboCIM's +-160 deg. Velocity 90 deg/s [EST] (EMU's provisional 97.5 deg/s). -->
  <joint name="base" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.705260" upper="2.705260" velocity="1.570796" effort="20.0"
           pathlab:acceleration="3.141593"/>
  </joint>

  <!-- Turret: column r 0.075 m up to the shoulder housing (0.13 x 0.17 x 0.11 m around the shoulder
       axis; its corners reach r = 0.109 m) [EST]. -->
  <link name="turret">
    <inertial>
      <origin xyz="0 0 0.1678"/>
      <mass value="3.0"/>
      <inertia ixx="0.03436" ixy="0" ixz="0" iyy="0.03436" iyz="0" izz="0.00944"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.11"/>
      <geometry><cylinder radius="0.075" length="0.22"/></geometry>
      <material name="labvolt_grey"/>
    </visual>
    <visual>
      <origin xyz="0.003 0 0.2835"/>
      <geometry><box size="0.13 0.17 0.11"/></geometry>
      <material name="labvolt_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.11"/>
      <geometry><cylinder radius="0.075" length="0.22"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.003 0 0.2835"/>
      <geometry><box size="0.13 0.17 0.11"/></geometry>
    </collision>
  </link>

  <!-- Shoulder: 0.3835 m above the mounting surface, 3 mm radial offset (RoboCIM d1, a1) [H].
       Limits -30..+120 deg from horizontal: the newer LV limit-switch revision [M], which MOE's software
       limits (-29..+120) confirm; RoboCIM allows -40..+130. Velocity 90 deg/s [EST]. -->
  <joint name="shoulder" type="revolute">
    <parent link="turret"/>
    <child link="upper_arm"/>
    <origin xyz="0.003 0 0.2835" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.523599" upper="2.094395" velocity="1.570796" effort="20.0"
           pathlab:acceleration="3.141593"/>
  </joint>

  <!-- Upper arm, 0.361 m shoulder to elbow (RoboCIM a2) [H]; envelope 0.45 x 0.08 x 0.075 m [EST]. -->
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.18 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.00200" ixy="0" ixz="0" iyy="0.03469" iyz="0" izz="0.03482"/>
    </inertial>
    <visual>
      <origin xyz="0.18 0 0"/>
      <geometry><box size="0.45 0.08 0.075"/></geometry>
      <material name="labvolt_orange"/>
    </visual>
    <collision>
      <origin xyz="0.18 0 0"/>
      <geometry><box size="0.45 0.08 0.075"/></geometry>
    </collision>
  </link>

  <!-- Elbow, relative to the upper arm. Limits -130..+100 deg: RoboCIM's actuator limits [M]. Not the
       tighter -120 (MOE software) or -125 (LV software): Lab-Volt's own stored points reach -129.7 deg
       (points C8, D8), and the paper's low gripper-down targets near the base (e.g. r = 0.27 m,
       z = 0.13 m, pitch -90 deg) need about -128 deg. Velocity 90 deg/s [EST]. -->
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.361 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.268928" upper="1.745329" velocity="1.570796" effort="10.0"
           pathlab:acceleration="3.141593"/>
  </joint>

  <!-- Forearm, 0.2278 m elbow to wrist-pitch axis (RoboCIM a3) [H]; envelope 0.295 x 0.07 x 0.06 m,
       ending 32 mm past the pitch axis so the gripper clears it when pointing down [EST]. -->
  <link name="forearm">
    <inertial>
      <origin xyz="0.1125 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00085" ixy="0" ixz="0" iyy="0.00906" iyz="0" izz="0.00919"/>
    </inertial>
    <visual>
      <origin xyz="0.1125 0 0"/>
      <geometry><box size="0.295 0.07 0.06"/></geometry>
      <material name="labvolt_orange"/>
    </visual>
    <collision>
      <origin xyz="0.1125 0 0"/>
      <geometry><box size="0.295 0.07 0.06"/></geometry>
    </collision>
  </link>

  <!-- Wrist pitch, relative to the forearm (= RoboCIM theta4 - 90 deg). Limits +-100 deg: RoboCIM's
       theta4 range -10..+190 deg [M]. LV's newer software limits (-60..+85) are more conservative; a
       scene or driver can tighten them. Velocity 90 deg/s [EST]. -->
  <joint name="wrist_pitch" type="revolute">
    <parent link="forearm"/>
    <child link="wrist"/>
    <origin xyz="0.2278 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.745329" upper="1.745329" velocity="1.570796" effort="5.0"
           pathlab:acceleration="3.141593"/>
  </joint>

  <!-- Wrist housing around the pitch axis, reaching forward to the roll flange [EST]. -->
  <link name="wrist">
    <inertial>
      <origin xyz="0.0065 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.000203" ixy="0" ixz="0" iyy="0.000209" iyz="0" izz="0.000241"/>
    </inertial>
    <visual>
      <origin xyz="0.0065 0 0"/>
      <geometry><box size="0.077 0.075 0.064"/></geometry>
      <material name="labvolt_blue"/>
    </visual>
    <collision>
      <origin xyz="0.0065 0 0"/>
      <geometry><box size="0.077 0.075 0.064"/></geometry>
    </collision>
  </link>

  <!-- Wrist roll, about the tool axis, on the pitch axis (RoboCIM a4 = d4 = 0) [H]. LV: the roll turns
       continuously with a switch only at neutral; RoboCIM's range is -1800..+1800 raw units, which reads
       as tenths of a degree. Modelled as revolute +-180 deg [M], so the planner's state space is a plain
       bounded box and every orientation about the tool axis is reachable. Velocity 180 deg/s [EST]
       (EMU's provisional 177 deg/s). -->
  <joint name="wrist_roll" type="revolute">
    <parent link="wrist"/>
    <child link="roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.141593" upper="3.141593" velocity="3.141593" effort="2.0"
           pathlab:acceleration="6.283185"/>
  </joint>

  <!-- Roll flange, 45..60 mm from the pitch axis [EST]. -->
  <link name="roll_link">
    <inertial>
      <origin xyz="0.0525 0 0" rpy="0 1.570796 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.0000137" ixy="0" ixz="0" iyy="0.0000137" iyz="0" izz="0.0000256"/>
    </inertial>
    <visual>
      <origin xyz="0.0525 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.032" length="0.015"/></geometry>
      <material name="labvolt_dark"/>
    </visual>
    <collision>
      <origin xyz="0.0525 0 0" rpy="0 1.570796 0"/>
      <geometry><cylinder radius="0.032" length="0.015"/></geometry>
    </collision>
  </link>

  <!-- Gripper: the real one has two pads on a worm-driven 4-bar linkage with no limit switch (LV); its
       stroke is not documented (doc [EST] 0-60 mm). PathLab plans the 5 arm axes only, so the gripper is
       rigid here: body 60..110 mm from the pitch axis, fingers 110..180 mm, pads 32 mm apart [EST]. -->
  <joint name="gripper_mount" type="fixed">
    <parent link="roll_link"/>
    <child link="gripper_body"/>
    <origin xyz="0.06 0 0" rpy="0 0 0"/>
  </joint>

  <link name="gripper_body">
    <inertial>
      <origin xyz="0.025 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.000177" ixy="0" ixz="0" iyy="0.0000833" iyz="0" izz="0.000177"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0"/>
      <geometry><box size="0.05 0.09 0.05"/></geometry>
      <material name="labvolt_grey"/>
    </visual>
    <collision>
      <origin xyz="0.025 0 0"/>
      <geometry><box size="0.05 0.09 0.05"/></geometry>
    </collision>
  </link>

  <joint name="finger_left_mount" type="fixed">
    <parent link="gripper_body"/>
    <child link="finger_left"/>
    <origin xyz="0.05 0.022 0" rpy="0 0 0"/>
  </joint>

  <link name="finger_left">
    <inertial>
      <origin xyz="0.035 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00000435" ixy="0" ixz="0" iyy="0.0000242" iyz="0" izz="0.0000210"/>
    </inertial>
    <visual>
      <origin xyz="0.035 0 0"/>
      <geometry><box size="0.07 0.012 0.03"/></geometry>
      <material name="pad_black"/>
    </visual>
    <collision>
      <origin xyz="0.035 0 0"/>
      <geometry><box size="0.07 0.012 0.03"/></geometry>
    </collision>
  </link>

  <joint name="finger_right_mount" type="fixed">
    <parent link="gripper_body"/>
    <child link="finger_right"/>
    <origin xyz="0.05 -0.022 0" rpy="0 0 0"/>
  </joint>

  <link name="finger_right">
    <inertial>
      <origin xyz="0.035 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00000435" ixy="0" ixz="0" iyy="0.0000242" iyz="0" izz="0.0000210"/>
    </inertial>
    <visual>
      <origin xyz="0.035 0 0"/>
      <geometry><box size="0.07 0.012 0.03"/></geometry>
      <material name="pad_black"/>
    </visual>
    <collision>
      <origin xyz="0.035 0 0"/>
      <geometry><box size="0.07 0.012 0.03"/></geometry>
    </collision>
  </link>

  <!-- Tool centre point: 0.165 m from the pitch axis along the tool axis (RoboCIM d5, end-effector
       offset 0) [H], between the pads 15 mm from their tips. Frame: x = tool axis (approach),
       z = up at the zero pose. -->
  <joint name="tcp_mount" type="fixed">
    <parent link="roll_link"/>
    <child link="tcp"/>
    <origin xyz="0.165 0 0" rpy="0 0 0"/>
  </joint>

  <link name="tcp"/>

</robot>
