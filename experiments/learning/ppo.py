"""The PPO learner of ``conf/train/ppo.yaml`` on an SB3 VecEnv, and its saved state.

Beside a run's checkpoint (``agents.checkpoint``) the trainer keeps the learner's state, what
``init=<run folder>`` continues from: the whole policy (actor, critic, action noise) as a state
dict of tensors, and the running statistics of observations and returns with their counts.
Both are data, loaded as the checkpoint is (``weights_only=True``, no pickles).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
from omegaconf import DictConfig

from agents import checkpoint as checkpoint_format
from experiments.learning.ppo_settings import ppo_settings
from sandbox.config.rules import ConfigError

TRAINER, TRAINER_STATS = "trainer.pt", "trainer.npz"
"""The learner's state beside the checkpoint, what ``init=<run folder>`` continues from: the
whole policy (actor, critic, action noise) as a state dict of tensors, and the running
statistics of observations and returns with their counts. Data, loaded as the checkpoint is."""

STATS = ("obs_mean", "obs_var", "obs_count", "ret_mean", "ret_var", "ret_count")


def make_model(
    cfg: DictConfig, venv, seed: int | None, recorded: tuple[str, ...] = ("success", "contacts")
):
    """The PPO learner of ``cfg.train`` on ``venv`` (an SB3 VecEnv), with ``VecMonitor``
    (recording the infos' ``recorded`` keys) and ``VecNormalize`` around it: (model, venv)."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    settings = ppo_settings(cfg.train)
    venv = VecMonitor(venv, info_keywords=recorded)
    venv = VecNormalize(venv, gamma=settings.gamma, **dataclasses.asdict(settings.normalize))
    model = PPO(
        "MlpPolicy",
        venv,
        seed=seed,
        device="cpu",
        policy_kwargs={"net_arch": list(settings.net_arch)},
        verbose=0,
        **settings.learner_kwargs(),
    )
    return model, venv


def save_trainer(folder: Path, model, venv) -> None:
    """Write the learner's state (``TRAINER``, ``TRAINER_STATS``) into ``folder``."""
    import torch

    torch.save(model.policy.state_dict(), folder / TRAINER)
    obs, ret = venv.obs_rms, venv.ret_rms
    values = (obs.mean, obs.var, obs.count, ret.mean, ret.var, ret.count)
    with open(folder / TRAINER_STATS, "wb") as f:
        np.savez(f, **{k: np.asarray(v, np.float64) for k, v in zip(STATS, values, strict=True)})


def require_trainer(folder: str) -> Path:
    """``folder`` as a path, or a one-line error if it lacks a learner's state to continue."""
    path, files = Path(folder), (TRAINER, TRAINER_STATS, checkpoint_format.META)
    if not all((path / name).is_file() for name in files):
        raise ConfigError(
            f"init={folder!r} must be a run folder of python -m experiments.train holding "
            f"{list(files)}"
        )
    return path


def read_trainer(folder: str) -> tuple[dict, dict[str, np.ndarray], int]:
    """The learner's state in the run ``folder``: its policy's tensors, its running statistics,
    and the agent-steps that run had trained in all.

    Raises:
        ConfigError: the folder is not a run, a file holds more than plain arrays or is cut,
            or the statistics are not finite (or a variance is negative).
    """
    import torch

    path, where = require_trainer(folder), f"init={folder!r}"
    try:
        state = torch.load(path / TRAINER, map_location="cpu", weights_only=True)
        with np.load(path / TRAINER_STATS, allow_pickle=False) as data:
            stats = {key: np.asarray(data[key], np.float64) for key in STATS}
    except Exception as error:  # pickles, cut or garbage files: whatever the readers raise
        raise ConfigError(
            f"{where}: its learner's state refused, it must hold plain tensors and float arrays "
            f"({type(error).__name__})"
        ) from None
    if not isinstance(state, dict) or not all(isinstance(v, torch.Tensor) for v in state.values()):
        raise ConfigError(f"{where}: its {TRAINER} is not a state dict of tensors")
    if not all(np.isfinite(v).all() for v in stats.values()) or (
        stats["obs_var"].min(initial=0.0) < 0 or stats["ret_var"].min(initial=0.0) < 0
    ):
        raise ConfigError(f"{where}: its {TRAINER_STATS} holds non-finite values or a variance < 0")
    meta = checkpoint_format.metadata(path)
    if meta is None:
        raise ConfigError(f"{where}: its {checkpoint_format.META} is not readable JSON")
    try:
        steps = int(meta["steps"]) + int(meta.get("init", {}).get("steps", 0))
    except (TypeError, ValueError, AttributeError, KeyError):
        raise ConfigError(f"{where}: its {checkpoint_format.META} holds no step count") from None
    return state, stats, steps


def fit_trainer(folder: str, state: dict, stats: dict[str, np.ndarray], policy) -> None:
    """A one-line ``ConfigError`` unless the learner's state of ``folder`` fits ``policy`` (an
    SB3 policy of this run's network and observation size)."""
    where, size = f"init={folder!r}", policy.observation_space.shape
    ours = {k: tuple(v.shape) for k, v in policy.state_dict().items()}
    if {k: tuple(v.shape) for k, v in state.items()} != ours:
        raise ConfigError(
            f"{where}: its policy is not this run's network ({size[0]} observations, hidden "
            f"{list(policy.net_arch)}); train.net_arch and the sensors must be those of the "
            "run continued"
        )
    if stats["obs_mean"].shape != size or stats["obs_var"].shape != size:
        raise ConfigError(f"{where}: its statistics are not for {size[0]} observations")


def network_of(cfg: DictConfig, observation_space, action_space):
    """An untrained SB3 policy of ``cfg.train``'s network for these spaces: what a run's
    learner holds, built without an env (``check`` compares shapes with it)."""
    from stable_baselines3.common.policies import ActorCriticPolicy

    net_arch = list(ppo_settings(cfg.train).net_arch)
    return ActorCriticPolicy(observation_space, action_space, lambda _: 0.0, net_arch=net_arch)


def load_trainer(folder: str, model, venv) -> int:
    """Continue from the run in ``folder``: its policy and running statistics go into ``model``
    and ``venv`` (the optimiser starts afresh); the agent-steps that run had trained.

    Raises:
        ConfigError: as ``read_trainer`` and ``fit_trainer``.
    """
    state, stats, steps = read_trainer(folder)
    fit_trainer(folder, state, stats, model.policy)
    model.policy.load_state_dict(state)
    venv.obs_rms.mean, venv.obs_rms.var = stats["obs_mean"], stats["obs_var"]
    venv.ret_rms.mean, venv.ret_rms.var = stats["ret_mean"], stats["ret_var"]
    venv.obs_rms.count, venv.ret_rms.count = float(stats["obs_count"]), float(stats["ret_count"])
    return steps
