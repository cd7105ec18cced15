"""The paper's "basic control method": a crisp switch between going and avoiding.

The paper compares against a basic method it does not define (docs/paper.md). This stand-in uses
the paper's own safety distances as thresholds on the sonar readings: ahead (beams L2, R1)
D = R + R_r of Eq. 13, beside (beams L1, R2) D = R (1 - cos theta) + R_r of Eq. 14, each plus
the distance run in one 100 ms read interval (``guidance.safety_distances_m``; with the bare
d_o = R, a robot meeting a 5 cm/s mover head-on has 1 s left to turn). While every beam is
clear it heads straight for the target at cruise speed; as soon as one beam reads inside its
threshold it turns away from the nearer side at ``avoid_speed``, and it switches back the
moment the beams clear. Having no memory and no hysteresis, it dithers at the threshold, which
is the jitter the paper reports.

How far it turns away is ``avoid_turn_deg`` against ``avoid_reference``:

- ``heading`` (default): it asks for a turn of ``avoid_turn_deg`` from its current heading at
  every read. Above top yaw rate / heading gain (24 deg with the default pilot) that only ever
  asks for the top yaw rate, so it turns at full rate while avoiding; smaller angles turn slower.
- ``target``: it heads ``avoid_turn_deg`` to the free side of the target's bearing, and never
  turns towards the nearer side (if that course lies on the obstacle's side, it holds its
  heading). The angle acts whatever its size: 45 deg settles on a course 45 deg off the line.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from agents.base import valid_observation
from agents.guidance import CRUISE, GuidanceController, safety_distances_m
from sandbox import contract
from sandbox.config.rules import ConfigError, Rule, checked

AVOID_REFERENCES = ("heading", "target")

RULES = {
    "avoid_turn_deg": Rule(ge=0, le=180, unit="deg"),
    "avoid_speed": Rule(gt=0, le=1, unit="of top speed"),
    "cruise_speed": CRUISE,
}
"""What each of the switcher's own parameters may be."""


class BasicController(GuidanceController):
    """Go to the target; inside a safety distance, turn away by a fixed angle, slower.

    The stand-in for the paper's undefined basic method (see the module docstring).

    Args:
        pilot: the pilot's gains (``conf/pilot/default.yaml``).
        turning_radius_m: R at top speed (Eq. 13-14).
        side_turn_deg: theta of Eq. 14, the turn assumed for an obstacle beside.
        lag_m: distance run in one read interval, added to both safety distances.
        avoid_turn_deg: how far to turn away while avoiding (deg).
        avoid_speed: speed while avoiding, a fraction of top speed.
        cruise_speed: speed while heading for the target, a fraction of top speed.
        avoid_reference: what ``avoid_turn_deg`` is measured from: ``heading`` or ``target``.
        robot: the robot the pilot is tuned on (a config name or a dict of overrides).
        sonar: the sonar whose range means "no echo"; it must have four beams.
        ignore_beyond_target: read an echo farther than the target as no echo.

    Raises:
        ConfigError: for an unknown ``avoid_reference`` or a sonar of other than four beams.
    """

    def __init__(
        self,
        pilot: dict[str, Any],
        turning_radius_m: float,
        side_turn_deg: float,
        lag_m: float,
        avoid_turn_deg: float,
        avoid_speed: float,
        cruise_speed: float,
        avoid_reference: str = "heading",
        robot: str | dict = "sur",
        sonar: str | dict = "us1000",
        ignore_beyond_target: bool = True,
    ):
        super().__init__(pilot, robot, sonar, ignore_beyond_target)
        if avoid_reference not in AVOID_REFERENCES:
            raise ConfigError(
                f"avoid_reference={avoid_reference!r} is unknown; choose one of {AVOID_REFERENCES}"
            )
        self.front_m, self.side_m = safety_distances_m(
            turning_radius_m, side_turn_deg, self.hull_radius_m, lag_m
        )
        avoid_turn_deg, self.avoid_speed, self.cruise_speed = checked(
            RULES,
            "agent",
            avoid_turn_deg=avoid_turn_deg,
            avoid_speed=avoid_speed,
            cruise_speed=cruise_speed,
        )
        self.avoid_turn = math.radians(avoid_turn_deg)
        self.avoid_reference = avoid_reference

    def avoiding(self, readings: np.ndarray) -> bool:
        """True when any beam (L1, L2, R1, R2 in m) reads inside its safety distance."""
        l1, l2, r1, r2 = readings
        return bool(min(l2, r1) < self.front_m or min(l1, r2) < self.side_m)

    def act(self, observation: np.ndarray) -> np.ndarray:
        """Go for the target; while a beam is inside its threshold, turn from the nearer side."""
        obs = valid_observation(observation)
        readings = self.sonar(obs)
        if not self.avoiding(readings):
            return self.pilot.command(float(obs[contract.ALPHA]), self.cruise_speed, obs)
        l1, l2, r1, r2 = readings
        away = -1.0 if min(l1, l2) <= min(r1, r2) else 1.0  # turn right (-) from a nearer left
        return self.pilot.command(
            self.avoid_theta(away, float(obs[contract.ALPHA])), self.avoid_speed, obs
        )

    def avoid_theta(self, away: float, alpha_rad: float) -> float:
        """Heading change (rad, CCW > 0) while avoiding; ``away`` is -1 to turn right, +1 left."""
        if self.avoid_reference == "heading":
            return away * self.avoid_turn
        theta = math.remainder(alpha_rad + away * self.avoid_turn, math.tau)
        return min(theta, 0.0) if away < 0 else max(theta, 0.0)  # never towards the nearer side
