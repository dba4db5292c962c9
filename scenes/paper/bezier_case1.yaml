# Paper, Table 1 ("two obstacles"): third-order Bezier curve P0..P3 for the Lab-Volt 5250.
# Start and goal are the tool points P0 and P3 with the gripper pointing down. The paper approximates each
# obstacle by its bounding cube and gives only its position, so each "obstacle" column becomes a 40 mm cube
# centred on that control point (40 mm: a small part such as a chess piece, and the size that keeps every
# start and goal pose free). The paper's frame is used as is: every point lies in the 5250's workspace.
name: bezier_case1
description: "Paper Table 1: two obstacles, cubic Bezier curve (n = 3)"
units: {length: mm, angle: deg}
robot: {urdf: ../robots/labvolt5250/labvolt5250.urdf, tool_link: tcp}
obstacles:
  - {name: obstacle1, box: {size: [40, 40, 40]}, position: [302.5, 180, 180]}
  - {name: obstacle2, box: {size: [40, 40, 40]}, position: [162.5, 230, 130]}
start: {tool: {position: [262.5, 80, 130], pitch: -90}}
goal: {tool: {position: [362.5, 280, 280], pitch: -90}}
bezier: {control_points: [[262.5, 80, 130], [302.5, 180, 180], [162.5, 230, 130], [362.5, 280, 280]]}
