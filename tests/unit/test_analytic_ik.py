"""The closed-form IK (services/geometry/analytic_ik.py) against the DLS solver and the
robot's own forward kinematics."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from services.geometry.analytic_ik import AnalyticIk, has_analytic_ik, make_ik
from services.geometry.ik import LOCAL_OPTIONS, IkSolver
from services.geometry.robot import RobotModel, load_robot


@pytest.fixture(scope="module", params=["panda", "ur5"])
def robot(request: pytest.FixtureRequest) -> RobotModel:
    return load_robot(str(request.param))


def _reachable(robot: RobotModel, n: int, seed: int) -> list[tuple[np.ndarray, pin.SE3]]:
    fk = IkSolver(robot)
    rng = np.random.default_rng(seed)
    return [(q, fk.tool_pose(q)) for q in (robot.random_q(rng) for _ in range(n))]


def _error(robot: RobotModel, q: np.ndarray, target: pin.SE3) -> tuple[float, float]:
    err = pin.log6(IkSolver(robot).tool_pose(q).actInv(target)).vector
    return float(np.linalg.norm(err[:3])), float(np.linalg.norm(err[3:]))


def test_every_reachable_target_is_solved_on_the_target_and_within_limits(
    robot: RobotModel,
) -> None:
    ik = AnalyticIk(robot)
    dls = IkSolver(robot)
    rng = np.random.default_rng(0)
    both = 0
    for _, target in _reachable(robot, 120, seed=1):
        q = ik.solve(target, robot.home, rng)
        assert q is not None
        assert robot.within_limits(q)
        pos, rot = _error(robot, q, target)
        assert pos < 1e-3 and rot < 1e-2
        q_dls = dls.solve(target, robot.home, rng)
        if q_dls is not None:  # the DLS puts the tool on the same pose, where it finds one
            both += 1
            assert _error(robot, q_dls, target)[0] < 1e-3
    assert both > 60  # the cross-check saw most targets


def test_a_target_out_of_reach_has_no_solution(robot: RobotModel) -> None:
    ik = AnalyticIk(robot)
    rng = np.random.default_rng(0)
    far = pin.SE3(np.eye(3), np.array([robot.reach_radius + 0.3, 0.0, 0.4]))
    assert ik.solve(far, robot.home, rng) is None
    # Within the reach sphere, but with the tool inside the base's own column pointing
    # up: no configuration puts it there.
    flipped = pin.SE3(pin.utils.rpyToMatrix(np.pi, 0.0, 0.0), np.array([0.0, 0.0, 0.05]))
    assert ik.solve(flipped, robot.home, rng) is None


def test_solutions_come_quickest_first_on_the_facing_seeds_side(robot: RobotModel) -> None:
    """Offered in the order of `AnalyticIk.cost` (the move's time from the seed, and the
    distance from the seed turned to face the target, where the DLS starts), stage by
    stage; a solution `accept` refuses is reported, and the next one tried."""
    ik = AnalyticIk(robot)
    dls = IkSolver(robot)
    rng = np.random.default_rng(0)
    for q_true, target in _reachable(robot, 20, seed=2):
        offered: list[np.ndarray] = []

        def refuse_all(q: np.ndarray, offered: list[np.ndarray] = offered) -> bool:
            offered.append(q.copy())
            return False

        accepted, rejected = ik.solve_filtered(target, robot.home, rng, refuse_all)
        assert accepted is None and rejected is not None
        assert np.allclose(rejected, offered[0])
        facing = dls.facing(robot.home, target)
        costs = list(ik.cost(np.array(offered), robot.home, facing))
        # Sorted within each stage: the seed's q7 neighbourhood, then (all refused) the
        # rest of the coarse grid.
        assert sum(1 for a, b in zip(costs, costs[1:], strict=False) if b < a) <= 1
        if len(offered) > 1:
            calls: list[int] = []

            def refuse_first(q: np.ndarray, calls: list[int] = calls) -> bool:
                calls.append(1)
                return len(calls) > 1

            accepted, rejected = ik.solve_filtered(target, robot.home, rng, refuse_first)
            assert accepted is not None and rejected is not None
            assert np.allclose(rejected, offered[0]) and np.allclose(accepted, offered[1])
        assert len(offered) <= 12
        del q_true


def test_a_local_solve_stays_on_the_seeds_branch(robot: RobotModel) -> None:
    """A short move from a known solution stays on the seed's branch, as the DLS
    descent from the seed does: within 0.15 rad of the DLS's move (the Panda keeps q7,
    which the DLS moves a little; near a singularity both move a lot)."""
    ik = AnalyticIk(robot)
    dls = IkSolver(robot)
    rng = np.random.default_rng(0)
    compared = 0
    for q, target in _reachable(robot, 40, seed=3):
        nearby = pin.SE3(target.rotation, target.translation + np.array([0.0, 0.0, 0.01]))
        q_dls = dls.solve(nearby, q, rng, LOCAL_OPTIONS)
        q2 = ik.solve(nearby, q, rng, LOCAL_OPTIONS)
        if q_dls is None:
            continue
        assert q2 is not None
        assert _error(robot, q2, nearby)[0] < 1e-3
        assert float(np.max(np.abs(q2 - q))) <= float(np.max(np.abs(q_dls - q))) + 0.15
        compared += 1
    assert compared > 20


def test_the_solver_is_chosen_by_robot_and_by_option() -> None:
    panda = load_robot("panda")
    assert has_analytic_ik(panda) and isinstance(make_ik(panda), AnalyticIk)
    assert isinstance(make_ik(panda, analytic=False), IkSolver)


def test_a_base_pose_is_honoured(robot: RobotModel) -> None:
    base = pin.SE3(pin.utils.rpyToMatrix(0.0, 0.0, 0.7), np.array([0.3, -0.2, 0.1]))
    ik = AnalyticIk(robot, base)
    fk = IkSolver(robot, base)
    rng = np.random.default_rng(0)
    for q_true, _ in _reachable(robot, 20, seed=4):
        target = fk.tool_pose(q_true)  # in the world
        q = ik.solve(target, robot.home, rng)
        assert q is not None
        err = pin.log6(fk.tool_pose(q).actInv(target)).vector
        assert np.linalg.norm(err[:3]) < 1e-3
