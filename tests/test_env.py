"""The environment's contract: observation layout, episode ends, rewards, seeding, errors."""

import math

import numpy as np
import pytest
from gymnasium.error import ResetNeeded

import sandbox
from sandbox import contract
from sandbox.config.rules import ConfigError
from sandbox.scenarios.obstacle_fields import is_solvable


def test_observation_follows_the_documented_layout():
    env = sandbox.parallel_env(scenario="front", start=[0.5, 0.5], target=[1.5, 1.5])
    obs, _ = env.reset(seed=0)
    o = obs["sur_0"]
    world = env.world
    x, y, psi = world.poses[0]
    np.testing.assert_allclose(o[contract.SONAR], env.rig.readings[0], atol=1e-6)
    bearing = math.atan2(1.5 - y, 1.5 - x) - psi
    assert o[contract.ALPHA] == pytest.approx(math.remainder(bearing, 2 * math.pi), abs=1e-6)
    assert o[contract.DISTANCE] == pytest.approx(math.hypot(1.5 - x, 1.5 - y), abs=1e-6)
    assert o.dtype == np.float32 and o.shape == (contract.OBS_SIZE,)


def test_target_on_the_left_has_positive_bearing_and_turning_left_is_positive_yaw():
    env = sandbox.parallel_env(scenario="front", start=[0.5, 0.5], target=[0.5, 1.5])
    obs, _ = env.reset(seed=0)
    env.world.bodies[0].angle = 0.0  # face +x: the target is straight to the left
    env.world.step([0.0], [0.0])
    obs, *_ = env.step({"sur_0": [0.0, 1.0]})
    assert obs["sur_0"][contract.ALPHA] == pytest.approx(math.pi / 2, abs=0.2)
    assert obs["sur_0"][contract.R] > 0  # counter-clockwise


def test_body_velocities_are_surge_sway_and_yaw_rate():
    env = sandbox.parallel_env(scenario="front", start=[0.5, 0.5], target=[1.5, 0.5])
    env.reset(seed=0)
    for _ in range(30):
        obs, *_ = env.step({"sur_0": [1.0, 0.0]})
    o = obs["sur_0"]
    speed = float(np.hypot(*env.world.velocities()[0, :2]))
    assert math.hypot(o[contract.U], o[contract.V]) == pytest.approx(speed, rel=1e-5)
    assert o[contract.U] > 0.9 * speed


def test_an_arrived_robot_terminates_and_leaves_the_agents():
    env = sandbox.parallel_env(
        scenario="front", start=[0.5, 0.95], target=[0.8, 0.95], obstacle_speed=0.0
    )
    obs, _ = env.reset(seed=0)
    env.world.bodies[0].angle = 0.0
    total = 0.0
    for _ in range(200):
        alpha = float(obs["sur_0"][contract.ALPHA])
        obs, rewards, terms, truncs, infos = env.step({"sur_0": [0.4, 2 * alpha]})
        total += rewards["sur_0"]
        if terms["sur_0"]:
            break
    assert terms["sur_0"] and not truncs["sur_0"] and infos["sur_0"]["reached"]
    assert env.agents == []
    assert total > 10.0 * 0.2  # progress over ~0.25 m plus the arrival bonus, minus time
    with pytest.raises(ResetNeeded, match="no live agents"):  # no phantom step
        env.step({})


def test_terminate_on_collision_ends_the_episode_at_the_first_touch():
    env = sandbox.parallel_env(
        scenario="front",
        start=[2.0, 0.4],
        target=[1.0, 1.5],
        terminate_on_collision=True,
        obstacle_speed=0.0,
    )
    env.reset(seed=0)
    env.world.bodies[0].angle = 0.0  # straight at the right wall, 0.145 m away
    for _ in range(100):
        _, rewards, terms, _, infos = env.step({"sur_0": [1.0, 0.0]})
        if terms["sur_0"]:
            break
    assert terms["sur_0"] and infos["sur_0"]["contacts"] == 1
    assert rewards["sur_0"] < 0


