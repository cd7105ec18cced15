"""Same seed, same trajectory to the last bit; another seed, another run."""

import numpy as np

from sandbox.params import sonar_params
from sandbox.physics.motion import make_script
from sandbox.physics.world import MoverSpec, RobotSpec, WorldSpec
from sandbox.scenarios.obstacle_fields import FieldSpec, random_field
from tests.helpers.worlds import sensed

TANK = (0.0, 0.0, 2.5, 2.0)


def run(seed: int) -> tuple[np.ndarray, np.ndarray]:
    robots = [RobotSpec((0.4, 1.0), 0.0, (2.1, 1.0)), RobotSpec((2.1, 0.5), 3.0, (0.4, 0.5))]
    field = random_field(
        FieldSpec(count=8),
        TANK,
        [(r.start, r.target) for r in robots],
        np.random.default_rng(seed),
        0.155,
    )
    mover = MoverSpec((1.2, 1.7), make_script("line", 0.2, heading_deg=-60), 0.155)
    world = sensed(
        WorldSpec(TANK, robots, field, [mover]),
        sonar=sonar_params(noise_std_m=0.01, dropout_prob=0.1),
        seed=seed,
    )
    poses, readings = [], []
    for k in range(200):
        world.step([0.9, 0.7], [0.3 * np.sin(k / 10), -0.2])
        poses.append(world.poses.copy())
        readings.append(world.readings.copy())
    return np.array(poses), np.array(readings)


def test_same_seed_gives_bit_identical_trajectories_and_readings():
    (p1, r1), (p2, r2) = run(11), run(11)
    assert p1.tobytes() == p2.tobytes() and r1.tobytes() == r2.tobytes()


def test_another_seed_gives_another_run():
    (p1, r1), (p2, r2) = run(11), run(12)
    assert p1.tobytes() != p2.tobytes() and r1.tobytes() != r2.tobytes()
