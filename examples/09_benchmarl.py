"""MAPPO and IPPO in BenchMARL on the ``sur/multi`` task the project ships.

``integrations.benchmarl`` adds the ``sur`` tasks to BenchMARL, so its own ``Experiment`` runs
them as any other task, and so does its Hydra entry point::

    python -m integrations.benchmarl algorithm=mappo task=sur/multi

Here the Python API: the task's yaml (``integrations/conf/task/sur/multi.yaml``), BenchMARL's
default experiment, algorithm and MLP configs, and a smaller budget. The task logs each
batch's robot-episodes and success rate (``sur/episodes``, ``sur/success_rate``); the
``Progress`` callback keeps them and the losses for the caller. Needs the benchmarl extra.
Run: ``python examples/09_benchmarl.py [mappo|ippo] [frames]``.
"""

from __future__ import annotations

import sys
import tempfile

import torch
from benchmarl.algorithms import IppoConfig, MappoConfig
from benchmarl.experiment import Experiment, ExperimentConfig
from benchmarl.models import MlpConfig

from integrations.benchmarl import Progress, SURTask

ALGORITHMS = {"mappo": MappoConfig, "ippo": IppoConfig}


def run(algorithm: str, frames: int, frames_per_batch: int = 6000, config=None) -> Progress:
    """Train ``algorithm`` (mappo or ippo) for ``frames`` env steps on ``sur/multi`` (or on
    ``config``, keyword arguments of ``sandbox.parallel_env``); what it logged."""
    torch.set_num_threads(1)  # small networks: one thread is faster (docs/learning/libraries.md)
    task = SURTask.MULTI.get_from_yaml() if config is None else SURTask.MULTI.get_task(config)
    experiment_config = ExperimentConfig.get_from_yaml()
    experiment_config.max_n_frames = frames
    experiment_config.on_policy_collected_frames_per_batch = frames_per_batch
    experiment_config.on_policy_n_envs_per_worker = 2
    experiment_config.on_policy_minibatch_size = min(400, frames_per_batch)
    experiment_config.on_policy_n_minibatch_iters = 4
    experiment_config.evaluation = False
    experiment_config.loggers = ["csv"]
    experiment_config.save_folder = tempfile.mkdtemp(prefix="benchmarl_")
    progress = Progress()
    experiment = Experiment(
        task=task,
        algorithm_config=ALGORITHMS[algorithm].get_from_yaml(),
        model_config=MlpConfig.get_from_yaml(),
        critic_model_config=MlpConfig.get_from_yaml(),
        seed=0,
        config=experiment_config,
        callbacks=[progress],
    )
    experiment.run()
    return progress


def main(algorithm: str = "mappo", frames: str = "60000") -> None:
    progress = run(algorithm, int(frames))
    for i, (batch, losses) in enumerate(zip(progress.batches, progress.losses, strict=False)):
        print(f"batch {i}: {batch} {losses}")


if __name__ == "__main__":
    main(*sys.argv[1:])
