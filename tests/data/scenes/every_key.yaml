# Every key of the format at least once (block style on purpose: the loader must not care).
name: every_key
description: |
  A scene that uses every key.
  Second line, with "quotes" and a colon: here.
units:
  length: cm
  angle: deg
robot:
  urdf: robots/arm.urdf
  tool_link: gripper_tip
bounds:
  min: [-50, -50, 0]
  max: [50, 50, 80.5]
obstacles:
  - name: table
    box: {size: [100, 60, 2]}
    position: [0, 0, -1]
    color: [0.6, 0.4, 0.2]
  - name: "ball #1"
    sphere:
      radius: 2.5
    position: [10, -5, 7]
    color: [1, 0, 0, 0.5]
  - cylinder: {radius: 1, length: 30}       # no name: becomes obstacle3
    position: [-10, 10, 15]
    rpy: [90, 0, 12.5]
  - name: fence
    wall: {from: [-20, 30], to: [20, 30], thickness: 0.5, height: 40}
    position: [0, 0, 0]
    rpy: [0, 0, 5]
start: {joints: [0, 45, -30, 0, 0]}
goal: {tool: {position: [30, 20, 10], pitch: -90, roll: 15}}
bezier:
  control_points:
    - [10, 0, 10]
    - [20, 10, 30]
    - [30, 20, 10]
planning: {motion_resolution: 0.005, padding: 0.5, time_limit: 2.5, planner: RRTConnect, seed: 42}
