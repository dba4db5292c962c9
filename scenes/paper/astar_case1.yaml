# Paper, section 6, A* case 1, as a planar point robot. The paper gives no unit; its 10 x 10 grid figure
# spans 100 units, so one unit is taken as 1 cm (a 1 m x 1 m table). Obstacles are line segments, modelled
# as walls 2 units thick (square caps).
name: astar_case1
description: "Paper A* case 1: start (0,0), walls (20,40)-(40,20) and (20,50)-(60,50), target (70,60)"
units: {length: cm, angle: deg}
robot: {point: 2}
bounds: {min: [0, 0], max: [100, 100]}
obstacles:
  - {name: obstacle1, wall: {from: [20, 40], to: [40, 20], thickness: 2}}
  - {name: obstacle2, wall: {from: [20, 50], to: [60, 50], thickness: 2}}
start: {position: [0, 0]}
goal: {position: [70, 60]}
