"""A neighbour tracker: where the nearest other robots and moving obstacles are, and how fast
they move, in the robot's own frame.

A sensor of ``sandbox.sensing.sensors`` (this module and ``conf/sensor/neighbours.yaml``), standing
for what an acoustic modem or a tracking system would tell a robot. For each of the ``slots``
nearest other bodies (robots, parked or not, and movers) whose centres lie within ``range_m``,
nearest first, it gives PRESENT (1, or 0 for an empty slot), the centre's position (DX ahead,
DY to the left) and its velocity relative to the robot's (DVX, DVY), in the robot's body frame.
An empty slot reads zeros. Static obstacles are not tracked: the sonar sees those.

This is more than the paper's robot knows (its four sonar beams miss whatever comes from
behind), so results of a policy that carries it say so in their label.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from numba import njit

from sandbox.config.rules import ruled, validate
from sandbox.contract import Field
from sandbox.params import RobotParams


@dataclasses.dataclass(frozen=True)
class NeighboursParams:
    """How many bodies the tracker reports, and how far it reaches; see its yaml."""

    slots: int = ruled(kind=int, ge=1, le=16, unit="count")
    range_m: float = ruled(gt=0, le=20, unit="m")

    def __post_init__(self) -> None:
        validate(self, "sensor.neighbours")


class Neighbours:
    """Tracks every robot's nearest neighbours (a ``sandbox.sensing.sensors.Sensor``)."""

    params_type = NeighboursParams

    def __init__(self, params: NeighboursParams, robot: RobotParams, rng: np.random.Generator):
        self.params = params
        reach, speed = params.range_m, 2 * robot.top_speed_m_s
        self.fields = tuple(
            field
            for k in range(params.slots)
            for field in (
                Field(f"N{k}_PRESENT", f"neighbour {k} tracked (1) or not (0)", "1", 0, 1, 1),
                Field(f"N{k}_DX", f"neighbour {k} ahead of the bow", "m", -reach, reach, reach),
                Field(f"N{k}_DY", f"neighbour {k} to the left", "m", -reach, reach, reach),
                Field(f"N{k}_DVX", f"neighbour {k} relative surge speed", "m/s", -1, 1, speed),
                Field(f"N{k}_DVY", f"neighbour {k} relative sway speed", "m/s", -1, 1, speed),
            )
        )
        self.values = np.empty((0, len(self.fields)))

    def refresh(self, world) -> None:
        """Read the robots' and movers' positions and velocities in ``world``."""
        robots = world.robot_states
        values = np.zeros((len(robots), self.params.slots, 5))
        psi = robots[:, 2]
        track(robots, world.mover_states(), np.cos(psi), np.sin(psi), self.params.range_m, values)
        self.values = values.reshape(len(robots), -1)


@njit(cache=True)
def track(robots, movers, cos, sin, reach, out):
    """Fill ``out`` (n, slots, 5), zeros on entry, from robot states (x, y, psi, vx, vy, r),
    mover states (x, y, vx, vy) and the cosine and sine of each robot's heading: for robot i,
    the nearest other bodies within ``reach``, nearest first (the lower index on a tie).

    One compiled pass over a few bodies, where numpy would spend a microsecond on each of some
    thirty small operations a step."""
    n, slots = robots.shape[0], out.shape[1]
    xy = np.empty((n + movers.shape[0], 4))  # every body's x, y, vx, vy
    xy[:n, :2], xy[:n, 2:] = robots[:, :2], robots[:, 3:5]
    xy[n:] = movers
    distance = np.empty(len(xy))
    for i in range(n):
        for j in range(len(xy)):
            d = np.hypot(xy[j, 0] - robots[i, 0], xy[j, 1] - robots[i, 1])
            distance[j] = np.inf if j == i or d > reach else d
        for k in range(slots):
            j = np.argmin(distance)  # the first of equal minima
            if not np.isfinite(distance[j]):
                break
            distance[j] = np.inf
            dx, dy = xy[j, 0] - robots[i, 0], xy[j, 1] - robots[i, 1]
            dvx, dvy = xy[j, 2] - robots[i, 3], xy[j, 3] - robots[i, 4]
            c, s = cos[i], sin[i]
            out[i, k, 0] = 1.0
            out[i, k, 1] = c * dx + s * dy
            out[i, k, 2] = -s * dx + c * dy
            out[i, k, 3] = c * dvx + s * dvy
            out[i, k, 4] = -s * dvx + c * dvy
