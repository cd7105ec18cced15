"""The neighbour tracker (``sandbox.sensing.neighbours``): the nearest robots and movers in the body
frame, nearest first, empty slots zero, after index 8, leaving indices 0-8 as they were."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from pettingzoo.test import parallel_api_test

import agents
import sandbox
from experiments.analysis.episode import run_episode
from sandbox import contract
from sandbox.sensing.neighbours import track

TRACKED = ["sonar", "neighbours"]
ACTIONS = np.array([[1.0, 0.2], [0.6, -0.4], [1.0, 0.0], [0.3, 1.0]], np.float32)


def expected(scene, robot: int, slots: int = 3, reach: float = 1.5) -> list[float]:
    """Robot ``robot``'s tracker fields computed body by body from the env's scene."""
    x, y, psi = scene.robot_poses[robot]
    vx, vy = scene.robot_velocities[robot, :2]
    others = [
        (scene.robot_poses[j, :2], scene.robot_velocities[j, :2])
        for j in range(len(scene.robot_poses))
        if j != robot
    ]
    others += list(zip(scene.mover_positions, scene.mover_velocities, strict=True))
    near = sorted(
        (math.dist(p, (x, y)), k, p, v)
        for k, (p, v) in enumerate(others)
        if math.dist(p, (x, y)) <= reach
    )
    c, s = math.cos(psi), math.sin(psi)
    fields = []
    for _, _, (px, py), (qx, qy) in near[:slots]:
        dx, dy, dvx, dvy = px - x, py - y, qx - vx, qy - vy
        fields += [1.0, c * dx + s * dy, -s * dx + c * dy, c * dvx + s * dvy, -s * dvx + c * dvy]
    return fields + [0.0] * (5 * slots - len(fields))


def test_the_tracker_reads_the_nearest_bodies_in_the_body_frame():
    env = sandbox.parallel_env(scenario="multi", robots=4, sensors=TRACKED)
    obs, _ = env.reset(seed=2)
    seen = 0
    for _ in range(150):
        scene = env.scene()
        for i, agent in enumerate(env.possible_agents):
            if agent in obs:
                tail = obs[agent][contract.OBS_SIZE :]
                np.testing.assert_allclose(tail, expected(scene, i), atol=1e-5)
                seen += int(tail[0])
        live = {a: ACTIONS[k] for k, a in enumerate(env.possible_agents) if a in env.agents}
        obs, *_ = env.step(live)
    assert seen > 0  # some robot tracked a neighbour


def test_the_kernel_orders_by_distance_breaks_ties_by_index_and_ignores_what_is_out_of_reach():
    """Robot 0 at the origin facing +y (90 degrees); robot 1 and the first mover 1 m away
    (a tie), robot 2 0.5 m away, the second mover beyond the 1.5 m reach."""
    robots = np.array([[0, 0, math.pi / 2, 0.1, 0, 0], [1, 0, 0, 0, 0, 0], [0, 0.5, 0, 0, 0, 0]])
    movers = np.array([[0.0, -1.0, 0.0, 0.1], [2.0, 0.0, 0.0, 0.0]])
    out = np.zeros((3, 4, 5))
    psi = robots[:, 2]
    track(robots, movers, np.cos(psi), np.sin(psi), 1.5, out)
    # body frame of robot 0: ahead is +y, left is -x; relative velocity (-0.1, 0) or (-0.1, 0.1)
    np.testing.assert_allclose(out[0, 0], [1, 0.5, 0, 0, 0.1], atol=1e-12)  # robot 2
    np.testing.assert_allclose(out[0, 1], [1, 0, -1, 0, 0.1], atol=1e-12)  # robot 1 (index 1)
    np.testing.assert_allclose(out[0, 2], [1, -1, 0, 0.1, 0.1], atol=1e-12)  # mover 0 (index 3)
    np.testing.assert_array_equal(out[0, 3], 0.0)  # mover 1 is 2 m away: an empty slot


def test_a_robot_alone_reads_empty_slots():
    env = sandbox.parallel_env(scenario="solo", sensors=TRACKED)
    obs, _ = env.reset(seed=0)
    assert obs["sur_0"].shape == (contract.OBS_SIZE + 15,)
    np.testing.assert_array_equal(obs["sur_0"][contract.OBS_SIZE :], 0.0)


def test_indices_0_to_8_are_as_without_the_tracker_and_stay_in_the_space():
    tracked = sandbox.parallel_env(scenario="multi", robots=4, sensors=TRACKED, normalize_obs=True)
    plain = sandbox.parallel_env(scenario="multi", robots=4, normalize_obs=True)
    a, _ = tracked.reset(seed=5)
    b, _ = plain.reset(seed=5)
    space = tracked.observation_space("sur_0")
    for _ in range(100):
        for agent in b:
            np.testing.assert_array_equal(a[agent][: contract.OBS_SIZE], b[agent])
            assert space.contains(a[agent])
        live = {x: ACTIONS[k] for k, x in enumerate(plain.possible_agents) if x in plain.agents}
        a, *_ = tracked.step(live)
        b, *_ = plain.step(live)


@pytest.mark.parametrize("name", ["fuzzy", "basic", "apf", "orca"])
def test_a_planner_drives_the_same_with_the_tracker(name):
    """The planners read indices 0-8 only (ORCA its privileged scene too), so a sweep that
    gives every agent the tracker, to pair them with a policy that needs it, leaves their
    rows as they are without it."""
    if name == "orca":
        pytest.importorskip("pyrvo")
    rows = []
    for sensors in (["sonar"], TRACKED):
        env = sandbox.parallel_env(scenario="multi", robots=4, sensors=sensors)
        episode = run_episode(env, [agents.make(name) for _ in range(4)], seed=3)
        rows.append(pd.DataFrame(episode.rows))
    pd.testing.assert_frame_equal(rows[0], rows[1])


def test_pettingzoo_parallel_api_with_the_tracker():
    parallel_api_test(sandbox.parallel_env(scenario="multi", sensors=TRACKED), num_cycles=100)
