"""The motion planner: collision-free joint paths (OMPL RRT-Connect), shortcutting and
time parameterisation of the approach, engage and retreat of one action."""

from services.geometry.timing import (
    blended_parameterize,
    segment_duration,
    time_parameterize,
)
from services.motion_planner.core import MotionStats, plan_motion, plan_motion_with_stats
from services.motion_planner.options import MotionPlannerOptions
from services.motion_planner.rrt import PlanOutcome, plan_path, solve

__all__ = [
    "MotionPlannerOptions",
    "MotionStats",
    "blended_parameterize",
    "PlanOutcome",
    "plan_motion",
    "plan_motion_with_stats",
    "plan_path",
    "segment_duration",
    "solve",
    "time_parameterize",
]
