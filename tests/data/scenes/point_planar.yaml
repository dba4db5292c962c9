# A planar point robot (the A* cases of the paper are of this kind).
name: point_planar
units: {length: cm, angle: deg}
robot: {point: 2, radius: 0.5}
bounds: {min: [0, 0], max: [100, 100]}
obstacles:
  - {name: w1, wall: {from: [20, 40], to: [40, 20], thickness: 2}}
  - {name: block, box: {size: [10, 10, 10]}, position: [70, 70]}
start: {position: [0, 0]}
goal: {position: [70.5, 60]}
bezier: {control_points: [[0, 0], [50, 80], [70.5, 60]]}
