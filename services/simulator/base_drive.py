"""A mobile base in physics: the robot's base driven kinematically along a timed path,
its tray a heavy dynamic plate held to the base at every step with the base's velocity
(so what stands in it rides by friction, as on a real tray), the docking error at the
end of a drive, and the base pose perception reports.

Kinematic, not wheeled: the wheels are fixed joints of the model, and the planner's
path is followed exactly; the docking error then stands in for everything a real
base's tracking and localisation get wrong (docs/decisions/0037-mobile-manipulation.md).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pybullet
from pybullet_utils.bullet_client import BulletClient

from proto.messages import Trajectory
from proto.scene import Pose, Scene
from services.common.robots import MobileBase
from services.geometry.mobile import BasePose, floor_pose, plane_pose, tray_surface
from services.simulator.frames import Transform, to_transform
from services.simulator.physics import PhysicsParams

# Heavy enough that the cylinders standing in it barely push it off its pose.
TRAY_MASS = 20.0
# N: the constraint holding the tray to the base outweighs the tray and its load many
# times over.
TRAY_HOLD_FORCE = 5000.0
# A base eased onto a pose (the docking error after a path's end, or a path's start
# off where the base stands) moves for at least this long (s), and longer where its
# acceleration limits ask.
DOCK_SETTLE_S = 0.5
# Poses of an eased move (the steps between them are interpolated).
EASE_POINTS = 26
# A drive may exceed the base's rated speed by this factor before it is refused.
SPEED_MARGIN = 1.1


def check_drive(
    traj: Trajectory, base: MobileBase, start: BasePose
) -> tuple[np.ndarray, np.ndarray]:
    """`traj` (rows x, y, yaw) as arrays with unwrapped yaw, or ValueError naming the
    field: times increasing, values finite, within the base's speed, from where it is."""
    if len(traj.t) != len(traj.q) or len(traj.t) < 2:
        raise ValueError("drive: t and q need the same length, at least 2")
    if any(len(row) != 3 for row in traj.q):
        raise ValueError("drive.q: rows are (x, y, yaw)")
    t = np.asarray(traj.t, dtype=np.float64)
    q = np.asarray(traj.q, dtype=np.float64)
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(q))):
        raise ValueError("drive: t and q must be finite")
    if np.any(np.diff(t) <= 0):
        raise ValueError("drive.t: times must increase strictly")
    q[:, 2] = np.unwrap(q[:, 2])
    dt = np.diff(t)
    speed = np.linalg.norm(np.diff(q[:, :2], axis=0), axis=1) / dt
    yaw_rate = np.abs(np.diff(q[:, 2])) / dt
    too_fast = speed.max() > base.max_speed * SPEED_MARGIN
    if too_fast or yaw_rate.max() > base.max_yaw_rate * SPEED_MARGIN:
        raise ValueError("drive: faster than the base's speed or yaw rate limit")
    gap = math.dist(q[0, :2], start[:2])
    turn = abs(math.remainder(q[0, 2] - start[2], 2.0 * math.pi))
    if gap > 0.05 or turn > 0.1:
        raise ValueError(f"drive.q[0]: starts {gap:.3f} m / {turn:.3f} rad from where the base is")
    return t - t[0], q


