"""A random policy: uniform surge and yaw fractions, each held for a few steps."""

from __future__ import annotations

import numpy as np

from agents.base import Controller, valid_observation
from sandbox.config.rules import Rule


class RandomController(Controller):
    """Uniform random actions in [-1, 1]^2, redrawn every ``hold_steps`` steps: the floor any
    controller should beat.

    Args:
        hold_steps: control steps each action is held for (at least 1).

    Raises:
        ConfigError: when ``hold_steps`` is not a whole number >= 1.
    """

    def __init__(self, hold_steps: int = 1):
        self.hold_steps = Rule(int, ge=1).check(hold_steps, "agent.hold_steps")
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        """Reseed the generator and forget the held action."""
        self.rng = np.random.default_rng(seed)
        self._steps = 0
        self._action = np.zeros(2, dtype=np.float32)

    def act(self, observation: np.ndarray) -> np.ndarray:
        """The held random action; a new one every ``hold_steps`` calls."""
        valid_observation(observation)
        if self._steps % self.hold_steps == 0:
            self._action = self.rng.uniform(-1.0, 1.0, 2).astype(np.float32)
        self._steps += 1
        return self._action.copy()
