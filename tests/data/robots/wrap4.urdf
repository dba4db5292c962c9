<?xml version="1.0"?>
<!--
  wrap4: a four-joint test arm whose base joint is continuous (tests/core/test_continuous_joints.cpp).
  Written for PathLab; made-up dimensions, primitives only. Zero pose: the arm stretched horizontally along +x
  at 0.2 m, tool point 0.75 m out. The yaw joint has no limits, so 3.0 rad to -3.0 rad is a turn of 0.283 rad
  through +-pi (the arm pointing along -x), not 6.0 rad through 0.
-->
<robot name="wrap4">
  <link name="base_link">
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.08" length="0.1"/></geometry></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.08" length="0.1"/></geometry></collision>
  </link>
  <joint name="yaw" type="continuous">
    <parent link="base_link"/><child link="column"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit velocity="1.0" effort="10"/>
  </joint>
  <link name="column">
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.05" length="0.1"/></geometry></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.05" length="0.1"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="column"/><child link="upper_arm"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 -1 0"/>
    <limit lower="-1.5" upper="1.5" velocity="1.0" effort="10"/>
  </joint>
  <link name="upper_arm">
    <visual><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.06 0.06"/></geometry></visual>
    <collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.06 0.06"/></geometry></collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/>
    <origin xyz="0.3 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.5" upper="2.5" velocity="1.0" effort="10"/>
  </joint>
  <link name="forearm">
    <visual><origin xyz="0.125 0 0"/><geometry><box size="0.25 0.05 0.05"/></geometry></visual>
    <collision><origin xyz="0.125 0 0"/><geometry><box size="0.25 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="forearm"/><child link="hand"/>
    <origin xyz="0.25 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.0" upper="2.0" velocity="1.0" effort="10"/>
  </joint>
  <link name="hand">
    <visual><origin xyz="0.1 0 0"/><geometry><box size="0.2 0.04 0.04"/></geometry></visual>
    <collision><origin xyz="0.1 0 0"/><geometry><box size="0.2 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="tcp_joint" type="fixed">
    <parent link="hand"/><child link="tcp"/><origin xyz="0.2 0 0"/>
  </joint>
  <link name="tcp"/>
</robot>
