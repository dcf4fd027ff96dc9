"""Where a mobile base stands to work at a station: poses facing one of the table's
sides, the arm's root nearest the leg's targets first, kept only where the whole
stowed robot stays clear of everything by the docking margin."""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from proto.scene import Pose, Scene, Surface
from services.geometry.footprint import FootprintChecker
from services.geometry.mobile import floor_pose, mobile_base
from services.geometry.robot import RobotModel


@dataclass(frozen=True)
class BasePoseOptions:
    # Candidates tried per drive before the drive's leg is given up.
    candidates: int = 12
    # Every robot part keeps this far (m) from a table or object at a candidate: the
    # base stops off its pose by the docking error (default 2 cm std dev per axis), and
    # a pose this clear survives 3 std devs of it; a drive itself keeps 3 cm.
    dock_clearance: float = 0.06
    # The front bumper's gap (m) to the table's edge: near enough that the arm's root
    # stands ~0.3 m from the edge and reaches ~0.6 m into the table.
    gap: tuple[float, float] = (0.07, 0.15)
    # Lateral spread (m, std dev) of candidates about the best spot along a side.
    lateral_sigma: float = 0.12
    # Candidates stay this far (m) inside the ends of the side they face.
    side_margin: float = 0.1


DEFAULT_BASE_OPTIONS = BasePoseOptions()


@dataclass(frozen=True)
class _Side:
    centre: tuple[float, float]
    along: tuple[float, float]  # unit vector along the edge
    outward: tuple[float, float]  # unit normal, away from the table
    half_length: float


def _sides(table: Surface) -> list[_Side]:
    cx, cy, _ = table.pose.xyz
    yaw = table.pose.rpy[2]
    ux, uy = math.cos(yaw), math.sin(yaw)  # the table's x axis
    vx, vy = -uy, ux
    hx, hy = table.size[0] / 2.0, table.size[1] / 2.0
    out = []
    for sign in (1.0, -1.0):
        out.append(_Side((cx + sign * hx * ux, cy + sign * hx * uy), (vx, vy),
                         (sign * ux, sign * uy), hy))
        out.append(_Side((cx + sign * hy * vx, cy + sign * hy * vy), (ux, uy),
                         (sign * vx, sign * vy), hx))
    return out


def base_candidates(
    robot: RobotModel,
    scene: Scene,
    station: str,
    targets: Sequence[tuple[float, float]],
    rng: np.random.Generator,
    options: BasePoseOptions = DEFAULT_BASE_OPTIONS,
) -> Iterator[Pose]:
    """Base poses for working at `station` on `targets` (points on the table; its
    centre when empty), best first, each clear by the docking margin."""
    base = mobile_base(scene)
    if base is None:
        raise ValueError(f"robot: {scene.robot.name!r} has no mobile base")
    table = scene.surface(station)
    aim = np.mean(np.array(targets), axis=0) if targets else np.array(table.pose.xyz[:2])
    checker = FootprintChecker(robot, scene, np.asarray(robot.home), options.dock_clearance)
    front = base.footprint[0] / 2.0
    mount = base.arm_mount[0]
    ranked = []
    for side in _sides(table):
        room = side.half_length - options.side_margin
        if room < 0.0:
            continue
        along = float(np.dot(aim - np.array(side.centre), side.along))
        best = float(np.clip(along, -room, room))
        gap = options.gap[0]
        # The arm's root in front of this side at the best spot, and its way to the aim.
        root = np.array(side.centre) + best * np.array(side.along) + (
            (front + gap - mount) * np.array(side.outward))
        ranked.append((float(np.linalg.norm(root - aim)), side, best, room))
    ranked.sort(key=lambda r: r[0])
    per_side = max(1, options.candidates // max(1, len(ranked)))
    for _, side, best, room in ranked:
        for k in range(per_side):
            offset = best if k == 0 else float(np.clip(
                best + rng.normal(0.0, options.lateral_sigma), -room, room))
            gap = options.gap[0] if k == 0 else float(rng.uniform(*options.gap))
            centre = (np.array(side.centre) + offset * np.array(side.along)
                      + (front + gap) * np.array(side.outward))
            yaw = math.atan2(-side.outward[1], -side.outward[0])
            pose = (float(centre[0]), float(centre[1]), yaw)
            if checker(pose):
                yield floor_pose(pose)
