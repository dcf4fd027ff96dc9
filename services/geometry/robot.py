"""The robot as Pinocchio sees it: kinematics, limits and real link collision geometry."""

from __future__ import annotations

import functools
import threading
from collections.abc import Sequence
from dataclasses import dataclass

import coal
import numpy as np
import numpy.typing as npt
import pinocchio as pin

from services.common.robot_models import srdf_path, urdf_path
from services.common.robots import RobotFacts, robot_facts, robots_share_dir

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class RobotModel:
    """One robot, loaded once per process and shared read-only between threads.

    Every `q` taken or returned by the geometry package is an ARM vector of length `nq`;
    the fingers are set separately (`full_q`) because they are not planned.
    """

    facts: RobotFacts
    model: pin.Model
    collision_model: pin.GeometryModel
    nq: int
    lower: FloatArray
    upper: FloatArray
    max_velocity: FloatArray
    max_acceleration: FloatArray
    home: FloatArray
    # Indices into the full pinocchio q / v vectors.
    arm_idx_q: tuple[int, ...]
    arm_idx_v: tuple[int, ...]
    finger_idx_q: tuple[int, ...]
    finger_lower: float
    finger_upper: float
    tool_frame_id: int
    # An upper bound on how far the tool frame can get from the first moving joint:
    # targets beyond it are rejected without running IK.
    reach_origin: FloatArray
    reach_radius: float
    # The same for the last arm joint's origin, which sits on that joint's axis and so
    # at a fixed place in the tool frame (`wrist_in_tool`): a tool target tells where
    # it has to be, and no IK can put it beyond `wrist_radius` from `reach_origin`.
    # None when the tool frame hangs from another joint.
    wrist_in_tool: FloatArray | None
    wrist_radius: float

    def full_q(self, q_arm: npt.ArrayLike, finger: float) -> FloatArray:
        """The pinocchio configuration with the arm at `q_arm` and both fingers at `finger`."""
        arm = np.asarray(q_arm, dtype=np.float64)
        if arm.shape != (self.nq,):
            raise ValueError(f"q: expected {self.nq} arm joint values, got shape {arm.shape}")
        q = pin.neutral(self.model)
        q[list(self.arm_idx_q)] = arm
        q[list(self.finger_idx_q)] = float(np.clip(finger, self.finger_lower, self.finger_upper))
        return np.asarray(q, dtype=np.float64)

    def within_limits(self, q_arm: FloatArray, tol: float = 1e-9) -> bool:
        return bool(np.all(q_arm >= self.lower - tol) and np.all(q_arm <= self.upper + tol))

    def random_q(self, rng: np.random.Generator) -> FloatArray:
        return np.asarray(rng.uniform(self.lower, self.upper), dtype=np.float64)


def _chain_bound(model: pin.Model, arm_joint_ids: list[int]) -> float:
    # Triangle inequality over the chain: the first arm joint's origin never moves, so
    # the sphere around it with the summed link offsets holds every position of the
    # last arm joint's origin.
    return sum(float(np.linalg.norm(model.jointPlacements[j].translation))
               for j in arm_joint_ids[1:])


# The wrist's farthest reach is searched for by gradient ascent from this many starts;
# what it finds is widened by the margin, for a maximum it may have fallen short of.
WRIST_REACH_STARTS = 32
WRIST_REACH_MARGIN = 0.005  # m


def _wrist_bound(model: pin.Model, arm_joint_ids: list[int], lower: FloatArray,
                 upper: FloatArray, arm_idx_q: tuple[int, ...],
                 arm_idx_v: tuple[int, ...]) -> float:
    """How far the last arm joint's origin gets from the first's, within the limits.

    The chain's triangle inequality bounds it for any robot, but loosely: 0.879 m for
    the Panda, whose arm stretched puts it 0.807 m out, because the elbow's offsets
    stand at right angles to the links. The distance is smooth in q, its maximum the
    stretched arm, so projected gradient ascent from a few starts finds it; the
    margin covers a shortfall, and the chain's bound caps the answer."""
    data = model.createData()
    last, first = arm_joint_ids[-1], arm_joint_ids[0]
    rng = np.random.default_rng(0)
    q = pin.neutral(model)
    idx_q, idx_v = list(arm_idx_q), list(arm_idx_v)

    def distance(arm: FloatArray) -> tuple[float, FloatArray]:
        q[idx_q] = arm
        pin.computeJointJacobians(model, data, q)
        d = data.oMi[last].translation - data.oMi[first].translation
        norm = float(np.linalg.norm(d))
        jac = pin.getJointJacobian(model, data, last, pin.LOCAL_WORLD_ALIGNED)[:3, idx_v]
        # The first joint's origin does not move, so only the wrist's motion counts.
        return norm, (d @ jac) / max(norm, 1e-12)

    best = 0.0
    for _ in range(WRIST_REACH_STARTS):
        arm = rng.uniform(lower, upper)
        step = 0.5
        value, grad = distance(arm)
        for _ in range(200):
            trial = np.clip(arm + step * grad, lower, upper)
            trial_value, trial_grad = distance(trial)
            if trial_value > value:
                arm, value, grad = trial, trial_value, trial_grad
                step *= 1.5
            else:
                step *= 0.5
                if step < 1e-6:
                    break
        best = max(best, value)
    return min(best + WRIST_REACH_MARGIN, _chain_bound(model, arm_joint_ids))


def _reach_bound(model: pin.Model, arm_joint_ids: list[int], tool_frame_id: int) -> float:
    # The chain's sphere grown by the tool frame's offset from the last joint.
    return _chain_bound(model, arm_joint_ids) + float(
        np.linalg.norm(model.frames[tool_frame_id].placement.translation)
    )


