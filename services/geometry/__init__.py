"""The robotics library the services share: robot models (Pinocchio), coal collision
worlds, IK of the tool frame, grasps, pose conversions, and the time law of a
trajectory. Submodules are imported by name (`services.geometry.ik`), and this file
imports none of them, so a light user (`poses`, `timing`) loads neither Pinocchio nor
coal."""
