# The scene-file example of issue 2, verbatim.
name: bezier_case1
units: {length: mm, angle: deg}          # or m / rad; the core works in metres and radians
robot: {urdf: ../robots/labvolt5250/labvolt5250.urdf, tool_link: tcp}   # path relative to the scene file
# robot: {point: 2}  with  bounds: {min: [0, 0], max: [100, 100]}  for a planar point robot (also point: 3)
obstacles:
  - {name: obstacle1, box: {size: [40, 40, 40]}, position: [302.5, 180, 180]}
  - {name: ball, sphere: {radius: 25}, position: [200, 150, 100]}
  - {name: post, cylinder: {radius: 10, length: 200}, position: [100, 300, 100], rpy: [0, 0, 0]}
  - {name: wall1, wall: {from: [20, 40], to: [40, 20], thickness: 2}}    # planar scenes
start: {tool: {position: [262.5, 80, 130], pitch: -90}}    # or {joints: [0, 45, -30, 0, 0]}
goal:  {tool: {position: [362.5, 280, 280], pitch: -90}}
bezier: {control_points: [[262.5, 80, 130], [302.5, 180, 180], [162.5, 230, 130], [362.5, 280, 280]]}
