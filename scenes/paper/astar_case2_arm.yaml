# Paper, section 6, A* case 2, in the Lab-Volt 5250's workspace: the planar layout of astar_case2.yaml
# mapped onto the table in front of the arm with x = 200 mm + 4 mm * u and y = -200 mm + 4 mm * v (the 100-unit
# square becomes 400 mm x 400 mm, r = 200..632 mm from the base axis). Each wall becomes an upright box
# 8 mm thick (2 units), 200 mm tall, standing on the table, with square caps (length = segment + thickness).
# The tool moves at 100 mm above the table with the gripper pointing down at start and goal.
name: astar_case2_arm
description: "Paper A* case 2 in the 5250's workspace (mapping in the header comment)"
units: {length: mm, angle: deg}
robot: {urdf: ../robots/labvolt5250/labvolt5250.urdf, tool_link: tcp}
obstacles:
  - {name: obstacle1, box: {size: [168, 8, 200]}, position: [280, -80, 100], rpy: [0, 0, 90]}
  - {name: obstacle2, box: {size: [128, 8, 200]}, position: [340, -160, 100], rpy: [0, 0, 0]}
start: {tool: {position: [200, -200, 100], pitch: -90}}
goal: {tool: {position: [360, -80, 100], pitch: -90}}
