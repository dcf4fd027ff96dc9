"""The PyBullet simulator core: worlds, trajectory tracking, finger grasps, run ids."""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt
import pinocchio as pin
import pybullet
import pytest
from pybullet_utils.bullet_client import BulletClient

from proto.messages import (
    Action,
    CreateWorld,
    ExecuteRequest,
    Observation,
    RunRef,
    Trajectory,
    WorldFrame,
)
from proto.scene import Cylinder, Goal, MovableObject, Pose, Scene
from services.common.robots import PANDA
from services.common.scenarios import load_scene
from services.geometry import grasps
from services.geometry.ik import IkSolver
from services.geometry.robot import load_robot
from services.simulator import DEFAULT_PHYSICS, Simulator, SimWorld
from services.simulator.urdf import pybullet_urdf

Vec = npt.NDArray[np.float64]
EMPTY = Trajectory(t=[], q=[])
HOME = np.array(PANDA.home)


def lone_cylinder_scene() -> Scene:
    table = load_scene("clutter_table/15/problem_0").surface("table")
    cyl = MovableObject(
        id="cyl",
        geometry=Cylinder(radius=0.015, height=0.2),
        pose=Pose(xyz=(0.55, 0.0, table.top_z() + 0.1)),
    )
    return Scene(name="lone_cylinder", surfaces=[table], objects=[cyl], goal=Goal(holding="cyl"))


def smooth(waypoints: Sequence[Vec], speed: float = 0.8, dt: float = 0.02) -> Trajectory:
    """Quintic segments through `waypoints`, peak joint speed `speed` (rad/s)."""
    t, q, t0 = [0.0], [list(map(float, waypoints[0]))], 0.0
    for a, b in zip(waypoints[:-1], waypoints[1:], strict=True):
        duration = max(0.2, 1.875 * float(np.max(np.abs(b - a))) / speed)
        n = max(2, math.ceil(duration / dt))
        for k in range(1, n + 1):
            s = k / n
            q.append(list(map(float, a + (b - a) * (10 * s**3 - 15 * s**4 + 6 * s**5))))
            t.append(t0 + s * duration)
        t0 += duration
    return Trajectory(t=t, q=q)


class PybulletIK:
    """Arm configurations for tool poses, from PyBullet's IK (tests only: the product
    uses Pinocchio's)."""

    def __init__(self) -> None:
        self.p = BulletClient(connection_mode=pybullet.DIRECT)
        self.robot = self.p.loadURDF(
            str(pybullet_urdf(PANDA)), useFixedBase=True, flags=pybullet.URDF_IGNORE_VISUAL_SHAPES
        )
        by_link = {
            self.p.getJointInfo(self.robot, j)[12].decode(): j
            for j in range(self.p.getNumJoints(self.robot))
        }
        self.tool = by_link[PANDA.tool_frame]
        self.arm = [by_link[f"panda_link{i}"] for i in range(1, 8)]
        info = [self.p.getJointInfo(self.robot, j) for j in self.arm]
        self.lower = np.array([i[8] for i in info])
        self.upper = np.array([i[9] for i in info])

    def solve(self, xyz: Vec, quat: Sequence[float], seed: Vec) -> Vec:
        q = seed.copy()
        for _ in range(30):
            for j, v in zip(self.arm, q, strict=True):
                self.p.resetJointState(self.robot, j, float(v))
            sol = self.p.calculateInverseKinematics(
                self.robot,
                self.tool,
                list(xyz),
                list(quat),
                maxNumIterations=100,
                residualThreshold=1e-7,
            )
            q = np.clip(np.array(sol[:7]), self.lower, self.upper)
        for j, v in zip(self.arm, q, strict=True):
            self.p.resetJointState(self.robot, j, float(v))
        got = self.p.getLinkState(self.robot, self.tool, computeForwardKinematics=True)[4]
        assert np.linalg.norm(np.array(got) - xyz) < 1e-4, "test IK did not converge"
        return q


def side_grasp_rotation(yaw: float) -> Vec:
    """The tool orientation of a level side grasp from direction `yaw` (the reasoner's
    convention: z points at the cylinder's axis, x down along it)."""
    z = -np.array([math.cos(yaw), math.sin(yaw), 0.0])
    x = np.array([0.0, 0.0, -1.0])
    return np.column_stack([x, np.cross(z, x), z])


