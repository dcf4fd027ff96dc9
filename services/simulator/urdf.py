"""The robot's URDF in a form PyBullet can load.

example-robot-data names its meshes `package://example-robot-data/...`; PyBullet does
not resolve ROS package URIs, so it loads a copy with absolute mesh paths, written once
per process (`services.common.robot_models`). The kinematics and link geometry stay
those of the URDF the planners read, so the simulated robot is the planned robot; for a
robot with a modelled gripper (the UR5) it is the very file the planners read.
"""

from __future__ import annotations

from pathlib import Path

from services.common.robot_models import resolved_urdf, urdf_path
from services.common.robots import RobotFacts
from services.common.urdf_xml import resolve_packages


def patched_urdf_text(robot: RobotFacts) -> str:
    return resolve_packages(urdf_path(robot).read_text())


def pybullet_urdf(robot: RobotFacts) -> Path:
    """The path of the patched URDF (written at the first call of this process)."""
    return resolved_urdf(robot)
