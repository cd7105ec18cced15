"""MAPPO in skrl: its PettingZoo wrapper, a Gaussian policy per robot, a critic on the state.

skrl's own recipe for a PettingZoo parallel env: ``wrap_env(env, wrapper="pettingzoo")``,
models from skrl's instantiators, a memory per agent, ``MAPPO`` and a ``SequentialTrainer``.
skrl looks every possible agent up in every dict at every step, so the env goes in behind
``FixedAgents(..., every_slot=True)``: a finished robot keeps its slot (zero observation, zero
reward, its end repeated) until the last one has finished, then the trainer resets. The critic
reads the env's global ``state()``. ``Tally`` counts robot-episodes and successes as each
robot ends. Needs the skrl extra. Run: ``python examples/11_skrl_mappo.py [timesteps]``.
"""

from __future__ import annotations

import dataclasses
import sys

import torch
from pettingzoo.utils.wrappers import BaseParallelWrapper
from skrl.envs.wrappers.torch import wrap_env
from skrl.memories.torch import RandomMemory
from skrl.multi_agents.torch.mappo import MAPPO, MAPPO_CFG
from skrl.trainers.torch import SequentialTrainer
from skrl.utils.model_instantiators.torch import deterministic_model, gaussian_model

import sandbox
from sandbox.wrappers import FixedAgents

MULTI = {"scenario": "multi", "robots": 4, "normalize_obs": True}
ROLLOUTS = 256  # env steps between updates


class Tally(BaseParallelWrapper):
    """The robot-episodes that ended so far, and how many of them were successes."""

    episodes = successes = 0

    def step(self, actions):
        step = super().step(actions)
        _, _, terminations, truncations, infos = step
        for agent, terminated in terminations.items():
            if terminated or truncations[agent]:
                self.episodes += 1
                self.successes += bool(infos[agent]["success"])
        return step


def make_agent(env) -> MAPPO:
    """MAPPO with one policy and one state critic per robot, skrl's default config else."""
    models, memories = {}, {}
    for agent in env.possible_agents:
        body = [{"name": "net", "layers": [64, 64], "activations": "tanh"}]
        models[agent] = {
            "policy": gaussian_model(
                observation_space=env.observation_space(agent),
                action_space=env.action_space(agent),
                clip_actions=True,
                network=[{**body[0], "input": "OBSERVATIONS"}],
                output="ACTIONS",
            ),
            "value": deterministic_model(
                state_space=env.state_space(agent),
                action_space=env.action_space(agent),
                network=[{**body[0], "input": "STATES"}],
                output="ONE",
            ),
        }
        memories[agent] = RandomMemory(memory_size=ROLLOUTS, num_envs=env.num_envs)
    # skrl 2.1.1 refuses its own empty ``*_kwargs`` defaults ("Specified keys (set()) do not
    # match possible agents"): give them per agent.
    kwargs = [f.name for f in dataclasses.fields(MAPPO_CFG) if f.name.endswith("_kwargs")]
    per_agent = {name: {agent: {} for agent in env.possible_agents} for name in kwargs}
    cfg = MAPPO_CFG(
        rollouts=ROLLOUTS, learning_epochs=4, mini_batches=2, learning_rate=3e-4, **per_agent
    )
    cfg.experiment.write_interval = 0  # keep the losses in tracking_data, no TensorBoard files
    cfg.experiment.checkpoint_interval = 0
    return MAPPO(
        possible_agents=env.possible_agents,
        models=models,
        memories=memories,
        observation_spaces=env.observation_spaces,
        state_spaces=env.state_spaces,
        action_spaces=env.action_spaces,
        cfg=cfg,
    )


def train(timesteps: int, **config) -> tuple[MAPPO, Tally]:
    """MAPPO for ``timesteps`` env steps; the agent (its ``tracking_data`` holds the losses)
    and the tally of robot-episodes."""
    torch.set_num_threads(1)  # small networks: one thread is faster (docs/learning/libraries.md)
    torch.manual_seed(0)
    tally = Tally(sandbox.parallel_env(**config))
    env = wrap_env(FixedAgents(tally, every_slot=True), wrapper="pettingzoo")
    agent = make_agent(env)
    cfg = {"timesteps": timesteps, "headless": True, "disable_progressbar": True}
    cfg["close_environment_at_exit"] = False  # closed here, not by skrl's exit hook
    SequentialTrainer(env=env, agents=agent, cfg=cfg).train()
    env.close()
    return agent, tally


def main(timesteps: int = 50_000) -> None:
    _, tally = train(timesteps, **MULTI)
    print(f"{tally.episodes} robot-episodes, {tally.successes} successes")


if __name__ == "__main__":
    main(*map(int, sys.argv[1:]))
