"""The sensors a world's robots carry, read after every control period, and every robot's
clearance to the nearest surface.

The world steps the bodies and senses nothing (``sandbox.physics``); the env refreshes the rig
after each step, so data flows one way: the physics moves, the sensing reads. Each sensor has a
random stream of its own, spawned from one seed, so that adding a sensor leaves the others'
readings as they were.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from sandbox.params import RobotParams, SonarParams
from sandbox.physics.world import World
from sandbox.sensing import raycast
from sandbox.sensing.sensors import Mount, Sensor
from sandbox.sensing.sonar import Sonar


class Rig:
    """Every robot's sonar and other sensors (``mounts``), and their clearances."""

    def __init__(
        self,
        sonar: SonarParams,
        robot: RobotParams,
        mounts: Sequence[Mount] = (),
        seed: int | None = None,
    ):
        self.hull_radius_m = robot.radius_m
        self.sonar = Sonar(sonar, robot, np.random.default_rng(seed))
        self.sensors: list[Sensor] = [self.sonar]
        for k, mount in enumerate(mounts, start=1):
            stream = np.random.SeedSequence(seed, spawn_key=(k,))
            self.sensors.append(mount.build(robot, np.random.default_rng(stream)))
        self.clearance = np.empty(0)

    def refresh(self, world: World) -> None:
        """Read ``world`` at its start or after a control period: every sensor, then every
        robot's gap (m) to the nearest wall, obstacle, mover or other robot."""
        for sensor in self.sensors:
            sensor.refresh(world)
        self.clearance = raycast.clearance(
            world.poses[:, :2], self.hull_radius_m, world.circles, world.segments
        )

    @property
    def readings(self) -> np.ndarray:
        """The sonar's held readings, (n_robots, n_beams) metres (L1, L2, R1, R2 by default)."""
        return self.sonar.readings
