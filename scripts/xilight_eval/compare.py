"""Reading speed against error: the Pareto front and equal-time / equal-error comparisons.

Mitsuba's curve is a few (time, error) points at increasing sample counts. A
technique is compared with it on the log-log curve through them: Monte Carlo
error falls as a power of time, which is a straight line there. Outside the
measured range the end segments are extended, and the result says so.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def pareto_front(costs: list[float], errors: list[float], tolerance: float = 0.0) -> list[int]:
    """Indices of the points no other point beats in both cost and error, by increasing cost.

    An error counts as lower only when it is lower by more than ``tolerance``: set to the
    reference's own error, it keeps differences the reference cannot resolve (and the timing
    noise that would then pick among them) off the front."""
    order = sorted(range(len(costs)), key=lambda i: (costs[i], errors[i]))
    front, best = [], float("inf")
    for i in order:
        if errors[i] < best - tolerance:
            front.append(i)
            best = errors[i]
    return front


@dataclass(frozen=True)
class Interpolated:
    value: float
    extrapolated: bool  # outside the measured range: the end segment was extended


def loglog_interpolate(xs: list[float], ys: list[float], x: float) -> Interpolated:
    """y at x on the piecewise-linear curve through (log xs, log ys); xs need not be sorted."""
    order = np.argsort(xs)
    lx, ly = np.log(np.asarray(xs, float)[order]), np.log(np.asarray(ys, float)[order])
    if len(lx) < 2:
        raise ValueError("a curve needs two points")
    t = np.log(x)
    k = int(np.clip(np.searchsorted(lx, t) - 1, 0, len(lx) - 2))
    slope = (ly[k + 1] - ly[k]) / (lx[k + 1] - lx[k])
    with np.errstate(over="ignore"):  # a far extrapolation may overflow to inf, which is then what it shows
        value = float(np.exp(ly[k] + slope * (t - lx[k])))
    return Interpolated(value, bool(t < lx[0] or t > lx[-1]))


def at_samples(samples: list[int], errors: list[float], spp: float) -> Interpolated:
    """A path tracer's error at ``spp`` samples per pixel from its curve at other counts, on the log-log line
    of error against samples (Monte Carlo error falls as a power of the sample count). For a count the
    sampler cannot render, such as 8 with a sampler that needs squares, that is the segment between the
    squares either side (4 and 9)."""
    return loglog_interpolate([float(n) for n in samples], errors, float(spp))


@dataclass(frozen=True)
class Versus:
    equal_time_error: Interpolated  # the path tracer's error in the technique's time
    equal_error_time: Interpolated  # the path tracer's time to the technique's error
    error_ratio: float  # technique error / path tracer error at equal time (< 1: technique better)
    speedup: float  # path tracer time / technique time at equal error (> 1: technique faster)


def versus(time: float, error: float, curve_times: list[float], curve_errors: list[float]) -> Versus:
    """A technique's (time, error) against a path tracer's (time, error) curve."""
    at_time = loglog_interpolate(curve_times, curve_errors, time)
    at_error = loglog_interpolate(curve_errors, curve_times, error)
    return Versus(at_time, at_error, error / at_time.value, at_error.value / time)
