"""The messages of runs: what a client asks for (`RunRequest`), how the executive
starts and reports a run (`StartRun`, `RunAccepted`, `RunEvent`, `RunHistory`), what a
run ends with (`RunResult`, `Timing`), and the gateway's record of it (`RunRecord`).
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Field, StrictBool, StrictFloat, StrictInt

from proto.messages import GRASPS_FROM_ABOVE_DOC, GraspsFromAbove, Message, RunId
from proto.scene import Scene

Horizon = int | Literal["inf"]
# A scenario is named, never given as a path: the server opens only files under its
# scenarios folder, so a request cannot make it read (or probe for) any other file.
SCENARIO_NAME_PATTERN = r"^[A-Za-z0-9_\-]+(/[A-Za-z0-9_\-]+){0,7}$"
MAX_HORIZON = 1000
MAX_SEED = 2**31 - 1


# A run's wall time is bounded by this many times its planning bound (docs/decisions/0025).
WALL_LIMIT_FACTOR = 3.0


class RunRequest(Message):
    """A problem to solve: a scenario by name, or a whole scene inline.

    Types are strict (no "yes" for true, no 4.0 for 4): a request that says something
    else than it means is refused, naming the field, rather than guessed at.
    """

    scenario: Annotated[str, Field(max_length=200, pattern=SCENARIO_NAME_PATTERN)] | None = (
        Field(
            default=None,
            description="a scenario's name under the server's scenarios folder",
            examples=["clutter_table/15/problem_0"],
        )
    )
    scene: Scene | None = None
    robot: Literal["panda", "ur5", "husky_ur5"] | None = None
    horizon: Annotated[StrictInt, Field(ge=1, le=MAX_HORIZON)] | Literal["inf"] = 4
    baseline: StrictBool = False
    seed: Annotated[StrictInt, Field(ge=0, le=MAX_SEED)] = 0
    max_iterations: Annotated[StrictInt, Field(ge=1, le=100000)] = 500
    time_limit_s: Annotated[StrictFloat, Field(gt=0, le=7200)] = Field(
        default=600.0,
        description="the bound on the run's planning time (the paper's Table 1); its "
        f"wall time is bounded by {WALL_LIMIT_FACTOR:g} times this",
    )
    # Overrides of the scene's perturbation model (None keeps the scene's value).
    move_prob: Annotated[StrictFloat, Field(ge=0, le=1)] | None = None
    grasp_fail_prob: Annotated[StrictFloat, Field(ge=0, le=1)] | None = None
    perception_noise: Annotated[StrictFloat, Field(ge=0, le=0.05)] | None = Field(
        default=None, description="std dev of perceived positions, metres"
    )
    dock_noise: Annotated[StrictFloat, Field(ge=0, le=0.5)] | None = Field(
        default=None, description="a mobile base's docking error, std dev per axis, metres "
        "(the scene's perturbation.base_dock_noise)"
    )
    realtime: StrictBool = Field(
        default=False,
        description="execute at the robot's own speed, so that wall time is what a real "
        "cell would see; the decisions are the same either way",
    )
    speculate: StrictBool = Field(
        default=False,
        description="while the robot moves, check the next window and plan its first "
        "motion on the predicted state; used when the observation matches it",
    )
    grasps_from_above: GraspsFromAbove = Field(
        default="last_resort",
        description=GRASPS_FROM_ABOVE_DOC + ": never, as a last resort (when the paper's "
        "grasps have led to a dead end the resets did not get out of), or always",
    )


    def wall_limit_s(self) -> float:
        """The bound on the run's wall time: planning, motion and simulation together."""
        return self.time_limit_s * WALL_LIMIT_FACTOR


class StartRun(Message):
    run_id: RunId
    request: RunRequest
    scene: Scene


class RunAccepted(Message):
    run_id: RunId
    executive: str = Field(description="the executive instance that holds the run")
    holding: list[RunId] = Field(
        default=[], description="every run this executive holds once it took this one"
    )


class Timing(Message):
    task_planning_s: float = 0.0
    reasoning_s: float = 0.0
    motion_planning_s: float = 0.0
    execution_s: float = Field(default=0.0, description="simulated robot time")
    wall_s: float = 0.0
    robot_idle_s: float = Field(
        default=0.0,
        description="wall time the robot stood waiting between the world's creation and "
        "its last action: the gaps between executions (docs/decisions/0027-honest-time.md)",
    )
    discarded_s: float = Field(
        default=0.0, description="planning done ahead and thrown away (not in planning)"
    )

    @property
    def planning_s(self) -> float:
        return self.task_planning_s + self.reasoning_s + self.motion_planning_s

    def split(self) -> dict[str, float]:
        """Where the run's time went so far: the `SPLIT_FIELDS`, by name."""
        return {k: float(getattr(self, k)) for k in SPLIT_FIELDS}


# The time split a follower draws (every event carries it as `data.spent`).
SPLIT_FIELDS = ("task_planning_s", "reasoning_s", "motion_planning_s", "execution_s")


RunStatus = Literal["queued", "running", "succeeded", "failed", "cancelled"]


class RunResult(Message):
    run_id: str
    status: RunStatus
    message: str = ""
    actions: list[str] = []
    replans: int = 0
    iterations: int = 0
    perturbations: int = 0
    grasp_failures: int = 0
    # Observations that differed from the prediction. In a static scene each one is a
    # disturbance the robot caused (an object knocked, tipped or dragged).
    mismatches: int = 0
    # Whether grasps from above were in use when the run ended (RunRequest).
    grasps_from_above: bool = False
    # Work ahead (RunRequest.speculate): look-aheads used, and thrown away.
    ahead_taken: int = 0
    ahead_dropped: int = 0
    timing: Timing = Timing()


EventKind = Literal[
    "run_started",
    "observed",
    "mismatch",
    "task_plan",
    "horizon_check",
    "motion_plan",
    "execution",
    "perturbation",
    "replan",
    "service_unavailable",
    "run_finished",
]


class RunEvent(Message):
    run_id: RunId
    seq: Annotated[int, Field(ge=1)]
    kind: EventKind
    iteration: int = 0
    wall_s: float = 0.0
    message: str = ""
    data: dict[str, Any] = {}

    def final_result(self) -> RunResult:
        """The result a `run_finished` event carries (a failed one if it is unreadable)."""
        try:
            return RunResult.model_validate(self.data["result"])
        except (KeyError, ValueError):
            return RunResult(run_id=self.run_id, status="failed", message=self.message)


class RunHistoryRequest(Message):
    run_id: RunId
    after: Annotated[int, Field(ge=0)] = Field(default=0, description="events after this seq")
    limit: Annotated[int, Field(ge=1, le=1000)] = 500


class RunHistory(Message):
    """The executive's own record of a run: its events in order, from `after` on."""

    run_id: RunId
    known: bool = Field(description="whether this executive holds or held the run")
    events: list[RunEvent] = []
    finished: bool = Field(default=False, description="the run has ended on this executive")
    more: bool = Field(default=False, description="events beyond `limit` remain")


class RunRecord(Message):
    id: str
    status: RunStatus
    request: RunRequest
    result: RunResult | None = None
    created_at: float
    owner: str | None = Field(default=None, description="the API key's name that submitted it")
    executive: str | None = Field(default=None, description="the executive holding the run")
    queue_position: int | None = Field(
        default=None, description="1 for the next run to start, while queued"
    )
