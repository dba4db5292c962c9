# chain7 on a table, reaching from one side of a block to the other with the tool pointing down: pose goals for a
# non-5250 arm (tests/core/test_pose_goals.cpp). Made up for PathLab.
name: chain7_table
robot: {urdf: ../robots/chain7.urdf, tool_link: tcp}
obstacles:
  - {name: table, box: {size: [1.6, 1.6, 0.04]}, position: [0, 0, -0.03]}
  - {name: block, box: {size: [0.2, 0.2, 0.3]}, position: [0.5, 0, 0.15]}
start: {tool: {position: [0.45, -0.35, 0.25], orientation: {rpy: [3.141592653589793, 0, 0]}}}
goal: {tool: {position: [0.45, 0.35, 0.25], orientation: {rpy: [3.141592653589793, 0, 0]}}}
