"""Pareto front and log-log interpolation on curves with known answers."""

import pytest

from xilight_eval import compare


def test_pareto_front_keeps_the_undominated_points():
    costs = [1.0, 2.0, 3.0, 4.0, 2.5]
    errors = [0.5, 0.6, 0.2, 0.1, 0.3]
    assert compare.pareto_front(costs, errors) == [0, 4, 2, 3]


def test_loglog_interpolation_is_exact_on_a_power_law():
    times = [1.0, 4.0, 16.0, 64.0]
    errors = [t ** -0.5 for t in times]
    inside = compare.loglog_interpolate(times, errors, 8.0)
    assert inside.value == pytest.approx(8.0 ** -0.5) and not inside.extrapolated
    outside = compare.loglog_interpolate(times, errors, 256.0)
    assert outside.value == pytest.approx(256.0 ** -0.5) and outside.extrapolated


def test_versus_a_monte_carlo_curve():
    times = [1.0, 4.0, 16.0, 64.0]
    errors = [0.8 * t ** -0.5 for t in times]
    v = compare.versus(4.0, 0.1, times, errors)
    assert v.equal_time_error.value == pytest.approx(0.4)
    assert v.error_ratio == pytest.approx(0.25)
    assert v.equal_error_time.value == pytest.approx(64.0)
    assert v.speedup == pytest.approx(16.0)


def test_differences_within_the_tolerance_are_ties():
    costs = [1.0, 2.0, 3.0]
    errors = [0.100, 0.099, 0.05]
    assert compare.pareto_front(costs, errors) == [0, 1, 2]
    assert compare.pareto_front(costs, errors, tolerance=0.002) == [0, 2]
