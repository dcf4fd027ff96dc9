"""`rhtamp bench ik`: the DLS and the closed-form IK side by side, on the same targets.

Two target sets per robot: reachable ones (the tool pose of a random configuration
within the limits) and random ones (a random position within the reach sphere, a random
orientation; some reachable, most not). Each solver gets the same targets from the same
seed configuration (home); the figures are CPU time per call (`time.process_time`, so
another process on the machine does not count), the fraction solved, and the ratios,
printed side by side. A solution counts only if the tool lands on the target within the
IK tolerances and every joint is within its limits.
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from services.geometry.analytic_ik import AnalyticIk, has_analytic_ik
from services.geometry.ik import DEFAULT_OPTIONS, IkSolver, InverseKinematics
from services.geometry.robot import RobotModel, load_robot


@dataclass(frozen=True)
class Figures:
    us_per_call: float
    solved: int
    total: int


def targets(robot: RobotModel, n: int, seed: int) -> dict[str, list[pin.SE3]]:
    fk = IkSolver(robot)
    rng = np.random.default_rng(seed)
    reachable = [fk.tool_pose(robot.random_q(rng)) for _ in range(n)]
    random = []
    for _ in range(n):
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        radius = robot.reach_radius * float(rng.uniform(0.0, 1.0)) ** (1.0 / 3.0)
        rotation = pin.Quaternion(*rng.normal(size=4)).normalized().matrix()
        random.append(pin.SE3(rotation, robot.reach_origin + radius * direction))
    return {"reachable": reachable, "random": random}


def measure(solver: InverseKinematics, robot: RobotModel, goals: list[pin.SE3]) -> Figures:
    fk = IkSolver(robot)
    rng = np.random.default_rng(0)
    answers = []
    t0 = time.process_time()
    for target in goals:
        answers.append(solver.solve(target, robot.home, rng))
    spent = time.process_time() - t0
    solved = 0
    for target, q in zip(goals, answers, strict=True):
        if q is None or not robot.within_limits(q):
            continue
        err = pin.log6(fk.tool_pose(q).actInv(target)).vector
        if (np.linalg.norm(err[:3]) < DEFAULT_OPTIONS.position_tolerance
                and np.linalg.norm(err[3:]) < DEFAULT_OPTIONS.rotation_tolerance):
            solved += 1
    return Figures(1e6 * spent / max(len(goals), 1), solved, len(goals))


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="rhtamp bench ik", description=__doc__)
    ap.add_argument("--robots", default="panda,ur5", help="e.g. panda,ur5")
    ap.add_argument("--targets", type=int, default=300, help="per set (default 300)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    names = [r.strip() for r in args.robots.split(",") if r.strip()]
    if args.targets < 1:
        print("rhtamp bench ik: targets: must be >= 1", file=sys.stderr)
        return 2
    rows = []
    for name in names:
        try:
            robot = load_robot(name)
        except ValueError as exc:
            print(f"rhtamp bench ik: {exc}", file=sys.stderr)
            return 2
        if not has_analytic_ik(robot):
            print(f"rhtamp bench ik: {name} has no closed-form IK", file=sys.stderr)
            return 2
        for label, goals in targets(robot, args.targets, args.seed).items():
            dls = measure(IkSolver(robot), robot, goals)
            analytic = measure(AnalyticIk(robot), robot, goals)
            rows.append((name, label, dls, analytic))
    print("| robot | targets | DLS us/call | analytic us/call | speed-up | DLS solved | "
          "analytic solved |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for name, label, dls, analytic in rows:
        print(
            f"| {name} | {label} ({dls.total}) | {dls.us_per_call:.0f} | "
            f"{analytic.us_per_call:.0f} | {dls.us_per_call / analytic.us_per_call:.1f}x | "
            f"{100 * dls.solved / dls.total:.1f} % | "
            f"{100 * analytic.solved / analytic.total:.1f} % |"
        )
    return 0
