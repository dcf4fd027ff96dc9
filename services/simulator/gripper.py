"""The robot's hand in physics: its fingers' motors and their coupling, the friction
anchors of a grasp, closing until blocked, and opening (the ramped target that lets an
opening run on beside the arm's motion, and the ways a released object is let go).

The hand does not step the world itself: it is given the world's `step` (one physics
step, with all that a step entails) and `steps_for` (seconds to steps), and the
world's lookup from object id to body.
"""

from __future__ import annotations

from collections.abc import Callable

import pybullet
from pybullet_utils.bullet_client import BulletClient

from services.simulator.perturbations import STALL_GAP
from services.simulator.physics import PhysicsParams


class Gripper:
    """The fingers of one robot, and whether the hand is closed or opening."""

    def __init__(
        self,
        p: BulletClient,
        robot: int,
        fingers: list[int],
        physics: PhysicsParams,
        finger_open: float,
        step: Callable[[], None],
        steps_for: Callable[[float], int],
        body_of: Callable[[str], int],
    ) -> None:
        self._p = p
        self._robot = robot
        self.fingers = fingers
        self.physics = physics
        self.finger_open = finger_open
        self._step = step
        self._steps_for = steps_for
        self._body = body_of
        self.closed = False
        # The fingers' ramped target while the hand opens beside the arm's motion.
        self._opening: float | None = None

    def couple(self) -> None:
        """Make a two-finger hand's fingers move together (a hand of another finger
        count is left as it is)."""
        if len(self.fingers) == 2:
            # The real hands move both fingers together (the Panda by one motor, the
            # 2F-85 by its linkage). Without this, two independent force-limited slides
            # leave a held object free to drift sideways through the grip (measured
            # 2.6 mm off centre and 0.12 rad of tilt after a carry, then a topple on
            # set-down). A stiffer coupling (1000 N) made contacts violent enough to
            # fling a neighbouring cylinder off the table; 50 N holds them level.
            c = self._p.createConstraint(
                self._robot,
                self.fingers[0],
                self._robot,
                self.fingers[1],
                pybullet.JOINT_GEAR,
                [0, 0, 1],
                [0, 0, 0],
                [0, 0, 0],
            )
            self._p.changeConstraint(c, gearRatio=-1, maxForce=50, erp=0.1)

    def command_to(self, position: float) -> None:
        ph = self.physics
        n = len(self.fingers)
        self._p.setJointMotorControlArray(
            self._robot,
            self.fingers,
            pybullet.POSITION_CONTROL,
            targetPositions=[position] * n,
            targetVelocities=[0.0] * n,
            forces=[ph.grip_force] * n,
            positionGains=[ph.finger_position_gain] * n,
            velocityGains=[1.0] * n,
        )

    def _command_closing(self) -> None:
        # Velocity control with a force cap is how the real hand grasps: it closes at
        # a set speed until blocked, then keeps pushing with the grip force.
        ph = self.physics
        n = len(self.fingers)
        self._p.setJointMotorControlArray(
            self._robot,
            self.fingers,
            pybullet.VELOCITY_CONTROL,
            targetVelocities=[-ph.finger_speed] * n,
            forces=[ph.grip_force] * n,
        )

    def state(self) -> tuple[list[float], list[float]]:
        """The fingers' positions and velocities."""
        states = self._p.getJointStates(self._robot, self.fingers)
        return [s[0] for s in states], [s[1] for s in states]

    def close(self, stall_near: int | None = None) -> int:
        """Close until blocked; with `stall_near` (a body), each finger stalls where it
        comes within `STALL_GAP` of that body, so the grasp never catches it."""
        ph = self.physics
        self.closed = True
        self._anchor(ph.finger.anchor)
        self._command_closing()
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
                self._stall_near(stall_near, stalled)
            _, vel = self.state()
            moving = any(abs(v) > ph.gripper_still_speed for v in vel)
            still = 0 if moving else still + 1
            if k > warmup and still >= needed:
                steps = k
                break
        self._solve_for_holding(True)
        return steps

    def _stall_near(self, body: int, stalled: set[int]) -> None:
        for finger in self.fingers:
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

    def _anchor(self, on: bool) -> None:
        for finger in self.fingers:
            self._p.changeDynamics(self._robot, finger, frictionAnchor=int(on))

    def open(self, released: str | None = None) -> int:
        """Open the hand; the steps spent.

        Letting go of `released`, it waits only until each pad has backed off the
        object by `PhysicsParams.release_gap`: the rest of the stroke is left to
        `advance_opening`, during the retreat, as a real hand's opening runs beside
        the arm's motion. Either way the hand is fully open before the next action."""
        ph = self.physics
        self.closed = False
        self._solve_for_holding(False)
        # An anchored contact holds on to its first point while the pads part, so an
        # opening finger dragged the object with it (measured: a released cylinder left
        # touching one pad, 30 mm from the other, and toppled by the retreat).
        self._anchor(False)
        if released is not None:
            self._drop_pad_contacts(released)
        target = self.finger_open
        limit = self._steps_for(ph.gripper_max_s)
        pos, _ = self.state()
        clear = [min(target, x + ph.release_gap) for x in pos] if released else None
        # A ramped target opens at the hand's speed instead of snapping open.
        self._opening = min(pos)
        for k in range(1, limit + 1):
            self.advance_opening()
            self._step()
            pos, _ = self.state()
            if clear is not None and all(x >= c for x, c in zip(pos, clear, strict=True)):
                return k
            if self._opening is None and self._is_open():
                return k
        self._opening = None
        return limit + (self.unlock(released, target) if released else 0)

    def advance_opening(self) -> None:
        """One step of an opening under way: the fingers' target moves on at the hand's
        speed, and the opening ends once it reaches fully open."""
        if self._opening is None:
            return
        target = self.finger_open
        step = self.physics.finger_speed * self.physics.dt
        ramp = self._opening
        ramp = min(target, ramp + step) if ramp < target else max(target, ramp - step)
        self.command_to(ramp)
        self._opening = None if ramp == target else ramp

    def _is_open(self) -> bool:
        target = self.finger_open
        return all(abs(x - target) < 1e-4 for x in self.state()[0])

    def finish_opening(self) -> int:
        """Steps until an opening left running by the retreat is done."""
        if self.closed:
            return 0
        steps = 0
        limit = self._steps_for(self.physics.gripper_max_s)
        while steps < limit and (self._opening is not None or not self._is_open()):
            self.advance_opening()
            self._step()
            steps += 1
        self._opening = None
        return steps

    def _drop_pad_contacts(self, released: str) -> None:
        """Starts the pads' contacts with the object being let go afresh (one step
        without them, the object standing on its support).

        Turning the friction anchors off leaves the contact points already made
        anchored, and a released cylinder followed the opening pad
        (docs/decisions/0011-grip-physics.md)."""
        body = self._body(released)
        pads = self._pads_on(body)
        self._collide_pads(body, pads, False)
        if pads:
            self._step()
        self._collide_pads(body, pads, True)

    def _pads_on(self, body: int) -> list[int]:
        """The finger links in contact with `body`."""
        return [
            f for f in self.fingers if self._p.getContactPoints(self._robot, body, linkIndexA=f)
        ]

    def _collide_pads(self, body: int, pads: list[int], on: bool) -> None:
        for finger in pads:
            self._p.setCollisionFilterPair(self._robot, body, finger, -1, int(on))

    def unlock(self, released: str, target: float) -> int:
        """Steps spent freeing fingers that stayed shut on the object just released.

        Now and then the rigid pads' contacts with a cylinder lock up in the solver,
        and the retreat drags it (docs/decisions/0011-grip-physics.md). A real hand
        opens; so here the locked pads stop colliding with that object until they are
        open, and then collide again. Only with that object: a finger held back by
        a neighbour is a real contact."""
        body = self._body(released)
        locked = self._pads_on(body)
        if not locked:
            return 0
        self._collide_pads(body, locked, False)
        self.command_to(target)
        steps, limit = 0, self._steps_for(self.physics.gripper_max_s)
        while steps < limit and not self._is_open():
            self._step()
            steps += 1
        self._collide_pads(body, locked, True)
        return steps
