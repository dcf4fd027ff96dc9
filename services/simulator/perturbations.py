"""How a simulated world changes without being asked: objects moved by someone else,
grasps that fail, and noisy perception (the scene's `PerturbationModel`).

Every draw comes from generators owned by the world and derived from its seed, never
from global state, so the same seed and the same commands give the same changes. Each
kind of change has its own stream: how often the world is observed (noise draws) does
not shift which object moves next or which grasp fails.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet
from pybullet_utils.bullet_client import BulletClient

from proto.scene import Box, MovableObject, PerturbationModel, Pose, Scene

# Spawn key that sets these streams apart from any other use of the world's seed.
_STREAM_KEY = 0x50455254  # "PERT"
# Yaw errors of a base (docking, perception) in radians per metre of its position error:
# a turn that moves the bumpers' corners, 0.5 m out, as far as the error moves the centre.
YAW_PER_METRE = 2.0

# Free space demanded around a moved object (m). A spot in a region is chosen among
# free ones with a clear centimetre, so the moved object is not left touching (and
# jostled by) a neighbour; an offset move goes where the model says, and only a real
# overlap with another object or the arm cancels it, as bodies cannot interpenetrate.
REGION_CLEARANCE = 0.01
OFFSET_CLEARANCE = 0.001
REGION_ATTEMPTS = 50

# A moved object is set down this far above its support and falls the rest, as
# scenario poses are.
DROP_HEIGHT = 0.001

# A failing grasp: the fingers stall this far (m) short of the object and never touch
# it, as a hand does whose object sits off-centre or whose motor faults. A weak grip
# that lets the object slip was tried first, but after the 5 cm lift of a pick the
# pads still straddle a 20 cm cylinder left standing, so the object would count as
# held while it stays on the table.
STALL_GAP = 0.004
GRASP_FAILURE = "the fingers stalled short of it and never closed on it"


@dataclass(frozen=True)
class MoveOutcome:
    """One object moved by the world: where from, where to (world x, y)."""

    object_id: str
    before: tuple[float, float]
    after: tuple[float, float]

    def describe(self) -> str:
        (x0, y0), (x1, y1) = self.before, self.after
        return f"{self.object_id} moved from ({x0:.3f}, {y0:.3f}) to ({x1:.3f}, {y1:.3f})"


def half_height(obj: MovableObject) -> float:
    g = obj.geometry
    return g.size[2] / 2.0 if isinstance(g, Box) else g.height / 2.0


def support_top(scene: Scene, x: float, y: float) -> float | None:
    """The highest surface top under (x, y), if any surface is there."""
    tops = [
        s.top_z()
        for s in scene.surfaces
        if abs(x - s.pose.xyz[0]) <= s.size[0] / 2.0 and abs(y - s.pose.xyz[1]) <= s.size[1] / 2.0
    ]
    return max(tops) if tops else None


def _upright(rpy: tuple[float, float, float]) -> tuple[float, float, float]:
    return (0.0, 0.0, rpy[2])


class Perturber:
    """The perturbation model of one world and its random streams."""

    def __init__(self, model: PerturbationModel, seed: int) -> None:
        if model.move.kind == "uniform_region" and model.move_prob > 0:
            region = model.move.region
            if region is None:
                raise ValueError("perturbation.move.region: needed for kind uniform_region")
            if not (region[0] < region[1] and region[2] < region[3]):
                raise ValueError("perturbation.move.region: give x0 < x1 and y0 < y1")
        self.model = model
        root = np.random.SeedSequence([seed % (1 << 64), _STREAM_KEY])
        # Children are keyed by their index: the first three streams are the same
        # whether or not the base's streams follow them.
        move, grasp, noise, dock, base_noise = root.spawn(5)
        self._move_rng = np.random.default_rng(move)
        self._grasp_rng = np.random.default_rng(grasp)
        self._noise_rng = np.random.default_rng(noise)
        self._dock_rng = np.random.default_rng(dock)
        self._base_noise_rng = np.random.default_rng(base_noise)

    # ------------------------------------------------------------------ grasps

    def grasp_fails(self) -> bool:
        """Whether the grasp now closing fails (one draw per close)."""
        p = self.model.grasp_fail_prob
        if p <= 0.0:
            return False
        return bool(self._grasp_rng.random() < p)

    # ------------------------------------------------------------------ perception

    def noisy(self, poses: dict[str, Pose]) -> dict[str, Pose]:
        """`poses` as perception reports them: Gaussian noise on x and y."""
        std = self.model.perception_noise
        if std <= 0.0:
            return poses
        out = {}
        # Sorted, so the draws do not depend on dict order.
        for oid in sorted(poses):
            pose = poses[oid]
            dx, dy = self._noise_rng.normal(0.0, std, 2)
            x, y, z = pose.xyz
            out[oid] = Pose(xyz=(x + float(dx), y + float(dy), z), rpy=pose.rpy)
        return {oid: out[oid] for oid in poses}

    # ------------------------------------------------------------------ the base

    def dock_error(self) -> tuple[float, float, float]:
        """Where a drive stops off its planned pose: x, y (m, base frame), yaw (rad)."""
        return _base_error(self._dock_rng, self.model.base_dock_noise)

    def base_noise(self) -> tuple[float, float, float]:
        """Perception's error on the base pose (the same size as on objects)."""
        return _base_error(self._base_noise_rng, self.model.perception_noise)

    # ------------------------------------------------------------------ moves

    def move_after_action(
        self,
        p: BulletClient,
        scene: Scene,
        bodies: dict[str, int],
        obstacles: list[int],
        held: str | None,
        riding: set[str] | None = None,
    ) -> MoveOutcome | None:
        """Maybe move one object not in the hand nor in the tray (`riding`), teleported
        upright, at rest.

        `bodies` are the objects' bodies by id, `obstacles` other bodies a moved object
        must keep clear of (the robot). The caller lets the world settle afterwards.
        """
        prob = self.model.move_prob
        if prob <= 0.0 or self._move_rng.random() >= prob:
            return None
        riding = riding or set()
        candidates = [o.id for o in scene.objects
                      if o.id != held and o.id in bodies and o.id not in riding]
        move = self.model.move
        if move.kind == "uniform_region" and move.from_region_only and move.region is not None:
            # Only what still stands in the region changes (a clutter that is shuffled,
            # not the objects already taken from it).
            x0, x1, y0, y1 = move.region
            inside = []
            for oid in candidates:
                (x, y, _), _ = p.getBasePositionAndOrientation(bodies[oid])
                if x0 <= x <= x1 and y0 <= y <= y1:
                    inside.append(oid)
            candidates = inside
        if not candidates:
            return None
        obj = scene.object(candidates[int(self._move_rng.integers(len(candidates)))])
        body = bodies[obj.id]
        others = [b for oid, b in bodies.items() if oid != obj.id] + obstacles
        pos, quat = p.getBasePositionAndOrientation(body)
        lin, ang = p.getBaseVelocity(body)
        before = (float(pos[0]), float(pos[1]))
        rpy = _upright(obj.pose.rpy)
        spots: list[tuple[float, float, float]] = []
        if move.kind == "offset_from_initial":
            x, y, z = obj.pose.xyz
            spots.append((x + move.offset[0], y + move.offset[1], z))
            clearance = OFFSET_CLEARANCE
        else:
            assert move.region is not None  # checked in __init__
            x0, x1, y0, y1 = move.region
            for _ in range(REGION_ATTEMPTS):
                x, y = float(self._move_rng.uniform(x0, x1)), float(self._move_rng.uniform(y0, y1))
                top = support_top(scene, x, y)
                if top is not None:
                    spots.append((x, y, top + half_height(obj) + DROP_HEIGHT))
            clearance = REGION_CLEARANCE
        orn = pybullet.getQuaternionFromEuler(rpy)
        for spot in spots:
            p.resetBasePositionAndOrientation(body, spot, orn)
            if not any(p.getClosestPoints(body, other, clearance) for other in others):
                p.resetBaseVelocity(body, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
                return MoveOutcome(obj.id, before, (spot[0], spot[1]))
        # No free spot: the object stays exactly as it was.
        p.resetBasePositionAndOrientation(body, pos, quat)
        p.resetBaseVelocity(body, lin, ang)
        return None


def _base_error(rng: np.random.Generator, std: float) -> tuple[float, float, float]:
    """A base pose error of `std` metres per axis and `YAW_PER_METRE` times that in yaw
    (no draw when `std` is 0, so a world without the error draws nothing)."""
    if std <= 0.0:
        return (0.0, 0.0, 0.0)
    dx, dy, dyaw = rng.normal(0.0, 1.0, 3)
    return (float(dx) * std, float(dy) * std, float(dyaw) * std * YAW_PER_METRE)
