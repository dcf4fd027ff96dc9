"""Time parameterisation of piecewise-linear joint paths.

Two laws. `blended_parameterize` joins the segments with parabolic blends, so the arm
keeps moving through each corner; it leaves the checked path inside the blends, so the
motion planner uses it only after checking its samples. `time_parameterize`, the
fallback and the law of every straight move, follows the path exactly. A
piecewise-linear path has a direction change at every interior waypoint, so following
it exactly means coming to rest there; on each straight segment the fastest motion
within per-joint velocity and acceleration limits is a synchronised trapezoidal (or
triangular) profile, limited by whichever joint is the most constrained. The result is
therefore time-optimal for the given path under exact path following.

Samples lie on the path (every waypoint is a sample), so linear interpolation between
consecutive samples stays on the checked path, and their finite differences respect
the limits: the velocity over a sample interval is an average of the true velocity,
and averages of an a-Lipschitz velocity over neighbouring intervals differ by at most
a times the distance between the interval centres.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from proto.messages import Trajectory

Vector = NDArray[np.float64]

DEFAULT_DT = 0.01  # s between samples


def segment_duration(a: ArrayLike, b: ArrayLike, max_velocity: ArrayLike,
                     max_acceleration: ArrayLike) -> float:
    """Rest-to-rest time of the straight move a -> b within the limits."""
    v, acc = _path_limits(np.asarray(b, float) - np.asarray(a, float),
                          np.asarray(max_velocity, float), np.asarray(max_acceleration, float))
    return _Profile(v, acc).duration if math.isfinite(v) else 0.0


def time_parameterize(
    path: Sequence[ArrayLike],
    max_velocity: ArrayLike,
    max_acceleration: ArrayLike,
    velocity_scale: float = 1.0,
    dt: float = DEFAULT_DT,
) -> Trajectory:
    """Samples (t, q) through every waypoint of `path`, at rest at each waypoint.

    `velocity_scale` scales the velocity limits by k and the acceleration limits by k^2:
    the same motion played 1/k times slower.
    """
    pts, vmax, amax = _checked(path, max_velocity, max_acceleration, velocity_scale, dt)

    times = [0.0]
    samples = [pts[0]]
    t_end = 0.0
    for a, b in zip(pts[:-1], pts[1:], strict=True):
        d = b - a
        v, acc = _path_limits(d, vmax, amax)
        if not math.isfinite(v):
            continue  # a repeated waypoint: no motion, no time
        profile = _Profile(v, acc)
        steps = max(1, math.ceil(profile.duration / dt - 1e-9))
        for k in range(1, steps + 1):
            t = profile.duration * k / steps
            times.append(t_end + t)
            samples.append(b if k == steps else a + d * profile.s(t))
        t_end += profile.duration
    return Trajectory(t=times, q=[q.tolist() for q in samples])


def _path_limits(d: Vector, vmax: Vector, amax: Vector) -> tuple[float, float]:
    """Limits on ds/dt and d2s/dt2 for q = a + s d, s in [0, 1] (inf for a null move)."""
    moving = np.abs(d) > 1e-12
    if not np.any(moving):
        return math.inf, math.inf
    mag = np.abs(d[moving])
    return float(np.min(vmax[moving] / mag)), float(np.min(amax[moving] / mag))


class _Profile:
    """Rest-to-rest s(t) from 0 to 1 with |ds/dt| <= v and |d2s/dt2| <= a."""

    def __init__(self, v: float, a: float) -> None:
        self.a = a
        if v * v / a >= 1.0:  # never reaches v: accelerate half-way, then brake
            self.t_acc = math.sqrt(1.0 / a)
            self.v_peak = a * self.t_acc
            self.duration = 2.0 * self.t_acc
        else:
            self.t_acc = v / a
            self.v_peak = v
            self.duration = v / a + 1.0 / v

    def s(self, t: float) -> float:
        if t <= 0:
            return 0.0
        if t >= self.duration:
            return 1.0
        if t < self.t_acc:
            return 0.5 * self.a * t * t
        if t <= self.duration - self.t_acc:
            return 0.5 * self.a * self.t_acc**2 + self.v_peak * (t - self.t_acc)
        rest = self.duration - t
        return 1.0 - 0.5 * self.a * rest * rest


def _checked(
    path: Sequence[ArrayLike],
    max_velocity: ArrayLike,
    max_acceleration: ArrayLike,
    velocity_scale: float,
    dt: float,
) -> tuple[list[Vector], Vector, Vector]:
    """The waypoints as arrays and the limits scaled (velocity by k, acceleration by
    k^2), or a ValueError naming the bad argument."""
    if not path:
        raise ValueError("path: needs at least one waypoint")
    pts = [np.asarray(q, dtype=np.float64) for q in path]
    n = pts[0].size
    vmax = _positive_vector("max_velocity", max_velocity, n)
    amax = _positive_vector("max_acceleration", max_acceleration, n)
    for k, q in enumerate(pts):
        if q.shape != (n,) or not np.all(np.isfinite(q)):
            raise ValueError(f"path[{k}]: expected {n} finite values, got shape {q.shape}")
    if not 0 < velocity_scale <= 1:
        raise ValueError(f"velocity_scale: must be in (0, 1], got {velocity_scale}")
    if not dt > 0:
        raise ValueError(f"dt: must be > 0, got {dt}")
    return pts, vmax * velocity_scale, amax * velocity_scale**2


def _distinct(pts: Sequence[Vector]) -> list[Vector]:
    """The waypoints without repeats: a repeated waypoint carries no motion."""
    vias = [pts[0]]
    for q in pts[1:]:
        if float(np.max(np.abs(q - vias[-1]))) > 1e-12:
            vias.append(q)
    return vias


def _positive_vector(name: str, value: ArrayLike, n: int) -> Vector:
    a = np.asarray(value, dtype=np.float64)
    if a.shape != (n,):
        raise ValueError(f"{name}: expected {n} values, got shape {a.shape}")
    if not np.all(np.isfinite(a)) or np.any(a <= 0):
        raise ValueError(f"{name}: every value must be finite and > 0")
    return a


def blended_parameterize(
    path: Sequence[ArrayLike],
    max_velocity: ArrayLike,
    max_acceleration: ArrayLike,
    velocity_scale: float = 1.0,
    dt: float = DEFAULT_DT,
) -> Trajectory:
    """Samples (t, q) of `path` as linear segments joined by parabolic blends: at rest
    only at the two ends, every joint within its velocity and acceleration limits.

    Each segment is crossed at the speed of its most constrained joint; at an interior
    waypoint the velocity changes from one segment's to the next's at the largest
    acceleration the limits allow, so the motion cuts the corner instead of stopping
    there (by at most |dv| t_blend / 8 per joint). It leaves the checked path, so the
    caller checks the samples before using them (`time_parameterize` is exact).
    """
    pts, vmax, amax = _checked(path, max_velocity, max_acceleration, velocity_scale, dt)
    n = pts[0].size
    vias = _distinct(pts)
    if len(vias) < 3:
        return time_parameterize(vias, vmax, amax, 1.0, dt)

    deltas = [b - a for a, b in zip(vias[:-1], vias[1:], strict=True)]
    durations = np.array([float(np.max(np.abs(d) / vmax)) for d in deltas])
    zero = np.zeros(n)
    for _ in range(100):
        vel = [zero, *(d / T for d, T in zip(deltas, durations, strict=True)), zero]
        # Blend i sits at via i, between velocity i (incoming) and i + 1 (outgoing).
        blends = np.array(
            [float(np.max(np.abs(vel[i + 1] - vel[i]) / amax)) for i in range(len(vias))]
        )
        need = 0.5 * (blends[:-1] + blends[1:])
        if np.all(need <= durations * (1 + 1e-9)):
            break
        # Two blends overlap on a segment: cross it slower (smaller velocities, and so
        # shorter blends at both of its ends).
        durations = np.where(need > durations, np.maximum(need, durations) * 1.05, durations)
    else:  # pragma: no cover - the loop converges: slower segments need shorter blends
        return time_parameterize(vias, vmax, amax, 1.0, dt)

    via_t = np.concatenate([[0.0], np.cumsum(durations)])
    start, end = -0.5 * blends[0], via_t[-1] + 0.5 * blends[-1]

    def at(t: float) -> Vector:
        i = int(np.clip(np.searchsorted(via_t, t), 0, len(vias) - 1))
        # The nearest via whose blend may contain t.
        for j in (i - 1, i):
            if 0 <= j < len(vias) and abs(t - via_t[j]) <= 0.5 * blends[j]:
                u = t - via_t[j] + 0.5 * blends[j]
                acc = (vel[j + 1] - vel[j]) / blends[j] if blends[j] > 0 else zero
                return np.asarray(vias[j] + vel[j] * (t - via_t[j]) + 0.5 * acc * u * u)
        j = int(np.clip(np.searchsorted(via_t, t, side="right") - 1, 0, len(vias) - 2))
        return np.asarray(vias[j] + vel[j + 1] * (t - via_t[j]))

    total = end - start
    steps = max(1, math.ceil(total / dt - 1e-9))
    times = [total * k / steps for k in range(steps + 1)]
    samples = [at(start + t) for t in times]
    samples[0], samples[-1] = vias[0], vias[-1]
    return Trajectory(t=times, q=[q.tolist() for q in samples])


def curve_parameterize(
    path: Sequence[ArrayLike],
    max_velocity: ArrayLike,
    max_acceleration: ArrayLike,
    velocity_scale: float = 1.0,
    dt: float = DEFAULT_DT,
) -> Trajectory:
    """Samples (t, q) of a smooth curve through the waypoints of a densely sampled one
    (the IK waypoints of the tool's straight line), at rest only at its two ends.

    The curve is the cubic Hermite spline through the waypoints, tangents by central
    differences (C1, so no corner to stop at), crossed with one trapezoidal profile in
    its parameter. Half of each joint's acceleration limit goes to speeding up along
    the curve and half to its bending, so every joint stays within both limits. The
    curve leaves the polyline between waypoints by a little: the caller checks the
    samples (`time_parameterize` is exact).
    """
    pts, vmax, amax = _checked(path, max_velocity, max_acceleration, velocity_scale, dt)
    vias = _distinct(pts)
    if len(vias) < 3:
        return time_parameterize(vias, vmax, amax, 1.0, dt)
    p = np.array(vias)
    n = len(p) - 1
    tangents = np.empty_like(p)
    tangents[1:-1] = 0.5 * (p[2:] - p[:-2])
    tangents[0], tangents[-1] = p[1] - p[0], p[-1] - p[-2]

    def at(sigma: float, order: int = 0) -> Vector:
        k = min(int(sigma), n - 1)
        u = sigma - k
        if order == 0:
            h = (2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2, u**3 - u**2)
        elif order == 1:
            h = (6 * u**2 - 6 * u, 3 * u**2 - 4 * u + 1, -6 * u**2 + 6 * u, 3 * u**2 - 2 * u)
        else:
            h = (12 * u - 6, 6 * u - 4, -12 * u + 6, 6 * u - 2)
        return np.asarray(
            h[0] * p[k] + h[1] * tangents[k] + h[2] * p[k + 1] + h[3] * tangents[k + 1]
        )

    grid = np.linspace(0.0, float(n), 16 * n + 1)
    d1 = np.max([np.abs(at(s, 1)) for s in grid], axis=0)
    d2 = np.max([np.abs(at(s, 2)) for s in grid], axis=0)
    moving = d1 > 1e-12
    v = float(np.min(vmax[moving] / d1[moving]))
    bending = d2 > 1e-12
    if np.any(bending):
        v = min(v, float(np.min(np.sqrt(0.5 * amax[bending] / d2[bending]))))
    a = float(np.min(0.5 * amax[moving] / d1[moving]))
    profile = _Profile(v / n, a / n)  # over s = sigma / n in [0, 1]
    steps = max(1, math.ceil(profile.duration / dt - 1e-9))
    times = [profile.duration * k / steps for k in range(steps + 1)]
    samples = [at(min(profile.s(t) * n, float(n))) for t in times]
    samples[0], samples[-1] = vias[0], vias[-1]
    return Trajectory(t=times, q=[q.tolist() for q in samples])
