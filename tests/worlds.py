"""Small hand-made worlds for the physics tests."""

from __future__ import annotations

from sandbox.params import robot_params, sonar_params
from sandbox.world import MoverSpec, RobotSpec, World, WorldSpec

BIG = (-50.0, -50.0, 50.0, 50.0)  # a tank so large nothing touches a wall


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
) -> World:
    spec = WorldSpec(
        bounds, [RobotSpec(start, heading, (1.0, 0.0))], list(obstacles), list(movers), current
    )
    robot, sonar = robot or robot_params(), sonar or sonar_params()
    return World(spec, robot, sonar, seed=seed, substeps=substeps, forcing=forcing)
