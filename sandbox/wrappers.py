"""A fixed set of agents for learners that want one slot per robot for the whole episode.

The env removes a robot from ``agents`` when it arrives; vectorised learners (SB3 through
SuperSuit's ``pettingzoo_env_to_vec_env_v1``, or ``sandbox.vec_env``) need every slot filled at
every step. ``FixedAgents`` keeps ``agents`` equal to ``possible_agents`` until the last robot has
finished. A finished robot's slot then holds a zero observation and a zero reward, and its info
stays the one of its final step (so ``reached`` and ``success`` survive to the end of the episode).
Its reset infos leave out the outcome keys (``sandbox.env.OUTCOME_KEYS``): SuperSuit's vector envs
merge the next episode's reset infos over the final step's, whose outcome thus survives. By default
terminations and truncations are reported only for the robots that were still running at that step,
exactly as the env reported them: each robot ends once, an arrival as a termination and the time
limit as a truncation (an arrival on the time limit's step as both). With ``every_slot=True`` they
are reported for every slot at every step, a finished slot's as they were at its end, for libraries
that look up every agent in every dict (skrl). SuperSuit 3.11's ``black_death_v3``, which does the
same job, reports every end as both and only when all robots end together.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from pettingzoo import ParallelEnv
from pettingzoo.utils.wrappers import BaseParallelWrapper

from sandbox.env import OUTCOME_KEYS


class FixedAgents(BaseParallelWrapper):
    """Every robot keeps its slot until the episode ends (see the module docstring).

    Args:
        env: the parallel env to wrap.
        every_slot: report ``terminated`` and ``truncated`` for every slot at every step (a
            finished slot's as at its end), not only for the robots still running.
    """

    def __init__(self, env: ParallelEnv, every_slot: bool = False):
        super().__init__(env)
        self.every_slot = every_slot

    def reset(self, seed: int | None = None, options: dict | None = None):
        """Reset the env; every robot starts running. The infos without the outcome keys."""
        observations, infos = self.env.reset(seed=seed, options=options)
        infos = {
            agent: {k: v for k, v in info.items() if k not in OUTCOME_KEYS}
            for agent, info in infos.items()
        }
        self.agents = list(self.env.possible_agents)
        self._final_infos: dict[str, dict[str, Any]] = {}
        self._ends: dict[str, tuple[bool, bool]] = {}  # (terminated, truncated) at the end
        self._zero = {
            agent: np.zeros_like(self.observation_space(agent).low) for agent in self.agents
        }
        return observations, infos

    def step(self, actions: dict[str, Any]):
        """Step the running robots; finished robots' actions are ignored. Every dict lists its
        agents in the order of ``possible_agents``."""
        running = list(self.env.agents)
        step = self.env.step({agent: actions[agent] for agent in running if agent in actions})
        observations, rewards, terminations, truncations, infos = step
        for agent in running:
            if terminations[agent] or truncations[agent]:
                self._final_infos[agent] = infos[agent]
                self._ends[agent] = terminations[agent], truncations[agent]
        obs, rew, info, term, trunc = {}, {}, {}, {}, {}
        for agent in self.agents:
            if agent in observations:
                obs[agent], rew[agent], info[agent] = (
                    observations[agent],
                    rewards[agent],
                    infos[agent],
                )
                term[agent], trunc[agent] = terminations[agent], truncations[agent]
            else:  # finished before this step
                obs[agent], rew[agent] = self._zero[agent], 0.0
                info[agent] = self._final_infos[agent]
                if self.every_slot:
                    term[agent], trunc[agent] = self._ends[agent]
        if not self.env.agents:
            self.agents = []
        return obs, rew, term, trunc, info

    def render(self, mode: str | None = None) -> np.ndarray | None:
        """The env's ``render()``; ``mode`` is ignored, as the env ignores it."""
        return self.env.render()
