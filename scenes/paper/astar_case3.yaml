# Paper, section 6, A* case 3, as a planar point robot (units as in astar_case1.yaml).
name: astar_case3
description: "Paper A* case 3: start (0,0), wall (30,60)-(50,10), target (60,40)"
units: {length: cm, angle: deg}
robot: {point: 2}
bounds: {min: [0, 0], max: [100, 100]}
obstacles:
  - {name: obstacle1, wall: {from: [30, 60], to: [50, 10], thickness: 2}}
start: {position: [0, 0]}
goal: {position: [60, 40]}
