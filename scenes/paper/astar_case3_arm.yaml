# Paper, section 6, A* case 3, in the Lab-Volt 5250's workspace: the planar layout of astar_case3.yaml
# mapped onto the table in front of the arm with x = 200 mm + 4 mm * u and y = -200 mm + 4 mm * v (the 100-unit
# square becomes 400 mm x 400 mm, r = 200..632 mm from the base axis). Each wall becomes an upright box
# 8 mm thick (2 units), 200 mm tall, standing on the table, with square caps (length = segment + thickness).
# The tool moves at 100 mm above the table with the gripper pointing down at start and goal.
name: astar_case3_arm
description: "Paper A* case 3 in the 5250's workspace (mapping in the header comment)"
units: {length: mm, angle: deg}
robot: {urdf: ../robots/labvolt5250/labvolt5250.urdf, tool_link: tcp}
obstacles:
  - {name: obstacle1, box: {size: [223.407, 8, 200]}, position: [360, -60, 100], rpy: [0, 0, -68.199]}
start: {tool: {position: [200, -200, 100], pitch: -90}}
goal: {tool: {position: [440, -40, 100], pitch: -90}}
