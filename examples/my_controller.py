"""A controller from outside the project: plug it in with Hydra's instantiate, no edits needed.

    python -m experiments.run agent=external agent._target_=my_controller.Bug0 \
        scenario=random +agent.gain=2.0        # with examples/ on PYTHONPATH

Any class with ``reset(seed)`` and ``act(observation) -> action`` works; this one steers for
the target and sidesteps whatever its front sonars see, a "Bug 0"-style reflex.
"""

from __future__ import annotations

import numpy as np

from sandbox import contract


class Bug0:
    """Head for the target; while a front beam reads closer than ``clear_m``, turn away."""

    def __init__(self, gain: float = 1.5, clear_m: float = 0.35):
        self.gain, self.clear_m = gain, clear_m

    def reset(self, seed: int | None = None) -> None:
        """Nothing to forget: the controller has no state."""

    def act(self, observation: np.ndarray) -> np.ndarray:
        left, right = observation[contract.L2], observation[contract.R1]
        if min(left, right) < self.clear_m:
            turn = -1.0 if left < right else 1.0  # away from the nearer front beam
            return np.array([0.3, turn], dtype=np.float32)
        yaw = np.clip(self.gain * observation[contract.ALPHA], -1.0, 1.0)
        return np.array([1.0, yaw], dtype=np.float32)
