"""Dense path checks and shortcutting of piecewise-linear joint paths.

OMPL checks motions at its own (coarse) resolution; everything here checks at a fixed
per-joint step instead, so a path that passes `path_is_valid` has every interpolated
configuration, no joint moving more than `step` between two of them, validated.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from services.geometry.segments import (
    DEFAULT_CHECK_STEP,
    Validity,
    Vector,
    first_invalid_on_segment,
    interpolate_segment,
    path_is_valid,
    segment_is_valid,
)
from services.motion_planner.options import DEFAULT_OPTIONS

__all__ = [
    "DEFAULT_CHECK_STEP",
    "Validity",
    "Vector",
    "first_invalid_on_segment",
    "interpolate_segment",
    "path_is_valid",
    "segment_is_valid",
]


def path_length(path: Sequence[Vector]) -> float:
    return float(sum(np.linalg.norm(path[i + 1] - path[i]) for i in range(len(path) - 1)))


def drop_redundant_waypoints(path: Sequence[Vector], tol: float = 1e-9) -> list[Vector]:
    """Remove repeated waypoints and interior waypoints on a straight line.

    A waypoint inside a straight run is a stop the time parameterisation would make
    for nothing (it stops at every corner); removing it changes no interpolated state.
    """
    out: list[Vector] = []
    for q in path:
        if out and float(np.max(np.abs(q - out[-1]))) <= tol:
            continue
        if len(out) >= 2 and _collinear(out[-2], out[-1], q, tol):
            out[-1] = q
            continue
        out.append(np.asarray(q, dtype=np.float64))
    return out


SegmentCost = Callable[[Vector, Vector], float]


def euclidean_cost(a: Vector, b: Vector) -> float:
    return float(np.linalg.norm(b - a))


def shortcut(
    path: Sequence[Vector],
    is_valid: Validity,
    rng: np.random.Generator,
    step: float = DEFAULT_CHECK_STEP,
    iterations: int = DEFAULT_OPTIONS.shortcut_iterations,
    cost: SegmentCost = euclidean_cost,
) -> list[Vector]:
    """Random shortcutting: replace the stretch between two random points of the path by
    a straight segment when that lowers the path's cost (a sum of `cost` over segments)
    and the segment is valid at `step`. The path stays valid at `step` if it was.

    Half of the tries join two vertices, half two points drawn by arc length (which cuts
    through the middle of segments). With a cost that charges each segment its
    rest-to-rest duration, a shortcut that adds corners is kept only if it saves time.
    """
    pts = drop_redundant_waypoints(path)
    for _ in range(iterations):
        if len(pts) < 3:
            break
        cum = np.concatenate(
            [[0.0], np.cumsum([np.linalg.norm(pts[k + 1] - pts[k]) for k in range(len(pts) - 1)])]
        )
        total = float(cum[-1])
        if total <= 0:
            break
        if rng.random() < 0.5:
            vi, vj = sorted(int(x) for x in rng.choice(len(pts), size=2, replace=False))
            if vj - vi < 2:
                continue
            # vertices vi and vj: the stretch pts[vi..vj] becomes one segment
            i, j, a, b = vi, vj - 1, pts[vi], pts[vj]
        else:
            u, v = sorted(float(x) for x in rng.uniform(0.0, total, size=2))
            i = min(int(np.searchsorted(cum, u, side="right")) - 1, len(pts) - 2)
            j = min(int(np.searchsorted(cum, v, side="right")) - 1, len(pts) - 2)
            if i == j:
                continue  # both on one straight segment: nothing to gain
            a, b = _point_at(pts, cum, i, u), _point_at(pts, cum, j, v)
        # the stretch pts[i] .. pts[j+1] is replaced by pts[i] -> a -> b -> pts[j+1]
        old = sum(cost(pts[k], pts[k + 1]) for k in range(i, j + 1))
        new = cost(pts[i], a) + cost(a, b) + cost(b, pts[j + 1])
        if new >= old - 1e-9:
            continue
        if not segment_is_valid(is_valid, a, b, step, skip_start=True):
            continue
        pts = drop_redundant_waypoints(pts[: i + 1] + [a, b] + pts[j + 1 :])
    return pts


def _point_at(pts: Sequence[Vector], cum: Vector, i: int, s: float) -> Vector:
    seg = float(cum[i + 1] - cum[i])
    frac = 0.0 if seg <= 0 else (s - float(cum[i])) / seg
    return pts[i] + (pts[i + 1] - pts[i]) * min(max(frac, 0.0), 1.0)


def _collinear(a: Vector, b: Vector, c: Vector, tol: float) -> bool:
    """b lies on the segment a-c (same direction, between the ends)."""
    ab, bc = b - a, c - b
    nab, nbc = float(np.linalg.norm(ab)), float(np.linalg.norm(bc))
    if nab <= tol or nbc <= tol:
        return True
    cross = np.linalg.norm(ab / nab - bc / nbc)
    return bool(cross <= 1e-7)
