"""Bad input to the environment, found by an adversarial review (issue 9), and what it must do.

Every value is checked before anything is built, so a NaN, an infinity, a wrong type or an
impossible layout raises a one-line ``ConfigError`` instead of corrupting, hanging or aborting
the simulation; ``step`` holds to its input contract (``SURParallelEnv``'s docstring).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from gymnasium.error import ResetNeeded

import sandbox
from sandbox.config.files import load_yaml
from sandbox.config.rules import ConfigError

NAN, INF = float("nan"), float("inf")


def make(**kwargs):
    return sandbox.parallel_env(**{"scenario": "front", **kwargs})


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"robot": {"jet_thrust_n": INF}}, ["robot.jet_thrust_n=inf", "(0, 10000]"]),
        ({"scenario": "front", "obstacle_speed": NAN}, ["obstacle_speed=nan", "[0, 1] (m/s)"]),
        ({"sonar": {"noise_std_m": INF}}, ["sonar.noise_std_m=inf", "[0, 10]"]),
        ({"max_time_s": NAN}, ["max_time_s=nan", "(0, 3600] (s)"]),
        ({"robot": {"added_mass_kg": -7.67}}, ["robot.added_mass_kg=-7.67"]),  # was SIGABRT
        ({"robot": {"friction": -5}}, ["robot.friction=-5", "[0, 10]"]),  # was SIGABRT
        ({"robot": {"mass_kg": 0}}, ["robot.mass_kg=0"]),
        ({"robot": {"elasticity": 1.5}}, ["robot.elasticity=1.5", "[0, 1]"]),
        ({"robot": {"n_jets": 2.5}}, ["robot.n_jets=2.5", "whole number"]),
        ({"terminate_on_collision": "no"}, ["terminate_on_collision='no'", "true or false"]),
        ({"sonar": {"rays": 2.5}}, ["sonar.rays=2.5", "whole number"]),
        ({"sonar": {"dropout_prob": 1.0}}, ["sonar.dropout_prob=1", "[0, 1)"]),
        ({"substeps": 1_000_000}, ["substeps=1000000", "[1, 1000]"]),
        ({"arrival_tolerance_m": "x"}, ["arrival_tolerance_m='x'", "finite number"]),
        ({"arrival_tolerance_m": -1}, ["arrival_tolerance_m=-1", ">= 0.005"]),
        ({"arrival_tolerance_m": 100}, ["arrival_tolerance_m=100", "tank's diagonal"]),
        ({"scenario": None}, ["scenario=None", "conf/scenario name"]),
        ({"obstacle_speed": 100}, ["obstacle_speed=100", "[0, 1] (m/s)"]),
        ({"reward": {"contat": -5}}, ["reward: unknown key(s) ['contat']", "'contact'"]),
        ({"reward": {"contact": "abc"}}, ["reward.contact='abc'"]),
        ({"target": [NAN, 1.0]}, ["target=[nan, 1]", "finite"]),
        ({"max_time_s": 1e8}, ["max_time_s=1e+08", "(0, 3600] (s)"]),  # ran for ever
        ({"max_time_s": 1e-9}, ["max_time_s=1e-09", "[0.1, 3600] (s)", "control period"]),
        ({"max_cycles": 10**9}, ["max_cycles=1000000000", "[1, 36000]"]),
        ({"obstacles": 20000}, ["obstacles=20000", "[0, 10000]"]),
        ({"robot": {"radius_m": 5}}, ["hull radius 5 m does not fit", "robot.radius_m"]),
        ({"scenarion": "front"}, ["unknown argument(s) ['scenarion']", "'scenario'", "'robots'"]),
    ],
)
def test_non_finite_wrong_typed_and_out_of_range_values_are_refused(kwargs, words):
    with pytest.raises(ConfigError) as err:
        make(**kwargs)
    assert "\n" not in str(err.value)
    for word in words:
        assert word in str(err.value)


@pytest.mark.parametrize(
    ("scenario", "key", "value", "words"),
    [
        ("side", "current", {"speed_m_s": NAN, "heading_deg": 0}, ["current.speed_m_s=nan"]),
        ("front", "jitter", {"start_m": -1}, ["jitter.start_m=-1"]),
        ("random", "tank_m", [0, 0, INF, 5], ["tank_m=[0, 0, inf, 5]"]),
        ("random", "field", {"rect_fraction": 2}, ["scenario.field.rect_fraction=2"]),
    ],
)
def test_scenario_values_are_checked_too(scenario, key, value, words):
    config = {**load_yaml("scenario", scenario), key: value, "name": scenario}
    with pytest.raises(ConfigError) as err:
        sandbox.parallel_env(scenario=config)
    for word in words:
        assert word in str(err.value)


def test_numpy_scalars_are_accepted_wherever_python_numbers_are():
    env = sandbox.parallel_env(scenario="random", obstacles=np.int64(5), max_time_s=np.float32(30))
    env.reset(seed=0)
    assert len(env.world.spec.obstacles) == 5 and env.max_time_s == 30.0
    assert len(sandbox.parallel_env(scenario="multi", robots=np.int64(3)).possible_agents) == 3


@pytest.mark.parametrize(
    ("obstacles", "words"),
    [
        ([{"circle": [0.0, 0.95, 0.1]}], ["overlaps the start [0, 0.95]"]),
        ([{"circle": [2.1, 0.9, 0.05]}], ["overlaps the target [2.1, 0.95]"]),
        ([{"rect": [2.0, 0.95, 0.1, 0.1]}], ["overlaps the target"]),
        ([{"circle": [1.0, 1.5, -0.1]}], ["r, w, h > 0"]),
        ([{"circle": [1.0, 1.5, NAN]}], ["finite numbers"]),
        ([5], ["obstacle 5 must be"]),
    ],
)
def test_explicit_obstacles_must_be_real_shapes_clear_of_start_and_target(obstacles, words):
    with pytest.raises(ConfigError) as err:
        make(obstacles=obstacles)
    for word in words:
        assert word in str(err.value)


def test_an_obstacle_just_clear_of_the_hull_is_accepted():
    # The start is jittered by up to 2 cm per coordinate: clear by hull + 2 sqrt(2) cm + 1 mm.
    gap = 0.155 + 0.02 * math.sqrt(2) + 0.001
    env = make(obstacles=[{"circle": [0.0, 0.95 + 0.1 + gap, 0.1]}])
    env.reset(seed=0)
    assert len(env.world.spec.obstacles) == 1


def test_a_drawn_start_never_lies_in_an_explicit_obstacle():
    block = {"circle": [3.0, 2.5, 1.5]}
    env = sandbox.parallel_env(scenario="random", obstacles=[block])
    for seed in range(20):
        env.reset(seed=seed)
        robot = env.world.spec.robots[0]
        for point in (robot.start, robot.target):
            assert math.dist(point, (3.0, 2.5)) > 1.5 + 0.155


def test_start_equal_to_target_is_refused():
    with pytest.raises(ConfigError, match=r"within arrival_tolerance_m=0\.05"):
        make(start=[1.0, 1.0], target=[1.0, 1.0])


@pytest.mark.parametrize("key", ["target", "start"])
def test_the_ring_refuses_a_start_or_target_it_would_ignore(key):
    with pytest.raises(ConfigError, match=f"{key}=.* cannot be set in scenario 'multi'"):
        sandbox.parallel_env(scenario="multi", **{key: [1.0, 1.0]})


def test_a_mover_speed_without_movers_is_refused_not_ignored():
    with pytest.raises(ConfigError, match="it has no moving obstacles"):
        sandbox.parallel_env(scenario="random", obstacle_speed=0.1)


def test_reward_overrides_merge_with_the_defaults():
    env = make(reward={"contact": -5})
    defaults = load_yaml("env", "default")["reward"]
    assert env.weights == {**defaults, "contact": -5.0}
    env.reset(seed=0)
    _, rewards, *_ = env.step({"sur_0": [1.0, 0.0]})  # was KeyError('time_per_s')
    assert math.isfinite(rewards["sur_0"])


# -- the action contract ---------------------------------------------------------------------
@pytest.mark.parametrize(
    "action", [None, 0.5, [0.5], "ab", [1.0, 2.0, 3.0], [[1.0, 0.0]], ["a", "b"], {"x": 1}]
)
def test_an_action_of_the_wrong_shape_or_kind_names_the_agent_and_the_shape(action):
    env = make()
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"action of sur_0=.* must be 2 numbers \[X, N\]"):
        env.step({"sur_0": action})


@pytest.mark.parametrize("action", [[NAN, 0.0], [0.0, NAN], [INF, 0.0], np.array([0.0, -INF])])
def test_a_non_finite_action_raises_and_never_enters_the_world(action):
    env = make()
    env.reset(seed=0)
    before = env.state().copy()
    with pytest.raises(ValueError, match=r"action of sur_0=.* must be finite"):
        env.step({"sur_0": action})
    assert np.array_equal(env.state(), before)  # the world did not move
    obs, rewards, *_ = env.step({"sur_0": [1.0, 0.0]})
    assert np.isfinite(obs["sur_0"]).all() and math.isfinite(rewards["sur_0"])
    assert np.isfinite(env.state()).all()


def test_an_action_for_an_unknown_agent_or_a_missing_one_raises():
    env = make()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="unknown agent 'sur_7'"):
        env.step({"sur_0": [0.0, 0.0], "sur_7": [0.0, 0.0]})
    with pytest.raises(ValueError, match=r"no action for live agent\(s\) \['sur_0'\]"):
        env.step({})
    with pytest.raises(ValueError, match="must be a dict"):
        env.step([0.0, 0.0])


def test_step_before_reset_and_after_the_end_raise():
    env = make(max_cycles=2)
    with pytest.raises(ResetNeeded, match="before reset"):
        env.step({"sur_0": [0.0, 0.0]})
    env.reset(seed=0)
    env.step({"sur_0": [0.0, 0.0]})
    env.step({"sur_0": [0.0, 0.0]})
    assert env.agents == []
    with pytest.raises(ResetNeeded, match="no live agents"):
        env.step({})  # the phantom step


def finished_master():
    """front_agents after its master robot arrived (its target is 0.3 m ahead)."""
    env = sandbox.parallel_env(scenario="front_agents", target=[0.3, 0.95])
    env.reset(seed=0)
    while "sur_0" in env.agents:
        _, _, terms, *_ = env.step({a: [0.5, 0.0] for a in env.agents})
    assert env.agents == ["sur_1"] and terms["sur_0"]
    return env


@pytest.mark.parametrize(
    "ignored",
    [[1.0, 1.0], None, [NAN, 0.0], np.array([INF, NAN]), "ab", [1.0, 2.0, 3.0], {"x": 1}],
)
def test_an_action_for_a_finished_agent_is_ignored_whatever_it_holds(ignored):
    quiet, busy = finished_master(), finished_master()
    for _ in range(5):
        quiet.step({"sur_1": [0.5, 0.0]})
        busy.step({"sur_0": ignored, "sur_1": [0.5, 0.0]})  # its jets stay off
    assert np.array_equal(quiet.state(), busy.state())
    with pytest.raises(ValueError, match="action of sur_1"):
        busy.step({"sur_0": [0.0, 0.0], "sur_1": [NAN, 0.0]})  # a live agent's is still checked
