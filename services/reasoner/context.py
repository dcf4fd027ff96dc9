"""What every action binder shares within one check: options, IK, randomness, counters."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Generic, Literal, Protocol, TypeVar

import numpy as np

from proto.messages import Action, ActionGeometry, Failure
from proto.scene import Pose
from services.geometry.ik import LOCAL_OPTIONS, IkOptions, InverseKinematics
from services.geometry.mobile import base_shift
from services.geometry.robot import FloatArray, RobotModel
from services.geometry.timing import segment_duration
from services.reasoner.base_poses import DEFAULT_BASE_OPTIONS, BasePoseOptions

Reason = Literal["obstructed", "unreachable", "no_placement", "no_path", "not_held"]


@dataclass(frozen=True)
class ReasonerOptions:
    # Where a mobile base stands to work at a table (base_poses.py).
    base: BasePoseOptions = DEFAULT_BASE_OPTIONS
    # The robot's closed-form IK where it has one (the Panda, the UR5) instead of the DLS
    # solver; off until it is judged on a benchmark set (docs/decisions/0024-analytic-ik.md).
    analytic_ik: bool = False
    ik: IkOptions = IkOptions()
    local_ik: IkOptions = LOCAL_OPTIONS  # pre/post configurations, seeded by the grasp's
    # The IK cache: a hint is reused when its object moved less than this (m, rad).
    hint_position_tolerance: float = 0.005
    hint_rotation_tolerance: float = 0.02
    # Approach pitches (rad, down from level) of the side grasps, tried in order: each
    # pitch gives the 40 yaws. The paper's grasps are level, (0.0,).
    grasp_pitches: tuple[float, ...] = (0.0,)
    # Beyond the paper: when every level side grasp of an upright cylinder is blocked,
    # grasps from above, (pitch rad, height fraction) each with the same yaws: the
    # approach tilted steeply down onto the cylinder's upper end, so the hand stays
    # above the neighbours' tops and only the fingers go down beside it; it breaks rings
    # of level grasps that block each other. Used when the request asks
    # (CheckRequest.grasps_from_above).
    # docs/decisions/0016-grasp-set-reach-and-grasps-from-above.md
    grasps_from_above: tuple[tuple[float, float], ...] = ((1.2, 0.9),)  # if asked for
    # Placement spots: candidates drawn per place, and how many are tried with IK.
    placement_samples: int = 400
    max_spots: int = 50
    # Free space kept between a placed object and its neighbours (surface to surface).
    placement_clearance: float = 0.02
    # A tray's spots keep this much more (m) from its edges than the object's radius:
    # a cylinder whose footprint reaches over the edge, by perception noise or the
    # set-down, tips at a fraction of a drive's acceleration.
    tray_margin: float = 0.01
    # A spot whose nearest neighbour is farther than this is as good as any other
    # such spot; closer ones rank by their distance to the clutter.
    open_space: float = 0.15
    # Among spots equally open, the nearer to where the object was picked the better:
    # a carry costs robot time (and a long one lets the object turn in the grip).
    # Per metre of carry, in metres of open space: 20 cm farther weighs as 1 cm less
    # open, so it mostly breaks ties among spots at `open_space`.
    carry_weight: float = 0.05
    # ...but not nearer than this (m): an object moved out of the way is not put back
    # where it stood in the way.
    min_carry: float = 0.10
    # Yaws of one spot are tried in order of preference; after this many IK failures
    # the spot is abandoned (the remaining yaws face away from the robot).
    spot_ik_failures: int = 12
    # At the edge of the reach an object or a slot is reached over a few degrees of
    # heading only: where none of the sampled yaws of a pick (at the highest grasp) or
    # of a set-down on a slot has an IK solution, this many more are tried between
    # each two of them (0: none; 2: 3 degrees apart with 40 samples).
    yaws_between: int = 2
    # A set-down yaw whose hand (or held object) already touches something with the
    # tool at the release pose is turned down before any IK: no arm configuration
    # reaching that pose can be free. In a crowd most yaws of a spot are such, each
    # had cost a full IK search (4 restarts) to find out.
    hand_check_first: bool = True
    # When a later action in the same horizon is blocked by an object this check has
    # just placed, the placement is drawn again (away from the spot that blocked) up
    # to this many times before the failure is reported.
    placement_retries: int = 5
    # ...and all of them together, in one check, this many times: each redraw binds
    # every action after it again, and unbounded redraws of a long window cost more
    # than the check saves (docs/decisions/0018-failure-causes-and-placements.md).
    redraws_per_check: int = 6
    # A redrawn placement keeps this far (m) from the spots that blocked before.
    avoid_radius: float = 0.10
    # Spots closer than this (m) to the strip from the robot base to the goal's object
    # are tried last.
    corridor_half_width: float = 0.12
    # A spot in such a strip to an object this check picks later (BindContext.
    # later_picks) is weighed down by this much (0: not looked at). Less than the goal's
    # strip and than a far spot (1.0 each): weighed as those, far spots whose yaws mostly
    # have no IK came first (docs/decisions/0018-failure-causes-and-placements.md).
    later_pick_weight: float = 0.5
    # Per object whose picking a spot would obstruct (the spot within `fan_radius` of
    # it, on its side towards the robot), in metres of open space.
    fan_weight: float = 0.03
    fan_radius: float = 0.4
    # Spots farther than this (m) from the base are tried last (with the fan on): at
    # 0.87 m a third of the Panda's side-grasp yaws have IK, at 0.93 m 3 in 120.
    comfortable_reach: float = 0.8
    # When no yaw of a table spot has an IK solution, the spots farther out than it,
    # less this (m), are tried after the nearer ones (0: in rank order regardless).
    reach_deferral: float = 0.02
    # For the action about to run (the first of a check): a valid grasp or set-down
    # yaw, found or cached, that the arm needs longer than this to reach (s, a
    # straight rest-to-rest move at the rated limits from where it is) is weighed
    # against up to `move_alternatives` more yaws, solved locally from there, the hand
    # turning least first; the quickest is taken. The first valid one often sits on
    # another branch of the arm; the bound is just above what a first move out from
    # home costs. Later actions keep the first valid one: their start is a prediction
    # (docs/decisions/0020-quickest-grasp.md).
    quick_move_s: float = 1.25
    move_alternatives: int = 6


@dataclass
class Counters:
    cache_hits: int = 0


@dataclass
class BindContext:
    """One action being bound: its index and action, and the check's shared tools."""

    robot: RobotModel
    ik: InverseKinematics
    rng: np.random.Generator
    options: ReasonerOptions
    max_grasps: int
    hints: list[ActionGeometry]
    index: int
    action: Action
    base_xy: tuple[float, float] = (0.0, 0.0)  # the robot base in the world plane
    # A mobile robot's base pose the check binds from (None for a fixed arm): a binding
    # records it, and a hint made for another base pose is not reused (its arm
    # configurations reach for the object from where the base stood).
    base: Pose | None = None
    counters: Counters = field(default_factory=Counters)
    avoid: tuple[tuple[float, float], ...] = ()  # spots (x, y) a placement must keep off
    protected: tuple[str, ...] = ()  # objects named as obstructors only as a last resort
    corridor_to: tuple[float, float] | None = None  # where the goal's object stands
    later_picks: tuple[tuple[float, float], ...] = ()  # where those picked later stand
    grasps_from_above: tuple[tuple[float, float], ...] = ()  # as the request asks
    highest_grasps_first: bool = False  # a pick bound again for a set-down out of reach
    # The first action of the check: the one the executive runs next, from where the
    # arm is now (ReasonerOptions.quick_move_s).
    next_to_run: bool = False
    # A set-down whose grasp is final: the object is held already, or its pick in this
    # check was bound again with the highest grasps first. Only then are the yaws
    # between a slot's samples tried (`yaws_between`): with a lower grasp that
    # reaches none of them, the pick is bound higher instead, for fewer IK calls.
    grasp_final: bool = True

    def fits_base(self, hint: ActionGeometry) -> bool:
        """Whether `hint` was bound for (about) the base pose this check binds from."""
        return base_shift(hint.base, self.base) <= self.options.hint_position_tolerance

    def fail(
        self,
        reason: Reason,
        target: str,
        obstructors: list[str] | None = None,
        message: str = "",
    ) -> Failure:
        return Failure(
            action_index=self.index,
            action=self.action,
            reason=reason,
            obstructors=sorted(obstructors or []),
            target=target,
            message=message,
        )


