"""What a world shows of itself: the robot's joints and hand, the objects' poses, which
object the hand holds and how, and the observation sent out (with perception's noise).

`Perception` is a part of `SimWorld` (its base class): it only reads the physics state,
never steps or changes it, apart from the noise draws of `observe`.
"""

from __future__ import annotations

from pybullet_utils.bullet_client import BulletClient

from proto.messages import Observation
from proto.scene import Pose
from services.simulator.frames import Transform, relative, to_pose
from services.simulator.gripper import Gripper
from services.simulator.perturbations import Perturber
from services.simulator.physics import PhysicsParams


class Perception:
    """The queries of a world; `SimWorld` provides the state they read."""

    physics: PhysicsParams
    perturber: Perturber
    _p: BulletClient
    _steps: int
    _objects: dict[str, int]
    _robot: int
    _arm: list[int]
    _tool: int
    _gripper: Gripper

    @property
    def sim_time(self) -> float:
        """Simulated seconds since the world was made (settling included)."""
        return self._steps * self.physics.dt

    def q(self) -> list[float]:
        return [float(s[0]) for s in self._p.getJointStates(self._robot, self._arm)]

    def fingers(self) -> list[float]:
        return [float(x) for x in self._gripper.state()[0]]

    def object_transform(self, object_id: str) -> Transform:
        pos, quat = self._p.getBasePositionAndOrientation(self._body(object_id))
        return (pos[0], pos[1], pos[2]), (quat[0], quat[1], quat[2], quat[3])

    def object_poses(self) -> dict[str, Pose]:
        return {oid: to_pose(*self.object_transform(oid)) for oid in self._objects}

    def tool_transform(self) -> Transform:
        state = self._p.getLinkState(self._robot, self._tool, computeForwardKinematics=True)
        # Entries 4 and 5 are the link's URDF frame (0 and 1 its centre of mass).
        pos, quat = state[4], state[5]
        return (pos[0], pos[1], pos[2]), (quat[0], quat[1], quat[2], quat[3])

    def touching(self, object_id: str) -> list[bool]:
        """Per finger: is it in contact with the object."""
        body = self._body(object_id)
        return [
            bool(
                self._p.getClosestPoints(
                    self._robot,
                    body,
                    self.physics.touch_distance,
                    linkIndexA=finger,
                )
            )
            for finger in self._gripper.fingers
        ]

    def finger_distances(self, object_id: str, within: float = 0.05) -> list[float]:
        """Per finger: its closest distance to the object (m), capped at `within`."""
        body = self._body(object_id)
        return [
            min(
                (c[8] for c in self._p.getClosestPoints(self._robot, body, within, linkIndexA=f)),
                default=within,
            )
            for f in self._gripper.fingers
        ]

    def holding(self) -> str | None:
        """The object between the closed fingers (both touch it), if any."""
        if not self._gripper.closed:
            return None
        for oid in self._objects:
            if all(self.touching(oid)):
                return oid
        return None

    def grasp(self) -> Pose | None:
        """The held object's pose in the tool frame."""
        return self._grasp_of(self.holding())

    def _grasp_of(self, held: str | None) -> Pose | None:
        if held is None:
            return None
        return to_pose(*relative(self.tool_transform(), self.object_transform(held)))

    def observe(self) -> Observation:
        held = self.holding()
        return Observation(
            # Perception errs; the physics state stays exact.
            objects=self.perturber.noisy(self.object_poses()),
            q=self.q(),
            holding=held,
            grasp=self._grasp_of(held),
            sim_time_s=self.sim_time,
        )

    def _body(self, object_id: str) -> int:
        try:
            return self._objects[object_id]
        except KeyError:
            raise ValueError(f"object_id: unknown object {object_id!r}") from None
