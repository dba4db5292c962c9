# Paper, section 6, A* case 2, as a planar point robot (units as in astar_case1.yaml).
name: astar_case2
description: "Paper A* case 2: start (0,0), walls (20,10)-(20,50) and (20,10)-(50,10), target (40,30)"
units: {length: cm, angle: deg}
robot: {point: 2}
bounds: {min: [0, 0], max: [100, 100]}
obstacles:
  - {name: obstacle1, wall: {from: [20, 10], to: [20, 50], thickness: 2}}
  - {name: obstacle2, wall: {from: [20, 10], to: [50, 10], thickness: 2}}
start: {position: [0, 0]}
goal: {position: [40, 30]}
