"""Per-robot-episode metrics: one CSV row of numbers from one robot's trajectory.

The paper reports path length (Fig. 16-17), time to target (Table 4) and an error (Fig. 18) that
the reproduction reads as the deviation between a simulated and a real run of the same seed
(``trajectory_deviation_m``); the cross-track error to the straight start-target line stays a
metric of its own. The sweep adds what a comparison of controllers needs beside those:
success, clearance (to obstacles and to walls, apart), the side the first obstacle was passed
on (``pass_side``), smoothness (yaw rate, heading changes per metre as bench-mr's
angle-over-length "AOL", curvature) and energy.

Every name carries its unit. Metrics listed in ``REACHED_ONLY`` describe the way to the target:
the tables average them over robots that arrived, since the time to target of a robot that
never arrived is undefined and its path is truncated at the time limit.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from numpy.typing import ArrayLike

REACHED_ONLY = frozenset(
    {
        "time_s",
        "path_length_m",
        "path_ratio",
        "heading_changes_rad_per_m",
        "max_curvature_1_per_m",
        "max_cross_track_m",
        "mean_cross_track_m",
        "mean_speed_m_s",
        "energy_j",
    }
)
"""Metrics of the way to the target: only meaningful for a robot that reached it."""

MIN_STEP_M = 1e-3
"""Thinning distance for travel directions: a tenth of a full-speed step (10 cm/s x 0.1 s)."""


@dataclasses.dataclass(frozen=True)
class Trajectory:
    """One robot's states, sampled every control period (0.1 s) from its start to its end.

    The episode ends for a robot when it reaches its target (then the last sample is the
    arrival) or when the episode is cut off. All arrays have shape (T,), T >= 1.

    Attributes:
        t_s: sample times (s).
        x_m, y_m: position of the robot's centre in the world frame (m).
        psi_rad: heading, CCW from the x axis (rad).
        r_rad_s: yaw rate, CCW positive (rad/s).
    """

    t_s: np.ndarray
    x_m: np.ndarray
    y_m: np.ndarray
    psi_rad: np.ndarray
    r_rad_s: np.ndarray

    def __post_init__(self) -> None:
        shape = None
        for field in dataclasses.fields(self):
            value = np.asarray(getattr(self, field.name), dtype=float)
            if value.ndim != 1 or value.size == 0 or shape not in (None, value.shape):
                raise ValueError(f"Trajectory.{field.name}: need one non-empty (T,) array each")
            shape = value.shape
            object.__setattr__(self, field.name, value)

    @property
    def xy_m(self) -> np.ndarray:
        """Positions as a (T, 2) array (m)."""
        return np.column_stack([self.x_m, self.y_m])


def wrap_angle(angle_rad: ArrayLike) -> np.ndarray:
    """Wrap angles to (-pi, pi]."""
    return np.pi - np.mod(np.pi - np.asarray(angle_rad, dtype=float), 2 * np.pi)


def cross_track_series(
    traj: Trajectory, start: ArrayLike, target: ArrayLike, *, signed: bool = False
) -> np.ndarray:
    """Distance of every sample to the straight line through start and target (m), Fig. 18.

    The line is infinite, as in the paper's figure. With ``signed=True`` a sample left of the
    start-to-target direction is positive. If start and target coincide there is no line: the
    distance to the start is returned (never negative).
    """
    start, target = np.asarray(start, dtype=float), np.asarray(target, dtype=float)
    line = target - start
    length = math.hypot(*line)
    offset = traj.xy_m - start
    if length == 0.0:
        return np.hypot(offset[:, 0], offset[:, 1])
    side = (line[0] * offset[:, 1] - line[1] * offset[:, 0]) / length
    return side if signed else np.abs(side)


def _thinned(xy_m: np.ndarray, min_step_m: float) -> np.ndarray:
    """The path's points with each kept point at least ``min_step_m`` from the previous one.

    Travel directions taken between raw samples are noise when the robot barely moves; thinning
    (rather than dropping short steps) still follows a slow crawl around a bend.
    """
    kept = [xy_m[0]]
    for point in xy_m[1:]:
        if math.dist(point, kept[-1]) >= min_step_m:
            kept.append(point)
    return np.asarray(kept)


def _turning(xy_m: np.ndarray, min_step_m: float) -> tuple[float, float]:
    """Total absolute change of travel direction (rad) and the largest curvature (1/m).

    The curvature at a kept point is its direction change over the mean length of its two
    segments: 1/R on a circle of radius R, a spike at a sharp corner.
    """
    steps = np.diff(_thinned(xy_m, min_step_m), axis=0)
    if len(steps) < 2:
        return 0.0, 0.0
    turns = np.abs(wrap_angle(np.diff(np.arctan2(steps[:, 1], steps[:, 0]))))
    lengths = np.hypot(steps[:, 0], steps[:, 1])
    curvature = turns / (0.5 * (lengths[:-1] + lengths[1:]))
    return float(turns.sum()), float(curvature.max())


def pass_side(
    xy_m: np.ndarray,
    start: ArrayLike,
    target: ArrayLike,
    centres_m: np.ndarray,
    radii_m: np.ndarray,
    hull_radius_m: float,
    detect_range_m: float,
) -> str:
    """The side on which the robot passed the first obstacle it met: ``"left"``, ``"right"``, or
    ``""`` if nothing came within ``detect_range_m`` of its hull.

    ``centres_m`` (K, T', 2) holds every obstacle's centre at each sample (T' >= T, a static
    one repeated), ``radii_m`` (K,) its radius (a box's circumscribed one). The first obstacle
    met is the nearest one at the first sample where any is within range; at that obstacle's
    closest approach, the robot passed on its right when the obstacle lay to the robot's left,
    both seen along the start-to-target direction (a head-on obstacle avoided to starboard is
    passed on the right). Two runs that are mirror images of each other get opposite sides.
    """
    radii = np.asarray(radii_m, dtype=float)
    if radii.size == 0:
        return ""
    centres = np.asarray(centres_m, dtype=float)[:, : len(xy_m)]
    offsets = centres - xy_m[None]
    gaps = np.hypot(offsets[..., 0], offsets[..., 1]) - radii[:, None] - hull_radius_m
    met = np.flatnonzero((gaps < detect_range_m).any(axis=0))
    if met.size == 0:
        return ""
    first = int(np.argmin(gaps[:, met[0]]))
    closest = int(np.argmin(gaps[first]))
    line = np.asarray(target, dtype=float) - np.asarray(start, dtype=float)
    rel = offsets[first, closest]
    return "right" if line[0] * rel[1] - line[1] * rel[0] > 0 else "left"


def by_arc_length(xy_m: np.ndarray, samples: int) -> np.ndarray:
    """``samples`` points spaced evenly along the path's arc length, first and last included."""
    steps = np.hypot(*np.diff(xy_m, axis=0).T)
    s = np.r_[0.0, np.cumsum(steps)]
    if s[-1] == 0.0:
        return np.repeat(xy_m[:1], samples, axis=0)
    grid = np.linspace(0.0, s[-1], samples)
    return np.column_stack([np.interp(grid, s, xy_m[:, 0]), np.interp(grid, s, xy_m[:, 1])])


def trajectory_deviation_m(a_xy_m: np.ndarray, b_xy_m: np.ndarray, samples: int = 501) -> float:
    """Largest distance between two paths aligned by arc length (m), the Fig. 18 error as the
    reproduction reads it: each path is resampled at the same fractions of its own length, so
    their starts meet their starts and their ends their ends, and the points compared are the
    ones equally far along."""
    a = by_arc_length(np.asarray(a_xy_m, dtype=float), samples)
    b = by_arc_length(np.asarray(b_xy_m, dtype=float), samples)
    return float(np.hypot(*(a - b).T).max())


def safe_ratio(numerator: float, denominator: float) -> float:
    """``numerator / denominator``, NaN when the denominator is zero (undefined, not infinite)."""
    return float(numerator) / float(denominator) if denominator != 0 else math.nan


def episode_metrics(
    traj: Trajectory,
    start: ArrayLike,
    target: ArrayLike,
    *,
    reached: bool,
    collisions: int,
    min_clearance_obstacles_m: float,
    min_clearance_walls_m: float,
    energy_j: float,
    max_time_s: float,
    min_step_m: float = MIN_STEP_M,
) -> dict[str, float | int | bool]:
    """The metric row of one robot's episode.

    Args:
        traj: the robot's trajectory from its start to the end of its episode.
        start, target: the robot's start and target positions (m).
        reached: whether the robot came within its arrival tolerance of the target.
        collisions: number of contacts with walls, obstacles or robots during the episode.
        min_clearance_obstacles_m: smallest signed gap seen between the hull and an obstacle, a
            mover or another robot (m), negative by the overlap at a contact; inf if there is
            none.
        min_clearance_walls_m: smallest signed gap seen between the hull and a tank wall (m).
        energy_j: thrust work spent (J), as accounted by the world.
        max_time_s: the episode's time limit (s).
        min_step_m: thinning distance for travel directions (see ``_thinned``).

    Returns:
        ``success`` (reached, without collision, within the time limit), ``reached``,
        ``collisions``, ``time_s`` (time to target if reached, else the episode time),
        ``path_length_m``, ``straight_line_m``, ``path_ratio``, ``final_distance_m`` (to the
        target), ``min_clearance_obstacles_m``, ``min_clearance_walls_m``,
        ``mean_abs_yaw_rate_rad_s``, ``heading_changes_rad_per_m``
        (AOL), ``max_curvature_1_per_m``, ``max_cross_track_m``, ``mean_cross_track_m``,
        ``mean_speed_m_s`` (path length over time) and ``energy_j``. Ratios with a zero
        denominator (no motion, start on the target) are NaN.
    """
    xy_m = traj.xy_m
    steps = np.diff(xy_m, axis=0)
    path_length_m = float(np.hypot(steps[:, 0], steps[:, 1]).sum())
    straight_line_m = math.dist(np.asarray(start, dtype=float), np.asarray(target, dtype=float))
    time_s = float(traj.t_s[-1] - traj.t_s[0])
    turning_rad, max_curvature = _turning(xy_m, min_step_m)
    cross_track_m = cross_track_series(traj, start, target)
    return {
        "success": bool(reached and collisions == 0 and time_s <= max_time_s),
        "reached": bool(reached),
        "collisions": int(collisions),
        "time_s": time_s,
        "path_length_m": path_length_m,
        "straight_line_m": straight_line_m,
        "path_ratio": safe_ratio(path_length_m, straight_line_m),
        "final_distance_m": math.dist(xy_m[-1], np.asarray(target, dtype=float)),
        "min_clearance_obstacles_m": float(min_clearance_obstacles_m),
        "min_clearance_walls_m": float(min_clearance_walls_m),
        "mean_abs_yaw_rate_rad_s": float(np.mean(np.abs(traj.r_rad_s))),
        "heading_changes_rad_per_m": safe_ratio(turning_rad, path_length_m),
        "max_curvature_1_per_m": max_curvature,
        "max_cross_track_m": float(cross_track_m.max()),
        "mean_cross_track_m": float(cross_track_m.mean()),
        "mean_speed_m_s": safe_ratio(path_length_m, time_s),
        "energy_j": float(energy_j),
    }
