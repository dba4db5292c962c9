name: panda_table_reach
units: {length: m, angle: rad}
packages: [../robots]
robot: {urdf: package://moveit_resources_panda_description/urdf/panda.urdf, srdf: package://moveit_resources_panda_moveit_config/config/panda.srdf, group: panda_arm}
obstacles:
  - {name: table, box: {size: [0.7, 1.2, 0.04]}, position: [0.6, 0, -0.02]}
  - {name: divider, box: {size: [0.3, 0.04, 0.35]}, position: [0.55, 0, 0.175]}
start: {joints: [0.4993, 0.34, 0, -2.22, 0, 2.56, 0.785]}
goal: {joints: [-0.4993, 0.34, 0, -2.22, 0, 2.56, 0.785]}
