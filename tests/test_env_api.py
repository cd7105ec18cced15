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
from sandbox.params import config_names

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
