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

import logging
import math
import os
import sys
from pathlib import Path
from typing import Any

import hydra
import pandas as pd
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig, OmegaConf

from agents import checkpoint as checkpoint_format
from agents.torch_threads import set_torch_threads
from experiments.launching import cli, interrupts, job, preflight
from experiments.learning.curve import CURVE, plot_curve, progress_callback, tensorboard_logger
from experiments.learning.ppo import (
    fit_trainer,
    load_trainer,
    make_model,
    network_of,
    read_trainer,
    save_trainer,
)
from experiments.learning.ppo_settings import ppo_settings
from sandbox.config.rules import ConfigError

log = logging.getLogger(__name__)

cli.register_resolvers()


def whole(cfg: DictConfig, key: str, low: int) -> int:
    """``cfg[key]`` as an int (``2e6`` is fine), or a one-line error unless it is >= ``low``."""
    value = cfg[key]
    number = value if isinstance(value, int | float) and not isinstance(value, bool) else None
    if number is None or not math.isfinite(number) or number != int(number) or number < low:
        raise ConfigError(f"{key}={value!r} must be a whole number >= {low}")
    return int(number)


def check(cfg: DictConfig) -> None:
    """What ``preflight`` runs before Hydra makes the run folder: the counts, the learner's
    hyperparameters and threads, the rl extra, one dry build of the env, and the learner's
    state of the run ``init=`` continues from (its files' contents, and that they fit this
    run's network); a one-line ``ConfigError`` for the first that is wrong."""
    whole(cfg, "steps", 1)
    whole(cfg, "seed", 0)
    whole(cfg, "log_every", 1)
    ppo_settings(cfg.train)
    try:
        import stable_baselines3  # noqa: F401
        import torch  # noqa: F401
    except ImportError as error:
        raise ConfigError(
            f"training needs the rl extra ({error.name} is missing): pip install -e '.[rl]'"
        ) from None
    from sandbox.sb3 import check_counts  # SB3's VecEnv: the rl extra

    check_counts(whole(cfg, "n_envs", 1), whole(cfg, "n_procs", 1))
    env = job.make_env(cfg)
    env.close()
    if cfg.init is not None:
        state, stats, _ = read_trainer(str(cfg.init))
        agent = env.possible_agents[0]
        network = network_of(cfg, env.observation_space(agent), env.action_space(agent))
        fit_trainer(str(cfg.init), state, stats, network)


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
        model.set_logger(tensorboard_logger(folder))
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
            "sensors": job.sensor_list(kwargs["sensors"]),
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

        rollout = model.n_steps * venv.num_envs  # SB3 trains in whole rollouts
        planned = math.ceil(steps / rollout) * rollout
        rounded = f" (steps={steps} rounded up to whole rollouts of {rollout})" * (planned != steps)
        log.info(
            "training %d agent-steps%s: %d worlds x %d robots of %s, torch on %d thread(s)",
            planned,
            rounded,
            n_envs,
            robots,
            scenario,
            threads,
        )
        model.learn(total_timesteps=steps, callback=progress_callback(planned, every, rows, save))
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
