schema_version: rhtamp.v1
name: sort_clutter/12_cylinders
source: sampled by rhtamp in the style of the authors' 8-cylinder instance (n=12,
  seed=12); tables and docks from the reference README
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
      xyz: [-0.14, 1.8, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: red_target_1
    pose:
      xyz: [0.0, 1.8, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: red_target_2
    pose:
      xyz: [0.14, 1.8, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: green_target_0
    pose:
      xyz: [-0.14, 1.95, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: green_target_1
    pose:
      xyz: [0.0, 1.95, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: green_target_2
    pose:
      xyz: [0.14, 1.95, 0.195]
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
      xyz: [-0.14, -1.8, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: blue_target_1
    pose:
      xyz: [0.0, -1.8, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: blue_target_2
    pose:
      xyz: [0.14, -1.8, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: yellow_target_0
    pose:
      xyz: [-0.14, -1.95, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: yellow_target_1
    pose:
      xyz: [0.0, -1.95, 0.195]
      rpy: [0.0, 0.0, 0.0]
    radius: 0.03
  - id: yellow_target_2
    pose:
      xyz: [0.14, -1.95, 0.195]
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
    xyz: [2.392371, 0.094484, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: red
  mass: 0.05
- id: red_1
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.449923, -0.21444, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: red
  mass: 0.05
- id: red_2
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.253258, -0.075147, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: red
  mass: 0.05
- id: green_0
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.332214, 0.186209, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: green_1
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.457178, 0.060874, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: green_2
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.29868, 0.243584, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: green
  mass: 0.05
- id: blue_0
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.267647, 0.191292, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: blue
  mass: 0.05
- id: blue_1
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.272383, 0.112167, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: blue
  mass: 0.05
- id: blue_2
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.3511, -0.057231, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: blue
  mass: 0.05
- id: yellow_0
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.502721, -0.288837, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: yellow
  mass: 0.05
- id: yellow_1
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.54614, 0.268028, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: yellow
  mass: 0.05
- id: yellow_2
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [2.428791, -0.013939, 0.296]
    rpy: [0.0, 0.0, 0.0]
  color: yellow
  mass: 0.05
goal:
  holding: null
  'on': {red_0: red_target_0, red_1: red_target_1, red_2: red_target_2, green_0: green_target_0,
    green_1: green_target_1, green_2: green_target_2, blue_0: blue_target_0, blue_1: blue_target_1,
    blue_2: blue_target_2, yellow_0: yellow_target_0, yellow_1: yellow_target_1, yellow_2: yellow_target_2}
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