def quat_of(r: Vec) -> tuple[float, float, float, float]:
    w = math.sqrt(max(0.0, 1 + r[0, 0] + r[1, 1] + r[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1 + r[0, 0] - r[1, 1] - r[2, 2])) / 2, r[2, 1] - r[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1 - r[0, 0] + r[1, 1] - r[2, 2])) / 2, r[0, 2] - r[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1 - r[0, 0] - r[1, 1] + r[2, 2])) / 2, r[1, 0] - r[0, 1])
    return (x, y, z, w)


def side_grasp_line(
    ik: PybulletIK, grasp_xyz: Vec
) -> tuple[tuple[float, float, float, float], list[Vec]]:
    """A level side grasp at `grasp_xyz`, the hand coming from +y (the fingers close
    along world x): its tool orientation, and the configurations straight in along
    the approach axis, from 0.08 m back to the grasp."""
    rot = side_grasp_rotation(math.pi / 2)
    quat, approach_dir = quat_of(rot), rot[:, 2]
    q_grasp = ik.solve(grasp_xyz, quat, HOME)
    line = [ik.solve(grasp_xyz - 0.08 * approach_dir, quat, q_grasp)]
    for s in np.linspace(0.2, 1.0, 5):
        line.append(ik.solve(grasp_xyz - 0.08 * (1 - s) * approach_dir, quat, line[-1]))
    return quat, line


def request(
    run_id: str,
    gripper: Literal["close", "open"],
    approach: Trajectory = EMPTY,
    engage: Trajectory = EMPTY,
    retreat: Trajectory = EMPTY,
    object_id: str = "cyl",
) -> ExecuteRequest:
    return ExecuteRequest(
        run_id=run_id,
        action=Action(name="pick" if gripper == "close" else "place", args=[object_id]),
        object_id=object_id,
        gripper=gripper,
        approach=approach,
        engage=engage,
        retreat=retreat,
    )


# ---------------------------------------------------------------------- tests


def test_patched_urdf_resolves_every_mesh() -> None:
    text = pybullet_urdf(PANDA).read_text()
    assert "package://" not in text
    assert "panda_hand_tcp" in text


def test_clutter_world_settles_with_cylinders_upright_at_their_poses() -> None:
    scene = load_scene("clutter_table/15/problem_0")
    world = SimWorld(scene)
    try:
        poses = world.object_poses()
        table_top = scene.surface("table").top_z()
        for o in scene.objects:
            got = poses[o.id]
            assert isinstance(o.geometry, Cylinder)
            assert np.linalg.norm(np.subtract(got.xyz[:2], o.pose.xyz[:2])) < 2e-3, o.id
            # Resting on the table: centre half a height above its top face.
            assert abs(got.xyz[2] - o.pose.xyz[2]) < 2e-3, o.id
            assert abs(got.xyz[2] - (table_top + o.geometry.height / 2)) < 1e-3, o.id
            assert max(abs(got.rpy[0]), abs(got.rpy[1])) < 0.01, o.id
        assert np.max(np.abs(np.array(world.q()) - HOME)) < 1e-3
        assert world.fingers() == pytest.approx([PANDA.finger_open] * 2, abs=1e-4)
    finally:
        world.close()


def test_position_control_ends_at_the_last_configuration(sim: Simulator) -> None:
    created = sim.create(CreateWorld(run_id="r", scene=lone_cylinder_scene()))
    assert np.max(np.abs(np.array(created.q) - HOME)) < 1e-3
    goal = HOME + np.array([-0.9, 0.3, 0.4, 0.5, -0.6, 0.4, 0.8])
    traj = smooth([HOME, goal], speed=2.0)  # near the rated joint speeds
    before = sim.observe(RunRef(run_id="r")).sim_time_s
    reply = sim.execute(request("r", "open", approach=traj))
    obs = sim.observe(RunRef(run_id="r"))
    assert np.max(np.abs(np.array(obs.q) - goal)) < 0.01
    assert reply.holding is None and obs.holding is None and obs.grasp is None
    # The fingers were open already, so the action lasts the trajectory (to a step).
    assert reply.duration_s == pytest.approx(traj.duration, abs=2 / 240)
    assert obs.sim_time_s - before >= reply.duration_s


