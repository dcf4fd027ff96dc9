schema_version: rhtamp.v1
name: clutter_table/20/problem_5
source: RH-TAMP authors' benchmark instance clutter_table/20/problem_5.yaml
domain: clutter
robot:
  name: panda
  base:
    xyz: [0.0, 0.0, 0.0]
    rpy: [0.0, 0.0, 0.0]
surfaces:
- id: table
  kind: table
  pose:
    xyz: [0.3, 0.0, -0.03]
    rpy: [0.0, 0.0, 0.0]
  size: [1.3, 0.75, 0.05]
  slots: []
  placement_region: [0.25, 0.92, -0.35, 0.35]
  dock: null
objects:
- id: object_0
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.65, 0.0, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: red
  mass: 0.05
- id: object_1
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.680058, -0.0814999, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_2
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.899208, 0.284328, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_3
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.4215, 0.21997, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_4
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.532048, 0.28462, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_5
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.89408, -0.121107, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_6
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.723482, -0.0163446, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_7
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.840031, -0.0534964, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_8
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.463787, -0.242763, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_9
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.542857, -0.119644, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_10
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.629829, 0.239854, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_11
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.682192, 0.22524, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_12
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.456162, -0.163485, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_13
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.747544, -0.28013, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_14
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.550099, 0.116102, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_15
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.403499, -0.0940817, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_16
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.68006, -0.137344, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_17
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.558782, 0.0289682, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_18
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.684624, 0.278717, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_19
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.41052, 0.158644, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
goal:
  holding: object_0
  'on': {}
perturbation:
  move_prob: 0.0
  move:
    kind: offset_from_initial
    offset: [0.02, 0.02]
    region: null
  grasp_fail_prob: 0.0
  perception_noise: 0.0
  base_dock_noise: 0.0
