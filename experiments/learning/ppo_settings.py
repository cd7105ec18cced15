"""The learner's hyperparameters (``conf/train/ppo.yaml``), checked before a learner is made.

Stable-Baselines3 takes a NaN learning rate or a discount of 2 without a word and trains on
NaN; ``ppo_settings`` turns every such value into the one-line error the other settings get,
naming the key (``train.<key>``), the value and what is allowed.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

from omegaconf import DictConfig, OmegaConf

from agents.torch_threads import THREADS
from sandbox.config.rules import ConfigError, Rule, build, ruled, show, validate

ALGORITHMS = ("ppo",)

LAYER = Rule(int, ge=1, le=4096, unit="units")
"""One hidden layer of ``net_arch``."""


@dataclasses.dataclass(frozen=True)
class Normalization:
    """``train.normalize``: SB3's ``VecNormalize`` of observations and returns."""

    norm_obs: bool = ruled(kind=bool)
    norm_reward: bool = ruled(kind=bool)
    clip_obs: float = ruled(gt=0, le=1e3, unit="standard deviations")
    clip_reward: float = ruled(10.0, gt=0, le=1e3, unit="standard deviations")
    epsilon: float = ruled(1e-8, gt=0, le=1)

    def __post_init__(self) -> None:
        validate(self, "train.normalize")


@dataclasses.dataclass(frozen=True)
class PPOSettings:
    """``conf/train/ppo.yaml``, every value checked (``torch_threads`` by the rule of
    ``agents.torch_threads``, which sets them)."""

    algorithm: str
    learning_rate: float = ruled(gt=0, le=1)
    n_steps: int = ruled(kind=int, ge=2, le=1_000_000, unit="steps per slot per rollout")
    batch_size: int = ruled(kind=int, ge=2, le=10_000_000, unit="agent-steps")
    n_epochs: int = ruled(kind=int, ge=1, le=1000)
    gamma: float = ruled(ge=0, le=1)
    gae_lambda: float = ruled(ge=0, le=1)
    clip_range: float = ruled(gt=0, le=10)
    ent_coef: float = ruled(ge=0, le=100)
    vf_coef: float = ruled(ge=0, le=100)
    max_grad_norm: float = ruled(gt=0, le=1e6)
    net_arch: tuple[int, ...] = ()
    normalize: Any = None
    torch_threads: Any = None

    def __post_init__(self) -> None:
        if self.algorithm not in ALGORITHMS:
            choices = list(ALGORITHMS)
            raise ConfigError(
                f"train.algorithm={show(self.algorithm)} is unknown; choose one of {choices}"
            )
        validate(self, "train")
        layers = self.net_arch
        if isinstance(layers, str | bytes) or not isinstance(layers, list | tuple) or not layers:
            raise ConfigError(f"train.net_arch={show(layers)} must be {self._layers()}")
        try:
            object.__setattr__(
                self, "net_arch", tuple(LAYER.check(n, "train.net_arch") for n in layers)
            )
        except ConfigError:
            raise ConfigError(
                f"train.net_arch={show(list(layers))} must be {self._layers()}"
            ) from None
        if not isinstance(self.normalize, Mapping):
            raise ConfigError(f"train.normalize={show(self.normalize)} must be a dict")
        object.__setattr__(
            self, "normalize", build(Normalization, self.normalize, "train.normalize")
        )
        threads = THREADS.check(self.torch_threads, "train.torch_threads")
        object.__setattr__(self, "torch_threads", threads)

    @staticmethod
    def _layers() -> str:
        return f"a non-empty list of hidden layers, each {LAYER.describe()}"

    def learner_kwargs(self) -> dict[str, Any]:
        """The keyword arguments of SB3's ``PPO`` these settings give."""
        ours = {"algorithm", "net_arch", "normalize", "torch_threads"}
        fields = [field.name for field in dataclasses.fields(self) if field.name not in ours]
        return {name: getattr(self, name) for name in fields}


def ppo_settings(train: DictConfig | Mapping[str, Any]) -> PPOSettings:
    """``cfg.train`` checked: every key known and in range, or a one-line ``ConfigError``."""
    values = (
        OmegaConf.to_container(train, resolve=True)
        if isinstance(train, DictConfig)
        else dict(train)
    )
    return build(PPOSettings, values, "train")
