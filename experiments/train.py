"""``python -m experiments.train scenario=multi robots=4 steps=2000000``: parameter-shared PPO.

One Stable-Baselines3 PPO policy drives every robot: ``sandbox.vec_env`` lays ``n_envs`` worlds
of ``robots`` robots side by side as slots, ``VecMonitor`` records each robot-episode's return
and ``success``, and ``VecNormalize`` keeps running statistics of observations and rewards.
Hyperparameters are in ``conf/train/ppo.yaml``; every key can be set on the command line
(``train.learning_rate=1e-4``, ``env.reward.in_contact_per_s=-2``, ``n_procs=2``).

The run folder, ``results/train/<timestamp>_<pid>/`` (``results/train/latest`` points at the
newest), holds the checkpoint ``agent=learned checkpoint=<folder>`` loads, in the data-only
format of ``agents.checkpoint``: ``policy.pt`` (the actor's weights), ``normalization.npz``
(the observation statistics) and ``checkpoint.json`` (the network, observation size, fields and
scales), all three rewritten at every progress line, so that a run cut short leaves a usable
checkpoint, and the learner's state ``init=<run folder>`` continues from (``trainer.pt``,
``trainer.npz``). Beside them: the resolved ``config.yaml``, the learning curve (``curve.csv``,
``curve.png``: mean return and success rate of the robot-episodes that ended in each stretch of
``log_every`` agent-steps) and ``train.log`` with the progress lines (agent-steps, steps/s,
ETA). With the same config and seed on one machine, the curve and the policy's weights are the
same, bit for bit. Torch runs on one thread unless ``train.torch_threads`` or
``OMP_NUM_THREADS`` says otherwise (``agents.torch_threads``).
"""

from __future__ import annotations

import dataclasses
import json
import logging
import math
import os
import pickle
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import hydra
import numpy as np
import pandas as pd
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig, OmegaConf

from agents import checkpoint as checkpoint_format
from agents.torch_threads import set_torch_threads
from experiments import cli, interrupts, job, preflight
from experiments.ppo_settings import ppo_settings
from sandbox.config.rules import ConfigError
from sandbox.sb3 import check_counts

log = logging.getLogger(__name__)

cli.register_resolvers()

CURVE = ["agent_steps", "episodes", "return_mean", "success_rate"]
"""Columns of ``curve.csv``."""

TRAINER, TRAINER_STATS = "trainer.pt", "trainer.npz"
"""The learner's state beside the checkpoint, what ``init=<run folder>`` continues from: the
whole policy (actor, critic, action noise) as a state dict of tensors, and the running
statistics of observations and returns with their counts. Data, loaded as the checkpoint is."""

STATS = ("obs_mean", "obs_var", "obs_count", "ret_mean", "ret_var", "ret_count")


def whole(cfg: DictConfig, key: str, low: int) -> int:
    """``cfg[key]`` as an int (``2e6`` is fine), or a one-line error unless it is >= ``low``."""
    value = cfg[key]
    number = value if isinstance(value, int | float) and not isinstance(value, bool) else None
    if number is None or not math.isfinite(number) or number != int(number) or number < low:
        raise ConfigError(f"{key}={value!r} must be a whole number >= {low}")
    return int(number)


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


