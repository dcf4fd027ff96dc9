schema_version: rhtamp.v1
name: sort_clutter/4_cylinders
source: sampled by rhtamp in the style of the authors' 8-cylinder instance (n=4, seed=4);
  tables and docks from the reference README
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
      xyz: [0.0, 1.8, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: green_target_0
    pose:
      xyz: [0.0, 1.95, 0.195]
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
      xyz: [0.0, -1.8, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: yellow_target_0
    pose:
      xyz: [0.0, -1.95, 0.195]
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
    xyz: [2.320814, -0.2381, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: red
  mass: 0.05
- id: green_0
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.269955, -0.059045, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: blue_0
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.525387, 0.180271, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: blue
  mass: 0.05
- id: yellow_0
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.479549, -0.166843, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: yellow
  mass: 0.05
goal:
  holding: null
  'on': {red_0: red_target_0, green_0: green_target_0, blue_0: blue_target_0, yellow_0: yellow_target_0}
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
