schema_version: rhtamp.v1
name: tests/knocked_over
source: hand-made for tests/e2e/test_solve.py - the goal object lies on its side, as a
  knocked-over cylinder does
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
    xyz: [0.55, 0.0, 0.011]
    rpy: [1.5707963267948966, 0.0, 0.4]
  color: red
  mass: 0.05
- id: object_1
  geometry: {shape: cylinder, radius: 0.015, height: 0.2}
  pose:
    xyz: [0.45, 0.15, 0.096]
    rpy: [0, 0, 0]
  color: green
  mass: 0.05
goal:
  holding: object_0
  'on': {}