class BaseDrive:
    """The mobile base of a `SimWorld` (a part of it, like `Perception`)."""

    physics: PhysicsParams
    scene: Scene
    _p: BulletClient
    _robot: int
    _step: Callable[[], None]

    def _init_base(self, base: MobileBase | None) -> None:
        self._mobile = base
        self._base_pose: BasePose = plane_pose(self.scene.robot.base)
        self._held_at: BasePose | None = None  # where _hold_base last put the base
        self._tray: int | None = None
        if base is None:
            return
        half = [v / 2.0 for v in base.tray_size]
        shape = self._p.createCollisionShape(pybullet.GEOM_BOX, halfExtents=half)
        pos, quat = self._tray_place()
        self._tray = int(self._p.createMultiBody(baseMass=TRAY_MASS, baseCollisionShapeIndex=shape,
                                                 basePosition=pos, baseOrientation=quat))
        # Held by a constraint the solver drives, so the plate moves with real velocities
        # and friction carries what stands in it (a teleported plate slides out from
        # under it).
        self._tray_hold = int(self._p.createConstraint(
            self._tray, -1, -1, -1, pybullet.JOINT_FIXED, [0, 0, 0], [0, 0, 0], pos, [0, 0, 0, 1],
            quat))
        self._hold_base()

    def _tray_place(self) -> Transform:
        """Where the tray's plate stands for the base's pose (the scene's tray surface)."""
        assert self._mobile is not None
        return to_transform(tray_surface(self._mobile, floor_pose(self._base_pose)).pose)

    @property
    def base_pose(self) -> BasePose:
        return self._base_pose

    def _hold_base(self) -> None:
        """Put the base and its tray where the base is, moving as the base moves (called
        before every physics step of a mobile world; a base standing still is left
        alone, as a fixed arm's is)."""
        if self._base_pose == self._held_at:
            return
        self._held_at = self._base_pose
        x, y, yaw = self._base_pose
        quat = pybullet.getQuaternionFromEuler([0.0, 0.0, yaw])
        self._p.resetBasePositionAndOrientation(self._robot, [x, y, 0.0], quat)
        if self._tray is None:
            return
        pos, orn = self._tray_place()
        self._p.changeConstraint(self._tray_hold, list(pos), orn, maxForce=TRAY_HOLD_FORCE)

    def _drive_to(self, poses: np.ndarray, times: np.ndarray) -> int:
        """Follow the timed base path; the steps taken."""
        dt = self.physics.dt
        n = max(1, math.ceil(times[-1] / dt - 1e-9))
        at = np.minimum(np.arange(n + 1) * dt, times[-1])
        track = np.column_stack([np.interp(at, times, poses[:, j]) for j in range(3)])
        for here in track[:-1]:
            self._base_pose = (float(here[0]), float(here[1]), float(here[2]))
            self._step()
        self._base_pose = (float(track[-1][0]), float(track[-1][1]), float(track[-1][2]))
        return n

    def _ease_to(self, goal: BasePose) -> int:
        """Move the base smoothly (a half cosine) from where it stands to `goal`, within
        its acceleration limits; the steps taken (none if it is there)."""
        assert self._mobile is not None
        x, y, yaw = self._base_pose
        start = np.array([x, y, yaw])
        end = np.array([goal[0], goal[1], yaw + math.remainder(goal[2] - yaw, 2.0 * math.pi)])
        distance = math.dist(start[:2], end[:2])
        turn = abs(end[2] - start[2])
        if distance < 1e-9 and turn < 1e-9:
            return 0
        # A half-cosine move of d over T peaks at d pi^2 / (2 T^2) acceleration.
        duration = max(
            DOCK_SETTLE_S,
            math.pi * math.sqrt(distance / (2.0 * self._mobile.max_acceleration)),
            math.pi * math.sqrt(turn / (2.0 * self._mobile.max_yaw_acceleration)),
        )
        k = np.linspace(0.0, 1.0, EASE_POINTS)
        ease = (1.0 - np.cos(math.pi * k)) / 2.0
        return self._drive_to(start + ease[:, None] * (end - start), k * duration)

    def _docked_pose(self, error: tuple[float, float, float]) -> BasePose:
        """The pose off where the base stands by `error` (base frame)."""
        x, y, yaw = self._base_pose
        dx, dy, dyaw = error
        c, s = math.cos(yaw), math.sin(yaw)
        return (x + dx * c - dy * s, y + dx * s + dy * c, yaw + dyaw)

    def base_frame_pose(self) -> Pose | None:
        """The base's exact pose (for viewers), None for a fixed arm."""
        return None if self._mobile is None else floor_pose(self._base_pose)

    def base_observed(self, noise: tuple[float, float, float]) -> Pose | None:
        if self._mobile is None:
            return None
        x, y, yaw = self._base_pose
        yaw = math.remainder(yaw + noise[2], 2.0 * math.pi)
        return floor_pose((x + noise[0], y + noise[1], yaw))
