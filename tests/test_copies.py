"""Copies of the env (pickle, cloudpickle, deepcopy): what SuperSuit and RLlib make of it.

A copy rebuilds its world from the constructor's arguments and replays the current episode's
actions, so it stands where the original stands; its own unseeded episodes come from fresh
entropy (``SURParallelEnv``'s "Copies and pickles").
"""

from __future__ import annotations

import copy
import pickle

import cloudpickle
import numpy as np
import pytest
from gymnasium.error import ResetNeeded

import sandbox
from sandbox.config.files import load_yaml

MULTI = {"scenario": "multi", "robots": 4, "max_time_s": 20.0}
COPIERS = {
    "pickle": lambda env: pickle.loads(pickle.dumps(env)),
    "cloudpickle": lambda env: cloudpickle.loads(cloudpickle.dumps(env)),
    "deepcopy": copy.deepcopy,
}


def actions(env, k: int) -> dict:
    """A fixed, varied action for each live robot at step ``k``."""
    return {a: np.array([0.8, np.sin(0.3 * k + i)], np.float32) for i, a in enumerate(env.agents)}


def assert_same_step(a, b) -> None:
    """Two ``step`` (or ``reset``) results equal to the last bit."""
    for mine, theirs in zip(a, b, strict=True):
        assert mine.keys() == theirs.keys()
        for agent in mine:
            np.testing.assert_array_equal(mine[agent], theirs[agent])


def run_alongside(original, twin, steps: int, start: int = 0) -> None:
    """Step both with the same actions, comparing every result and the global state."""
    for k in range(start, start + steps):
        if not original.agents:
            break
        assert_same_step(original.step(actions(original, k)), twin.step(actions(twin, k)))
        np.testing.assert_array_equal(original.state(), twin.state())
        assert original.agents == twin.agents


@pytest.mark.parametrize("copier", COPIERS.values(), ids=COPIERS.keys())
def test_a_copy_made_before_reset_plays_the_same_seeded_episode_bit_for_bit(copier):
    original = sandbox.parallel_env(**MULTI)
    twin = copier(original)
    assert twin.agents == [] and twin.possible_agents == original.possible_agents
    assert_same_step(original.reset(seed=11), twin.reset(seed=11))
    run_alongside(original, twin, 200)


@pytest.mark.parametrize("copier", COPIERS.values(), ids=COPIERS.keys())
def test_a_copy_made_mid_episode_stands_where_the_original_stands(copier):
    original = sandbox.parallel_env(scenario="front_agents", target=[0.3, 0.95])
    original.reset(seed=4)
    k = 0
    while "sur_0" in original.agents:  # until the master robot arrives: a finished robot too
        original.step({a: [0.5, 0.0] for a in original.agents})
        k += 1
    twin = copier(original)
    assert twin.agents == original.agents == ["sur_1"]
    assert twin.world.time_s == original.world.time_s > 0
    np.testing.assert_array_equal(twin.state(), original.state())
    np.testing.assert_array_equal(twin.rig.readings, original.rig.readings)
    run_alongside(original, twin, 30, start=k)
    assert_same_step(original.reset(seed=5), twin.reset(seed=5))  # and the next seeded episode


def test_a_copy_of_a_finished_episode_is_finished_too():
    original = sandbox.parallel_env(scenario="front", max_cycles=3)
    original.reset(seed=0)
    for _ in range(3):
        original.step({"sur_0": [1.0, 0.0]})
    twin = copy.deepcopy(original)
    assert twin.agents == [] and twin.world.time_s == original.world.time_s
    with pytest.raises(ResetNeeded, match="no live agents"):
        twin.step({})


@pytest.mark.parametrize("after_reset", [False, True], ids=["before-reset", "after-reset"])
def test_unseeded_copies_play_different_layouts(after_reset):
    original = sandbox.parallel_env(scenario="random", obstacles=20)
    if after_reset:
        original.reset(seed=1)
    first, second = copy.deepcopy(original), pickle.loads(pickle.dumps(original))
    first.reset(), second.reset()
    assert not np.array_equal(first.layout().starts, second.layout().starts)
    assert not np.array_equal(first.state(), second.state())


def test_a_copy_keeps_the_configuration_not_later_changes_to_its_arguments():
    scenario = load_yaml("scenario", "multi")
    scenario["robots"] = 2
    env = sandbox.parallel_env(scenario=scenario, render_mode="rgb_array")
    scenario["robots"] = 3  # the caller's dict changed after construction
    twin = copy.deepcopy(env)
    assert twin.possible_agents == ["sur_0", "sur_1"] and twin.render_mode == "rgb_array"
    twin.reset(seed=0)
    assert twin.render().shape == (*reversed(twin.render_size), 3)


def test_the_copy_of_a_wrapped_env_keeps_the_wrappers_state():
    from sandbox.wrappers import FixedAgents

    original = FixedAgents(sandbox.parallel_env(**MULTI), every_slot=True)
    original.reset(seed=3)
    for k in range(40):
        original.step(actions(original.unwrapped, k))
    twin = pickle.loads(pickle.dumps(original))
    assert twin.every_slot and twin.agents == original.agents
    for k in range(40, 80):
        assert_same_step(original.step(actions(original, k)), twin.step(actions(twin, k)))


def test_the_aec_form_copies_mid_cycle_and_steps_on_alike():
    original = sandbox.env(scenario="multi", robots=2)
    original.reset(seed=1)
    for _ in range(7):  # three full cycles and half of the fourth
        original.step(np.array([0.5, 0.1], np.float32))
    twin = copy.deepcopy(original)
    assert twin.agent_selection == original.agent_selection
    for _ in range(20):
        action = np.array([0.5, -0.1], np.float32)
        original.step(action)
        twin.step(action)
        assert twin.agent_selection == original.agent_selection
        np.testing.assert_array_equal(twin.state(), original.state())
