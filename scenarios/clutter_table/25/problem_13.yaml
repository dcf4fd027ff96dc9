schema_version: rhtamp.v1
name: clutter_table/25/problem_13
source: RH-TAMP authors' benchmark instance clutter_table/25/problem_13.yaml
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
    xyz: [0.479399, 0.233831, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_2
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.639156, -0.237102, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_3
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.432737, -0.295082, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_4
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.485333, -0.115684, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_5
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.607305, 0.0282634, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_6
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.410773, 0.259775, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_7
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.807759, -0.19243, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_8
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.453042, 0.0725543, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_9
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.877543, -0.164334, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_10
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.725652, -0.286981, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_11
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.56964, -0.220414, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_12
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.622155, -0.17556, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_13
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.748201, 0.0618652, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_14
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.448559, -0.195171, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_15
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.753969, -0.202445, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_16
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.491456, -0.24217, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_17
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.601788, 0.088051, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_18
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.850342, -0.0449262, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_19
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.689855, 0.129721, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_20
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.702204, -0.0554421, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_21
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.838211, 0.126294, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_22
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.41426, 0.198904, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_23
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.8683, 0.25476, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_24
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.760274, -0.0656354, 0.096]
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
