"""The simulated world of one run, and the simulator that keeps one world per run.

Each `SimWorld` owns its own PyBullet DIRECT physics client, so worlds are
independent and many live in one process. Time advances only by fixed physics steps,
never by the wall clock, so the same scene and the same commands give the same
observations.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pybullet
from pybullet_utils.bullet_client import BulletClient

from proto.messages import (
    ExecuteReply,
    ExecuteRequest,
    Observation,
)
from proto.scene import Box, MovableObject, Pose, Scene, Surface
from services.common.robots import RobotFacts, robot_facts
from services.simulator.frames import Transform, relative, to_pose, to_transform
from services.simulator.perturbations import GRASP_FAILURE, STALL_GAP, Perturber
from services.simulator.physics import DEFAULT_PHYSICS, Contact, PhysicsParams
from services.simulator.trajectory import (
    CheckedTrajectory,
    FloatArray,
    JointBounds,
    check_trajectory,
)
from services.simulator.urdf import pybullet_urdf


class SimWorld:
    """One scene in physics: static surfaces, dynamic objects, the robot on its base."""

    def __init__(
        self, scene: Scene, seed: int = 0, physics: PhysicsParams = DEFAULT_PHYSICS
    ) -> None:
        self.scene = scene
        self.physics = physics
        self.robot_facts: RobotFacts = robot_facts(scene.robot.name)
        self.perturber = Perturber(scene.perturbation, seed)
        self._steps = 0
        self._lying: set[str] = set()
        self._roll_check_every = max(1, round(physics.roll_check_s / physics.dt))
        self._gripper_closed = False
        # The fingers' ramped target while the hand opens beside the arm's motion.
        self._opening: float | None = None
        self._closed = False
        self._p = BulletClient(connection_mode=pybullet.DIRECT)
        try:
            self._build()
        except BaseException:
            self.close()
            raise

    # ------------------------------------------------------------------ building

    def _build(self) -> None:
        p, ph = self._p, self.physics
        p.setTimeStep(ph.dt)
        p.setGravity(0.0, 0.0, -ph.gravity)
        p.setPhysicsEngineParameter(
            numSolverIterations=ph.solver_iterations, deterministicOverlappingPairs=1
        )
        self._add_floor()
        for surface in self.scene.surfaces:
            self._add_surface(surface)
        self._objects = {o.id: self._add_object(o) for o in self.scene.objects}
        self._add_robot()
        for _ in range(self._steps_for(ph.settle_s)):
            self._step()

    def _set_contact(self, body: int, link: int, c: Contact) -> None:
        self._p.changeDynamics(
            body,
            link,
            lateralFriction=c.lateral,
            spinningFriction=c.spinning,
            rollingFriction=c.rolling,
            frictionAnchor=int(c.anchor),
        )

    def _add_floor(self) -> None:
        # Scenes describe table tops only; a floor under them lets an object knocked
        # off come to rest (and stay observable) instead of falling forever.
        p = self._p
        lowest = min(s.pose.xyz[2] - s.size[2] / 2.0 for s in self.scene.surfaces)
        shape = p.createCollisionShape(pybullet.GEOM_PLANE)
        floor = p.createMultiBody(
            baseMass=0.0,
            baseCollisionShapeIndex=shape,
            basePosition=[0.0, 0.0, lowest - self.physics.floor_below_surfaces],
        )
        self._set_contact(floor, -1, self.physics.surface)

    def _add_surface(self, s: Surface) -> int:
        p = self._p
        half = [v / 2.0 for v in s.size]
        shape = p.createCollisionShape(pybullet.GEOM_BOX, halfExtents=half)
        pos, quat = to_transform(s.pose)
        body: int = p.createMultiBody(
            baseMass=0.0, baseCollisionShapeIndex=shape, basePosition=pos, baseOrientation=quat
        )
        self._set_contact(body, -1, self.physics.surface)
        return body

    def _add_object(self, o: MovableObject) -> int:
        p = self._p
        g = o.geometry
        if isinstance(g, Box):
            shape = p.createCollisionShape(pybullet.GEOM_BOX, halfExtents=[v / 2.0 for v in g.size])
        else:
            shape = p.createCollisionShape(pybullet.GEOM_CYLINDER, radius=g.radius, height=g.height)
        pos, quat = to_transform(o.pose)
        body: int = p.createMultiBody(
            baseMass=o.mass,
            baseCollisionShapeIndex=shape,
            basePosition=pos,
            baseOrientation=quat,
            # A lone rigid body needs no reduced coordinates, and the maximal form
            # steps faster.
            useMaximalCoordinates=True,
        )
        self._set_contact(body, -1, self.physics.object)
        # A resting object that fell asleep would ignore a teleport or a neighbour
        # taken away from under it.
        p.changeDynamics(body, -1, activationState=pybullet.ACTIVATION_STATE_DISABLE_SLEEPING)
        return body

    def _add_robot(self) -> None:
        p, rf, ph = self._p, self.robot_facts, self.physics
        pos, quat = to_transform(self.scene.robot.base)
        self._robot: int = p.loadURDF(
            str(pybullet_urdf(rf)),
            basePosition=pos,
            baseOrientation=quat,
            useFixedBase=True,
            # Inertias as the URDF gives them (PyBullet otherwise derives them from
            # the collision shapes); visuals are not needed without a renderer.
            flags=pybullet.URDF_USE_INERTIA_FROM_FILE | pybullet.URDF_IGNORE_VISUAL_SHAPES,
        )
        joints: dict[str, int] = {}
        links: dict[str, int] = {}
        lower, upper, effort, velocity = {}, {}, {}, {}
        for j in range(p.getNumJoints(self._robot)):
            info = p.getJointInfo(self._robot, j)
            name = info[1].decode()
            joints[name] = j
            links[info[12].decode()] = j
            lower[name], upper[name], effort[name], velocity[name] = info[8:12]
        missing = [n for n in (*rf.arm_joints, *rf.finger_joints) if n not in joints]
        if missing or rf.tool_frame not in links:
            raise ValueError(f"robot: URDF lacks {missing or [rf.tool_frame]}")
        self._arm = [joints[n] for n in rf.arm_joints]
        self._fingers = [joints[n] for n in rf.finger_joints]
        self._tool = links[rf.tool_frame]
        self._bounds = JointBounds(
            lower=np.array([lower[n] for n in rf.arm_joints]),
            upper=np.array([upper[n] for n in rf.arm_joints]),
            velocity=np.array([velocity[n] for n in rf.arm_joints]),
        )
        self._arm_forces = [float(effort[n]) for n in rf.arm_joints]
        for finger in self._fingers:
            self._set_contact(self._robot, finger, ph.finger)
        for j, value in zip(self._arm, rf.home, strict=True):
            p.resetJointState(self._robot, j, value)
        for j in self._fingers:
            p.resetJointState(self._robot, j, rf.finger_open)
        self._arm_target = np.array(rf.home, dtype=np.float64)
        self._command_arm(self._arm_target, np.zeros(len(self._arm)))
        self._command_fingers_to(rf.finger_open)
        if len(self._fingers) == 2:
            # The real hands move both fingers together (the Panda by one motor, the
            # 2F-85 by its linkage). Without this, two independent force-limited slides
            # leave a held object free to drift sideways through the grip (measured
            # 2.6 mm off centre and 0.12 rad of tilt after a carry, then a topple on
            # set-down). A stiffer coupling (1000 N) made contacts violent enough to
            # fling a neighbouring cylinder off the table; 50 N holds them level.
            c = self._p.createConstraint(
                self._robot,
                self._fingers[0],
                self._robot,
                self._fingers[1],
                pybullet.JOINT_GEAR,
                [0, 0, 1],
                [0, 0, 0],
                [0, 0, 0],
            )
            self._p.changeConstraint(c, gearRatio=-1, maxForce=50, erp=0.1)

    # ------------------------------------------------------------------ stepping

    def _steps_for(self, seconds: float) -> int:
        return max(0, round(seconds / self.physics.dt))

    def _step(self) -> None:
        self._p.stepSimulation()
        self._steps += 1
        if self._steps % self._roll_check_every == 0:
            self._update_rolling()

    def _update_rolling(self) -> None:
        ph = self.physics
        for oid, body in self._objects.items():
            _, (x, y, _, _) = self._p.getBasePositionAndOrientation(body)
            up_z = 1.0 - 2.0 * (x * x + y * y)  # the object's z . world z, from its quaternion
            lying = up_z < math.cos(ph.lying_tilt)
            if lying != (oid in self._lying):
                rolling = ph.lying_rolling if lying else ph.object.rolling
                self._p.changeDynamics(body, -1, rollingFriction=rolling)
                (self._lying.add if lying else self._lying.discard)(oid)

    def _command_arm(self, q: FloatArray, v: FloatArray) -> None:
        ph = self.physics
        n = len(self._arm)
        self._p.setJointMotorControlArray(
            self._robot,
            self._arm,
            pybullet.POSITION_CONTROL,
            targetPositions=[float(x) for x in q],
            targetVelocities=[float(x) for x in v],
            forces=self._arm_forces,
            positionGains=[ph.arm_position_gain] * n,
            velocityGains=[ph.arm_velocity_gain] * n,
        )

    def _command_fingers_to(self, position: float) -> None:
        ph = self.physics
        n = len(self._fingers)
        self._p.setJointMotorControlArray(
            self._robot,
            self._fingers,
            pybullet.POSITION_CONTROL,
            targetPositions=[position] * n,
            targetVelocities=[0.0] * n,
            forces=[ph.grip_force] * n,
            positionGains=[ph.finger_position_gain] * n,
            velocityGains=[1.0] * n,
        )

    def _command_fingers_closing(self) -> None:
        # Velocity control with a force cap is how the real hand grasps: it closes at
        # a set speed until blocked, then keeps pushing with the grip force.
        ph = self.physics
        n = len(self._fingers)
        self._p.setJointMotorControlArray(
            self._robot,
            self._fingers,
            pybullet.VELOCITY_CONTROL,
            targetVelocities=[-ph.finger_speed] * n,
            forces=[ph.grip_force] * n,
        )

    def _follow(self, traj: CheckedTrajectory) -> int:
        """Track `traj` with the arm motors; the number of steps taken."""
        if traj.empty:
            return 0
        dt = self.physics.dt
        targets = traj.sample(dt)
        for here, there in zip(targets[:-1], targets[1:], strict=True):
            # The target for this step and the mean velocity to the next one: the
            # feedforward carries the arm along, the position term corrects drift.
            self._command_arm(here, (there - here) / dt)
            self._advance_opening()
            self._step()
        self._arm_target = traj.q[-1].copy()
        self._command_arm(self._arm_target, np.zeros(len(self._arm)))
        return len(targets) - 1

    def _finger_state(self) -> tuple[list[float], list[float]]:
        states = self._p.getJointStates(self._robot, self._fingers)
        return [s[0] for s in states], [s[1] for s in states]

    def _close_gripper(self, stall_near: int | None = None) -> int:
        """Close until blocked; with `stall_near` (a body), each finger stalls where it
        comes within `STALL_GAP` of that body, so the grasp never catches it."""
        ph = self.physics
        self._gripper_closed = True
        self._anchor_fingers(ph.finger.anchor)
        self._command_fingers_closing()
        stalled: set[int] = set()
        needed = max(1, self._steps_for(ph.gripper_still_s))
        # The fingers start at rest: give them a few steps to get moving before
        # stillness means "blocked".
        warmup = 3
        still = 0
        limit = self._steps_for(ph.gripper_max_s)
        steps = limit
        for k in range(1, limit + 1):
            self._step()
            if stall_near is not None:
                self._stall_fingers_near(stall_near, stalled)
            _, vel = self._finger_state()
            moving = any(abs(v) > ph.gripper_still_speed for v in vel)
            still = 0 if moving else still + 1
            if k > warmup and still >= needed:
                steps = k
                break
        self._solve_for_holding(True)
        return steps

    def _stall_fingers_near(self, body: int, stalled: set[int]) -> None:
        for finger in self._fingers:
            if finger in stalled:
                continue
            if self._p.getClosestPoints(self._robot, body, STALL_GAP, linkIndexA=finger):
                stalled.add(finger)
                here = self._p.getJointState(self._robot, finger)[0]
                self._p.setJointMotorControl2(
                    self._robot,
                    finger,
                    pybullet.POSITION_CONTROL,
                    targetPosition=here,
                    force=self.physics.grip_force,
                )

    def _solve_for_holding(self, closed: bool) -> None:
        """The solver's iterations for a closed hand, or back to the default
        (PhysicsParams.holding_solver_iterations says why)."""
        ph = self.physics
        iterations = ph.holding_solver_iterations if closed else ph.solver_iterations
        self._p.setPhysicsEngineParameter(numSolverIterations=iterations)

    def _anchor_fingers(self, on: bool) -> None:
        for finger in self._fingers:
            self._p.changeDynamics(self._robot, finger, frictionAnchor=int(on))

    def _open_gripper(self, released: str | None = None) -> int:
        """Open the hand; the steps spent.

        Letting go of `released`, it waits only until each pad has backed off the
        object by `PhysicsParams.release_gap`: the rest of the stroke is left to
        `_advance_opening`, during the retreat, as a real hand's opening runs beside
        the arm's motion. Either way the hand is fully open before the next action."""
        ph = self.physics
        self._gripper_closed = False
        self._solve_for_holding(False)
        # An anchored contact holds on to its first point while the pads part, so an
        # opening finger dragged the object with it (measured: a released cylinder left
        # touching one pad, 30 mm from the other, and toppled by the retreat).
        self._anchor_fingers(False)
        if released is not None:
            self._drop_pad_contacts(released)
        target = self.robot_facts.finger_open
        limit = self._steps_for(ph.gripper_max_s)
        pos, _ = self._finger_state()
        clear = [min(target, x + ph.release_gap) for x in pos] if released else None
        # A ramped target opens at the hand's speed instead of snapping open.
        self._opening = min(pos)
        for k in range(1, limit + 1):
            self._advance_opening()
            self._step()
            pos, _ = self._finger_state()
            if clear is not None and all(x >= c for x, c in zip(pos, clear, strict=True)):
                return k
            if self._opening is None and self._fingers_open():
                return k
        self._opening = None
        return limit + (self._unlock_fingers(released, target) if released else 0)

    def _advance_opening(self) -> None:
        """One step of an opening under way: the fingers' target moves on at the hand's
        speed, and the opening ends once it reaches fully open."""
        if self._opening is None:
            return
        target = self.robot_facts.finger_open
        step = self.physics.finger_speed * self.physics.dt
        ramp = self._opening
        ramp = min(target, ramp + step) if ramp < target else max(target, ramp - step)
        self._command_fingers_to(ramp)
        self._opening = None if ramp == target else ramp

    def _fingers_open(self) -> bool:
        target = self.robot_facts.finger_open
        return all(abs(x - target) < 1e-4 for x in self._finger_state()[0])

    def _finish_opening(self) -> int:
        """Steps until an opening left running by the retreat is done."""
        if self._gripper_closed:
            return 0
        steps = 0
        limit = self._steps_for(self.physics.gripper_max_s)
        while steps < limit and (self._opening is not None or not self._fingers_open()):
            self._advance_opening()
            self._step()
            steps += 1
        self._opening = None
        return steps

    def _drop_pad_contacts(self, released: str) -> None:
        """Starts the pads' contacts with the object being let go afresh (one step
        without them, the object standing on its support).

        Turning the friction anchors off leaves the contact points already made
        anchored: measured on non_monotonic/8_cylinders (Panda, baseline, seeds 3 and
        4), a cylinder set down at surface_8 or surface_9 followed the opening left pad
        1.5 cm, stayed leaning on it, and the retreat dragged it 8 cm off its slot."""
        body = self._body(released)
        pads = self._pads_on(body)
        self._collide_pads(body, pads, False)
        if pads:
            self._step()
        self._collide_pads(body, pads, True)

    def _pads_on(self, body: int) -> list[int]:
        """The finger links in contact with `body`."""
        return [
            f for f in self._fingers if self._p.getContactPoints(self._robot, body, linkIndexA=f)
        ]

    def _collide_pads(self, body: int, pads: list[int], on: bool) -> None:
        for finger in pads:
            self._p.setCollisionFilterPair(self._robot, body, finger, -1, int(on))

    def _unlock_fingers(self, released: str, target: float) -> int:
        """Steps spent freeing fingers that stayed shut on the object just released.

        Now and then the rigid pads' contacts with a cylinder lock up in the solver:
        measured on clutter_table/30/problem_1 (Panda, h=4), after a place both pads
        stayed on the cylinder at 10 N while their motors pushed outwards, still at
        70 N, and the retreat dragged it 8 cm and toppled four neighbours. A real hand
        opens; so here the locked pads stop colliding with that object until they are
        open, and then collide again. Only with that object: a finger held back by
        a neighbour is a real contact."""
        body = self._body(released)
        locked = self._pads_on(body)
        if not locked:
            return 0
        self._collide_pads(body, locked, False)
        self._command_fingers_to(target)
        steps, limit = 0, self._steps_for(self.physics.gripper_max_s)
        while steps < limit and not self._fingers_open():
            self._step()
            steps += 1
        self._collide_pads(body, locked, True)
        return steps

    # ------------------------------------------------------------------ actions

    def execute(self, request: ExecuteRequest) -> ExecuteReply:
        """Run one action: approach, engage, close or open the hand, retreat, rest.

        The reply's duration is the robot's: its motions and the hand's closing, and of
        an opening only the part before the pads clear what they let go of (the rest
        runs during the retreat, and is counted only where it outlasts it); the pause
        at the end, for the world to come to rest, is not counted."""
        if request.object_id not in self._objects:
            raise ValueError(f"object_id: unknown object {request.object_id!r}")
        start: Sequence[float] = self.q()
        checked = []
        for name in ("approach", "engage", "retreat"):
            traj = check_trajectory(name, getattr(request, name), self._bounds, start)
            if not traj.empty:
                start = [float(x) for x in traj.q[-1]]
            checked.append(traj)
        approach, engage, retreat = checked
        steps, fails = 0, False
        if request.gripper == "close":
            if self._gripper_closed and self.holding() is None:
                # A hand left closed on nothing (a missed grasp) opens before it
                # reaches for the next object, as a real robot's does.
                steps += self._open_gripper()
            # Only a grasp of something not yet held can fail.
            fails = self.holding() is None and self.perturber.grasp_fails()
        steps += self._follow(approach) + self._follow(engage)
        if request.gripper == "close":
            steps += self._close_gripper(self._objects[request.object_id] if fails else None)
        else:
            steps += self._open_gripper(released=request.object_id)
        steps += self._follow(retreat) + self._finish_opening()
        for _ in range(self._steps_for(self.physics.hold_s)):
            self._step()
        held = self.holding()
        notes = []
        if fails:
            notes.append(f"grasp of {request.object_id} failed: {GRASP_FAILURE}")
        moved = None
        if request.final:
            moved = self.perturber.move_after_action(
                self._p, self.scene, self._objects, [self._robot], held
            )
        if moved is not None:
            notes.append(moved.describe())
            for _ in range(self._steps_for(self.physics.settle_s)):
                self._step()
        return ExecuteReply(duration_s=steps * self.physics.dt, holding=held, perturbations=notes)

    def perturb_move(
        self, object_id: str, xyz: Sequence[float], rpy: Sequence[float] | None = None
    ) -> None:
        """Teleport an object (at rest) to `xyz`, keeping its orientation unless given."""
        body = self._body(object_id)
        if len(xyz) != 3 or not all(np.isfinite(xyz)):
            raise ValueError("xyz: three finite coordinates are needed")
        _, quat = self._p.getBasePositionAndOrientation(body)
        if rpy is not None:
            if len(rpy) != 3 or not all(np.isfinite(rpy)):
                raise ValueError("rpy: three finite angles are needed")
            quat = pybullet.getQuaternionFromEuler([float(a) for a in rpy])
        self._p.resetBasePositionAndOrientation(body, [float(v) for v in xyz], quat)
        self._p.resetBaseVelocity(body, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])

    # ------------------------------------------------------------------ perception

    @property
    def sim_time(self) -> float:
        """Simulated seconds since the world was made (settling included)."""
        return self._steps * self.physics.dt

    def q(self) -> list[float]:
        return [float(s[0]) for s in self._p.getJointStates(self._robot, self._arm)]

    def fingers(self) -> list[float]:
        return [float(x) for x in self._finger_state()[0]]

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
            for finger in self._fingers
        ]

    def finger_distances(self, object_id: str, within: float = 0.05) -> list[float]:
        """Per finger: its closest distance to the object (m), capped at `within`."""
        body = self._body(object_id)
        return [
            min(
                (c[8] for c in self._p.getClosestPoints(self._robot, body, within, linkIndexA=f)),
                default=within,
            )
            for f in self._fingers
        ]

    def holding(self) -> str | None:
        """The object between the closed fingers (both touch it), if any."""
        if not self._gripper_closed:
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

    def close(self) -> None:
        """Release the physics client (the world is unusable afterwards)."""
        if not self._closed:
            self._closed = True
            self._p.disconnect()
