# Paper, Table 2 ("three obstacles"): fourth-order Bezier curve P0..P4 for the Lab-Volt 5250.
# Obstacles are 40 mm cubes centred on P1..P3 (see bezier_case1.yaml for why); no frame offset is needed.
name: bezier_case2
description: "Paper Table 2: three obstacles, quartic Bezier curve (n = 4)"
units: {length: mm, angle: deg}
robot: {urdf: ../robots/labvolt5250/labvolt5250.urdf, tool_link: tcp}
obstacles:
  - {name: obstacle1, box: {size: [40, 40, 40]}, position: [180, 230, 330]}
  - {name: obstacle2, box: {size: [40, 40, 40]}, position: [330, 280, 230]}
  - {name: obstacle3, box: {size: [40, 40, 40]}, position: [330, 330, 430]}
# P0 is only 197 mm from the base axis: with the gripper straight down the elbow would need -146 deg
# (limit -130), so the start gives the position only and the IK picks the pitch nearest -90 deg that fits.
start: {tool: {position: [180, 80, 130]}}
goal: {tool: {position: [180, 380, 430], pitch: -90}}
bezier: {control_points: [[180, 80, 130], [180, 230, 330], [330, 280, 230], [330, 330, 430], [180, 380, 430]]}
