"""What a run is given: its settings (`RunSettings`), the workers it calls (`Workers`,
which the bus adapter implements) and where it reports progress (`EventSink`); and
`RunFailed`, which ends a run."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

from proto.messages import (
    Ack,
    CheckReply,
    CheckRequest,
    CreateWorld,
    ExecuteReply,
    ExecuteRequest,
    GraspsFromAbove,
    MotionReply,
    MotionRequest,
    Observation,
    PlanReply,
    PlanRequest,
    RunRef,
    WorldCreated,
)
from proto.runs import EventKind
from services.executive.state import DEFAULT_POSITION_TOLERANCE


class Workers(Protocol):
    def plan(self, req: PlanRequest) -> PlanReply: ...
    def check(self, req: CheckRequest) -> CheckReply: ...
    def motion(self, req: MotionRequest) -> MotionReply: ...
    def create(self, req: CreateWorld) -> WorldCreated: ...
    def execute(self, req: ExecuteRequest) -> ExecuteReply: ...
    def observe(self, req: RunRef) -> Observation: ...
    def destroy(self, req: RunRef) -> Ack: ...


class EventSink(Protocol):
    def __call__(
        self, kind: EventKind, message: str, iteration: int, data: dict[str, Any]
    ) -> None: ...


@dataclass(frozen=True)
class RunSettings:
    horizon: int | None = 4  # None: the whole remaining plan (h = inf)
    baseline: bool = False
    seed: int = 0
    max_iterations: int = 500
    time_limit_s: float = 600.0  # planning time (RunRequest.time_limit_s)
    wall_limit_s: float = 1800.0  # RunRequest.wall_limit_s()
    plan_timeout_s: float = 10.0  # the paper's Table 1
    motion_timeout_s: float = 10.0
    motion_attempts: int = 3
    tolerance: float = DEFAULT_POSITION_TOLERANCE
    velocity_scale: float = 1.0
    realtime: bool = False  # RunRequest.realtime: the simulator paces execution
    # RunRequest.speculate: the next window checked, and its first motion planned,
    # while the robot moves (docs/decisions/0029-work-ahead.md).
    speculate: bool = False
    # Failures that teach the planner nothing new are retried with a fresh seed this
    # many times in a row before the run gives up.
    max_fruitless_failures: int = 3
    # Cycles of obstructions broken (forgotten and re-checked) before giving up.
    max_cycle_breaks: int = 10
    # Dead ends (the task planner finds no plan under the learned predicates and no
    # cycle explains it, or failures keep teaching nothing) answered by forgetting
    # everything and re-checking with fresh samples, before giving up. Each predicate
    # came from one sample of grasps and placements; a different sample often needs
    # none of them.
    max_resets: int = 5
    # A place is executed in two legs, with a look at the grasp between (see
    # Run._carry); rebound when the object turned more than this (rad) in the hand.
    check_grasp_before_release: bool = True
    grasps_from_above: GraspsFromAbove = "last_resort"  # RunRequest.grasps_from_above
    grasp_drift_tolerance: float = 0.035
    # A picked object in the hand that rose less than this part of the lift slid
    # through the fingers: the hand lets go of it (see Run._left_behind).
    lifted_fraction: float = 0.5
    # A cylinder that turned more than this (rad) in the hand, and for which no set-down
    # can be bound as it is now, is not let go of (see Run._carry).
    release_drift_limit: float = 0.087
    # A set-down bound again mid-carry is taken only if its approach moves no joint
    # further than this (rad) from where the arm is (see Run._rebind_place).
    rebind_max_joint_move: float = 0.6


class RunFailed(Exception):
    pass
