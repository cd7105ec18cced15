"""A fixed set of agents for learners that want one slot per robot for the whole episode.

The env removes a robot from ``agents`` when it arrives; vectorised learners (SB3 through
SuperSuit's ``pettingzoo_env_to_vec_env_v1``, or ``sandbox.vec_env``) need every slot filled at
every step. ``FixedAgents`` keeps ``agents`` equal to ``possible_agents`` until the last robot
has finished. A finished robot's slot then holds a zero observation and a zero reward, and its
info stays the one of its final step (so ``reached`` and ``success`` survive to the end of the
episode). Terminations and truncations are reported only for the robots that were still
running at that step, exactly as the env reported them: each robot ends once, an arrival as a
termination and the time limit as a truncation. SuperSuit 3.11's ``black_death_v3``, which does
the same job, reports every end as both and only when all robots end together.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from pettingzoo.utils.wrappers import BaseParallelWrapper


class FixedAgents(BaseParallelWrapper):
    """Every robot keeps its slot until the episode ends (see the module docstring)."""

    def reset(self, seed: int | None = None, options: dict | None = None):
        """Reset the env; every robot starts running."""
        observations, infos = self.env.reset(seed=seed, options=options)
        self.agents = list(self.env.possible_agents)
        self._final_infos: dict[str, dict[str, Any]] = {}
        self._zero = {
            agent: np.zeros_like(self.observation_space(agent).low) for agent in self.agents
        }
        return observations, infos

    def step(self, actions: dict[str, Any]):
        """Step the running robots; finished robots' actions are ignored."""
        running = list(self.env.agents)
        step = self.env.step({agent: actions[agent] for agent in running if agent in actions})
        observations, rewards, terminations, truncations, infos = step
        for agent in running:
            if terminations[agent] or truncations[agent]:
                self._final_infos[agent] = infos[agent]
        for agent in self.agents:
            if agent not in running:
                observations[agent] = self._zero[agent]
                rewards[agent] = 0.0
                infos[agent] = self._final_infos[agent]
        if not self.env.agents:
            self.agents = []
        return observations, rewards, terminations, truncations, infos
