schema_version: rhtamp.v1
name: non_monotonic/6_cylinders
source: RH-TAMP authors' benchmark instance non_monotonic/6_cylinders.yaml; table
  and slot frames, sizes, goal and perturbation region from the reference README
domain: non_monotonic
robot:
  name: panda
  base:
    xyz: [0.0, 0.0, 0.0]
    rpy: [0.0, 0.0, 0.0]
surfaces:
- id: table
  kind: table
  pose:
    xyz: [0.3, 0.3, -0.03]
    rpy: [0.0, 0.0, 0.0]
  size: [1.3, 1.3, 0.05]
  slots:
  - id: surface_0
    pose:
      xyz: [0.8, -0.15, -0.004]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: surface_1
    pose:
      xyz: [0.8, 0.0, -0.004]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: surface_2
    pose:
      xyz: [0.8, 0.15, -0.004]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: surface_3
    pose:
      xyz: [0.9, -0.15, -0.004]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: surface_4
    pose:
      xyz: [0.9, 0.0, -0.004]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: surface_5
    pose:
      xyz: [0.9, 0.15, -0.004]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: surface_6
    pose:
      xyz: [-0.15, 0.9, -0.004]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: surface_7
    pose:
      xyz: [0.0, 0.9, -0.004]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: surface_8
    pose:
      xyz: [0.15, 0.9, -0.004]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: surface_9
    pose:
      xyz: [-0.15, 0.8, -0.004]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: surface_10
    pose:
      xyz: [0.0, 0.8, -0.004]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: surface_11
    pose:
      xyz: [0.15, 0.8, -0.004]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  placement_region: [0.3, 0.7, -0.3, 0.7]
  dock: null
objects:
- id: object_0
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.9, -0.15, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: blue
  mass: 0.05
- id: object_1
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.9, 0.0, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: blue
  mass: 0.05
- id: object_2
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.9, 0.15, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: blue
  mass: 0.05
- id: object_3
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [-0.15, 0.8, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: red
  mass: 0.05
- id: object_4
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.0, 0.8, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: red
  mass: 0.05
- id: object_5
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.15, 0.8, 0.096]
    rpy: [0.0, 0.0, 0.0]
  color: red
  mass: 0.05
goal:
  holding: null
  'on': {object_0: surface_6, object_1: surface_7, object_2: surface_8, object_3: surface_0,
    object_4: surface_1, object_5: surface_2}
perturbation:
  move_prob: 0.0
  move:
    kind: uniform_region
    offset: [0.02, 0.02]
    region: [0.3, 0.6, 0.3, 0.6]
  grasp_fail_prob: 0.0
  perception_noise: 0.0
  base_dock_noise: 0.0