def _progress_callback(
    total: int, every: int, rows: list[dict[str, Any]], save: Callable[[], None]
):
    """An SB3 callback: gathers finished robot-episodes, and every ``every`` agent-steps logs a
    progress line, appends a curve row to ``rows`` and calls ``save``."""
    from stable_baselines3.common.callbacks import BaseCallback

    class Progress(BaseCallback):
        def _on_training_start(self) -> None:
            self.start, self.next = time.perf_counter(), every
            self.returns: list[float] = []
            self.successes: list[bool] = []
            self.episodes = 0

        def _on_step(self) -> bool:
            for info in self.locals["infos"]:
                if "episode" in info:
                    self.returns.append(float(info["episode"]["r"]))
                    self.successes.append(bool(info["episode"]["success"]))
            if self.num_timesteps >= self.next:
                self.row()
                self.next += every
            return True

        def _on_training_end(self) -> None:
            if self.returns:
                self.row()

        def row(self) -> None:
            self.episodes += len(self.returns)
            mean = float(np.mean(self.returns)) if self.returns else math.nan
            success = float(np.mean(self.successes)) if self.successes else math.nan
            rows.append(
                dict(zip(CURVE, (self.num_timesteps, self.episodes, mean, success), strict=False))
            )
            rate = self.num_timesteps / (time.perf_counter() - self.start)
            eta = max(total - self.num_timesteps, 0) / rate
            log.info(
                "%d/%d agent-steps, %.0f steps/s, ETA %.0f s; %d episodes, return %.2f, "
                "success %.3f",
                self.num_timesteps,
                total,
                rate,
                eta,
                len(self.returns),
                mean,
                success,
            )
            self.returns, self.successes = [], []
            save()

    return Progress()


def plot_curve(curve: pd.DataFrame, path: Path, title: str) -> None:
    """Mean return and success rate against agent-steps, one panel each."""
    import matplotlib as mpl

    mpl.use("Agg")
    import matplotlib.pyplot as plt

    from experiments.figure_style import PAGE_WIDTH_IN, STYLE

    with mpl.rc_context(STYLE):
        fig, (left, right) = plt.subplots(1, 2, figsize=(PAGE_WIDTH_IN, 2.4))
        steps = curve["agent_steps"] / 1e6
        left.plot(steps, curve["return_mean"], color="#0072B2")
        left.set(xlabel="agent-steps (millions)", ylabel="mean robot-episode return")
        right.plot(steps, curve["success_rate"], color="#009E73")
        right.set(xlabel="agent-steps (millions)", ylabel="success rate", ylim=(-0.02, 1.02))
        fig.suptitle(title)
        fig.tight_layout()
        fig.savefig(path, format="png", metadata={"Software": None})
        plt.close(fig)


def check(cfg: DictConfig) -> None:
    """What ``preflight`` runs before Hydra makes the run folder: the counts, the learner's
    hyperparameters and threads, the rl extra, the files of the run ``init=`` continues from
    and one dry build of the env; a one-line ``ConfigError`` for the first that is wrong. (The
    ``init`` run's network and its files' contents are checked when the run starts.)"""
    whole(cfg, "steps", 1)
    whole(cfg, "seed", 0)
    whole(cfg, "log_every", 1)
    check_counts(whole(cfg, "n_envs", 1), whole(cfg, "n_procs", 1))
    ppo_settings(cfg.train)
    try:
        import stable_baselines3  # noqa: F401
        import torch  # noqa: F401
    except ImportError as error:
        raise ConfigError(
            f"training needs the rl extra ({error.name} is missing): pip install -e '.[rl]'"
        ) from None
    if cfg.init is not None:
        require_trainer(str(cfg.init))
    job.make_env(cfg).close()


