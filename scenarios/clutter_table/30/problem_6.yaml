schema_version: rhtamp.v1
name: clutter_table/30/problem_6
source: RH-TAMP authors' benchmark instance clutter_table/30/problem_6.yaml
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
    xyz: [0.440811, 0.0445416, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_2
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.795466, 0.0487709, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_3
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.414043, 0.144156, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_4
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.559398, 0.268406, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_5
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.792846, -0.266924, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_6
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.427293, -0.122948, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_7
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.666476, 0.264651, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_8
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.768636, 0.281936, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_9
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.465, 0.179178, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_10
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.857803, -0.125552, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_11
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.679356, 0.0966676, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_12
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.689723, -0.121777, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_13
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.53578, 0.0639026, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_14
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.63211, -0.0910131, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_15
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.430308, 0.271672, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_16
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.429267, -0.0723518, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_17
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.850065, 0.206535, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_18
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.868693, -0.28452, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_19
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.737608, 0.211795, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_20
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.558274, -0.159644, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_21
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.665482, 0.171399, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_22
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.623025, -0.2576, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_23
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.411727, 0.08575, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_24
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.839151, 0.0758729, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_25
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.544057, 0.164462, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_26
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.65152, -0.164701, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_27
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.799952, -0.193047, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_28
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.439245, -0.23013, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: object_29
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.606091, 0.0555574, 0.096]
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
