"""IPPO in AgileRL: its vectorised PettingZoo env and its own multi-agent on-policy trainer.

AgileRL's recipe: ``AsyncPettingZooVecEnv`` runs copies of the parallel env in worker
processes, ``IPPO`` takes the spaces and agent ids (``sur_0`` ... share one network, as AgileRL
groups agents by the name before the last ``_``), and ``train_multi_agent_on_policy`` collects
and learns. AgileRL's vec env fills the slots of agents absent from a step with NaN, and its
IPPO learns from them: rewards and dones of NaN turn every weight to NaN. So the env goes in
behind ``FixedAgents(..., every_slot=True)``: a finished robot keeps its slot (zero
observation, zero reward, its end repeated) until the last one has finished.
AgileRL pins an older pymunk (<7.4) and a TensorDict that TorchRL 0.11 cannot use, so it gets a
venv of its own: ``make recipe-agilerl``. ``Outcomes`` appends every robot-episode's success
(1 or 0) to a file, from the worker processes. Run: ``python examples/12_agilerl_ippo.py
[agent-steps]``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import torch
from agilerl.algorithms import IPPO
from agilerl.training.train_multi_agent_on_policy import train_multi_agent_on_policy
from agilerl.vector.pz_async_vec_env import AsyncPettingZooVecEnv
from pettingzoo.utils.wrappers import BaseParallelWrapper

import sandbox
from sandbox.wrappers import FixedAgents

MULTI = {"scenario": "multi", "robots": 4, "normalize_obs": True}


class Outcomes(BaseParallelWrapper):
    """Appends ``1`` (success) or ``0`` to ``path`` each time a robot's episode ends."""

    def __init__(self, env, path: Path):
        super().__init__(env)
        self.path = path

    def step(self, actions):
        step = super().step(actions)
        _, _, terminations, truncations, infos = step
        ended = [a for a, done in terminations.items() if done or truncations[a]]
        if ended:
            with open(self.path, "a") as log:
                log.writelines(f"{int(infos[a]['success'])}\n" for a in ended)
        return step


def train(steps: int, outcomes: Path, copies: int = 2, **config) -> IPPO:
    """IPPO for ``steps`` agent-steps on ``copies`` env copies; the trained agent."""
    torch.set_num_threads(1)  # small networks: one thread is faster (docs/learning/libraries.md)
    torch.manual_seed(0)
    env = AsyncPettingZooVecEnv(
        [
            lambda: FixedAgents(Outcomes(sandbox.parallel_env(**config), outcomes), every_slot=True)
            for _ in range(copies)
        ]
    )
    env.reset(seed=0)
    agent = IPPO(
        [env.single_observation_space(a) for a in env.agents],
        [env.single_action_space(a) for a in env.agents],
        agent_ids=list(env.agents),
        learn_step=512,
        batch_size=256,
        lr=3e-4,
    )
    (trained,), _ = train_multi_agent_on_policy(
        env, "sur", "IPPO", [agent], max_steps=steps, evo_steps=steps, verbose=False
    )
    env.close()
    return trained


def main(steps: int = 100_000, outcomes: str = "agilerl_outcomes.txt") -> None:
    path = Path(outcomes)
    path.unlink(missing_ok=True)
    train(steps, path, **MULTI)
    ends = [int(line) for line in path.read_text().split()]
    print(f"{len(ends)} robot-episodes, {sum(ends)} successes")


if __name__ == "__main__":
    main(*map(int, sys.argv[1:2]), *sys.argv[2:3])
