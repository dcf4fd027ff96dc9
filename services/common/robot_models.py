"""Robot description files generated from the facts in `services.common.robots`, and
which file each world loads (`urdf_path`, `srdf_path`, `resolved_urdf`).

The example-robot-data wheel ships the UR5 without a hand, so the gripper a
`ParallelGripper` describes (`services.common.gripper_model`) is appended to the arm's
URDF text, which is otherwise kept byte for byte; a robot on a mobile base is that arm
file set on the base (`services.common.mobile_model`). Mesh URIs (`package://...`) are
resolved to absolute paths, so Pinocchio/coal and PyBullet load the very same file; the
SRDF gets the added parts' never-colliding pairs appended the same way.
"""

from __future__ import annotations

import functools
import xml.etree.ElementTree as ET
from pathlib import Path

from services.common import mobile_model
from services.common.gripper_model import gripper_elements, gripper_of, gripper_srdf_pairs
from services.common.robots import RobotFacts, robots_share_dir
from services.common.urdf_xml import append_before_end, cached_file, indented, resolve_packages


def combined_urdf_text(facts: RobotFacts) -> str:
    """The arm's URDF (from the wheel) with the gripper appended, meshes resolved."""
    g = gripper_of(facts)
    arm_path = robots_share_dir() / facts.urdf
    arm_text = arm_path.read_text()
    arm = ET.fromstring(arm_text)
    if arm.find(f"link[@name='{g.mount_link}']") is None:
        raise ValueError(f"robot {facts.name}: mount link {g.mount_link!r} is not in {arm_path}")
    comment = (
        f"  <!-- Gripper added by rhtamp from services/common/robots.py: tool frame "
        f"{facts.tool_frame} is {g.tcp_offset:.3f} m out of {g.mount_link}. -->\n"
    )
    addition = comment + indented(gripper_elements(facts, g.mount_link))
    return resolve_packages(append_before_end(arm_text, addition, str(arm_path)))


def combined_srdf_text(facts: RobotFacts) -> str:
    """The arm's SRDF with the pairs the gripper's own parts cannot collide in."""
    arm = ET.fromstring((robots_share_dir() / facts.urdf).read_text())
    srdf_path = robots_share_dir() / facts.srdf
    elements = gripper_srdf_pairs(facts, arm)
    return append_before_end(srdf_path.read_text(), indented(elements), str(srdf_path))


def robot_urdf_text(facts: RobotFacts) -> str:
    """The generated URDF of `facts`: arm + gripper, on its mobile base if it has one."""
    arm = combined_urdf_text(facts)
    return arm if facts.mobile is None else mobile_model.mobile_urdf_text(facts, arm)


def robot_srdf_text(facts: RobotFacts) -> str:
    arm = combined_srdf_text(facts)
    if facts.mobile is None:
        return arm
    return mobile_model.mobile_srdf_text(facts, arm, robot_urdf_text(facts))


@functools.cache
def combined_urdf(facts: RobotFacts) -> Path:
    """The generated URDF's path (written at the first call of this process)."""
    return cached_file(facts.name, ".urdf", robot_urdf_text(facts))


@functools.cache
def combined_srdf(facts: RobotFacts) -> Path:
    return cached_file(facts.name, ".srdf", robot_srdf_text(facts))


def urdf_path(facts: RobotFacts) -> Path:
    """The URDF every world loads: the wheel's own file, or the generated file
    (absolute mesh paths) for a robot with a modelled gripper."""
    if facts.gripper is None:
        return robots_share_dir() / facts.urdf
    return combined_urdf(facts)


def srdf_path(facts: RobotFacts) -> Path:
    if facts.gripper is None:
        return robots_share_dir() / facts.srdf
    return combined_srdf(facts)


@functools.cache
def resolved_urdf(facts: RobotFacts) -> Path:
    """A URDF of `facts` with absolute mesh paths (what PyBullet needs): the generated
    file itself for a robot with a modelled gripper, else a patched copy of the wheel's."""
    if facts.gripper is not None:
        return combined_urdf(facts)
    return cached_file(facts.name, ".urdf", resolve_packages(urdf_path(facts).read_text()))
