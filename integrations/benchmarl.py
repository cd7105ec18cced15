"""The env as a BenchMARL task: ``sur/multi`` and friends, for BenchMARL's own experiments.

BenchMARL builds every task from a ``Task`` enum member and its ``TaskClass``; this module adds
the ``sur`` environment to BenchMARL's registry, so ``SURTask.MULTI.get_from_yaml()`` gives a
task for ``benchmarl.experiment.Experiment`` and the Hydra entry point runs ``task=sur/multi``::

    python -m integrations.benchmarl algorithm=mappo task=sur/multi

The task config (``integrations/conf/task/sur/<name>.yaml``) is the keyword arguments of
``sandbox.parallel_env``. The env reaches BenchMARL through TorchRL's ``PettingZooWrapper``
with ``use_mask=True, done_on_any=False`` (the episode runs until the last robot has finished)
and ``return_state=True`` (the global state, for MAPPO's centralised critic). BenchMARL's
losses do not read the mask: a finished robot's rows, zero reward and done, stay in the batch.
Needs the ``benchmarl`` extra.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import hydra
import torch
from benchmarl.environments import Task, TaskClass, task_config_registry
from benchmarl.experiment import Callback
from benchmarl.hydra_config import load_experiment_from_hydra
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig
from tensordict import TensorDictBase
from torchrl.data import Composite
from torchrl.envs import EnvBase, PettingZooWrapper

import sandbox

CONF = Path(__file__).resolve().parent / "conf"


class SURTaskClass(TaskClass):
    """How BenchMARL builds a ``sur`` task: one group ``sur`` of every robot."""

    def get_env_fun(
        self, num_envs: int, continuous_actions: bool, seed: int | None, device: Any
    ) -> Callable[[], EnvBase]:
        """A factory of the env as a TorchRL env (BenchMARL batches ``num_envs`` of them)."""
        config = dict(self.config)
        return lambda: PettingZooWrapper(
            sandbox.parallel_env(**config),
            use_mask=True,
            done_on_any=False,
            return_state=True,
            seed=seed,
            device=device,
        )

    def supports_continuous_actions(self) -> bool:
        return True

    def supports_discrete_actions(self) -> bool:
        return False

    def max_steps(self, env: EnvBase) -> int:
        """The episode's step limit: its time limit over the control period (the wrapper hands
        these attribute reads to the PettingZoo env)."""
        return math.ceil(env.max_time_s / env.period_s - 1e-9)

    def has_render(self, env: EnvBase) -> bool:
        return False

    def group_map(self, env: EnvBase) -> dict[str, list[str]]:
        return env.group_map

    def observation_spec(self, env: EnvBase) -> Composite:
        return self._group_entries(env, "observation")

    def info_spec(self, env: EnvBase) -> Composite | None:
        return self._group_entries(env, "info")

    def state_spec(self, env: EnvBase) -> Composite | None:
        return Composite({"state": env.observation_spec["state"].clone()})

    def action_spec(self, env: EnvBase) -> Composite:
        return env.full_action_spec

    def action_mask_spec(self, env: EnvBase) -> Composite | None:
        return None  # continuous actions: nothing to mask

    @staticmethod
    def env_name() -> str:
        return "sur"

    @staticmethod
    def log_info(batch: TensorDictBase) -> dict[str, float]:
        """Logged with every batch: robot-episodes ended in it and their success rate."""
        counts = outcomes(batch)
        rate = counts["successes"] / counts["episodes"] if counts["episodes"] else math.nan
        return {"sur/episodes": counts["episodes"], "sur/success_rate": rate}

    def _group_entries(self, env: EnvBase, key: str) -> Composite:
        """The observation spec cut down to each group's ``key`` entry."""
        spec = env.observation_spec.clone()
        del spec["state"]
        for group in self.group_map(env):
            for name in list(spec[group].keys()):
                if name != key:
                    del spec[group][name]
        return spec


class SURTask(Task):
    """The ``sur`` tasks; each member's config is ``conf/task/sur/<member>.yaml`` here."""

    MULTI = None

    @staticmethod
    def associated_class() -> type[TaskClass]:
        return SURTaskClass

    def get_from_yaml(self, path: str | None = None) -> TaskClass:
        """The task with its config from ``path``, by default this package's yaml."""
        default = CONF / "task" / "sur" / f"{self.name.lower()}.yaml"
        return super().get_from_yaml(str(default if path is None else path))


def outcomes(batch: TensorDictBase) -> dict[str, int]:
    """The robot-episodes that ended in a collected batch and how many were successes: a
    robot ends at the step where it was running (mask) and its next step is done."""
    ended = batch["sur", "mask"] & batch["next", "sur", "done"].squeeze(-1)
    success = batch["next", "sur", "info", "success"].bool() & ended
    return {"episodes": int(ended.sum()), "successes": int(success.sum())}


class Progress(Callback):
    """Keeps each batch's ``outcomes`` and each update's mean losses (for a run's caller)."""

    def __init__(self):
        super().__init__()
        self.batches: list[dict[str, int]] = []
        self.losses: list[dict[str, float]] = []

    def on_batch_collected(self, batch: TensorDictBase) -> None:
        self.batches.append(outcomes(batch))

    def on_train_end(self, training_td: TensorDictBase, group: str) -> None:
        losses = {k: v.mean().item() for k, v in training_td.items() if k.startswith("loss")}
        self.losses.append(losses)


for _member in SURTask:
    task_config_registry[f"sur/{_member.name.lower()}"] = _member


@hydra.main(version_base=None, config_path="conf", config_name="benchmarl")
def main(cfg: DictConfig) -> None:
    """BenchMARL's ``run.py`` with the ``sur`` tasks: ``algorithm=... task=sur/multi``."""
    torch.set_num_threads(1)  # small networks train faster so (docs/learning/libraries.md)
    task = HydraConfig.get().runtime.choices.task
    load_experiment_from_hydra(cfg, task_name=task).run()


if __name__ == "__main__":
    main()
