"""Per-episode metrics against paths whose answers can be worked out by hand."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from experiments.analysis.metrics import (
    REACHED_ONLY,
    Trajectory,
    cross_track_series,
    episode_metrics,
    pass_side,
    trajectory_deviation_m,
    wrap_angle,
)

pytestmark = pytest.mark.filterwarnings("error")

PERIOD_S = 0.1


def trajectory(xy_m, r_rad_s=0.0) -> Trajectory:
    """A trajectory through the (T, 2) points, one per control period (no metric uses psi)."""
    xy_m = np.asarray(xy_m, dtype=float)
    t_s = PERIOD_S * np.arange(len(xy_m))
    return Trajectory(t_s, xy_m[:, 0], xy_m[:, 1], 0 * t_s, np.broadcast_to(r_rad_s, t_s.shape))


def metrics(traj, start, target, **overrides):
    kwargs = dict(reached=True, collisions=0, energy_j=1.5, max_time_s=600.0)
    kwargs |= dict(min_clearance_obstacles_m=0.2, min_clearance_walls_m=0.3)
    return episode_metrics(traj, start, target, **(kwargs | overrides))


def straight(start, target, n=201):
    return np.linspace(start, target, n)


def l_path(step_m=0.01):
    """(0, 0) -> (1, 0) -> (1, 1) in steps of ``step_m``."""
    leg = np.arange(0.0, 1.0, step_m)
    return np.concatenate([np.column_stack([leg, 0 * leg]), np.column_stack([1 + 0 * leg, leg])])


def semicircle(radius_m, n=2001):
    """From (0, 0) to (2 R, 0) over the upper half of the circle about (R, 0)."""
    theta = np.linspace(0.0, math.pi, n)
    return np.column_stack([radius_m * (1 - np.cos(theta)), radius_m * np.sin(theta)])


def test_straight_line_has_ratio_one_and_no_cross_track_or_turning():
    m = metrics(trajectory(straight((0, 0), (2, 0))), (0, 0), (2, 0))
    assert m["path_length_m"] == pytest.approx(2.0)
    assert m["straight_line_m"] == pytest.approx(2.0)
    assert m["path_ratio"] == pytest.approx(1.0)
    assert m["max_cross_track_m"] == pytest.approx(0.0, abs=1e-12)
    assert m["mean_cross_track_m"] == pytest.approx(0.0, abs=1e-12)
    assert m["heading_changes_rad_per_m"] == pytest.approx(0.0, abs=1e-9)
    assert m["max_curvature_1_per_m"] == pytest.approx(0.0, abs=1e-6)
    assert m["time_s"] == pytest.approx(20.0)
    assert m["mean_speed_m_s"] == pytest.approx(0.1)
    assert m["final_distance_m"] == pytest.approx(0.0, abs=1e-12)


def test_right_angle_turn_gives_a_quarter_turn_over_the_path_length():
    path = l_path()
    m = metrics(trajectory(path), (0, 0), (1, 1))
    length = 2 - 0.01  # the last sample is one step short of (1, 1)
    assert m["path_length_m"] == pytest.approx(length)
    assert m["heading_changes_rad_per_m"] == pytest.approx((math.pi / 2) / length)
    assert m["path_ratio"] == pytest.approx(length / math.sqrt(2), rel=1e-6)
    # The corner is the farthest point from the diagonal: 1 / sqrt(2) from it.
    assert m["max_cross_track_m"] == pytest.approx(1 / math.sqrt(2))
    assert m["max_curvature_1_per_m"] == pytest.approx((math.pi / 2) / 0.01)


def test_semicircle_has_cross_track_radius_length_pi_r_and_curvature_one_over_r():
    radius = 0.5
    m = metrics(trajectory(semicircle(radius)), (0, 0), (2 * radius, 0))
    assert m["path_length_m"] == pytest.approx(math.pi * radius, rel=1e-6)
    assert m["path_ratio"] == pytest.approx(math.pi / 2, rel=1e-6)
    assert m["max_cross_track_m"] == pytest.approx(radius)
    assert m["mean_cross_track_m"] == pytest.approx(2 * radius / math.pi, rel=1e-3)
    assert m["heading_changes_rad_per_m"] == pytest.approx(1 / radius, rel=1e-3)
    assert m["max_curvature_1_per_m"] == pytest.approx(1 / radius, rel=1e-3)


def test_jitter_at_standstill_adds_no_heading_changes():
    rng = np.random.default_rng(0)
    path = straight((0, 0), (1, 0), n=101)
    parked = path[-1] + rng.normal(scale=1e-4, size=(200, 2))  # 0.1 mm wobble at the target
    m = metrics(trajectory(np.concatenate([path, parked])), (0, 0), (1, 0))
    assert m["heading_changes_rad_per_m"] < 0.01


def test_slow_crawl_round_a_bend_still_counts_its_turn():
    theta = np.linspace(0.0, math.pi / 2, 1000)  # 0.5 mm steps, below the thinning distance
    path = np.column_stack([0.3 * np.sin(theta), 0.3 * (1 - np.cos(theta))])
    m = metrics(trajectory(path), path[0], path[-1])
    assert m["heading_changes_rad_per_m"] == pytest.approx(
        (math.pi / 2) / (0.3 * math.pi / 2), 0.02
    )


def test_heading_change_across_the_back_of_the_compass_is_small():
    # Travelling in -x, nudging up then down: directions pi - 0.01 and -(pi - 0.01).
    path = np.array([[0.0, 0.0], [-1.0, 0.01], [-2.0, 0.0]])
    m = metrics(trajectory(path), (0, 0), (-2, 0))
    assert m["heading_changes_rad_per_m"] == pytest.approx(2 * math.atan(0.01) / m["path_length_m"])


def test_wrap_angle_maps_to_the_half_open_interval_minus_pi_to_pi():
    angles = wrap_angle([math.pi, -math.pi, 1.5 * math.pi, -0.5 * math.pi, 4 * math.pi])
    np.testing.assert_allclose(angles, [math.pi, math.pi, -0.5 * math.pi, -0.5 * math.pi, 0.0])


def test_success_needs_arrival_without_collision_within_the_time_limit():
    traj = trajectory(straight((0, 0), (1, 0)))
    assert metrics(traj, (0, 0), (1, 0))["success"]
    assert not metrics(traj, (0, 0), (1, 0), collisions=1)["success"]
    assert not metrics(traj, (0, 0), (1, 0), max_time_s=10.0)["success"]
    failed = metrics(traj, (0, 0), (3, 0), reached=False)
    assert not failed["success"] and not failed["reached"]
    assert failed["time_s"] == pytest.approx(20.0)  # the episode's time, no arrival
    assert failed["final_distance_m"] == pytest.approx(2.0)


def test_yaw_rate_is_averaged_in_magnitude():
    traj = trajectory(straight((0, 0), (1, 0), n=4), r_rad_s=np.array([0.2, -0.2, 0.2, -0.2]))
    assert metrics(traj, (0, 0), (1, 0))["mean_abs_yaw_rate_rad_s"] == pytest.approx(0.2)


def test_robot_that_never_moves_gets_nan_ratios_not_warnings():
    m = metrics(trajectory([[0.0, 0.0], [0.0, 0.0]]), (0, 0), (1, 0), reached=False)
    assert m["path_length_m"] == 0.0 and m["path_ratio"] == 0.0
    assert math.isnan(m["heading_changes_rad_per_m"])
    single = Trajectory([0.0], [0.0], [0.0], [0.0], [0.0])
    assert math.isnan(metrics(single, (0, 0), (1, 0), reached=False)["mean_speed_m_s"])


def test_passthrough_values_and_reached_only_names_are_metric_keys():
    m = metrics(trajectory(straight((0, 0), (1, 0))), (0, 0), (1, 0), collisions=2)
    assert (m["collisions"], m["min_clearance_obstacles_m"], m["energy_j"]) == (2, 0.2, 1.5)
    assert m["min_clearance_walls_m"] == 0.3
    assert set(REACHED_ONLY) <= set(m)


def test_cross_track_series_is_signed_positive_left_of_the_start_target_direction():
    traj = trajectory([[0.0, 0.0], [1.0, 0.3], [2.0, -0.2], [3.0, 0.0]])
    np.testing.assert_allclose(cross_track_series(traj, (0, 0), (3, 0)), [0, 0.3, 0.2, 0])
    np.testing.assert_allclose(
        cross_track_series(traj, (0, 0), (3, 0), signed=True), [0, 0.3, -0.2, 0]
    )
    np.testing.assert_allclose(
        cross_track_series(traj, (3, 0), (0, 0), signed=True), [0, -0.3, 0.2, 0]
    )


def test_cross_track_without_a_line_is_the_distance_to_the_start():
    traj = trajectory([[0.0, 0.0], [3.0, 4.0]])
    np.testing.assert_allclose(cross_track_series(traj, (0, 0), (0, 0)), [0.0, 5.0])


def test_trajectory_rejects_arrays_of_different_lengths():
    with pytest.raises(ValueError, match="r_rad_s"):
        Trajectory([0.0, 0.1], [0.0, 1.0], [0.0, 0.0], [0.0, 0.0], [0.0])


@settings(max_examples=40, deadline=None)
@given(
    angle=st.floats(-math.pi, math.pi),
    shift=st.tuples(st.floats(-5, 5), st.floats(-5, 5)),
    seed=st.integers(0, 2**16),
)
def test_metrics_do_not_depend_on_where_the_tank_is_or_how_it_is_turned(angle, shift, seed):
    rng = np.random.default_rng(seed)
    path = np.cumsum(rng.normal(scale=0.01, size=(60, 2)), axis=0)
    start, target = path[0], path[-1] + 0.1
    rotation = np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])

    def moved(p):
        return np.asarray(p) @ rotation.T + shift

    here = metrics(trajectory(path), start, target)
    there = metrics(trajectory(moved(path)), moved(start), moved(target))
    for name, value in here.items():
        assert there[name] == pytest.approx(value, rel=1e-6, abs=1e-9), name


def test_pass_side_names_the_side_of_the_first_obstacle_met_and_mirrors():
    # straight along +x, then a bump to -y (right) round an obstacle at (1, 0.1)
    x = np.linspace(0.0, 2.0, 201)
    y = -0.3 * np.exp(-(((x - 1.0) / 0.2) ** 2))
    path = np.column_stack([x, y])
    centres = np.tile([[1.0, 0.1]], (len(x), 1))[None]
    radii = np.array([0.155])
    side = pass_side(path, (0, 0), (2, 0), centres, radii, 0.155, 0.8)
    assert side == "right"  # the obstacle lay on the robot's left: it went by on the right
    mirrored = pass_side(path * [1, -1], (0, 0), (2, 0), centres * [1, -1], radii, 0.155, 0.8)
    assert mirrored == "left"
    far = pass_side(path, (0, 0), (2, 0), centres + np.array([0.0, 5.0]), radii, 0.155, 0.8)
    assert far == ""  # never within the sonar's range
    assert pass_side(path, (0, 0), (2, 0), np.zeros((0, len(x), 2)), radii[:0], 0.155, 0.8) == ""


def test_trajectory_deviation_aligns_paths_by_arc_length():
    line = np.column_stack([np.linspace(0, 2, 21), np.zeros(21)])
    dense = np.column_stack([np.linspace(0, 2, 401), np.zeros(401)])
    assert trajectory_deviation_m(line, dense) == pytest.approx(0.0, abs=1e-12)  # sampling
    shifted = line + np.array([0.0, 0.05])
    assert trajectory_deviation_m(line, shifted) == pytest.approx(0.05)
    # a detour of height h halfway along: the largest gap is h, where both are half-way along
    bump = np.array([[0.0, 0.0], [1.0, 0.1], [2.0, 0.0]])
    assert trajectory_deviation_m(np.array([[0.0, 0.0], [2.0, 0.0]]), bump) == pytest.approx(0.1)
