"""Every message the workers exchange (the runs' own, with the REST bodies built from
them, are in proto/runs.py).

Workers are stateless: each request carries the world it is about (`WorldState`), so
any replica can answer it.
"""

from __future__ import annotations

from typing import Annotated, Literal, get_args

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from proto.scene import Pose, Scene

ErrorCode = Literal["invalid_request", "infeasible", "timeout", "unavailable", "internal"]


# Beyond the paper's level side grasps: when all of an upright cylinder's are blocked,
# grasps tilted steeply down onto its upper end are tried too. When a run uses them:
# never; as a last resort, once the paper's grasps have led to a dead end that every
# reset ran into again (the run would fail otherwise); or always.
GraspsFromAbove = Literal["never", "last_resort", "always"]
GRASPS_FROM_ABOVE_CHOICES: tuple[str, ...] = get_args(GraspsFromAbove)
GRASPS_FROM_ABOVE_DOC = (
    "beyond the paper's level side grasps: when all of an upright cylinder's are "
    "blocked, also try grasps tilted steeply down onto its upper end"
)

# A run id becomes a chunk of key expressions: letters, digits, '_' and '-' only, so
# no id can widen a key ('*', '**', '/') or reach another run's keys.
RUN_ID_PATTERN = r"^[A-Za-z0-9_-]{1,64}$"
RunId = Annotated[str, Field(pattern=RUN_ID_PATTERN, description="a run's id")]


class Message(BaseModel):
    # Non-finite numbers are refused everywhere: a NaN stored once made every later
    # read of the record fail (JSON has no NaN).
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class ErrorInfo(Message):
    """The error half of every reply."""

    code: ErrorCode
    message: str
    field: str | None = None


class Ack(Message):
    ok: bool = True


class Ping(Message):
    pass


class Pong(Message):
    service: str
    instance: str
    pid: int = Field(default=0, description="the serving process, for health and provenance")


# ---------------------------------------------------------------- symbolic


class Fact(Message):
    name: str
    args: list[str] = []

    def __str__(self) -> str:
        return f"({self.name} {' '.join(self.args)})".replace(" )", ")")


# The action vocabulary every service shares: these take an object into the hand
# (unstack: from a slot), those set it down (stack: onto a slot).
PICK_ACTIONS = frozenset({"pick", "unstack", "unload"})
PLACE_ACTIONS = frozenset({"place", "stack", "load"})
# A mobile base's drive to a station: navigate(station), with the arm stowed.
NAVIGATE = "navigate"


class Action(Message):
    name: str
    args: list[str]

    def __str__(self) -> str:
        return f"{self.name}({', '.join(self.args)})"


class Travel(Message):
    """The estimated time a mobile base takes to drive to station `target`, from
    station `source`, or from where it stands now when `source` is None."""

    source: str | None = None
    target: str
    seconds: Annotated[float, Field(ge=0, le=3600)]


class PlanRequest(Message):
    domain: Literal["clutter", "non_monotonic", "sort_clutter"] = "clutter"
    objects: list[str]
    surfaces: list[str]
    init: list[Fact]
    goal: list[Fact]
    timeout_s: Annotated[float, Field(gt=0, le=600)] = 10.0
    # For a mobile manipulator's domain (sort_clutter): what the tray carries at once,
    # and the drives between its stations.
    tray_capacity: Annotated[int, Field(ge=0, le=16)] = 0
    travel: Annotated[list[Travel], Field(max_length=2500)] = []


class PlanReply(Message):
    status: Literal["solved", "unsolvable", "timeout"]
    plan: list[Action] = []
    elapsed_s: float = 0.0


# ---------------------------------------------------------------- geometric


class HeldObject(Message):
    object_id: str
    grasp: Pose = Field(description="the object's pose in the tool frame")


class WorldState(Message):
    """The geometric state a worker reasons about: objects at their current poses."""

    scene: Scene
    q: list[float]
    held: HeldObject | None = None


class ActionGeometry(Message):
    """The geometric binding of one symbolic action.

    pick: pre_q (approach standoff) -> q (fingers around the object) -> post_q (lifted).
    place: pre_q (above the spot) -> q (object resting) -> post_q (hand backed off).
    """

    action: Action
    object_id: str
    pre_q: list[float]
    q: list[float]
    post_q: list[float]
    grasp: Pose = Field(description="object pose in the tool frame while held")
    placement: Pose | None = Field(default=None, description="object pose after a place")
    object_pose: Pose = Field(description="object pose when the binding was computed")
    base: Pose | None = Field(
        default=None,
        description="navigate: where the base is to stand (the scene's robot.base); any "
        "other action of a mobile robot: where the base stood when it was bound (its arm "
        "configurations are for that base pose)",
    )