class _Reached(Protocol):
    @property
    def pre_q(self) -> FloatArray: ...


C = TypeVar("C", bound=_Reached)


class Quickest(Generic[C]):
    """The quickest valid binding so far of one action, by the time the arm needs to
    reach its first configuration from `start` (ReasonerOptions.quick_move_s), and how
    many more candidates may be tried for a quicker one."""

    def __init__(self, ctx: BindContext, start: FloatArray) -> None:
        self._ctx, self._start = ctx, start
        self._left = ctx.options.move_alternatives
        self.best: C | None = None
        self._cost = math.inf
        self._cached: C | None = None

    def _time(self, configs: C) -> float:
        robot = self._ctx.robot
        return segment_duration(self._start, configs.pre_q, robot.max_velocity,
                                robot.max_acceleration)

    def _enough(self, cost: float) -> bool:
        return not self._ctx.next_to_run or cost <= self._ctx.options.quick_move_s

    def keeps_hint(self, cached: C) -> bool:
        """True when a cached binding is taken as it is; else it is the one to beat. A
        hint was bound from wherever the arm was predicted to be then; the action about
        to run starts from where the arm is, and may have a quicker binding."""
        cost = self._time(cached)
        if self._enough(cost):
            self._ctx.counters.cache_hits += 1
            return True
        self.best, self._cost, self._cached = cached, cost, cached
        return False

    def ik_options(self) -> IkOptions | None:
        """How to solve the next candidate: in full while nothing is found; locally from
        where the arm is while looking for a quicker one (a quicker binding is near
        there); None once the alternatives are spent."""
        if self.best is None:
            return self._ctx.options.ik
        if self._left <= 0:
            return None
        self._left -= 1
        return self._ctx.options.local_ik

    def offer(self, configs: C) -> bool:
        """Keeps `configs` if quicker than the best so far; True when the search is over."""
        cost = self._time(configs)
        if cost < self._cost:
            self.best, self._cost = configs, cost
        return self._enough(cost)

    def best_is_hint(self) -> bool:
        """True when the best is the hint (counted as a cache hit: it is taken)."""
        if self.best is None or self.best is not self._cached:
            return False
        self._ctx.counters.cache_hits += 1
        return True
