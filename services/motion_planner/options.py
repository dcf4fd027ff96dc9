"""Every tuned number of the motion planner, in one place.

`plan_motion(request, options)` takes one `MotionPlannerOptions`; the service serves
the defaults. Values shared with other services (the check step, the trajectory
sampling, the local IK) stay in services/geometry and are only the defaults here.
"""

from __future__ import annotations

from dataclasses import dataclass

from services.geometry.ik import LOCAL_OPTIONS, IkOptions
from services.geometry.segments import DEFAULT_CHECK_STEP
from services.geometry.timing import DEFAULT_DT


@dataclass(frozen=True)
class MotionPlannerOptions:
    # ------------------------------------------------------------ checking paths

    # The largest joint move (rad, any joint) between two checked states of every
    # segment, search and timed motion: geometry's DEFAULT_CHECK_STEP, the step the
    # reasoner checks its segments at, so what it accepted is checked alike here.
    check_step: float = DEFAULT_CHECK_STEP
    # OMPL's own motion-checking resolution during RRT-Connect, as a fraction of the
    # space's maximum extent (~0.13 rad for the Panda): coarse keeps the search cheap,
    # and a path that slipped past a thin object fails the dense re-check at
    # `check_step` (then the search runs again at half the resolution); half this
    # cost ~7 % more checks and changed no outcome.
    resolution: float = 0.01
    # Rounds of OMPL's vertex reduction on a found path (each stops early when it
    # removes nothing); OMPL's B-spline smoothing is not used, it adds vertices.
    simplify_rounds: int = 5
    # Random shortcut tries (smoothing.shortcut) on a searched or overhead path, with
    # each segment costed by its rest-to-rest duration, so one that adds corners is
    # kept only if it saves time.
    shortcut_iterations: int = 60

    # ------------------------------------------------------------- the request

    # A start this far (rad) outside a joint limit is sensor or tracking noise and
    # clamped into the limits; further out the request is refused.
    start_limit_tolerance: float = 1e-3
    # Any other configuration this far (rad) outside a limit is round-off: clamped,
    # and not named as "joint limits" when a pose is in collision.
    limit_tolerance: float = 1e-6
    # An object stands on a surface (which it may touch while being lifted off or set
    # down) when its bottom is this close (m) to the surface's top.
    support_tolerance: float = 0.02
    # Near a start that already touches objects (one that settled against the hand
    # after a place, or the hand left within the safety margin of one), those contacts
    # are allowed within this (rad, per joint) of it, so the arm can move away.
    escape_radius: float = 0.15

    # Every other search is also bounded by this many validity checks, beside the
    # request's timeout (the paper's 10 s): about the checks a quiet 2-core machine
    # makes in that time on Clutter 40. A bound in checks ends at the same sample
    # however busy the machine is, so a seeded request gets the same answer with
    # planning running beside execution; the timeout binds first only on a machine
    # more than about twice as slow (docs/decisions/0029-work-ahead.md).
    search_checks: int = 120_000

    # ------------------------------------------------------------------ a carry

    # A carried object is kept within this tilt (rad) of how it was picked, as one
    # carries a glass: a two-finger grip does not hold one swung through a free
    # joint-space path (docs/decisions/0011-grip-physics.md).
    max_carry_tilt: float = 0.3
    # One picked lying (knocked over) is righted on the way: its limit is the tilt it
    # starts the carry with plus this (rad), so it may only come nearer upright
    # (docs/decisions/0011-grip-physics.md).
    carry_tilt_slack: float = 0.05
    # Room (m, beyond the obstacles' safety margin) the first search of a carry keeps
    # around the carried object against the other objects: the grip is a pivot and
    # the object's far end swings into neighbours (docs/decisions/0012-carry-clearance.md).
    carry_clearance: float = 0.015
    # ...except straight above a carry's ends: the carried object's centre within this
    # (m, horizontally) of where it is at the start or the goal, where the neighbours
    # of a cluttered spot stand closer and the hand moves only up and down
    # (docs/decisions/0012-carry-clearance.md).
    column_radius: float = 0.015
    # That roomy search gets this many validity checks (about 1 s on a quiet 2-core
    # machine), not a wall-time bound, so a seeded run takes the same carry however
    # busy the machine is; then the carry is searched for as tightly as the margin
    # allows (docs/decisions/0012-carry-clearance.md).
    roomy_carry_checks: int = 12_000
    # ...in this many RRT-Connect attempts: where a roomy path exists one attempt finds
    # it in a fraction of the budget (docs/decisions/0012-carry-clearance.md).
    roomy_carry_attempts: int = 1

    # ------------------------------------------------------- over the clutter

    # Where the straight move is blocked, a path up, across and down is tried first;
    # the search across, between the tops of the legs, gets 1/this of the time and
    # of the checks of one search (docs/decisions/0009-action-geometry-and-overhead-moves.md).
    across_share: int = 2

    # --------------------------------------------- straight moves of the tool

    # Engage and retreat follow the tool's straight line where the straight joint move
    # strays from it further than this (m): a line is crossed at the pace of its
    # slowest stretch (~0.3 s longer), and most joint moves stray by 1-2 mm
    # (docs/decisions/0014-straight-tool-moves.md).
    line_tolerance: float = 0.005
    # How many points (evenly spaced in joint space) of a straight joint move are
    # measured against the tool's line (docs/decisions/0014-straight-tool-moves.md).
    line_stray_samples: int = 10
    # The line's IK waypoints are this far apart (m of the tool's travel), each solved
    # from the one before; a straight joint move at the edge of the reach strays by
    # more than the fingers' room beside a cylinder (docs/decisions/0014-straight-tool-moves.md).
    line_step: float = 0.01
    # ...and this far apart in the tool's turn (rad) (docs/decisions/0014-straight-tool-moves.md).
    line_turn_step: float = 0.05
    # Where a line at those steps loses IK or jumps, it is tried again at the steps
    # divided by each of these in turn: near the stretched arm a small move of the
    # tool is a large one of the joints (docs/decisions/0014-straight-tool-moves.md).
    line_refinements: tuple[int, ...] = (1, 2, 4)
    # Two waypoints of a line further apart than this (rad, any joint) mean the IK
    # jumped branch; the line is then not used (docs/decisions/0014-straight-tool-moves.md).
    line_max_jump: float = 0.3
    # The IK of each waypoint: local, from the one before, no random restarts
    # (geometry's LOCAL_OPTIONS, as the reasoner's pre and post configurations).
    line_ik: IkOptions = LOCAL_OPTIONS
    # The robot's closed-form IK where it has one instead of the DLS solver, for the
    # tool's lines and the lifts over the clutter; off until it is judged on a
    # benchmark set (docs/decisions/0024-analytic-ik.md).
    analytic_ik: bool = False
    # A tool line is timed in one smooth sweep (no stop at its waypoints) where every
    # sample of the sweep is valid, else it stops at each waypoint
    # (docs/decisions/0014-straight-tool-moves.md).
    sweep_lines: bool = True

    # ------------------------------------------------------------------ timing

    # The approach and the carry have their corners blended where every sample of the
    # blended motion (the carried object's tilt included) is valid and it is quicker
    # than stopping at each waypoint (docs/decisions/0010-timing-blending-and-early-release.md).
    blend_corners: bool = True
    # Time (s) between two samples of a timed segment: geometry's DEFAULT_DT; the
    # simulator interpolates linearly between samples, and the blended and swept
    # motions are checked sample to sample.
    sample_dt: float = DEFAULT_DT

    def __post_init__(self) -> None:
        positive = {
            "check_step": self.check_step,
            "carry_clearance": self.carry_clearance,
            "line_step": self.line_step,
            "line_turn_step": self.line_turn_step,
            "line_max_jump": self.line_max_jump,
            "sample_dt": self.sample_dt,
            "roomy_carry_checks": self.roomy_carry_checks,
            "search_checks": self.search_checks,
            "roomy_carry_attempts": self.roomy_carry_attempts,
            "across_share": self.across_share,
            "line_stray_samples": self.line_stray_samples,
        }
        for name, value in positive.items():
            if not value > 0:
                raise ValueError(f"{name}: must be > 0, got {value}")
        if not 0 < self.resolution <= 1:
            raise ValueError(f"resolution: must be in (0, 1], got {self.resolution}")
        if not self.line_refinements or min(self.line_refinements) < 1:
            raise ValueError(f"line_refinements: must be >= 1 each, got {self.line_refinements}")


DEFAULT_OPTIONS = MotionPlannerOptions()