@pytest.mark.parametrize("config", [{"scenario": "random"}, {"scenario": "multi", "robots": 4}])
def test_observations_stay_inside_their_spaces_over_long_random_rollouts(config):
    env = sandbox.parallel_env(**config, max_time_s=60.0)
    for seed in range(3):
        obs, _ = env.reset(seed=seed)
        rng = np.random.default_rng(seed)
        while env.agents:
            for agent, o in obs.items():
                assert env.observation_space(agent).contains(o), (agent, o)
            actions = {a: rng.uniform(-1, 1, 2).astype(np.float32) for a in env.agents}
            obs, *_ = env.step(actions)
        assert env.state_space.contains(env.state())


def test_the_same_seed_gives_the_same_episode_to_the_last_bit():
    def run(seed):
        env = sandbox.parallel_env(scenario="random", sonar="noisy")
        obs, _ = env.reset(seed=seed)
        trace = [obs["sur_0"].tobytes()]
        for k in range(150):
            obs, *_ = env.step({"sur_0": [1.0, math.sin(k / 7)]})
            trace.append(obs["sur_0"].tobytes())
        return b"".join(trace), env.world.spec

    (a, spec_a), (b, spec_b), (c, spec_c) = run(5), run(5), run(6)
    assert a == b and spec_a.obstacles == spec_b.obstacles
    assert a != c and spec_a.obstacles != spec_c.obstacles


def test_paper_scenarios_sit_at_the_papers_coordinates():
    front = sandbox.parallel_env(scenario="front")
    front.reset(seed=0)
    spec = front.world.spec
    assert spec.bounds[2] - spec.bounds[0] == pytest.approx(2.5)
    assert spec.bounds[3] - spec.bounds[1] == pytest.approx(2.0)
    robot = spec.robots[0]
    assert robot.target == (2.1, 0.95)
    np.testing.assert_allclose(robot.start, (0.0, 0.95), atol=0.02 + 1e-12)
    mover = front.world.mover_states()[0]
    assert mover[1] == pytest.approx(0.95)  # on the start-target line
    side = sandbox.parallel_env(scenario="side")
    side.reset(seed=0)
    robot = side.world.spec.robots[0]
    assert robot.target == (1.6, 0.38)
    np.testing.assert_allclose(robot.start, (0.3, 1.2), atol=0.02 + 1e-12)


def test_front_mover_heads_towards_the_robot():
    env = sandbox.parallel_env(scenario="front")
    env.reset(seed=0)
    start_x = env.world.mover_states()[0, 0]
    for _ in range(30):
        env.step({"sur_0": [0.0, 0.0]})
    assert env.world.mover_states()[0, 0] < start_x


@pytest.mark.parametrize("count", [20, 30])
def test_random_fields_are_solvable_for_100_seeds_in_a_row(count):
    env = sandbox.parallel_env(scenario="random", obstacles=count)
    for seed in range(100):
        env.reset(seed=seed)
        spec = env.world.spec
        robot = spec.robots[0]
        assert len(spec.obstacles) == count
        assert math.dist(robot.start, robot.target) >= 3.0
        assert is_solvable(spec.obstacles, spec.bounds, 0.155, [(robot.start, robot.target)])


def test_multi_robots_see_each_other():
    env = sandbox.parallel_env(scenario="multi", robots=2, obstacles=0, obstacle_speed=0.0)
    env.reset(seed=0)
    owners = env.world.circles[:, 3]
    assert sorted(owners[owners >= 0]) == [0, 1]
    for _ in range(300):  # the two robots head for each other's start, through the centre
        obs, *_ = env.step({a: [0.6, 0.0] for a in env.agents})
        gap = math.dist(*env.world.poses[:, :2]) - 2 * 0.155
        if gap < 0.6:
            break
    # Each robot's nearest echo is the other robot, about the gap between the hulls away.
    for o in obs.values():
        assert o[contract.SONAR].min() == pytest.approx(gap, abs=0.05)