class Failure(Message):
    action_index: int
    action: Action
    reason: Literal["obstructed", "unreachable", "no_placement", "no_path", "not_held"]
    obstructors: list[str] = []
    target: str = Field(description="the object (pick) or surface (place) that was blocked")
    message: str = ""


class CheckRequest(Message):
    state: WorldState
    actions: list[Action]
    hints: list[ActionGeometry] = []
    seed: int = 0
    max_grasps: Annotated[int, Field(ge=1, le=360)] = 40
    protected: list[str] = Field(
        default=[],
        description="objects to name as obstructors only when no candidate avoids them",
    )
    grasps_from_above: bool = Field(
        default=False, description=GRASPS_FROM_ABOVE_DOC
    )


class CheckReply(Message):
    geometry: list[ActionGeometry] = Field(description="bindings of the feasible prefix")
    failure: Failure | None = None
    elapsed_s: float = 0.0
    ik_calls: int = 0
    cache_hits: int = 0


class Trajectory(Message):
    t: list[float]
    q: list[list[float]]

    @property
    def duration(self) -> float:
        return self.t[-1] - self.t[0] if self.t else 0.0


class MotionRequest(Message):
    state: WorldState
    geometry: ActionGeometry
    timeout_s: Annotated[float, Field(gt=0, le=120)] = 10.0
    attempts: Annotated[int, Field(ge=1, le=10)] = 3
    seed: int = 0
    velocity_scale: Annotated[float, Field(gt=0, le=1)] = 1.0


class MotionReply(Message):
    status: Literal["ok", "failed"]
    approach: Trajectory | None = None
    engage: Trajectory | None = None
    retreat: Trajectory | None = None
    # navigate: the base's timed path, rows of (x, y, yaw) in the world, after the
    # approach (which stows the arm).
    drive: Trajectory | None = None
    failure: Failure | None = None
    elapsed_s: float = 0.0


# ---------------------------------------------------------------- simulator


class CreateWorld(Message):
    run_id: RunId
    scene: Scene
    seed: int = 0
    # Pace execution at the robot's own speed (RunRequest.realtime); physics unchanged.
    realtime: bool = False


class WorldCreated(Message):
    run_id: RunId
    q: list[float]


class RunRef(Message):
    run_id: RunId


class ExecuteRequest(Message):
    run_id: RunId
    action: Action
    object_id: str
    gripper: Literal["close", "open"]
    approach: Trajectory
    engage: Trajectory
    retreat: Trajectory
    drive: Trajectory | None = None  # navigate: see MotionReply.drive
    # False for the first leg of an action executed in two (a carry, then the set-down):
    # the scene's perturbations come once per action, after its last leg.
    final: bool = True


class ExecuteReply(Message):
    duration_s: float = Field(description="simulated robot time of this action")
    holding: str | None
    perturbations: list[str] = []


class WorldFrame(Message):
    """One run's world at one instant of an execution, as the simulator steps it: what
    a viewer draws. Published on `run/<run_id>/world`, only while someone listens."""

    run_id: RunId
    seq: int = Field(ge=0, description="frames of this run so far")
    sim_time_s: float = 0.0
    q: list[float] = Field(description="the arm's joint positions")
    fingers: list[float] = []
    objects: dict[str, Pose] = {}
    base: Pose | None = Field(default=None, description="a mobile base's pose (exact)")


# A frame of a scene at its object limit is ~30 kB of JSON; far larger is not a frame.
MAX_FRAME_BYTES = 256 * 1024


def read_frame(payload: bytes, run_id: str) -> WorldFrame | None:
    """The frame of run `run_id` in a payload off the bus, or None: too large, not a
    WorldFrame, or another run's (a frame names its run; the key it came on must agree)."""
    if len(payload) > MAX_FRAME_BYTES:
        return None
    try:
        frame = WorldFrame.model_validate_json(payload)
    except ValidationError:
        return None
    return frame if frame.run_id == run_id else None


class WorldScene(Message):
    """The scene a run's world was built from, for a viewer that joins mid-run."""

    run_id: RunId
    scene: Scene


class Observation(Message):
    objects: dict[str, Pose]
    q: list[float]
    base: Pose | None = Field(default=None, description="the perceived base pose (a mobile base)")
    holding: str | None = None
    grasp: Pose | None = None
    sim_time_s: float = 0.0
