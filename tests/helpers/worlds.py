"""Small hand-made worlds for the physics and sensing tests, and an episode's arrival step."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import sandbox
from sandbox.params import robot_params, sonar_params
from sandbox.physics.world import MoverSpec, RobotSpec, World, WorldSpec
from sandbox.sensing.rig import Rig
from sandbox.sensing.sensors import Mount

BIG = (-50.0, -50.0, 50.0, 50.0)  # a tank so large nothing touches a wall


class Sensed:
    """A world and the rig its robots carry, stepped together as the env steps them: the
    world's attributes, and the rig's ``readings``, ``sonar``, ``sensors`` and ``clearance``."""

    def __init__(self, world: World, rig: Rig):
        self.world, self.rig = world, rig
        rig.refresh(world)

    def step(self, surge_n: Sequence[float], yaw_nm: Sequence[float]) -> None:
        self.world.step(surge_n, yaw_nm)
        self.rig.refresh(self.world)

    def __getattr__(self, name: str) -> Any:
        if name in ("readings", "sonar", "sensors", "clearance"):
            return getattr(self.rig, name)
        return getattr(self.world, name)


def sensed(spec: WorldSpec, robot=None, sonar=None, mounts: Sequence[Mount] = (), seed=0, **world):
    """``spec`` as a ``Sensed`` world: the default robot and sonar unless given."""
    robot, sonar = robot or robot_params(), sonar or sonar_params()
    return Sensed(World(spec, robot, **world), Rig(sonar, robot, mounts, seed))


def lone_robot(
    bounds=BIG,
    heading=0.0,
    start=(0.0, 0.0),
    substeps=5,
    current=(0.0, 0.0),
    obstacles=(),
    movers: tuple[MoverSpec, ...] = (),
    robot=None,
    sonar=None,
    seed=0,
    forcing="batched",
) -> Sensed:
    """One robot at ``start`` heading ``heading`` (rad), its target 1 m along x from the origin."""
    spec = WorldSpec(
        bounds, [RobotSpec(start, heading, (1.0, 0.0))], list(obstacles), list(movers), current
    )
    return sensed(spec, robot, sonar, seed=seed, substeps=substeps, forcing=forcing)


def arrival_step(**config) -> int:
    """The step on which front_agents' master robot (its target 0.3 m ahead) arrives."""
    env = sandbox.parallel_env(scenario="front_agents", target=[0.3, 0.95], **config)
    env.reset(seed=0)
    steps = 0
    while "sur_0" in env.agents:
        env.step({a: [0.5, 0.0] for a in env.agents})
        steps += 1
    return steps
