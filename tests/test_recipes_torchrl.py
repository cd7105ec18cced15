"""The TorchRL MAPPO recipe (examples/08) trains through robots' arrivals on the global state:
losses finite, robot-episodes ended (mask and done), successes read from the infos."""

from __future__ import annotations

import math

import pytest

from tests.helpers.recipes import QUICK, example

pytest.importorskip("torchrl")


def test_mappo_with_the_state_critic_counts_arrivals():
    log = example("08_torchrl_mappo").train(2000, frames_per_batch=500, **QUICK)
    assert len(log) == 4
    assert all(math.isfinite(v) for line in log for k, v in line.items() if k.startswith("loss"))
    assert sum(line["episodes"] for line in log) >= 4 * 4  # every robot of 4 episodes at least
    assert sum(line["successes"] for line in log) >= 1


def test_the_wrapper_gives_the_envs_global_state():
    import sandbox

    env = example("08_torchrl_mappo").make_env(**QUICK)
    td = env.reset()
    assert td["state"].shape == sandbox.parallel_env(**QUICK).state_space.shape
