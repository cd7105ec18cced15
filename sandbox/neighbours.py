"""A neighbour tracker: where the nearest other robots and moving obstacles are, and how fast
they move, in the robot's own frame.

A sensor of ``sandbox.sensors`` (this module and ``conf/sensor/neighbours.yaml``), standing for
what an acoustic modem or a tracking system would tell a robot. For each of the ``slots``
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

from sandbox.contract import Field
from sandbox.params import RobotParams, ruled, validate


@dataclasses.dataclass(frozen=True)
class NeighboursParams:
    """How many bodies the tracker reports, and how far it reaches; see its yaml."""

    slots: int = ruled(kind=int, ge=1, le=16, unit="count")
    range_m: float = ruled(gt=0, le=20, unit="m")

    def __post_init__(self) -> None:
        validate(self, "sensor.neighbours")


class Neighbours:
    """Tracks every robot's nearest neighbours (a ``sandbox.sensors.Sensor``)."""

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
        movers = world.mover_states()
        n = len(robots)
        xy = np.concatenate([robots[:, :2], movers[:, :2]])
        vxy = np.concatenate([robots[:, 3:5], movers[:, 2:4]])
        offset = xy[None, :, :] - robots[:, None, :2]  # (n, n + m, 2)
        relative = vxy[None, :, :] - robots[:, None, 3:5]
        distance = np.hypot(offset[..., 0], offset[..., 1])
        distance[np.arange(n), np.arange(n)] = np.inf  # not itself
        distance[distance > self.params.range_m] = np.inf
        c, s = np.cos(robots[:, 2])[:, None], np.sin(robots[:, 2])[:, None]
        slots = self.params.slots
        values = np.zeros((n, slots, 5))
        order = np.argsort(distance, axis=1, kind="stable")[:, :slots]
        for k in range(order.shape[1]):
            j = order[:, k]
            rows = np.arange(n)
            seen = np.isfinite(distance[rows, j])
            (dx, dy), (dvx, dvy) = offset[rows, j].T, relative[rows, j].T
            body = np.stack(
                [
                    np.ones(n),
                    c[:, 0] * dx + s[:, 0] * dy,
                    -s[:, 0] * dx + c[:, 0] * dy,
                    c[:, 0] * dvx + s[:, 0] * dvy,
                    -s[:, 0] * dvx + c[:, 0] * dvy,
                ],
                axis=1,
            )
            values[:, k] = np.where(seen[:, None], body, 0.0)
        self.values = values.reshape(n, slots * 5)
