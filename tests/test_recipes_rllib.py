"""RLlib's PPO with one shared policy (examples/10) trains through robots' arrivals: losses
finite, episodes ended, successes counted from the robots' final infos."""

from __future__ import annotations

import math

import pytest

from tests.helpers.recipes import QUICK, example

pytest.importorskip("ray.rllib")


def test_rllib_ppo_with_a_shared_policy_counts_arrivals():
    (result,) = example("10_rllib_ppo").train(1, batch=2000, **QUICK)
    runners, learner = result["env_runners"], result["learners"]["shared"]
    assert math.isfinite(learner["policy_loss"]) and math.isfinite(learner["vf_loss"])
    assert runners["num_episodes"] >= 4
    assert runners["successes"] >= 1
