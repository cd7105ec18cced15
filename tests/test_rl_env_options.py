"""The env options learning agents need: normalised observations, the in-contact and clearance
reward terms, ``success`` in infos, and the read-only ``env.scene()``."""

from __future__ import annotations

import math

import numpy as np
import pytest

import agents
import sandbox
from experiments.analysis.episode import run_episode
from sandbox.config.files import load_yaml


def only(**weights: float) -> dict[str, float]:
    """A complete reward dict with every weight zero but ``weights``."""
    reward = {key: 0.0 for key in load_yaml("env", "default")["reward"]}
    reward["clearance_margin_m"] = 0.1
    return {**reward, **weights}


def into_the_wall(**kwargs):
    """The front scenario's robot 0.145 m from the right wall, heading straight at it."""
    env = sandbox.parallel_env(
        scenario="front", start=[2.0, 0.4], target=[1.0, 1.5], obstacle_speed=0.0, **kwargs
    )
    env.reset(seed=0)
    env.world.bodies[0].angle = 0.0
    return env


def test_normalised_observations_are_the_plain_ones_over_their_physical_bounds():
    plain = sandbox.parallel_env(scenario="multi", robots=4)
    scaled = sandbox.parallel_env(scenario="multi", robots=4, normalize_obs=True)
    # multi with 4 robots: a 1.4 m ring plus 0.6 m on each side, a 4 m x 4 m tank; top speed
    # 10 cm/s; top yaw rate N_max / N_r = 0.978 N x 0.7894 m / 1.22 N m s.
    top_rate = plain.robot.max_yaw_nm / plain.robot.yaw_damping_nms
    expected = [0.8] * 4 + [math.pi, math.hypot(4.0, 4.0), 0.1, 0.1, top_rate]
    np.testing.assert_allclose(scaled.obs_scale, expected, rtol=1e-6)
    space = scaled.observation_space("sur_0")
    assert space.low.min() >= -1 and space.high.max() <= 1
    rng = np.random.default_rng(0)
    a, _ = plain.reset(seed=3)
    b, _ = scaled.reset(seed=3)
    for _ in range(300):
        for agent in plain.agents:
            want = np.clip(a[agent] / scaled.obs_scale, -1, 1)
            np.testing.assert_allclose(b[agent], want, rtol=1e-6, atol=1e-7)
            assert space.contains(b[agent])
        actions = {agent: rng.uniform(-1, 1, 2).astype(np.float32) for agent in plain.agents}
        a, *_ = plain.step(actions)
        b, *_ = scaled.step(actions)


def test_in_contact_penalty_is_charged_every_step_the_hull_touches():
    env = into_the_wall(reward=only(in_contact_per_s=-1.0))
    slop = env._slop_m
    charged = 0
    for _ in range(60):
        _, rewards, _, _, infos = env.step({"sur_0": [1.0, 0.0]})
        touching = infos["sur_0"]["clearance_m"] < slop
        assert rewards["sur_0"] == pytest.approx(-0.1 if touching else 0.0)
        charged += touching
    # pushing on against the wall: one contact began, but every step of it costs
    assert infos["sur_0"]["contacts"] == 1
    assert charged > 10


def test_clearance_penalty_grows_linearly_inside_its_margin():
    env = into_the_wall(reward=only(clearance_per_s=-2.0))
    seen = []
    for _ in range(40):
        _, rewards, _, _, infos = env.step({"sur_0": [0.3, 0.0]})
        gap = infos["sur_0"]["clearance_m"]
        assert rewards["sur_0"] == pytest.approx(-2.0 * 0.1 * max(0.0, 1.0 - gap / 0.1))
        seen.append(gap)
    assert min(seen) < 0.05 < max(seen)  # both inside the margin and the free part were seen


def test_success_means_reached_without_a_contact():
    env = sandbox.parallel_env(scenario="front")
    episode = run_episode(env, [agents.make("fuzzy")], seed=0)
    row = episode.rows[0]
    assert row["reached"] and row["collisions"] == 0 and row["success"]
    wall = into_the_wall()
    for _ in range(30):
        _, _, _, _, infos = wall.step({"sur_0": [1.0, 0.0]})
    assert infos["sur_0"]["contacts"] >= 1 and not infos["sur_0"]["success"]


def test_scene_is_a_read_only_copy_of_the_world_state():
    env = sandbox.parallel_env(scenario="multi", robots=4)
    env.reset(seed=1)
    for _ in range(20):
        env.step({agent: [1.0, 0.2] for agent in env.agents})
    scene = env.scene()
    state = env.state().reshape(-1)[: 4 * 8].reshape(4, 8)
    np.testing.assert_allclose(scene.robot_poses[:, :2], state[:, :2], rtol=1e-6)
    np.testing.assert_allclose(scene.robot_velocities[:, :2], state[:, 3:5], rtol=1e-5)
    np.testing.assert_allclose(scene.targets, state[:, 6:8], rtol=1e-6)
    assert scene.robot_radius_m.tolist() == [env.robot.radius_m] * 4
    assert scene.mover_radius_m.tolist() == [0.155]  # conf/scenario/multi.yaml
    assert scene.active.all()
    with pytest.raises(ValueError):
        scene.robot_poses[0, 0] = 0.0
    before = scene.robot_poses.copy()
    env.step({agent: [1.0, 0.0] for agent in env.agents})
    np.testing.assert_array_equal(scene.robot_poses, before)  # a snapshot, not a view
