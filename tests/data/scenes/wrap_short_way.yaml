# A continuous base joint turning from 3.0 rad to -3.0 rad: 0.283 rad through +-pi (the arm pointing along -x),
# not 6.0 rad through 0, where the box stands in the way (tests/core/test_continuous_joints.cpp).
name: wrap_short_way
robot: {urdf: ../robots/wrap4.urdf, tool_link: tcp}
obstacles:
  - {name: post, box: {size: [0.2, 0.2, 0.6]}, position: [0.5, 0, 0.3]}
start: {joints: [3.0, -0.3, 0.6, -0.3]}
goal: {joints: [-3.0, -0.3, 0.6, -0.3]}
