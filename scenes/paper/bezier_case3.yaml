# Paper, Table 3 ("four obstacles"): fifth-order Bezier curve P0..P5 for the Lab-Volt 5250.
# Obstacles are 40 mm cubes centred on P1..P4 (see bezier_case1.yaml for why); no frame offset is needed.
name: bezier_case3
description: "Paper Table 3: four obstacles, quintic Bezier curve (n = 5)"
units: {length: mm, angle: deg}
robot: {urdf: ../robots/labvolt5250/labvolt5250.urdf, tool_link: tcp}
obstacles:
  - {name: obstacle1, box: {size: [40, 40, 40]}, position: [80, 130, 230]}
  - {name: obstacle2, box: {size: [40, 40, 40]}, position: [230, 230, 330]}
  - {name: obstacle3, box: {size: [40, 40, 40]}, position: [330, 280, 380]}
  - {name: obstacle4, box: {size: [40, 40, 40]}, position: [130, 330, 280]}
start: {tool: {position: [330, 80, 110], pitch: -90}}
goal: {tool: {position: [230, 380, 255], pitch: -90}}
bezier: {control_points: [[330, 80, 110], [80, 130, 230], [230, 230, 330], [330, 280, 380], [130, 330, 280], [230, 380, 255]]}
