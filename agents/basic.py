"""The paper's "basic control method": a crisp switch between going and avoiding.

The paper compares against a basic method it does not define (PAPER_NOTES). This stand-in uses
the paper's own safety distances as thresholds on the sonar readings: ahead (beams L2, R1)
D = R + R_r of Eq. 13, beside (beams L1, R2) D = R (1 - cos theta) + R_r of Eq. 14, each plus
the distance run in one 100 ms read interval. The paper measures D from the robot's centre; we
apply it to the readings, which are measured from the hull, so the switch keeps one hull radius
of margin (with the bare d_o = R, a robot meeting a 5 cm/s mover head-on has 1 s left to
turn). While every beam is clear it heads straight for the target at cruise speed; as soon as
one beam reads inside its threshold it turns away from the nearer side by a fixed angle at
reduced speed, and it switches back the moment the beams clear. Having no memory and no
hysteresis, it dithers at the threshold, which is the jitter the paper reports.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from agents.guidance import GuidanceController
from sandbox import contract


class BasicController(GuidanceController):
    """Go to the target; inside a safety distance, turn away by a fixed angle, slower."""

    def __init__(
        self,
        pilot: dict[str, Any],
        turning_radius_m: float,
        side_turn_deg: float,
        lag_m: float,
        avoid_turn_deg: float,
        avoid_speed: float,
        cruise_speed: float,
        robot: str | dict = "sur",
        sonar: str | dict = "us1000",
        ignore_beyond_target: bool = True,
    ):
        super().__init__(pilot, robot, sonar, ignore_beyond_target)
        hull = self.hull_radius_m
        self.front_m = turning_radius_m + hull + lag_m  # Eq. 13
        self.side_m = turning_radius_m * (1 - math.cos(math.radians(side_turn_deg))) + hull + lag_m
        self.avoid_turn = math.radians(avoid_turn_deg)
        self.avoid_speed, self.cruise_speed = avoid_speed, cruise_speed

    def avoiding(self, readings: np.ndarray) -> bool:
        """True when any beam (L1, L2, R1, R2 in m) reads inside its safety distance."""
        l1, l2, r1, r2 = readings
        return bool(min(l2, r1) < self.front_m or min(l1, r2) < self.side_m)

    def act(self, observation: np.ndarray) -> np.ndarray:
        """Go for the target; while a beam is inside its threshold, turn from the nearer side."""
        obs = observation
        readings = self.sonar(obs)
        if not self.avoiding(readings):
            return self.pilot.command(float(obs[contract.ALPHA]), self.cruise_speed, obs)
        l1, l2, r1, r2 = readings
        left, right = min(l1, l2), min(r1, r2)
        turn = -self.avoid_turn if left <= right else self.avoid_turn  # away from the nearer side
        return self.pilot.command(turn, self.avoid_speed, obs)
