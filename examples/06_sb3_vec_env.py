"""Parameter-shared PPO (Stable-Baselines3) on the project's own vec env, one slot per robot.

``sandbox.vec_env(n, **config)`` lays ``n`` worlds side by side, one slot per robot, so SB3's
single-agent PPO trains one policy that drives every robot. ``VecMonitor`` records each
robot-episode, with its ``success`` (reached, no contact) from the final step's infos. Needs the
rl extra. Run: ``python examples/06_sb3_vec_env.py [agent-steps]``.
"""

from __future__ import annotations

import sys

import torch
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

import sandbox

MULTI = {"scenario": "multi", "robots": 4, "normalize_obs": True}


def train(steps: int, n_envs: int = 2, **config) -> PPO:
    """PPO for ``steps`` agent-steps on ``n_envs`` copies of ``sandbox.parallel_env(**config)``;
    the model's ``ep_info_buffer`` holds the last robot-episodes (return, length, success)."""
    torch.set_num_threads(1)  # small networks: one thread is faster (docs/learning/libraries.md)
    venv = sandbox.vec_env(n_envs, **config)
    venv = VecNormalize(VecMonitor(venv, info_keywords=("success",)))
    model = PPO("MlpPolicy", venv, n_steps=256, batch_size=256, seed=0)
    return model.learn(steps)


def main(steps: int = 200_000) -> None:
    model = train(steps, **MULTI)
    episodes = list(model.ep_info_buffer)
    success = sum(e["success"] for e in episodes) / max(len(episodes), 1)
    print(f"last {len(episodes)} robot-episodes: success {success:.2f}")


if __name__ == "__main__":
    main(*map(int, sys.argv[1:]))