def test_random_obstacles_keep_clear_of_the_movers_paths():
    for seed in range(10):
        env = sandbox.parallel_env(scenario="multi", robots=4)
        env.reset(seed=seed)
        (ax, ay), (bx, by) = env.world.spec.movers[0].script.points
        xs = np.linspace(ax, bx, 200)
        ys = np.linspace(ay, by, 200)
        for ob in env.world.spec.obstacles:
            assert ob.distance(xs, ys).min() > 0.155  # the mover's hull passes


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"scenario": "nowhere"}, "scenario='nowhere' is unknown"),
        ({"scenario": "front", "target": [5.0, 0.5]}, "target=[5, 0.5] is outside the tank"),
        ({"scenario": "random", "obstacles": -3}, "obstacles=-3 must be a whole number"),
        ({"scenario": "random", "obstacles": 2.5}, "obstacles=2.5 must be a whole number"),
        ({"scenario": "front", "robots": 3}, "robots=3 cannot be set"),
        ({"scenario": "front", "max_time_s": -1}, "max_time_s=-1 must be a finite number in (0,"),
        ({"scenario": "front", "substeps": 0}, "substeps=0 must be a whole number in [1, 1000]"),
        ({"scenario": "front", "obstacle_speed": "abc"}, "obstacle_speed='abc' must be a finite"),
        ({"scenario": "front", "obstacles": [{"circle": [1, 1]}]}, "must be {circle: [x, y, r]}"),
        ({"scenario": "front", "target": [2.25, 0.95]}, "target=[2.25, 0.95] is outside"),
        (
            {"scenario": "front", "sonar": {"mount_deg": []}},
            "sonar.mount_deg=[] must be a list of 1",
        ),
        ({"scenario": "front", "render_mode": "ascii"}, "render_mode='ascii' must be one of"),
        ({"scenario": "front", "sonar": {"rays": 0}}, "sonar.rays=0 must be a whole number in"),
        (  # a period this short would have the sonar count its missed samples for ever
            {"scenario": "front", "sonar": {"period_s": 1e-300}},
            "sonar.period_s=1e-300 must be a finite number in [0.001, 10] (s)",
        ),
        ({"scenario": "front", "warp": 9}, "unknown argument(s) ['warp']"),
    ],
)
def test_bad_input_gives_a_one_line_error_naming_the_value(kwargs, message):
    with pytest.raises(ConfigError) as err:
        sandbox.parallel_env(**kwargs)
    assert message in str(err.value) and "\n" not in str(err.value)


def test_rendered_frame_has_the_configured_size_and_changes_when_a_robot_moves():
    env = sandbox.parallel_env(scenario="front", render_mode="rgb_array", render_size=(320, 256))
    env.reset(seed=0)
    first = env.render()
    assert first.shape == (256, 320, 3) and first.dtype == np.uint8
    assert len(np.unique(first.reshape(-1, 3), axis=0)) > 5
    for _ in range(20):
        env.step({"sur_0": [1.0, 0.0]})
    assert (env.render() != first).any()


def test_normalize_obs_scales_the_observation_and_nothing_else():
    # The same actions (steering at the target, found on the unscaled run) in both envs: the
    # arrival and the progress reward are in metres whether or not observations are scaled.
    plain = sandbox.parallel_env(scenario="front")
    scaled = sandbox.parallel_env(scenario="front", normalize_obs=True)
    (obs, _), (obs_scaled, _) = plain.reset(seed=2), scaled.reset(seed=2)
    for _ in range(2000):
        yaw = min(max(2.0 * float(obs["sur_0"][contract.ALPHA]), -1.0), 1.0)
        action = {"sur_0": [0.6, yaw]}
        obs, rewards, terms, *_ = plain.step(action)
        obs_scaled, rewards_scaled, terms_scaled, *_ = scaled.step(action)
        assert (rewards_scaled, terms_scaled) == (rewards, terms)
        physical, bound = obs_scaled["sur_0"] * scaled.obs_scale, scaled.obs_scale
        expected = np.clip(obs["sur_0"], -bound, bound)  # scaled values are clipped to [-1, 1]
        np.testing.assert_allclose(physical, expected, rtol=1e-6, atol=1e-6)
        if not plain.agents:
            break
    assert terms["sur_0"] and not scaled.agents  # both arrived, at the same step
