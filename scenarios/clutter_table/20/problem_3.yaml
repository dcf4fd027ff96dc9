schema_version: rhtamp.v1
name: clutter_table/20/problem_3
source: RH-TAMP authors' benchmark instance clutter_table/20/problem_3.yaml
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
    xyz: [0.858354, -0.107185, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_2
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.735293, -0.17457, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_3
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.705459, -0.0448769, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_4
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.45708, 0.249598, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_5
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.833696, -0.00678013, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_6
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.454854, -0.22854, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_7
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.627867, -0.101812, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_8
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.842662, -0.186215, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_9
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.866716, 0.223103, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_10
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.624368, 0.0937719, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_11
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.609066, -0.195119, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_12
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.550656, -0.174392, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_13
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.406307, -0.0569568, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_14
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.79033, 0.257593, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_15
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.763215, -0.029252, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_16
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.469186, -0.0975913, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_17
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.526672, 0.146306, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_18
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.770616, -0.082168, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_19
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.831472, 0.0610195, 0.096]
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
