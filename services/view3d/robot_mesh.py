"""The robots as viser draws them: the same generated URDF that planning and physics
load (services.common.robot_models), read once per process with its meshes, and the
mapping from a frame's arm and finger positions to the URDF's actuated joints."""

from __future__ import annotations

import functools
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from services.common.robot_models import resolved_urdf
from services.common.robots import robot_facts

if TYPE_CHECKING:
    import yourdfpy


@functools.lru_cache(maxsize=8)
def robot_urdf(name: str) -> yourdfpy.URDF:
    """The robot `name`'s URDF with its visual meshes (shared: viser only reads it)."""
    import yourdfpy  # a second of import: only processes that draw pay it

    return yourdfpy.URDF.load(resolved_urdf(robot_facts(name)), build_scene_graph=True)


def joint_configuration(
    name: str, actuated: Sequence[str], q: Sequence[float], fingers: Sequence[float]
) -> np.ndarray:
    """Values for the URDF's `actuated` joints, in their order, from a frame's arm
    positions `q` (the facts' arm joints) and `fingers` (the facts' finger joints);
    a joint the frame does not give stays at 0."""
    facts = robot_facts(name)
    known = dict(zip(facts.arm_joints, q, strict=False))
    known.update(zip(facts.finger_joints, fingers, strict=False))
    return np.array([float(known.get(joint, 0.0)) for joint in actuated])
