"""Dense checks of straight joint-space segments, shared by the reasoner (which must
not accept a binding the motion planner would then reject) and the motion planner."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]
Validity = Callable[[Vector], bool]

DEFAULT_CHECK_STEP = 0.02  # rad: the largest joint move between two checked states


def interpolate_segment(a: Vector, b: Vector, step: float) -> list[Vector]:
    """States from a to b (both included), no joint moving more than `step` between two."""
    if step <= 0:
        raise ValueError(f"step: must be > 0, got {step}")
    span = float(np.max(np.abs(b - a))) if a.size else 0.0
    n = max(1, math.ceil(span / step))
    return [a + (b - a) * (k / n) for k in range(n + 1)]


def first_invalid_on_segment(
    is_valid: Validity, a: Vector, b: Vector, step: float, *, skip_start: bool = False
) -> Vector | None:
    """The first invalid interpolated state from a to b, or None if all are valid.

    Both ends are checked at once, then the interior coarse-to-fine (bisection order),
    so a blocked segment is usually rejected after a few checks rather than a sweep.
    """
    states = interpolate_segment(a, b, step)
    order = _bisection_order(len(states), skip_start)
    for k in order:
        if not is_valid(states[k]):
            return states[k]
    return None


def segment_is_valid(
    is_valid: Validity, a: Vector, b: Vector, step: float, *, skip_start: bool = False
) -> bool:
    return first_invalid_on_segment(is_valid, a, b, step, skip_start=skip_start) is None


def path_is_valid(is_valid: Validity, path: Sequence[Vector], step: float) -> bool:
    """Every waypoint and every interpolated state between consecutive waypoints is valid."""
    if not path:
        return False
    if len(path) == 1:
        return is_valid(path[0])
    return all(
        segment_is_valid(is_valid, path[i], path[i + 1], step, skip_start=i > 0)
        for i in range(len(path) - 1)
    )


def _bisection_order(n: int, skip_start: bool) -> list[int]:
    """Indices 0..n-1 ends first, then midpoints of ever finer halves."""
    order = [n - 1] if skip_start else [0, n - 1]
    if n <= 2:
        return order
    seen = set(order)
    if skip_start:
        seen.add(0)
    queue = [(0, n - 1)]
    while queue:
        nxt: list[tuple[int, int]] = []
        for lo, hi in queue:
            if hi - lo < 2:
                continue
            mid = (lo + hi) // 2
            if mid not in seen:
                seen.add(mid)
                order.append(mid)
            nxt.extend(((lo, mid), (mid, hi)))
        queue = nxt
    return order


def segment_collisions(
    collisions: Callable[[Vector], set[str]], a: Vector, b: Vector, step: float
) -> set[str]:
    """Everything touched anywhere along a -> b (to name what blocks a segment)."""
    hits: set[str] = set()
    for q in interpolate_segment(a, b, step):
        hits |= collisions(q)
    return hits
