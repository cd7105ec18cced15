"""Training speed of the PPO recipe: agent-steps/s on ``multi`` with 4 robots against MPE2.

The same learner (``conf/train/ppo.yaml`` through ``experiments.learning.ppo.make_model``: PPO with
VecMonitor and VecNormalize, 4 copies) trains for the same number of agent-steps on this env
(``sandbox.vec_env``, 4 worlds x 4 robots, in one process) and on MPE2's ``simple_spread``
(``v4``, or ``v3`` under an older mpe2; N=4, continuous actions), vectorised the usual way with
SuperSuit (``pettingzoo_env_to_vec_env_v1``, ``concat_vec_envs_v1``), in the same run. It prints
agent-steps/s of each, their ratio, and the share of the time the learner's own updates take;
then the vec env's own stepping rate (random actions, no learner) in one and in two processes.
Needs the rl and bench extras. Run: ``python -m benchmarks.train_step [agent-steps]``.
"""

from __future__ import annotations

import sys
import time

# This file's folder, first on the path when run as a script, holds an ``agents.py`` that would
# shadow the ``agents`` package: import from the repo root instead (worker processes, which
# import this file again, may not have it on the path).
import numpy as np
from hydra import compose, initialize_config_module
from omegaconf import DictConfig

import sandbox
from agents.torch_threads import set_torch_threads
from experiments.launching import cli, job
from experiments.learning.ppo import make_model

STEPS = 65536  # 8 PPO rollouts of 512 x 16 agent-steps


def simple_spread(robots: int):
    """MPE2's simple_spread with ``robots`` agents, the newest version installed."""
    try:
        from mpe2 import simple_spread_v4 as spread
    except ImportError:
        from mpe2 import simple_spread_v3 as spread
    name = spread.__name__.rsplit(".", 1)[-1]
    return name, spread.parallel_env(N=robots, continuous_actions=True, max_cycles=1800)


def train_rate(cfg, venv, steps: int, recorded: tuple[str, ...]) -> tuple[float, float]:
    """(agent-steps/s of ``steps`` of training, share of the time in the learner's updates)."""
    model, venv = make_model(cfg, venv, None, recorded)  # SuperSuit's vec env has no seed()
    updates = 0.0
    train = model.train

    def timed_train() -> None:
        nonlocal updates
        start = time.perf_counter()
        train()
        updates += time.perf_counter() - start

    model.train = timed_train
    start = time.perf_counter()
    model.learn(total_timesteps=steps)
    seconds = time.perf_counter() - start
    venv.close()
    return model.num_timesteps / seconds, updates / seconds


def stepping_rate(cfg, procs: int, steps: int) -> float:
    """Agent-steps/s of ``sandbox.vec_env`` alone, random actions, ``procs`` processes."""
    venv = sandbox.vec_env(cfg.n_envs, procs, **job.env_kwargs(cfg))
    venv.seed(0)
    venv.reset()
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (steps // venv.num_envs, venv.num_envs, 2))
    start = time.perf_counter()
    for row in actions:
        venv.step(row)
    seconds = time.perf_counter() - start
    venv.close()
    return actions.shape[0] * venv.num_envs / seconds


def recipe() -> DictConfig:
    """The trainer's config on ``multi`` with 4 robots; torch on the threads the trainer uses."""
    cli.register_resolvers()
    with initialize_config_module("conf", version_base="1.3"):
        cfg = compose("train", overrides=["scenario=multi", "robots=4"])
    set_torch_threads(cfg.train.torch_threads, "train.torch_threads")
    return cfg


def main(steps: int = STEPS) -> None:
    import supersuit

    cfg = recipe()
    ours = sandbox.vec_env(cfg.n_envs, **job.env_kwargs(cfg))
    name, spread = simple_spread(4)
    theirs = supersuit.concat_vec_envs_v1(
        supersuit.pettingzoo_env_to_vec_env_v1(spread),
        cfg.n_envs,
        num_cpus=0,
        base_class="stable_baselines3",
    )
    rows = [("multi, 4 robots", *train_rate(cfg, ours, steps, ("success",)))]
    rows.append((f"MPE2 {name}, N=4", *train_rate(cfg, theirs, steps, ())))
    print(f"PPO, {cfg.n_envs} copies, {steps:,} agent-steps each")
    print(f"{'env':<26} {'agent-steps/s':>14} {'in updates':>11}")
    for label, rate, share in rows:
        print(f"{label:<26} {rate:>14,.0f} {share:>10.0%}")
    print(f"ratio (ours / MPE2): {rows[0][1] / rows[1][1]:.2f}")
    one, two = (stepping_rate(cfg, procs, steps) for procs in (1, 2))
    print(f"vec env stepping alone: {one:,.0f} agent-steps/s in 1 process, {two:,.0f} in 2")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else STEPS)
