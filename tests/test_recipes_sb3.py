"""The Stable-Baselines3 recipes (examples/06 and 07) train through robots' arrivals: losses
finite, robot-episodes ended, successes counted from the final step's infos."""

from __future__ import annotations

import math

import pytest

from tests.helpers.recipes import QUICK, example

pytest.importorskip("stable_baselines3")
pytest.importorskip("supersuit")

STEPS = 8192  # agent-steps: four PPO updates of 2 copies x 4 robots x 256 steps


def assert_progress(model) -> None:
    losses = {k: v for k, v in model.logger.name_to_value.items() if k.endswith("loss")}
    assert losses and all(math.isfinite(v) for v in losses.values()), losses
    episodes = list(model.ep_info_buffer)
    assert len(episodes) >= 4  # robot-episodes ended, arrivals or the time limit
    assert sum(e["success"] for e in episodes) >= 1  # an arrival counted through the infos


def test_ppo_on_the_projects_vec_env_counts_arrivals():
    assert_progress(example("06_sb3_vec_env").train(STEPS, **QUICK))


def test_pettingzoos_supersuit_recipe_counts_arrivals():
    assert_progress(example("07_sb3_supersuit").train(STEPS, num_cpus=0, **QUICK))