def _wrist_in_tool(model: pin.Model, arm_joint_ids: list[int], tool_frame_id: int
                   ) -> FloatArray | None:
    frame = model.frames[tool_frame_id]
    if frame.parentJoint != arm_joint_ids[-1]:
        return None
    wrist = np.array(frame.placement.inverse().translation, dtype=np.float64)
    wrist.setflags(write=False)
    return wrist


_LOAD_LOCK = threading.Lock()


def load_robot(name: str = "panda") -> RobotModel:
    """The robot `name` (see services.common.robots); cached, loaded once per process.

    The URDF is `urdf_path(facts)`: the wheel's file for the Panda (the simulator loads
    a copy with resolved mesh paths), the generated arm + gripper file for the UR5 (the
    very file the simulator loads).
    """
    # Worker threads may ask at the same moment; parsing the URDF twice is wasted time.
    with _LOAD_LOCK:
        return _load(name)


def _as_physics_collides(geometry: coal.CollisionGeometry) -> coal.CollisionGeometry:
    """A link's mesh as its convex hull, which is how PyBullet collides a moving link.

    The planned robot must be the simulated one: the hull of a tube between two wider
    joint housings spans the waist by centimetres. A real arm lies inside its hull, so
    the check only gets more cautious (docs/decisions/0007-one-robot-model.md).
    """
    if not isinstance(geometry, coal.BVHModelBase):
        return geometry
    points = [np.asarray(p, dtype=np.float64) for p in np.asarray(geometry.vertices())]
    return coal.Convex.convexHull(points, False, "")


@functools.cache
def _load(name: str) -> RobotModel:
    # Keyed on the name alone, so load_robot() and load_robot("panda") share one model.
    facts = robot_facts(name)
    urdf = urdf_path(facts)
    srdf = srdf_path(facts)
    model, collision_model, _visual = pin.buildModelsFromUrdf(
        str(urdf), package_dirs=[str(robots_share_dir())]
    )
    for go in collision_model.geometryObjects:
        go.geometry = _as_physics_collides(go.geometry)
    collision_model.addAllCollisionPairs()
    pin.removeCollisionPairs(model, collision_model, str(srdf))

    arm_joint_ids = [model.getJointId(j) for j in facts.arm_joints]
    finger_joint_ids = [model.getJointId(j) for j in facts.finger_joints]
    for jname, jid in zip(facts.arm_joints + facts.finger_joints, arm_joint_ids + finger_joint_ids,
                          strict=True):
        if jid >= model.njoints:
            raise ValueError(f"robot {name}: joint {jname!r} is not in {urdf}")
    if not model.existFrame(facts.tool_frame):
        raise ValueError(f"robot {name}: tool frame {facts.tool_frame!r} is not in {urdf}")
    tool_frame_id = model.getFrameId(facts.tool_frame)

    arm_idx_q = tuple(int(model.idx_qs[j]) for j in arm_joint_ids)
    arm_idx_v = tuple(int(model.idx_vs[j]) for j in arm_joint_ids)
    finger_idx_q = tuple(int(model.idx_qs[j]) for j in finger_joint_ids)
    lower = np.array(model.lowerPositionLimit[list(arm_idx_q)], dtype=np.float64)
    upper = np.array(model.upperPositionLimit[list(arm_idx_q)], dtype=np.float64)
    velocity = np.array(model.velocityLimit[list(arm_idx_v)], dtype=np.float64)
    finger_lower = float(max(model.lowerPositionLimit[finger_idx_q[0]], facts.finger_closed))
    finger_upper = float(model.upperPositionLimit[finger_idx_q[0]])

    if not finger_lower <= facts.finger_open <= finger_upper:
        raise ValueError(
            f"robot {name}: finger_open {facts.finger_open} is outside the finger joint "
            f"range [{finger_lower}, {finger_upper}]"
        )

    home = np.array(facts.home, dtype=np.float64)
    if home.shape != lower.shape or not (np.all(home >= lower) and np.all(home <= upper)):
        raise ValueError(f"robot {name}: home configuration is outside the URDF limits")

    data = model.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))
    reach_origin = np.array(data.oMi[arm_joint_ids[0]].translation, dtype=np.float64)

    for arr in (lower, upper, velocity, home, reach_origin):
        arr.setflags(write=False)
    acc = np.array(facts.max_acceleration, dtype=np.float64)
    acc.setflags(write=False)
    return RobotModel(
        facts=facts,
        model=model,
        collision_model=collision_model,
        nq=len(arm_joint_ids),
        lower=lower,
        upper=upper,
        max_velocity=velocity,
        max_acceleration=acc,
        home=home,
        arm_idx_q=arm_idx_q,
        arm_idx_v=arm_idx_v,
        finger_idx_q=finger_idx_q,
        finger_lower=finger_lower,
        finger_upper=finger_upper,
        tool_frame_id=tool_frame_id,
        reach_origin=reach_origin,
        reach_radius=_reach_bound(model, arm_joint_ids, tool_frame_id),
        wrist_in_tool=_wrist_in_tool(model, arm_joint_ids, tool_frame_id),
        wrist_radius=_wrist_bound(model, arm_joint_ids, lower, upper, arm_idx_q, arm_idx_v),
    )


def as_arm_q(q: Sequence[float] | FloatArray, robot: RobotModel, field: str = "q") -> FloatArray:
    """`q` as an arm vector, or ValueError naming `field`."""
    arr = np.asarray(q, dtype=np.float64)
    if arr.shape != (robot.nq,):
        raise ValueError(f"{field}: expected {robot.nq} arm joint values, got {len(arr.ravel())}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{field}: values must be finite")
    return arr
