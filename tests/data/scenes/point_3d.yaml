# A point robot in space, in metres and radians (the defaults, written out).
name: point_3d
units: {length: m, angle: rad}
robot: {point: 3}
bounds: {min: [-1, -1, 0], max: [1, 1, 1.5]}
obstacles:
  - {name: pillar, cylinder: {radius: 0.1, length: 1.5}, position: [0, 0, 0.75], rpy: [0, 0, 0.7853981633974483]}
start: {position: [-0.9, -0.9, 0.1]}
goal: {position: [0.9, 0.9, 1.4]}
planning: {time_limit: 1}
