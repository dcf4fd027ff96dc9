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
from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from proto.messages import Trajectory

Vector = NDArray[np.float64]

DEFAULT_DT = 0.01  # s between samples

# Grid points per waypoint interval of `curve_parameterize`'s speed profile, and the
# share of each bound it uses: the first derivative of the cubic can peak between
# grid points, by well under 1 % at this spacing.
CURVE_GRID = 32
CURVE_MARGIN = 0.98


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

    The curve is a cubic Hermite spline through the waypoints with monotone tangents
    (per joint, the harmonic mean of the neighbouring steps, zero where the joint turns
    back), so no joint overshoots its waypoints: near the stretched arm a waypoint sits
    at a joint limit, and an overshoot crossed it. Its speed varies along it: near the
    stretched arm the last centimetre of a tool line can turn a joint by 0.3 rad, and
    one speed for the whole curve, set by that stretch, took longer than stopping at
    every waypoint. The speed profile is the fastest within per-point bounds (forward
    and backward passes over a grid, constant acceleration in the parameter between
    grid points); half of each joint's acceleration limit goes to speeding up along the
    curve and half to its bending, so every joint stays within both limits. The curve
    leaves the polyline between waypoints by a little: the caller checks the samples
    (`time_parameterize` is exact).
    """
    pts, vmax, amax = _checked(path, max_velocity, max_acceleration, velocity_scale, dt)
    vias = _distinct(pts)
    if len(vias) < 3:
        return time_parameterize(vias, vmax, amax, 1.0, dt)
    p = np.array(vias)
    n = len(p) - 1
    steps = np.diff(p, axis=0)
    tangents = np.empty_like(p)
    tangents[0], tangents[-1] = steps[0], steps[-1]
    before, after = steps[:-1], steps[1:]
    same_way = before * after > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        harmonic = np.where(same_way, 2 * before * after / (before + after), 0.0)
    tangents[1:-1] = harmonic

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

    sigma = np.linspace(0.0, float(n), CURVE_GRID * n + 1)
    speed2, accel = _curve_bounds(sigma, at, vmax, amax)
    # Fastest profile: at rest at both ends, each grid step at most the bound on
    # d(sigma)/dt squared, reached or left at most at the bound on its acceleration.
    ds = np.diff(sigma)
    v2 = speed2.copy()
    v2[0] = v2[-1] = 0.0
    for i in range(len(ds)):
        v2[i + 1] = min(v2[i + 1], v2[i] + 2 * accel[i] * ds[i])
    for i in range(len(ds) - 1, -1, -1):
        v2[i] = min(v2[i], v2[i + 1] + 2 * accel[i] * ds[i])
    v = np.sqrt(v2)
    step_t = 2 * ds / np.maximum(v[:-1] + v[1:], 1e-300)
    grid_t = np.concatenate([[0.0], np.cumsum(step_t)])
    duration = float(grid_t[-1])

    def sigma_at(t: float) -> float:
        i = int(np.clip(np.searchsorted(grid_t, t, side="right") - 1, 0, len(ds) - 1))
        tau = t - grid_t[i]
        acc = (v2[i + 1] - v2[i]) / (2 * ds[i])
        return float(min(sigma[i] + v[i] * tau + 0.5 * acc * tau * tau, sigma[i + 1]))

    count = max(1, math.ceil(duration / dt - 1e-9))
    times = [duration * k / count for k in range(count + 1)]
    samples = [at(sigma_at(t)) for t in times]
    samples[0], samples[-1] = vias[0], vias[-1]
    return Trajectory(t=times, q=[q.tolist() for q in samples])



def _curve_bounds(
    sigma: NDArray[np.float64],
    at: Callable[[float, int], Vector],
    vmax: Vector,
    amax: Vector,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Per grid point, the bound on (d sigma / dt)^2 (velocity, and half of the
    acceleration for the bending); per grid step, the bound on d2 sigma / dt2 (the other
    half), the tighter of the step's two ends."""
    d1 = np.abs(np.array([at(float(x), 1) for x in sigma]))
    # The second derivative jumps at a waypoint (the spline is C1): both sides count.
    d2 = np.maximum(
        np.abs(np.array([at(float(x), 2) for x in sigma])),
        np.abs(np.array([at(max(0.0, float(x) - 1e-9), 2) for x in sigma])),
    )
    with np.errstate(divide="ignore"):
        by_velocity = np.min((CURVE_MARGIN * vmax / d1) ** 2, axis=1)
        by_bending = np.min(CURVE_MARGIN * 0.5 * amax / d2, axis=1)
        tangential = np.min(CURVE_MARGIN * 0.5 * amax / d1, axis=1)
    accel = np.minimum(tangential[:-1], tangential[1:])
    return np.minimum(by_velocity, by_bending), accel
