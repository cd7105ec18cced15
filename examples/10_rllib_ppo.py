"""PPO in RLlib with one policy shared by every robot, through RLlib's PettingZoo wrapper.

RLlib's own recipe for a PettingZoo parallel env: register a creator that wraps it in
``ParallelPettingZooEnv``, then map every agent to one policy (``"shared"``), so a single
network drives all robots. RLlib drops an agent from its batches once it is done. Needs the
rllib extra. Run: ``python examples/10_rllib_ppo.py [iterations]``.
"""

from __future__ import annotations

import sys

import ray
import torch
from ray.rllib.algorithms.ppo import PPOConfig
from ray.rllib.core.rl_module import MultiRLModuleSpec, RLModuleSpec
from ray.rllib.env.wrappers.pettingzoo_env import ParallelPettingZooEnv
from ray.tune.registry import register_env

import sandbox

MULTI = {"scenario": "multi", "robots": 4, "normalize_obs": True}


def make_env(config: dict) -> ParallelPettingZooEnv:
    """The env for RLlib's env runners, one per call (``config``: its keyword arguments)."""
    torch.set_num_threads(1)  # small networks: one thread is faster (docs/learning/libraries.md)
    return ParallelPettingZooEnv(sandbox.parallel_env(**config))


def count_successes(episode, metrics_logger, **_) -> None:
    """RLlib's ``on_episode_end`` callback: the robots whose final infos say ``success``."""
    robots = episode.agent_episodes.values()
    successes = sum(bool(robot.get_infos(-1).get("success")) for robot in robots)
    metrics_logger.log_value("successes", successes, reduce="sum")


def train(iterations: int, batch: int = 4000, **config) -> list[dict]:
    """``iterations`` PPO iterations of ``batch`` env steps each; each iteration's result
    (``result["env_runners"]["successes"]``: robots that succeeded in its episodes)."""
    torch.set_num_threads(1)
    register_env("sur", make_env)
    ppo = (
        PPOConfig()
        .environment("sur", env_config=config)
        .env_runners(num_env_runners=0, num_envs_per_env_runner=1)
        .multi_agent(policies={"shared"}, policy_mapping_fn=lambda agent, *_, **__: "shared")
        .rl_module(rl_module_spec=MultiRLModuleSpec(rl_module_specs={"shared": RLModuleSpec()}))
        .training(
            train_batch_size_per_learner=batch,
            minibatch_size=min(batch, 500),
            num_epochs=4,
            lr=3e-4,
        )
        .callbacks(on_episode_end=count_successes)
        .debugging(seed=0)
    )
    ray.init(num_cpus=1, include_dashboard=False, ignore_reinit_error=True)
    try:
        algo = ppo.build_algo()
        results = [algo.train() for _ in range(iterations)]
        algo.stop()
    finally:
        ray.shutdown()
    return results


def main(iterations: int = 25) -> None:
    for i, result in enumerate(train(iterations, **MULTI)):
        runners = result["env_runners"]
        episodes, successes = runners["num_episodes"], runners["successes"]
        print(f"iteration {i}: {episodes} episodes, {successes} robot successes")


if __name__ == "__main__":
    main(*map(int, sys.argv[1:]))
