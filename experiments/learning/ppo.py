"""The PPO learner of ``conf/train/ppo.yaml`` on an SB3 VecEnv, and its saved state.

Beside a run's checkpoint (``agents.checkpoint``) the trainer keeps the learner's state, what
``init=<run folder>`` continues from: the whole policy (actor, critic, action noise) as a state
dict of tensors, and the running statistics of observations and returns with their counts.
Both are data, loaded as the checkpoint is (``weights_only=True``, no pickles).
"""

from __future__ import annotations

import dataclasses
import json
import pickle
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


def make_model(cfg: DictConfig, venv, seed: int | None, recorded: tuple[str, ...] = ("success",)):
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


def load_trainer(folder: str, model, venv) -> int:
    """Continue from the run in ``folder``: its policy and running statistics go into ``model``
    and ``venv`` (the optimiser starts afresh); the agent-steps that run had trained.

    Raises:
        ConfigError: the folder lacks the learner's state, a file holds more than plain arrays,
            or the policy does not fit this run's network.
    """
    import torch

    path, where = require_trainer(folder), f"init={folder!r}"
    try:
        state = torch.load(path / TRAINER, map_location="cpu", weights_only=True)
        with np.load(path / TRAINER_STATS, allow_pickle=False) as data:
            stats = {key: np.asarray(data[key], np.float64) for key in STATS}
    except (pickle.UnpicklingError, RuntimeError, ValueError, KeyError, OSError) as error:
        raise ConfigError(
            f"{where}: its learner's state refused, it must hold plain tensors and float arrays "
            f"({type(error).__name__})"
        ) from None
    ours = model.policy.state_dict()
    if not isinstance(state, dict) or {k: tuple(v.shape) for k, v in state.items()} != {
        k: tuple(v.shape) for k, v in ours.items()
    }:
        raise ConfigError(
            f"{where}: its policy is not this run's network ({venv.observation_space.shape[0]} "
            f"observations, hidden {list(model.policy.net_arch)}); train.net_arch and the "
            "sensors must be those of the run continued"
        )
    model.policy.load_state_dict(state)
    size = venv.obs_rms.mean.shape
    if stats["obs_mean"].shape != size or stats["obs_var"].shape != size:
        raise ConfigError(f"{where}: its statistics are not for {size[0]} observations")
    venv.obs_rms.mean, venv.obs_rms.var = stats["obs_mean"], stats["obs_var"]
    venv.ret_rms.mean, venv.ret_rms.var = stats["ret_mean"], stats["ret_var"]
    venv.obs_rms.count, venv.ret_rms.count = float(stats["obs_count"]), float(stats["ret_count"])
    meta = json.loads((path / checkpoint_format.META).read_text())
    return int(meta.get("steps", 0)) + int(meta.get("init", {}).get("steps", 0))
