"""The motion planner on the bus: `plan` returns the three segments of one action."""

from __future__ import annotations

from functools import partial

from services.common.config import BusConfig
from services.common.runtime import run_service
from services.motion_planner.core import plan_motion
from services.motion_planner.options import DEFAULT_OPTIONS, MotionPlannerOptions


def main(
    config: BusConfig,
    instance: str | None = None,
    workers: int = 2,
    options: MotionPlannerOptions = DEFAULT_OPTIONS,
) -> None:
    """Serve `plan` with one options object for every request (the defaults unless told)."""
    plan = partial(plan_motion, options=options)
    run_service("motion_planner", config, {"plan": plan}, instance, workers)
