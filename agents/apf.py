"""Artificial potential field on the sonar: pulled to the target, pushed from echoes.

The target pulls with a unit force along its bearing. Each beam with an echo at distance
d < d0 pushes with k (1/d - 1/d0) / d^2 (Khatib 1986) along the opposite of its mounting
direction. The sum, in the body frame, gives the heading change (its angle) and the speed (the
cruise speed scaled by how much of the sum points forward), flown by the pilot.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from agents.base import valid_observation
from agents.guidance import CRUISE, GuidanceController
from sandbox import contract
from sandbox.config.rules import Rule, checked
from sandbox.params import sonar_from

RULES = {
    "attraction": Rule(ge=0, le=1e6),
    "repulsion": Rule(ge=0, le=1e6),
    "influence_m": Rule(gt=0, le=100, unit="m"),
    "cruise_speed": CRUISE,
}
"""What each of the field's parameters may be."""


class PotentialFieldController(GuidanceController):
    """Reactive potential-field navigation on the four sonar beams.

    A pull of ``attraction`` towards the target and, from each echo nearer than
    ``influence_m``, a push of ``repulsion (1/d - 1/d0) / d^2`` away along its beam; the pilot
    turns towards the sum and flies ``cruise_speed`` times how much of it points forward.

    Args:
        pilot: the pilot's gains (``conf/pilot/default.yaml``).
        attraction: weight of the pull towards the target.
        repulsion: weight k of each echo's push.
        influence_m: distance d0 (m) inside which an echo pushes.
        cruise_speed: flying speed, a fraction of top speed.
        robot: the robot the pilot is tuned on (a config name or a dict of overrides).
        sonar: the sonar whose beams give the push directions; it must have four beams.
        ignore_beyond_target: read an echo farther than the target as no echo.
    """

    def __init__(
        self,
        pilot: dict[str, Any],
        attraction: float,
        repulsion: float,
        influence_m: float,
        cruise_speed: float,
        robot: str | dict = "sur",
        sonar: str | dict = "us1000",
        ignore_beyond_target: bool = True,
    ):
        super().__init__(pilot, robot, sonar, ignore_beyond_target)
        mounts = np.radians(sonar_from(sonar).mount_deg)
        self.beam_dirs = np.stack([np.cos(mounts), np.sin(mounts)], axis=1)
        self.attraction, self.repulsion, self.influence, self.cruise_speed = checked(
            RULES,
            "agent",
            attraction=attraction,
            repulsion=repulsion,
            influence_m=influence_m,
            cruise_speed=cruise_speed,
        )

    def act(self, observation: np.ndarray) -> np.ndarray:
        """Fly along the sum of the pull to the target and the pushes from the echoes."""
        obs = valid_observation(observation)
        alpha = float(obs[contract.ALPHA])
        fx, fy = self.attraction * math.cos(alpha), self.attraction * math.sin(alpha)
        d = np.maximum(self.sonar(obs), 1e-3)
        push = np.where(
            d < self.influence, self.repulsion * (1 / d - 1 / self.influence) / d**2, 0.0
        )
        fx -= float(push @ self.beam_dirs[:, 0])
        fy -= float(push @ self.beam_dirs[:, 1])
        theta = math.atan2(fy, fx)
        speed = self.cruise_speed * max(0.0, math.cos(theta))
        return self.pilot.command(theta, speed, obs)
