"""The flags of a run (`add_run_flags`) and the request they make (`run_request`), one
place for `rhtamp solve` and `rhtamp submit`."""

from __future__ import annotations

import argparse
from pathlib import Path

from proto.messages import GRASPS_FROM_ABOVE_CHOICES
from proto.runs import Horizon, RunRequest
from proto.scene import Scene
from services.common.scenarios import load_scene


def parse_horizon(text: str) -> Horizon:
    if text.lower() in ("inf", "infinity", "all"):
        return "inf"
    try:
        h = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"horizon: {text!r} is not an integer or 'inf'") from None
    if h < 1:
        raise argparse.ArgumentTypeError("horizon: must be >= 1 or 'inf'")
    return h


def add_run_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("scenario", help="a scenario file or name, e.g. clutter_table/15/problem_0")
    p.add_argument("--robot", choices=["panda", "ur5", "husky_ur5"])
    p.add_argument("--horizon", type=parse_horizon, default=4, help="1..N or inf (default 4)")
    p.add_argument("--baseline", action="store_true", help="plan everything first, then execute")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--time-limit", type=float, default=600.0, help="seconds (default 600)")
    add_condition_flags(p)
    p.add_argument(
        "--grasps-from-above", choices=GRASPS_FROM_ABOVE_CHOICES, default="last_resort",
        help="beyond the paper: steep grasps of a cylinder's top when every side grasp is "
        "blocked; as a last resort (default: when the run would fail otherwise), always or never",
    )


def add_condition_flags(p: argparse.ArgumentParser) -> None:
    """The perturbations and the execution modes, the same for one run and for a grid."""
    p.add_argument("--move-prob", type=float, help="chance an object moves after each action")
    p.add_argument("--grasp-fail-prob", type=float, help="chance a grasp fails")
    p.add_argument("--perception-noise", type=float, help="std dev of perceived positions, m")
    p.add_argument("--dock-noise", type=float,
                   help="a mobile base's docking error, std dev per axis, m")
    p.add_argument(
        "--realtime", action="store_true",
        help="execute at the robot's own speed, so wall time is what a real cell would see",
    )
    p.add_argument(
        "--speculate", action="store_true",
        help="check the next window and plan its motion while the robot moves",
    )


def scenario_or_scene(scenario: str) -> tuple[str | None, Scene | None]:
    """A scenario file is sent inline (as `scene`), anything else as a name: requests
    take names only, so that a service never opens a file a caller chose."""
    path = Path(scenario)
    if path.suffix in (".yaml", ".yml") and path.is_file():
        return None, load_scene(scenario)
    return scenario, None


def run_request(args: argparse.Namespace) -> RunRequest:
    """The request the flags of `add_run_flags` describe (ValidationError if bad)."""
    name, scene = scenario_or_scene(args.scenario)
    return RunRequest(
        scenario=name,
        scene=scene,
        robot=args.robot,
        horizon=args.horizon,
        baseline=args.baseline,
        seed=args.seed,
        time_limit_s=args.time_limit,
        move_prob=args.move_prob,
        grasp_fail_prob=args.grasp_fail_prob,
        perception_noise=args.perception_noise,
        dock_noise=args.dock_noise,
        grasps_from_above=args.grasps_from_above,
        realtime=args.realtime,
        speculate=args.speculate,
    )
