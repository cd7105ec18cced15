"""The TorchRL recipe (examples/05_torchrl_recipe.py): specs check, and the mask drops robot by
robot while the episode runs on, where TorchRL's default stops at the first arrival."""

from __future__ import annotations

import importlib.util
import itertools
from pathlib import Path

import pytest

pytest.importorskip("torchrl")

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "05_torchrl_recipe.py"


def recipe():
    spec = importlib.util.spec_from_file_location("torchrl_recipe", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_mask_drops_as_robots_arrive_and_the_episode_runs_to_the_last():
    running = recipe().main()
    assert running[0] <= 4 and running[-1] == 0
    assert all(a >= b for a, b in itertools.pairwise(running))  # a robot never comes back
    assert len(set(running)) >= 3  # robots finished at different steps, one episode throughout


def test_torchrls_default_ends_the_episode_at_the_first_arrival():
    from torchrl.envs.libs.pettingzoo import PettingZooWrapper

    import sandbox

    module = recipe()
    default = PettingZooWrapper(
        sandbox.parallel_env(scenario="multi", robots=4), use_mask=True, seed=0
    )
    rollout = default.rollout(5000, policy=module.fuzzy_policy(4), break_when_any_done=True)
    running = rollout["next", "sur", "mask"].sum(-1).tolist()
    assert running[-1] == 3  # done after the first robot arrived: three never finished