def train(cfg: DictConfig, folder: Path) -> pd.DataFrame:
    """Train as ``cfg`` says (``check`` has passed it) and write the run's files into
    ``folder``; the learning curve."""
    steps, seed = whole(cfg, "steps", 1), whole(cfg, "seed", 0)
    n_envs, n_procs, every = (whole(cfg, key, 1) for key in ("n_envs", "n_procs", "log_every"))
    import torch

    import sandbox

    threads = set_torch_threads(cfg.train.torch_threads, "train.torch_threads")
    torch.use_deterministic_algorithms(True)
    kwargs, scenario = job.env_kwargs(cfg), cfg.scenario.name
    (folder / "config.yaml").write_text(OmegaConf.to_yaml(cfg, resolve=True))
    venv = sandbox.vec_env(n_envs, n_procs, **kwargs)
    rows: list[dict[str, Any]] = []
    try:
        (scale,) = venv.get_attr("obs_scale", [0])
        (fields,) = venv.get_attr("observation_fields", [0])
        robots = venv.num_envs // n_envs
        model, venv = make_model(cfg, venv, seed)
        init = {}
        if cfg.init is not None:
            if Path(str(cfg.init)).resolve() == folder.resolve():
                raise ConfigError(
                    f"init={cfg.init!r} is this run's own folder (hydra.run.dir); give the "
                    "folder of the run to continue"
                )
            init = {"run": str(cfg.init), "steps": load_trainer(str(cfg.init), model, venv)}
        meta = {
            "obs_size": int(venv.observation_space.shape[0]),
            "observation_fields": [field.name for field in fields],
            "normalize_obs": bool(kwargs.get("normalize_obs", False)),
            "obs_scale": [float(x) for x in scale],
            "normalization": {"clip_obs": float(venv.clip_obs), "epsilon": float(venv.epsilon)},
            "scenario": scenario,
            "robots": robots,
            "seed": seed,
            "trainer": "stable-baselines3 PPO (experiments.train)",
            **({"init": init} if init else {}),
        }

        def save() -> None:  # at every curve row, so that a run cut short leaves a checkpoint
            spec, weights = checkpoint_format.from_sb3(model.policy)
            rms = venv.obs_rms
            info = {**meta, "steps": int(model.num_timesteps)}
            checkpoint_format.save(folder, spec, weights, rms.mean, rms.var, info)
            save_trainer(folder, model, venv)
            job.write_csv(pd.DataFrame(rows, columns=CURVE), folder / "curve.csv")

        log.info(
            "training %s agent-steps: %d worlds x %d robots of %s, torch on %d thread(s)",
            steps,
            n_envs,
            robots,
            scenario,
            threads,
        )
        model.learn(total_timesteps=steps, callback=_progress_callback(steps, every, rows, save))
        save()
    finally:
        venv.close()
    curve = pd.DataFrame(rows, columns=CURVE)
    who = f"{robots} robot{'s' if robots > 1 else ''}"
    plot_curve(curve, folder / "curve.png", f"PPO on {scenario}, {who}, seed {seed}")
    return curve


@hydra.main(version_base="1.3", config_path="pkg://conf", config_name="train")
def main(cfg: DictConfig) -> None:
    """The Hydra task: ``train``, a bad input one line and exit 2 (``cli.bad_input_exits``)."""
    with cli.bad_input_exits():
        hc = HydraConfig.get()
        folder = Path(hc.runtime.output_dir)
        with interrupts.let_through():
            curve = train(cfg, folder)
        last = curve.iloc[-1] if len(curve) else None
        if last is not None:
            print(
                f"trained {int(last.agent_steps)} agent-steps: last return "
                f"{last.return_mean:.2f}, success {last.success_rate:.3f}"
            )
        print(f"checkpoint in {folder}")


def launch(argv: list[str]) -> int:
    """Check the run (or every run of a ``-m`` multirun) with the command line ``argv`` before
    Hydra makes a folder or moves ``results/train/latest``, then train; the exit status.
    ``init=`` is resolved first: ``init=results/train/latest`` is the newest run before this
    one, not this run's own folder, which Hydra points the link at when it starts."""
    argv = [resolved_init(arg) for arg in argv]
    multirun = any(arg in ("-m", "--multirun") for arg in argv)
    preflight.plan("train", [*argv, "hydra.mode=MULTIRUN"] if multirun else argv, check)
    sys.argv[1:] = argv  # what hydra.main reads
    with interrupts.held():  # Ctrl-C held back while Hydra works, let through in train
        main()
    return 0


def resolved_init(arg: str) -> str:
    """An ``init=<folder>`` override that goes through a link (``results/train/latest``) with
    the folder the link points at, relative as given; any other argument as it is."""
    key, _, value = arg.partition("=")
    if key != "init" or value in ("", "null") or "," in value:
        return arg
    target = Path(value).resolve()
    if target == Path(value).absolute():
        return arg
    return f"init={cli.hydra_value(os.path.relpath(target))}"


if __name__ == "__main__":
    cli.main(lambda: launch(sys.argv[1:]))
