"""A path over the clutter: straight up from the start until what the hand carries
clears every object, across, and straight down to the goal (why: geometry/lift.py and
docs/decisions/0009-action-geometry-and-overhead-moves.md). The objects are upright
prisms on a table, so where the hand is free, the column above it is mostly free too;
the legs are still checked state by state like any path.
"""

from __future__ import annotations

from collections.abc import Callable

from services.geometry.ik import InverseKinematics
from services.geometry.lift import vertical_leg
from services.motion_planner.smoothing import Validity, Vector, path_is_valid


def over_the_top(
    is_valid: Validity,
    ik: InverseKinematics,
    start: Vector,
    goal: Vector,
    clear_z: Callable[[Vector], float],
    step: float,
    across: Callable[[Vector, Vector], list[Vector] | None],
) -> list[Vector] | None:
    """start, up, across, down to goal, valid at every `step`; or None.

    `clear_z(q)`: the tool height at which the hand (and what it holds), in its
    orientation at `q`, clears every object. A leg the arm cannot finish (a joint at
    its limit) goes as far as it can: the search across then starts higher up, out of
    the narrowest part. `across(a, b)`: a path between the two ends of the legs, asked
    for when the straight segment between them is not valid; None if it finds none.
    """
    up = _valid_part(is_valid, vertical_leg(ik, start, clear_z(start), whole=False), step)
    down = _valid_part(is_valid, vertical_leg(ik, goal, clear_z(goal), whole=False), step)
    if len(up) == 1 and len(down) == 1:
        return None  # nothing to add to a plain search
    down.reverse()
    straight = [up[-1], down[0]]
    middle = straight if path_is_valid(is_valid, straight, step) else across(*straight)
    if middle is None:
        return None
    return up[:-1] + middle + down[1:]


def _valid_part(is_valid: Validity, leg: list[Vector] | None, step: float) -> list[Vector]:
    """The leg up to its last configuration reached by valid segments."""
    assert leg  # whole=False legs hold their start at least
    out = [leg[0]]
    for q in leg[1:]:
        if not path_is_valid(is_valid, [out[-1], q], step):
            break
        out.append(q)
    return out
