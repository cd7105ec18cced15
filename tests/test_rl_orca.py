"""agent=orca: ORCA's velocities checked against the geometry of a velocity obstacle, its echo
obstacles against the beams' mounting, and its episodes through the experiments' loop."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

import agents
import sandbox
from experiments.analysis.episode import run_episode
from sandbox import contract
from sandbox.config.rules import ConfigError
from sandbox.scene import Scene

pytest.importorskip("pyrvo")


def scene(poses, velocities, targets, movers=()) -> Scene:
    n, m = len(poses), len(movers)
    return Scene(
        time_s=0.0,
        bounds=(-5.0, -5.0, 5.0, 5.0),
        robot_poses=np.array(poses, dtype=float),
        robot_velocities=np.array(velocities, dtype=float),
        robot_radius_m=np.full(n, 0.155),
        targets=np.array(targets, dtype=float),
        active=np.ones(n, dtype=bool),
        clearance_m=np.ones(n),
        energy_j=np.zeros(n),
        mover_positions=np.array([p for p, _ in movers], dtype=float).reshape(m, 2),
        mover_velocities=np.array([v for _, v in movers], dtype=float).reshape(m, 2),
        mover_radius_m=np.full(m, 0.155),
        obstacle_clearance_m=np.ones(n),
        wall_clearance_m=np.ones(n),
    )


def controllers(view: Scene, count: int) -> list:
    env = SimpleNamespace(scene=lambda: view, period_s=0.1)
    out = []
    for i in range(count):
        c = agents.make("orca")
        c.attach(env, i)
        out.append(c)
    return out


def no_echo(count: int) -> np.ndarray:
    obs = np.zeros((count, contract.OBS_SIZE), np.float32)
    obs[:, contract.SONAR] = 0.8
    obs[:, contract.DISTANCE] = 3.0
    return obs


def test_head_on_robots_get_reciprocal_velocities_outside_the_velocity_obstacle():
    # two robots 1 m apart, flying at each other at top speed
    view = scene(
        poses=[(0.0, 0.0, 0.0), (1.0, 0.02, math.pi)],
        velocities=[(0.1, 0.0, 0.0), (-0.1, 0.0, 0.0)],
        targets=[(3.0, 0.0), (-2.0, 0.02)],  # the pair is symmetric about its midpoint
    )
    pair = controllers(view, 2)
    (ax, ay), (bx, by) = pair[0].orca_velocities(view, pair, no_echo(2))
    assert ax + bx == pytest.approx(0, abs=1e-4) and ay + by == pytest.approx(0, abs=1e-4)
    reach = 2 * (0.155 + pair[0].margin_m)
    times = np.linspace(0, pair[0].horizon_s, 301)

    def closest(rel_v) -> float:  # smallest gap of the inflated hulls within the horizon
        rel_p = np.array([1.0, 0.02])
        return float((np.hypot(*(rel_p[:, None] + np.c_[rel_v] * times)) - reach).min())

    assert closest([-0.2, 0.0]) < -0.1  # the preferred velocities collide ...
    assert closest([bx - ax, by - ay]) > -1e-3  # ... ORCA's do not


def test_a_lone_robot_flies_straight_at_its_target():
    view = scene(poses=[(0.0, 0.0, 0.3)], velocities=[(0.0, 0.0, 0.0)], targets=[(2.0, 2.0)])
    (c,) = controllers(view, 1)
    ((vx, vy),) = c.orca_velocities(view, [c], no_echo(1))
    assert math.atan2(vy, vx) == pytest.approx(math.pi / 4, abs=1e-6)
    assert math.hypot(vx, vy) == pytest.approx(c.top_speed_m_s, rel=1e-6)  # nothing in the way


def test_each_echo_becomes_a_square_behind_the_reflecting_surface():
    view = scene(poses=[(1.0, 2.0, 0.5)], velocities=[(0, 0, 0)], targets=[(4.0, 2.0)])
    (c,) = controllers(view, 1)
    obs = no_echo(1)[0]
    obs[contract.L2] = 0.3  # front-left beam, mounted at +30 deg
    (square,) = c._echoes(view, obs)
    centre = np.mean(square, axis=0)
    reach = 0.155 + 0.3 + c.echo_m / 2
    expected = (
        1.0 + reach * math.cos(0.5 + math.radians(30)),
        2.0 + reach * math.sin(0.5 + 0.5236),
    )
    np.testing.assert_allclose(centre, expected, atol=1e-4)


def test_orca_needs_the_env_attached():
    c = agents.make("orca")
    with pytest.raises(ConfigError, match="attach"):
        c.act(no_echo(1)[0])


def test_orca_drives_robots_to_their_targets_in_the_experiments_loop():
    env = sandbox.parallel_env(scenario="multi", robots=4)
    episode = run_episode(env, [agents.make("orca") for _ in range(4)], seed=0)
    assert sum(row["reached"] for row in episode.rows) >= 3
    assert agents.config("orca")["label"] == "orca (privileged)"