def test_trajectory_is_tracked_along_the_way() -> None:
    world = SimWorld(lone_cylinder_scene())
    try:
        goal = HOME + np.array([0.8, 0.2, -0.3, 0.6, 0.5, -0.4, 0.3])
        traj = smooth([HOME, goal], speed=2.0)
        half = Trajectory(t=traj.t[: len(traj.t) // 2], q=traj.q[: len(traj.q) // 2])
        world.execute(request("r", "open", approach=half))
        # Stopped halfway, the arm is where the planned path is at that time.
        assert np.max(np.abs(np.array(world.q()) - np.array(half.q[-1]))) < 0.01
    finally:
        world.close()


def test_finger_grasp_lifts_the_cylinder_and_open_releases_it(sim: Simulator) -> None:
    scene = lone_cylinder_scene()
    sim.create(CreateWorld(run_id="g", scene=scene))
    start = sim.observe(RunRef(run_id="g")).objects["cyl"]
    ik = PybulletIK()
    grasp_xyz = np.array(start.xyz)
    quat, line = side_grasp_line(ik, grasp_xyz)
    q_pre, q_grasp = line[0], line[-1]
    q_lift = ik.solve(grasp_xyz + [0.0, 0.0, 0.1], quat, q_grasp)

    reply = sim.execute(
        request(
            "g",
            "close",
            approach=smooth([HOME, q_pre]),
            engage=smooth(line, speed=0.2),
            retreat=smooth([q_grasp, q_lift], speed=0.3),
        )
    )
    obs = sim.observe(RunRef(run_id="g"))
    assert reply.holding == "cyl"
    assert obs.holding == "cyl"
    lifted = obs.objects["cyl"]
    assert lifted.xyz[2] - start.xyz[2] == pytest.approx(0.1, abs=5e-3)
    assert np.linalg.norm(np.subtract(lifted.xyz[:2], start.xyz[:2])) < 5e-3
    check_grasp_is_object_in_tool_frame(sim.world("g"), obs)

    # Carried fast, the cylinder stays put in the hand.
    q_far = ik.solve(np.array([0.35, -0.3, 0.35]), quat, q_lift)
    sim.execute(
        request(
            "g",
            "close",
            approach=smooth([q_lift, q_far], speed=2.0),
            retreat=smooth([q_far, q_lift], speed=2.0),
        )
    )
    carried = sim.observe(RunRef(run_id="g"))
    assert carried.holding == "cyl" and carried.grasp is not None and obs.grasp is not None
    assert np.linalg.norm(np.subtract(carried.grasp.xyz, obs.grasp.xyz)) < 2e-3

    # Set it down, open, back off: released, standing near where it was.
    down, back = smooth([q_lift, q_grasp], speed=0.3), smooth([q_grasp, q_pre], speed=0.3)
    reply = sim.execute(request("g", "open", engage=down, retreat=back))
    obs = sim.observe(RunRef(run_id="g"))
    assert reply.holding is None and obs.holding is None and obs.grasp is None
    placed = obs.objects["cyl"]
    assert placed.xyz[2] == pytest.approx(start.xyz[2], abs=2e-3)
    assert max(abs(placed.rpy[0]), abs(placed.rpy[1])) < 0.02
    assert np.linalg.norm(np.subtract(placed.xyz[:2], start.xyz[:2])) < 5e-3
    assert sim.world("g").fingers() == pytest.approx([PANDA.finger_open] * 2, abs=1e-3)
    # The arm waited only for the pads to clear the cylinder (release_gap of the
    # stroke) and the hand opened the rest of the way while it backed off.
    ph = sim.world("g").physics
    stroke_s = (PANDA.finger_open - 0.015) / ph.finger_speed
    gap_s = ph.release_gap / ph.finger_speed
    arm_s = down.t[-1] + back.t[-1]
    assert arm_s + gap_s - 0.01 <= reply.duration_s < arm_s + stroke_s - 0.5 * (stroke_s - gap_s)


def test_pads_shut_on_a_released_object_are_freed_without_dragging_it(sim: Simulator) -> None:
    """The lock-up itself (rigid pads stuck on a cylinder while their motors push
    outwards) comes and goes with the solver; what is tested is the way out: pads that
    touch the released object open fully, it stays where it stands, and the two
    collide again afterwards."""
    scene = lone_cylinder_scene()
    sim.create(CreateWorld(run_id="u", scene=scene))
    start = sim.observe(RunRef(run_id="u")).objects["cyl"]
    _, line = side_grasp_line(PybulletIK(), np.array(start.xyz))
    reply = sim.execute(
        request("u", "close", approach=smooth([HOME, line[0]]), engage=smooth(line, speed=0.2))
    )
    assert reply.holding == "cyl"
    world = sim.world("u")
    assert all(world.touching("cyl"))
    assert world._unlock_fingers("cyl", PANDA.finger_open) > 0
    assert world.fingers() == pytest.approx([PANDA.finger_open] * 2, abs=1e-3)
    assert not any(world.touching("cyl"))
    after = sim.observe(RunRef(run_id="u")).objects["cyl"]
    assert np.linalg.norm(np.subtract(after.xyz, start.xyz)) < 3e-3
    assert world._unlock_fingers("cyl", PANDA.finger_open) == 0  # nothing to free
    # Collisions are back on: closed again, the pads stop on the cylinder, not in it.
    world._close_gripper()
    assert all(world.touching("cyl"))
    assert min(world.fingers()) > 0.01


@dataclass
class HighGrasp:
    """A lone cylinder at a far slot of non_monotonic/8_cylinders, and the Panda's
    first side grasp of it at 0.9 of its height (of 120 yaws; only a few reach)."""

    start: Vec  # where it stands after settling
    ik: IkSolver
    rng: np.random.Generator
    tool: pin.SE3  # the grasp's tool pose
    q_grasp: Vec
    line: list[Vec]  # straight in from 0.08 m back to the grasp


def high_grasp_at(sim: Simulator, run_id: str, xy: tuple[float, float], points: int) -> HighGrasp:
    table = load_scene("non_monotonic/8_cylinders").surface("table")
    shape = Cylinder(radius=0.015, height=0.2)
    cyl = MovableObject(id="cyl", geometry=shape, pose=Pose(xyz=(*xy, table.top_z() + 0.1)))
    scene = Scene(name=run_id, surfaces=[table], objects=[cyl], goal=Goal(holding="cyl"))
    sim.create(CreateWorld(run_id=run_id, scene=scene))
    start = np.array(sim.observe(RunRef(run_id=run_id)).objects["cyl"].xyz)
    ik, rng = IkSolver(load_robot("panda")), np.random.default_rng(0)
    object_frame = pin.SE3(np.eye(3), start)
    for k in range(120):
        tool = object_frame * grasps.tool_in_object(shape, 2 * math.pi * k / 120, 0.9)
        q_grasp = ik.solve(tool, HOME, rng)
        if q_grasp is not None:
            break
    assert q_grasp is not None
    line = [
        ik.solve(grasps.backed_off(tool, 0.08 * (1 - s)), q_grasp, rng)
        for s in np.linspace(0, 1, points)
    ]
    assert all(q is not None for q in line)
    return HighGrasp(start, ik, rng, tool, q_grasp, [q for q in line if q is not None])


def test_a_cylinder_held_high_does_not_creep_in_the_grip_on_fast_carries(
    sim: Simulator,
) -> None:
    """Held at 0.9 of its height (the only grasps there are at non_monotonic/8's outer
    slots), a cylinder hangs 8 cm below the pads. Carried four times at up to 2 rad/s
    with nothing touching it, at 50 solver iterations it crept round the closing axis
    by 6.5, 12, 14 and 34 degrees; with the hand closed the solver runs longer."""
    g = high_grasp_at(sim, "c", (0.9, -0.25), points=6)
    at, q_grasp, approach = g.start, g.q_grasp, g.line

    def solve(target: pin.SE3, seed: Vec) -> Vec | None:
        return g.ik.solve(target, seed, g.rng)

    def tool_at(xyz: Vec, seed: Vec) -> Vec:
        """A level side grasp pose at `xyz`, the hand from the base's side if it can."""
        facing = math.atan2(xyz[1], xyz[0]) + math.pi
        for k in range(40):
            yaw = facing + (k + 1) // 2 * (-1) ** k * math.pi / 20
            q = solve(pin.SE3(side_grasp_rotation(yaw), xyz), seed)
            if q is not None:
                return q
        raise AssertionError(f"no IK at {xyz}")

    q_lift = solve(grasps.lifted(g.tool, 0.1), q_grasp)
    assert q_lift is not None
    reply = sim.execute(
        request(
            "c",
            "close",
            approach=smooth([HOME, approach[0]]),
            engage=smooth(approach, speed=0.2),
            retreat=smooth([q_grasp, q_lift], speed=0.3),
        )
    )
    assert reply.holding == "cyl"

    def axis_in_hand() -> Vec:
        grasp = sim.observe(RunRef(run_id="c")).grasp
        assert grasp is not None
        quat = pybullet.getQuaternionFromEuler(grasp.rpy)
        return np.array(pybullet.getMatrixFromQuaternion(quat)).reshape(3, 3)[:, 2]

    held = axis_in_hand()
    z = at[2] + 0.08
    q_mid = tool_at(np.array([0.45, 0.45, z + 0.15]), q_lift)
    q_near = tool_at(np.array([0.6, -0.1, z + 0.1]), q_lift)
    for leg in ([q_lift, q_mid], [q_mid, q_near], [q_near, q_mid], [q_mid, q_lift]):
        sim.execute(request("c", "close", approach=smooth(leg, speed=2.0)))
        turned = math.degrees(math.acos(min(1.0, float(held @ axis_in_hand()))))
        assert turned < 2.5, f"turned {turned:.1f} degrees in the grip"


def test_a_cylinder_let_go_at_a_far_slot_touches_neither_pad(sim: Simulator) -> None:
    """Set down at non_monotonic/8_cylinders' surface_9 after a lift, and let go: the
    cylinder stands where it was and the open pads are off it. (In whole runs, seeds 3
    and 4 of the Panda's baseline, one followed a pad 1.5 cm while the pads' contacts
    stayed anchored; the pads' contacts now start afresh as they open. This lone
    set-down does not reproduce that: it checks the release, not the fix.)"""
    g = high_grasp_at(sim, "s", (-0.1, 0.9), points=9)
    start, q_grasp, path = g.start, g.q_grasp, g.line
    q_lift = g.ik.solve(grasps.lifted(g.tool, 0.05), q_grasp, g.rng)
    assert q_lift is not None
    reply = sim.execute(
        request("s", "close", approach=smooth([HOME, path[0]]), engage=smooth(path, speed=0.2))
    )
    assert reply.holding == "cyl"
    sim.execute(request("s", "close", approach=smooth([q_grasp, q_lift, q_grasp], speed=0.5)))
    assert all(sim.world("s").touching("cyl"))
    reply = sim.execute(request("s", "open", retreat=smooth(path[::-1], speed=0.2)))
    assert reply.holding is None
    after = sim.observe(RunRef(run_id="s")).objects["cyl"]
    assert float(np.linalg.norm(np.subtract(after.xyz, start))) < 0.004
    assert not any(sim.world("s").touching("cyl"))


def check_grasp_is_object_in_tool_frame(world: SimWorld, obs: Observation) -> None:
    assert obs.grasp is not None and obs.holding is not None
    tool_pos, tool_quat = world.tool_transform()
    pos, quat = pybullet.multiplyTransforms(
        tool_pos, tool_quat, obs.grasp.xyz, pybullet.getQuaternionFromEuler(obs.grasp.rpy)
    )
    held = obs.objects[obs.holding]
    assert np.allclose(pos, held.xyz, atol=1e-6)
    assert np.allclose(pybullet.getEulerFromQuaternion(quat), held.rpy, atol=1e-6)
    # Held centred between the pads, where the grasp was aimed.
    assert np.linalg.norm(obs.grasp.xyz) < 3e-3


def test_closing_on_nothing_holds_nothing(sim: Simulator) -> None:
    sim.create(CreateWorld(run_id="e", scene=lone_cylinder_scene()))
    reply = sim.execute(request("e", "close"))
    assert reply.holding is None
    assert sim.world("e").fingers() == pytest.approx([0.0, 0.0], abs=1e-3)
    assert reply.duration_s <= DEFAULT_PHYSICS.gripper_max_s + 1e-9


def test_same_scene_and_commands_give_the_same_observations(sim: Simulator) -> None:
    scene = load_scene("clutter_table/15/problem_0")
    # The hand goes down among the cylinders, then swings sideways through them.
    low = np.array([0.0, 0.22, 0.0, -2.54, 0.0, 3.28, 0.785])
    sweep = smooth([HOME, low, low + [0.5, 0, 0, 0, 0, 0, 0]], speed=1.5)
    for run in ("a", "b"):
        sim.create(CreateWorld(run_id=run, scene=scene))
    # Interleaved, so the two physics clients also prove independent.
    for run in ("a", "b"):
        sim.execute(request(run, "close", approach=sweep, object_id="object_0"))
    a, b = sim.observe(RunRef(run_id="a")), sim.observe(RunRef(run_id="b"))
    assert a == b
    moved = [
        k
        for k, p in a.objects.items()
        if np.linalg.norm(np.subtract(p.xyz, scene.object(k).pose.xyz)) > 5e-3
    ]
    assert moved, "the sweep should disturb some object (else the test proves little)"


def test_a_realtime_world_takes_the_robots_time_and_the_same_steps(sim: Simulator) -> None:
    """Pacing changes the wall clock only: a realtime world's action lasts at least its
    robot time, and it ends in the same state as an unpaced world's."""
    scene = load_scene("clutter_table/15/problem_0")
    low = np.array([0.0, 0.22, 0.0, -2.54, 0.0, 3.28, 0.785])
    sweep = smooth([HOME, low, low + [0.5, 0, 0, 0, 0, 0, 0]], speed=1.5)
    sim.create(CreateWorld(run_id="fast", scene=scene))
    sim.create(CreateWorld(run_id="paced", scene=scene, realtime=True))
    walls = {}
    for run in ("fast", "paced"):
        t = time.monotonic()
        reply = sim.execute(request(run, "close", approach=sweep, object_id="object_0"))
        walls[run] = (time.monotonic() - t, reply.duration_s)
    wall, robot = walls["paced"]
    assert robot > 1.0 and wall >= robot
    assert walls["fast"][1] == robot
    assert sim.observe(RunRef(run_id="fast")) == sim.observe(RunRef(run_id="paced"))


def test_perturb_move_teleports_an_object_at_rest(sim: Simulator) -> None:
    sim.create(CreateWorld(run_id="p", scene=lone_cylinder_scene()))
    z = sim.observe(RunRef(run_id="p")).objects["cyl"].xyz[2]
    sim.perturb_move("p", "cyl", (0.6, 0.1, z))
    sim.execute(request("p", "open"))  # lets time pass
    pose = sim.observe(RunRef(run_id="p")).objects["cyl"]
    assert pose.xyz == pytest.approx((0.6, 0.1, z), abs=1e-3)
    with pytest.raises(ValueError, match="object_id"):
        sim.perturb_move("p", "nope", (0.6, 0.1, z))


def test_bad_trajectories_raise_value_error_naming_the_field(sim: Simulator) -> None:
    sim.create(CreateWorld(run_id="v", scene=lone_cylinder_scene()))
    home = list(PANDA.home)
    cases = {
        "approach.q[1]": Trajectory(t=[0.0, 1.0], q=[home, home[:6]]),
        "engage.t[1]": Trajectory(t=[0.0, 0.0], q=[home, home]),
        "retreat.q[0]": Trajectory(t=[0.0], q=[[v + 0.5 for v in home]]),
        "approach.q[1][0]": Trajectory(t=[0.0, 0.1], q=[home, [home[0] + 1.0, *home[1:]]]),
        "engage.q[1][3]": Trajectory(t=[0.0, 5.0], q=[home, [*home[:3], 0.5, *home[4:]]]),
    }
    for field, traj in cases.items():
        name = field.split(".")[0]
        with pytest.raises(ValueError, match=field.replace("[", r"\[").replace("]", r"\]")):
            sim.execute(request("v", "open", **{name: traj}))  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="object_id"):
        sim.execute(request("v", "open", object_id="nope"))
    # Nothing ran: the arm has not moved.
    assert sim.observe(RunRef(run_id="v")).q == pytest.approx(home, abs=1e-3)


def test_unknown_run_id_raises_key_error(sim: Simulator) -> None:
    with pytest.raises(KeyError):
        sim.observe(RunRef(run_id="missing"))
    with pytest.raises(KeyError):
        sim.execute(request("missing", "open"))
    with pytest.raises(KeyError):
        sim.destroy(RunRef(run_id="missing"))
    sim.create(CreateWorld(run_id="x", scene=lone_cylinder_scene()))
    assert sim.destroy(RunRef(run_id="x")).ok
    with pytest.raises(KeyError):
        sim.observe(RunRef(run_id="x"))


def test_a_lying_cylinder_pushed_stops_rolling_on_the_table() -> None:
    """Knocked over, a cylinder rolls on a line contact; rolling resistance stops it
    (without it one rolled 4 m, off the table). Upright ones go without."""
    scene = load_scene("clutter_table/15/problem_0").model_copy(deep=True)
    lying = scene.objects[5]
    lying.pose = Pose(xyz=(0.3, 0.25, 0.011), rpy=(math.pi / 2, 0.0, 0.0))
    world = SimWorld(scene)
    try:
        body = world._objects[lying.id]
        world._p.resetBaseVelocity(body, [0.0, -0.3, 0.0], [20.0, 0.0, 0.0])
        for _ in range(world._steps_for(5.0)):
            world._step()
        pos, _ = world._p.getBaseVelocity(body)
        at = world.object_poses()[lying.id].xyz
        assert world._lying == {lying.id}
        assert float(np.linalg.norm(pos)) < 1e-3  # at rest
        assert at[1] > -0.05 and at[2] > 0.0  # still on the table, near where it lay
    finally:
        world.close()


class ListSink:
    def __init__(self, watching: bool = True) -> None:
        self.watching = watching
        self.frames: list[WorldFrame] = []

    def wanted(self) -> bool:
        return self.watching

    def send(self, frame: WorldFrame) -> None:
        self.frames.append(frame)


def test_frames_are_taken_only_while_wanted_and_change_nothing() -> None:
    """A watched world sends a frame every 0.1 s of robot time, the last one as the
    world ends; an unwatched one sends nothing; both end where an unfed world ends."""
    scene = load_scene("clutter_table/15/problem_0")
    low = np.array([0.0, 0.22, 0.0, -2.54, 0.0, 3.28, 0.785])
    sweep = smooth([HOME, low, low + [0.5, 0, 0, 0, 0, 0, 0]], speed=1.5)
    sinks = {"watched": ListSink(), "unwatched": ListSink(watching=False), "plain": None}
    sim = Simulator(frame_sink=lambda run_id: sinks[run_id])
    try:
        for run in sinks:
            sim.create(CreateWorld(run_id=run, scene=scene))
            sim.execute(request(run, "close", approach=sweep, object_id="object_0"))
        seen = {run: sim.observe(RunRef(run_id=run)) for run in sinks}
    finally:
        sim.close()
    assert seen["watched"] == seen["plain"] == seen["unwatched"]
    frames = sinks["watched"].frames  # type: ignore[union-attr]
    assert len(frames) >= 10 and [f.seq for f in frames] == list(range(len(frames)))
    assert np.allclose(np.diff([f.sim_time_s for f in frames]), 0.1, atol=1e-6)
    last = frames[-1]
    assert seen["watched"].sim_time_s - last.sim_time_s < 0.1 + 1e-6
    assert np.allclose(last.q, seen["watched"].q, atol=0.05)
    assert set(last.objects) == set(seen["watched"].objects)
    assert sinks["unwatched"].frames == []  # type: ignore[union-attr]
