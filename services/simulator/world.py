"""The simulated world of one run: `SimWorld` builds a scene in physics, steps it and
executes the actions sent to it.

Each `SimWorld` owns its own PyBullet DIRECT physics client, so worlds are
independent and many live in one process. Time advances only by fixed physics steps,
never by the wall clock, so the same scene and the same commands give the same
observations. A world made `realtime` only waits between steps of an action, so that
the action takes as long on the wall clock as on the robot's.

The parts live beside it: the bodies of a scene in `bodies`, the hand in `gripper`,
what the world shows (observations, noise) in `perception`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence

import numpy as np
import pybullet
from pybullet_utils.bullet_client import BulletClient

from proto.messages import NAVIGATE, ExecuteReply, ExecuteRequest, Observation
from proto.scene import TRAY_ID, Scene
from services.common.robots import RobotFacts, robot_facts
from services.simulator.base_drive import BaseDrive, check_drive
from services.simulator.bodies import (
    add_floor,
    add_object,
    add_surface,
    load_robot,
    set_contact,
)
from services.simulator.frame_feed import FrameFeed
from services.simulator.gripper import Gripper
from services.simulator.perception import Perception
from services.simulator.perturbations import GRASP_FAILURE, Perturber
from services.simulator.physics import DEFAULT_PHYSICS, PhysicsParams
from services.simulator.trajectory import (
    CheckedTrajectory,
    FloatArray,
    check_trajectory,
)

# A paced world sleeps only once it is this far ahead of the wall clock, so a sleep
# is never shorter than the scheduler can keep.
PACE_SLACK_S = 0.005


class SimWorld(Perception, BaseDrive):
    """One scene in physics: static surfaces, dynamic objects, the robot on its base
    (a mobile one driven with its tray: base_drive.py)."""

    def __init__(
        self,
        scene: Scene,
        seed: int = 0,
        physics: PhysicsParams = DEFAULT_PHYSICS,
        realtime: bool = False,
    ) -> None:
        self.scene = scene
        self.physics = physics
        self.realtime = realtime
        # While an action runs in real time: the wall clock and step count it began at.
        self._pace: tuple[float, int] | None = None
        self.robot_facts: RobotFacts = robot_facts(scene.robot.name)
        self.perturber = Perturber(scene.perturbation, seed)
        self._steps = 0
        self._lying: set[str] = set()
        self._roll_check_every = max(1, round(physics.roll_check_s / physics.dt))
        self._closed = False
        # Frames for viewers, attached once the world is built (frame_feed.py).
        self.feed: FrameFeed | None = None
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
        add_floor(p, self.scene, ph)
        for surface in self.scene.surfaces:
            if surface.id != TRAY_ID:  # a mobile robot's tray rides with its base
                add_surface(p, surface, ph)
        self._objects = {o.id: add_object(p, o, ph) for o in self.scene.objects}
        self._mobile = None
        self._add_robot()
        self._init_base(self.robot_facts.mobile)
        for _ in range(self._steps_for(ph.settle_s)):
            self._step()

    def _add_robot(self) -> None:
        p, rf, ph = self._p, self.robot_facts, self.physics
        robot = load_robot(p, self.scene.robot.base, rf)
        self._robot = robot.body
        self._arm = robot.arm
        self._tool = robot.tool
        self._bounds = robot.bounds
        self._arm_forces = robot.arm_forces
        self._gripper = Gripper(
            p,
            robot.body,
            robot.fingers,
            ph,
            rf.finger_open,
            self._step,
            self._steps_for,
            self._body,
        )
        for finger in self._gripper.fingers:
            set_contact(p, self._robot, finger, ph.finger)
        for j, value in zip(self._arm, rf.home, strict=True):
            p.resetJointState(self._robot, j, value)
        for j in self._gripper.fingers:
            p.resetJointState(self._robot, j, rf.finger_open)
        self._arm_target = np.array(rf.home, dtype=np.float64)
        self._command_arm(self._arm_target, np.zeros(len(self._arm)))
        self._gripper.command_to(rf.finger_open)
        self._gripper.couple()

    # ------------------------------------------------------------------ stepping

    def _steps_for(self, seconds: float) -> int:
        return max(0, round(seconds / self.physics.dt))

    def step_for(self, seconds: float) -> None:
        """Step physics `seconds` of robot time with the last commands held (benchmarks:
        services/simulator/frame_bench.py)."""
        for _ in range(self._steps_for(seconds)):
            self._step()

    def _step(self) -> None:
        if self._mobile is not None:
            self._hold_base()
        self._p.stepSimulation()
        self._steps += 1
        if self._steps % self._roll_check_every == 0:
            self._update_rolling()
        if self.feed is not None:
            self.feed.tick(self, self._steps)
        if self._pace is not None:
            began, first = self._pace
            ahead = began + (self._steps - first) * self.physics.dt - time.monotonic()
            if ahead > PACE_SLACK_S:
                time.sleep(ahead)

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
            self._gripper.advance_opening()
            self._step()
        self._arm_target = traj.q[-1].copy()
        self._command_arm(self._arm_target, np.zeros(len(self._arm)))
        return len(targets) - 1

    # ------------------------------------------------------------------ the hand

    def _close_gripper(self, stall_near: int | None = None) -> int:
        """`Gripper.close`, kept on the world for the tests that drive the hand."""
        return self._gripper.close(stall_near)

    def _unlock_fingers(self, released: str, target: float) -> int:
        """`Gripper.unlock`, kept on the world for the tests that drive the hand."""
        return self._gripper.unlock(released, target)

    # ------------------------------------------------------------------ actions

    def execute(self, request: ExecuteRequest) -> ExecuteReply:
        """Run one action: approach, engage, close or open the hand, retreat, rest.

        The reply's duration is the robot's: its motions and the hand's closing, and of
        an opening only the part before the pads clear what they let go of (the rest
        runs during the retreat, and is counted only where it outlasts it); the pause
        at the end, for the world to come to rest, is not counted."""
        driving = request.action.name == NAVIGATE
        if driving and (self._mobile is None or request.drive is None):
            raise ValueError("drive: a navigate needs a mobile robot and a drive")
        if not driving and request.object_id not in self._objects:
            raise ValueError(f"object_id: unknown object {request.object_id!r}")
        if self.realtime:
            self._pace = (time.monotonic(), self._steps)
        try:
            return self._execute(request)
        finally:
            self._pace = None

    def _navigate(self, request: ExecuteRequest) -> ExecuteReply:
        """Stow the arm, drive, stop off the pose by the docking error, rest."""
        assert self._mobile is not None and request.drive is not None
        stow = check_trajectory("approach", request.approach, self._bounds, self.q())
        times, poses = check_drive(request.drive, self._mobile, self.base_pose)
        steps = self._follow(stow)
        # A path planned for a pose the base is near but not at (the baseline's plan,
        # made before the docking error): the base is first eased onto its start, as its
        # controller would, not jerked there in one step.
        steps += self._ease_to((float(poses[0][0]), float(poses[0][1]), float(poses[0][2])))
        steps += self._drive_to(poses, times)
        dock = self.perturber.dock_error()
        if dock != (0.0, 0.0, 0.0):
            steps += self._ease_to(self._docked_pose(dock))
        for _ in range(self._steps_for(self.physics.hold_s)):
            self._step()
        held = self.holding()
        notes = self._perturb_after(request, held)
        return ExecuteReply(duration_s=steps * self.physics.dt, holding=held, perturbations=notes)

    def _perturb_after(self, request: ExecuteRequest, held: str | None) -> list[str]:
        """The scene's perturbation after an action's last leg, the world let settle."""
        if not request.final:
            return []
        moved = self.perturber.move_after_action(
            self._p, self.scene, self._objects, [self._robot], held, self._riding()
        )
        if moved is None:
            return []
        for _ in range(self._steps_for(self.physics.settle_s)):
            self._step()
        return [moved.describe()]

    def _riding(self) -> set[str]:
        """The objects standing in the tray (touching it)."""
        if self._tray is None:
            return set()
        return {oid for oid, body in self._objects.items()
                if self._p.getContactPoints(self._tray, body)}

    def _execute(self, request: ExecuteRequest) -> ExecuteReply:
        if request.action.name == NAVIGATE:
            return self._navigate(request)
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
            if self._gripper.closed and self.holding() is None:
                # A hand left closed on nothing (a missed grasp) opens before it
                # reaches for the next object, as a real robot's does.
                steps += self._gripper.open()
            # Only a grasp of something not yet held can fail.
            fails = self.holding() is None and self.perturber.grasp_fails()
        steps += self._follow(approach) + self._follow(engage)
        if request.gripper == "close":
            steps += self._gripper.close(self._objects[request.object_id] if fails else None)
        else:
            steps += self._gripper.open(released=request.object_id)
        steps += self._follow(retreat) + self._gripper.finish_opening()
        for _ in range(self._steps_for(self.physics.hold_s)):
            self._step()
        held = self.holding()
        notes = [f"grasp of {request.object_id} failed: {GRASP_FAILURE}"] if fails else []
        notes += self._perturb_after(request, held)
        return ExecuteReply(duration_s=steps * self.physics.dt, holding=held, perturbations=notes)

    def observe(self) -> Observation:
        """What perception reports, the base's pose included for a mobile robot."""
        seen = super().observe()
        if self._mobile is None:
            return seen
        return seen.model_copy(update={"base": self.base_observed(self.perturber.base_noise())})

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

    def close(self) -> None:
        """Release the physics client (the world is unusable afterwards)."""
        if not self._closed:
            self._closed = True
            self._p.disconnect()
