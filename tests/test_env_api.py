"""PettingZoo's own checkers over every scenario, with one and with several robots."""

import functools
import types

import numpy as np
import pytest
from pettingzoo.test import (
    api_test,
    max_cycles_test,
    parallel_api_test,
    parallel_seed_test,
    render_test,
    seed_test,
)
from pettingzoo.test.state_test import state_test

import sandbox
from sandbox.config.files import config_names
from tests.helpers.worlds import arrival_step

CASES = [{"scenario": name} for name in config_names("scenario")] + [
    {"scenario": "multi", "robots": 1},  # the multi-robot layout with a single robot
]
"""Every ``conf/scenario/*.yaml`` as it is, so that a new file is checked without editing
this list, and the cases its defaults do not show."""
IDS = [f"{c['scenario']}-{c.get('robots', '')}" for c in CASES]
ONE_AND_MANY = [{"scenario": "front"}, {"scenario": "front_agents"}]  # one robot, several


@pytest.mark.parametrize("config", CASES, ids=IDS)
def test_parallel_api(config):
    parallel_api_test(sandbox.parallel_env(**config), num_cycles=300)


@pytest.mark.parametrize("config", CASES, ids=IDS)
def test_aec_api(config):
    api_test(sandbox.env(**config), num_cycles=100)


@pytest.mark.parametrize("config", CASES, ids=IDS)
def test_parallel_seed(config):
    parallel_seed_test(functools.partial(sandbox.parallel_env, **config), num_cycles=100)


@pytest.mark.parametrize("config", CASES, ids=IDS)
def test_aec_seed(config):
    seed_test(functools.partial(sandbox.env, **config), num_cycles=50)


@pytest.mark.parametrize("config", CASES, ids=IDS)
def test_state(config):
    state_test(sandbox.env(**config), sandbox.parallel_env(**config), num_cycles=20)


@pytest.mark.parametrize("config", ONE_AND_MANY, ids=["front", "front_agents"])
def test_max_cycles_truncates_every_agent(config):
    module = types.SimpleNamespace(
        parallel_env=functools.partial(sandbox.parallel_env, **config),
        env=functools.partial(sandbox.env, **config),
    )
    max_cycles_test(module)


@pytest.mark.parametrize("config", ONE_AND_MANY, ids=["front", "front_agents"])
def test_render(config):
    render_test(functools.partial(sandbox.env, **config))


def test_truncation_after_max_time():
    env = sandbox.parallel_env(scenario="front", max_time_s=0.5)
    env.reset(seed=0)
    for _ in range(5):
        assert env.agents == ["sur_0"]
        _, _, terms, truncs, _ = env.step({"sur_0": np.zeros(2)})
    assert truncs == {"sur_0": True} and terms == {"sur_0": False}
    assert env.agents == []


def test_space_dicts_name_every_robot_on_the_env_and_through_wrappers():
    from sandbox.wrappers import FixedAgents

    env = sandbox.parallel_env(scenario="multi", robots=3)
    for view in (env, FixedAgents(env), sandbox.env(scenario="multi", robots=3)):
        assert list(view.observation_spaces) == list(view.action_spaces) == env.possible_agents
        for agent in env.possible_agents:
            assert view.observation_spaces[agent] == env.observation_space(agent)
            assert view.action_spaces[agent] == env.action_space(agent)


def test_render_takes_and_ignores_a_mode_as_rllib_passes_it():
    from sandbox.wrappers import FixedAgents

    env = sandbox.parallel_env(scenario="front", render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    np.testing.assert_array_equal(env.render(env.render_mode), frame)
    np.testing.assert_array_equal(FixedAgents(env).render("rgb_array"), frame)


def test_reset_infos_are_the_step_infos_keys_and_the_wrappers_hold_no_outcome():
    from sandbox.env import OUTCOME_KEYS
    from sandbox.wrappers import FixedAgents

    env = sandbox.parallel_env(scenario="multi", robots=2)
    _, reset_infos = env.reset(seed=0)  # TorchRL's info specs come from these
    _, wrapped_infos = FixedAgents(env).reset(seed=0)  # SuperSuit merges these over the last
    _, _, _, _, step_infos = env.step({a: np.zeros(2) for a in env.agents})
    for agent in env.possible_agents:
        assert reset_infos[agent].keys() == step_infos[agent].keys() >= set(OUTCOME_KEYS)
        assert wrapped_infos[agent].keys() == step_infos[agent].keys() - set(OUTCOME_KEYS)


@pytest.mark.parametrize("every_slot", [False, True])
def test_the_fixed_agents_wrapper_passes_the_parallel_api_test(every_slot):
    from sandbox.wrappers import FixedAgents

    env = FixedAgents(sandbox.parallel_env(scenario="front_agents"), every_slot=every_slot)
    parallel_api_test(env, num_cycles=300)


def test_an_arrival_on_the_time_limits_step_is_truncated_too_so_every_robot_ends_alike():
    steps = arrival_step()
    env = sandbox.parallel_env(scenario="front_agents", target=[0.3, 0.95], max_cycles=steps)
    env.reset(seed=0)
    for _ in range(steps):
        _, _, terms, truncs, infos = env.step({a: [0.5, 0.0] for a in env.agents})
    assert env.agents == []
    assert terms == {"sur_0": True, "sur_1": False} and infos["sur_0"]["reached"]
    assert truncs == {"sur_0": True, "sur_1": True}  # RLlib's __all__ is all(truncateds)
