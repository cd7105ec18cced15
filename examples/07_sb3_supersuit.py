"""PettingZoo's own SB3 tutorial recipe: SuperSuit's vec env of the parallel env, then PPO.

As PettingZoo's SB3 tutorials do: ``pettingzoo_env_to_vec_env_v1`` turns the parallel env
into a vec env with one slot per agent, ``concat_vec_envs_v1(..., base_class=
"stable_baselines3")`` stacks copies of it (cloned with cloudpickle, stepped in ``num_cpus``
worker processes), and one SB3 PPO policy drives every slot. SuperSuit needs every agent in
every step: ``FixedAgents`` keeps a finished robot's slot (zero observation, zero reward, its
final infos) until the last robot has finished, where the tutorials use ``black_death_v3``
(see docs/learning/libraries.md). Needs the rl extra.
Run: ``python examples/07_sb3_supersuit.py [agent-steps]``.
"""

from __future__ import annotations

import sys

import supersuit as ss
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecMonitor

import sandbox
from sandbox.wrappers import FixedAgents

MULTI = {"scenario": "multi", "robots": 4, "normalize_obs": True}


def train(steps: int, copies: int = 2, num_cpus: int = 0, **config) -> PPO:
    """PPO for ``steps`` agent-steps on ``copies`` SuperSuit copies of the env; the model's
    ``ep_info_buffer`` holds the last robot-episodes (return, length, success)."""
    torch.set_num_threads(1)  # small networks: one thread is faster (docs/learning/libraries.md)
    env = FixedAgents(sandbox.parallel_env(**config))
    env.reset(seed=0)
    env = ss.pettingzoo_env_to_vec_env_v1(env)
    env = ss.concat_vec_envs_v1(env, copies, num_cpus=num_cpus, base_class="stable_baselines3")
    env = VecMonitor(env, info_keywords=("success",))
    # No PPO(seed=...): it calls the vec env's seed(), which SuperSuit's ConcatVecEnv lacks.
    model = PPO("MlpPolicy", env, n_steps=256, batch_size=256)
    return model.learn(steps)


def main(steps: int = 200_000) -> None:
    model = train(steps, num_cpus=2, **MULTI)
    model.get_env().close()  # SuperSuit's worker processes: the interpreter waits for them
    episodes = list(model.ep_info_buffer)
    success = sum(e["success"] for e in episodes) / max(len(episodes), 1)
    print(f"last {len(episodes)} robot-episodes: success {success:.2f}")


if __name__ == "__main__":
    main(*map(int, sys.argv[1:]))
