schema_version: rhtamp.v1
name: clutter_table/30/problem_2
source: RH-TAMP authors' benchmark instance clutter_table/30/problem_2.yaml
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
    xyz: [0.511424, 0.0356892, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_2
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.652146, 0.209798, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_3
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.493094, -0.0232682, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_4
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.58633, -0.0196607, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_5
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.551754, 0.121523, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_6
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.489599, 0.197636, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_7
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.848433, 0.285412, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_8
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.881144, 0.0846136, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_9
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.608218, -0.095916, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_10
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.696925, -0.294721, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_11
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.823917, -0.0975101, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_12
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.411571, 0.115635, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_13
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.682215, -0.152405, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_14
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.820304, 0.153899, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_15
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.759337, -0.283922, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_16
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.508859, -0.245199, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_17
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.796936, 0.103937, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_18
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.724457, -0.112257, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_19
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.565881, 0.298897, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_20
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.895909, 0.148918, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_21
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.569151, -0.154719, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_22
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.621191, 0.259291, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_23
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.525467, -0.12587, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_24
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.891471, 0.200439, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_25
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.895824, -0.0469494, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_26
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.898848, -0.177813, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_27
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.438828, 0.0240647, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_28
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.714033, 0.0120227, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_29
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.68798, 0.103888, 0.096]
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
