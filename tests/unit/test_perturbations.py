"""A changing world in the simulator: objects moved, failed grasps, noisy perception."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pytest

from proto.messages import CreateWorld, RunRef
from proto.scene import MoveModel, PerturbationModel, Scene
from services.common.scenarios import load_scene
from services.simulator import Simulator, SimWorld
from services.simulator.perturbations import REGION_CLEARANCE, Perturber
from tests.unit.test_simulator import (
    HOME,
    PybulletIK,
    Vec,
    lone_cylinder_scene,
    quat_of,
    request,
    side_grasp_rotation,
    smooth,
)


@pytest.fixture
def sim() -> Iterator[Simulator]:
    s = Simulator()
    yield s
    s.close()


def with_model(scene: Scene, **fields: object) -> Scene:
    return scene.model_copy(update={"perturbation": PerturbationModel.model_validate(fields)})


def idle(sim: Simulator, run: str, object_id: str = "cyl") -> list[str]:
    """An action that moves nothing (the hand opens where it is): time passes."""
    return sim.execute(request(run, "open", object_id=object_id)).perturbations


def test_move_prob_one_moves_the_object_to_its_initial_pose_plus_the_offset(
    sim: Simulator,
) -> None:
    scene = with_model(lone_cylinder_scene(), move_prob=1.0)
    sim.create(CreateWorld(run_id="m", scene=scene))
    start = sim.observe(RunRef(run_id="m")).objects["cyl"]
    # Somewhere else first, so "initial pose + offset" is not "current pose + offset".
    sim.perturb_move("m", "cyl", (0.7, -0.1, start.xyz[2]))
    notes = idle(sim, "m")
    x0, y0, _ = scene.object("cyl").pose.xyz
    assert notes == [f"cyl moved from (0.700, -0.100) to ({x0 + 0.02:.3f}, {y0 + 0.02:.3f})"]
    pose = sim.observe(RunRef(run_id="m")).objects["cyl"]
    assert pose.xyz[0] == pytest.approx(x0 + 0.02, abs=1e-3)
    assert pose.xyz[1] == pytest.approx(y0 + 0.02, abs=1e-3)
    # Settled: standing upright on the table, as it started.
    assert pose.xyz[2] == pytest.approx(start.xyz[2], abs=1e-3)
    assert max(abs(pose.rpy[0]), abs(pose.rpy[1])) < 0.01


def test_move_prob_zero_moves_nothing(sim: Simulator) -> None:
    scene = with_model(
        load_scene("clutter_table/15/problem_0"),
        move_prob=0.0,
        move={"kind": "uniform_region", "region": [0.4, 0.9, -0.3, 0.3]},
    )
    sim.create(CreateWorld(run_id="z", scene=scene))
    before = sim.observe(RunRef(run_id="z")).objects
    for _ in range(5):
        assert idle(sim, "z", "object_0") == []
    after = sim.observe(RunRef(run_id="z")).objects
    for oid, pose in before.items():
        assert math.dist(pose.xyz, after[oid].xyz) < 1e-4, oid


def region_run(sim: Simulator, run: str, seed: int, actions: int = 6) -> list[str]:
    scene = with_model(
        load_scene("clutter_table/15/problem_0"),
        move_prob=0.5,
        move={"kind": "uniform_region", "region": [0.3, 0.9, -0.3, 0.3]},
    )
    sim.create(CreateWorld(run_id=run, scene=scene, seed=seed))
    notes: list[str] = []
    for _ in range(actions):
        notes += idle(sim, run, "object_0")
    return notes


def test_same_seed_gives_the_same_perturbations(sim: Simulator) -> None:
    a = region_run(sim, "a", seed=11)
    b = region_run(sim, "b", seed=11)
    c = region_run(sim, "c", seed=12)
    assert a == b
    assert sim.observe(RunRef(run_id="a")) == sim.observe(RunRef(run_id="b"))
    assert 0 < len(a) < 6, "p = 0.5 over 6 actions should move some objects, not all"
    assert a != c


def test_region_moves_land_free_inside_the_region(sim: Simulator) -> None:
    region = (0.3, 0.9, -0.3, 0.3)
    scene = with_model(
        load_scene("clutter_table/15/problem_0"),
        move_prob=1.0,
        move={"kind": "uniform_region", "region": list(region)},
    )
    sim.create(CreateWorld(run_id="r", scene=scene, seed=5))
    radius = 0.015
    for _ in range(4):
        (note,) = idle(sim, "r", "object_0")
        moved = note.split()[0]
        poses = sim.observe(RunRef(run_id="r")).objects
        x, y, z = poses[moved].xyz
        assert region[0] <= x <= region[1] and region[2] <= y <= region[3]
        to = tuple(float(v) for v in note.rsplit("(", 1)[1].rstrip(")").split(", "))
        assert math.dist((x, y), to) < 2e-3  # where it was set down, then settled
        assert z == pytest.approx(scene.surface("table").top_z() + 0.1, abs=1e-3)
        for oid, pose in poses.items():
            if oid != moved:
                assert math.dist((x, y), pose.xyz[:2]) >= 2 * radius + REGION_CLEARANCE - 2e-3


def pick_configurations(start_xyz: tuple[float, float, float]) -> tuple[Vec, list[Vec], Vec]:
    """Stand-off, the straight line in, and the lifted configuration of a level side
    grasp of the lone cylinder (lifted 5 cm, as the reasoner's picks are)."""
    ik = PybulletIK()
    rot = side_grasp_rotation(math.pi / 2)
    quat, approach_dir = quat_of(rot), rot[:, 2]
    grasp_xyz = np.array(start_xyz)
    q_grasp = ik.solve(grasp_xyz, quat, HOME)
    q_pre = ik.solve(grasp_xyz - 0.08 * approach_dir, quat, q_grasp)
    line = [q_pre]
    for s in np.linspace(0.2, 1.0, 5):
        line.append(ik.solve(grasp_xyz - 0.08 * (1 - s) * approach_dir, quat, line[-1]))
    q_lift = ik.solve(grasp_xyz + [0.0, 0.0, 0.05], quat, line[-1])
    return q_pre, line, q_lift


@pytest.mark.parametrize("prob", [0.0, 1.0])
def test_grasp_fail_prob_one_makes_a_real_grasp_fail(sim: Simulator, prob: float) -> None:
    scene = with_model(lone_cylinder_scene(), grasp_fail_prob=prob)
    sim.create(CreateWorld(run_id="g", scene=scene))
    start = sim.observe(RunRef(run_id="g")).objects["cyl"]
    q_pre, line, q_lift = pick_configurations(start.xyz)
    pick = request(
        "g",
        "close",
        approach=smooth([HOME, q_pre]),
        engage=smooth(line, speed=0.2),
        retreat=smooth([line[-1], q_lift], speed=0.3),
    )
    if prob == 0.0:
        # A hand closed on nothing first: the pick must open it before reaching in.
        assert sim.execute(request("g", "close")).holding is None
    reply = sim.execute(pick)
    obs = sim.observe(RunRef(run_id="g"))
    if prob == 0.0:
        # The same pick succeeds when grasps do not fail: the failure is the model's.
        assert reply.holding == "cyl" and obs.holding == "cyl" and reply.perturbations == []
        assert obs.objects["cyl"].xyz[2] - start.xyz[2] == pytest.approx(0.05, abs=5e-3)
        return
    assert reply.holding is None and obs.holding is None
    assert reply.perturbations == [
        "grasp of cyl failed: the fingers stalled short of it and never closed on it"
    ]
    # Never touched: the cylinder still stands where it was.
    assert math.dist(obs.objects["cyl"].xyz, start.xyz) < 1e-3
    assert not any(sim.world("g").touching("cyl"))


def test_perception_noise_perturbs_observed_poses_but_not_the_physics() -> None:
    base = load_scene("clutter_table/15/problem_0")
    noisy = SimWorld(with_model(base, perception_noise=0.003), seed=2)
    quiet = SimWorld(base, seed=2)
    try:
        truth = quiet.object_poses()
        errors = []
        for _ in range(40):
            seen = noisy.observe().objects
            for oid, pose in seen.items():
                errors.append(np.subtract(pose.xyz, truth[oid].xyz))
                assert pose.rpy == truth[oid].rpy
        err = np.array(errors)
        assert err.shape == (40 * 15, 3)
        assert np.all(err[:, 2] == 0.0)
        std = err[:, :2].std(axis=0)
        assert std == pytest.approx([0.003, 0.003], rel=0.1)
        assert np.abs(err[:, :2].mean(axis=0)).max() < 0.0005
        # The physics state is exact: the noisy world's bodies are where the quiet
        # world's are.
        assert noisy.object_poses() == truth
        assert quiet.observe().objects == truth
    finally:
        noisy.close()
        quiet.close()


def test_region_model_without_a_region_is_rejected() -> None:
    model = PerturbationModel(move_prob=0.1, move=MoveModel(kind="uniform_region"))
    with pytest.raises(ValueError, match="perturbation.move.region"):
        Perturber(model, seed=0)


def test_perturbations_come_after_an_actions_last_leg_only(sim: Simulator) -> None:
    scene = with_model(lone_cylinder_scene(), move_prob=1.0)
    sim.create(CreateWorld(run_id="l", scene=scene))
    first_leg = request("l", "open").model_copy(update={"final": False})
    assert sim.execute(first_leg).perturbations == []
    assert len(sim.execute(request("l", "open")).perturbations) == 1
