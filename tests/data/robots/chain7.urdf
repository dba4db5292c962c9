<?xml version="1.0"?>
<!--
  chain7: a seven-joint test arm in the layout of KUKA's LBR iiwa (tests/core/test_pose_goals.cpp). Written for
  PathLab; made-up dimensions, primitives only. Every joint origin lies on the link's z axis, so the tool pose
  is the product
      T(q) = Tz(0.10) Rz(q1) Tz(0.24) Ry(q2) Tz(0.20) Rz(q3) Tz(0.20) Ry(q4) Tz(0.20) Rz(q5) Tz(0.20) Ry(q6)
             Tz(0.10) Rz(q7) Tz(0.06)
  which the test computes by hand: shoulder (joints 2) at 0.34 m, elbow (4) 0.40 m above it, wrist (6) 0.40 m
  above that, tool point 0.16 m beyond the wrist centre; 1.30 m up at the zero pose.
-->
<robot name="chain7">
  <link name="base_link">
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.08" length="0.1"/></geometry></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.08" length="0.1"/></geometry></collision>
  </link>
  <joint name="a1" type="revolute">
    <parent link="base_link"/><child link="link1"/><origin xyz="0 0 0.10"/><axis xyz="0 0 1"/>
    <limit lower="-2.967" upper="2.967" velocity="1.5" effort="10"/>
  </joint>
  <link name="link1">
    <visual><origin xyz="0 0 0.12"/><geometry><cylinder radius="0.06" length="0.18"/></geometry></visual>
    <collision><origin xyz="0 0 0.12"/><geometry><cylinder radius="0.06" length="0.18"/></geometry></collision>
  </link>
  <joint name="a2" type="revolute">
    <parent link="link1"/><child link="link2"/><origin xyz="0 0 0.24"/><axis xyz="0 1 0"/>
    <limit lower="-2.094" upper="2.094" velocity="1.5" effort="10"/>
  </joint>
  <link name="link2">
    <visual><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.055" length="0.12"/></geometry></visual>
    <collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.055" length="0.12"/></geometry></collision>
  </link>
  <joint name="a3" type="revolute">
    <parent link="link2"/><child link="link3"/><origin xyz="0 0 0.20"/><axis xyz="0 0 1"/>
    <limit lower="-2.967" upper="2.967" velocity="1.5" effort="10"/>
  </joint>
  <link name="link3">
    <visual><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.05" length="0.12"/></geometry></visual>
    <collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.05" length="0.12"/></geometry></collision>
  </link>
  <joint name="a4" type="revolute">
    <parent link="link3"/><child link="link4"/><origin xyz="0 0 0.20"/><axis xyz="0 1 0"/>
    <limit lower="-2.094" upper="2.094" velocity="1.5" effort="10"/>
  </joint>
  <link name="link4">
    <visual><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.05" length="0.12"/></geometry></visual>
    <collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.05" length="0.12"/></geometry></collision>
  </link>
  <joint name="a5" type="revolute">
    <parent link="link4"/><child link="link5"/><origin xyz="0 0 0.20"/><axis xyz="0 0 1"/>
    <limit lower="-2.967" upper="2.967" velocity="1.5" effort="10"/>
  </joint>
  <link name="link5">
    <visual><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.045" length="0.12"/></geometry></visual>
    <collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.045" length="0.12"/></geometry></collision>
  </link>
  <joint name="a6" type="revolute">
    <parent link="link5"/><child link="link6"/><origin xyz="0 0 0.20"/><axis xyz="0 1 0"/>
    <limit lower="-2.094" upper="2.094" velocity="1.5" effort="10"/>
  </joint>
  <link name="link6">
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.04" length="0.04"/></geometry></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.04" length="0.04"/></geometry></collision>
  </link>
  <joint name="a7" type="revolute">
    <parent link="link6"/><child link="link7"/><origin xyz="0 0 0.10"/><axis xyz="0 0 1"/>
    <limit lower="-3.054" upper="3.054" velocity="2.0" effort="10"/>
  </joint>
  <link name="link7">
    <visual><origin xyz="0 0 0.03"/><geometry><box size="0.04 0.12 0.02"/></geometry></visual>
    <collision><origin xyz="0 0 0.03"/><geometry><box size="0.04 0.12 0.02"/></geometry></collision>
  </link>
  <joint name="tcp_joint" type="fixed">
    <parent link="link7"/><child link="tcp"/><origin xyz="0 0 0.06"/>
  </joint>
  <link name="tcp"/>
</robot>
