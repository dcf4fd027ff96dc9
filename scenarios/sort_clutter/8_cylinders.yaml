schema_version: rhtamp.v1
name: sort_clutter/8_cylinders
source: RH-TAMP authors' benchmark instance sort_clutter/final.yaml; tables, docks
  and frames from the reference README
domain: sort_clutter
robot:
  name: husky_ur5
  base:
    xyz: [0.0, 0.0, 0.0]
    rpy: [0.0, 0.0, 0.0]
surfaces:
- id: table_1
  kind: table
  pose:
    xyz: [0.0, 2.0, 0.095]
    rpy: [0.0, 0.0, 0.0]
  size: [1.2, 0.8, 0.2]
  slots:
  - id: red_target_0
    pose:
      xyz: [0.07, 1.8, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: red_target_1
    pose:
      xyz: [-0.07, 1.8, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: green_target_0
    pose:
      xyz: [0.07, 1.95, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: green_target_1
    pose:
      xyz: [-0.07, 1.95, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  placement_region: null
  dock:
    xyz: [0.0, 0.9, 0.0]
    rpy: [0.0, 0.0, 1.570796]
- id: table_2
  kind: table
  pose:
    xyz: [0.0, -2.0, 0.095]
    rpy: [0.0, 0.0, 0.0]
  size: [1.2, 0.8, 0.2]
  slots:
  - id: blue_target_0
    pose:
      xyz: [0.07, -1.8, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: blue_target_1
    pose:
      xyz: [-0.07, -1.8, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: yellow_target_0
    pose:
      xyz: [0.07, -1.95, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: yellow_target_1
    pose:
      xyz: [-0.07, -1.95, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  placement_region: null
  dock:
    xyz: [0.0, -0.9, 0.0]
    rpy: [0.0, 0.0, -1.570796]
- id: table_3
  kind: table
  pose:
    xyz: [2.5, 0.0, 0.095]
    rpy: [0.0, 0.0, 0.0]
  size: [0.8, 1.2, 0.2]
  slots: []
  placement_region: null
  dock:
    xyz: [1.55, 0.0, 0.0]
    rpy: [0.0, 0.0, 0.0]
objects:
- id: red_0
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.3, -0.2, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: red
  mass: 0.05
- id: red_1
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.43, -0.05, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: red
  mass: 0.05
- id: green_0
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.28, 0.15, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: green_1
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.45, -0.23, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: blue_0
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.37, 0.2, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: blue
  mass: 0.05
- id: blue_1
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.49, 0.07, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: blue
  mass: 0.05
- id: yellow_0
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.52, -0.12, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: yellow
  mass: 0.05
- id: yellow_1
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.31, 0.01, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: yellow
  mass: 0.05
goal:
  holding: null
  'on': {red_0: red_target_0, red_1: red_target_1, green_0: green_target_0, green_1: green_target_1,
    blue_0: blue_target_0, blue_1: blue_target_1, yellow_0: yellow_target_0, yellow_1: yellow_target_1}
perturbation:
  move_prob: 0.2
  move:
    kind: uniform_region
    offset: [0.02, 0.02]
    region: [2.25, 2.55, -0.3, 0.3]
    from_region_only: true
  grasp_fail_prob: 0.0
  perception_noise: 0.0
  base_dock_noise: 0.02
