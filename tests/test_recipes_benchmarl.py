"""BenchMARL's MAPPO and IPPO (examples/09) train on the project's ``sur`` task through robots'
arrivals, and its Hydra entry point resolves ``task=sur/multi``."""

from __future__ import annotations

import math

import pytest

from tests.helpers.recipes import QUICK, example

pytest.importorskip("benchmarl")


@pytest.mark.parametrize("algorithm", ["mappo", "ippo"])
def test_benchmarl_trains_on_the_sur_task_through_arrivals(algorithm):
    progress = example("09_benchmarl").run(algorithm, 2000, frames_per_batch=1000, config=QUICK)
    assert len(progress.batches) == 2 and progress.losses
    assert all(math.isfinite(v) for losses in progress.losses for v in losses.values())
    assert sum(b["episodes"] for b in progress.batches) >= 4 * 4
    assert sum(b["successes"] for b in progress.batches) >= 1


def test_the_hydra_entry_point_composes_task_sur_multi():
    from hydra import compose, initialize_config_module

    from integrations.benchmarl import SURTask, task_config_registry

    with initialize_config_module("integrations.conf", version_base=None):
        cfg = compose("benchmarl", overrides=["algorithm=mappo", "task=sur/multi"])
    assert cfg.task.scenario == "multi" and cfg.task.robots == 4
    assert task_config_registry["sur/multi"] is SURTask.MULTI
    assert "clip_epsilon" in cfg.algorithm  # BenchMARL's own MAPPO config
