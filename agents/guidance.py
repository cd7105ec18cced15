"""Shared plumbing of the controllers that steer through the pilot."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from agents.base import Controller
from agents.pilot import Pilot
from sandbox import contract
from sandbox.config.rules import Rule, checked
from sandbox.params import robot_from, sonar_from
from sandbox.sensing.sonar import require_four_beams

CRUISE = Rule(gt=0, le=1, unit="of top speed")
"""A controller's cruise speed: a fraction of the robot's top speed."""

SAFETY = {
    "turning_radius_m": Rule(gt=0, le=10, unit="m"),
    "side_turn_deg": Rule(ge=0, le=180, unit="deg"),
    "lag_m": Rule(ge=0, le=1, unit="m"),
}
"""What the parameters of the safety distances (Eq. 13-14) may be."""


def safety_distances_m(
    turning_radius_m: float, side_turn_deg: float, hull_radius_m: float, lag_m: float
) -> tuple[float, float]:
    """Eq. 13 (obstacle ahead) and Eq. 14 (obstacle beside) safety distances, each plus the
    distance run in one read interval (m).

    The paper measures D from the robot's centre; we apply it to sonar readings, which are
    measured from the hull, so each keeps one hull radius of margin. With R = 0.158 m, a 60 deg
    turn, the 0.155 m hull and a 1.5 cm lag they are 0.328 m and 0.249 m.
    """
    turning_radius_m, side_turn_deg, lag_m = checked(
        SAFETY, "agent", turning_radius_m=turning_radius_m, side_turn_deg=side_turn_deg, lag_m=lag_m
    )
    front = turning_radius_m + hull_radius_m + lag_m
    side = turning_radius_m * (1 - math.cos(math.radians(side_turn_deg))) + hull_radius_m + lag_m
    return front, side


class GuidanceController(Controller):
    """A controller that decides a heading change and a speed and lets the pilot fly them.

    ``robot`` and ``sonar`` name the models the pilot is tuned on and whose range means "no
    echo" (config names, dicts of overrides, or composed configs); the experiment entry points
    pass the condition's own, so ``robot.jet_thrust_n=0.2`` retunes the pilot too.

    With ``ignore_beyond_target`` (our amendment; the paper is silent), an echo whose range
    (from the hull) exceeds the distance from the robot's centre to its target is read as no
    echo: whatever the beam's direction, that surface is more than a hull radius beyond the
    target, so a robot standing on the target does not touch it. A wall behind the target is
    then not in the way; without this, a robot whose target lies 4.5 cm from a wall, as in the
    paper's tank, is turned away from it and never arrives.

    Args:
        pilot: the pilot's gains (``conf/pilot/default.yaml``).
        robot: the robot model (a config name, a dict of overrides, or a composed config).
        sonar: the sonar model; it must have four beams.
        ignore_beyond_target: read an echo farther than the target as no echo.

    Raises:
        ConfigError: for a bad robot or sonar value, or a sonar of other than four beams.
    """

    def __init__(
        self,
        pilot: dict[str, Any],
        robot: str | dict = "sur",
        sonar: str | dict = "us1000",
        ignore_beyond_target: bool = True,
    ):
        params = robot_from(robot)
        self.pilot = Pilot(params, **pilot)
        self.top_speed_m_s = params.top_speed_m_s
        self.hull_radius_m = params.radius_m
        sonar_params = sonar_from(sonar)
        require_four_beams(sonar_params, type(self).__name__)
        self.max_range = sonar_params.max_range_m
        key = "agent.ignore_beyond_target"
        self.ignore_beyond_target = Rule(bool).check(ignore_beyond_target, key)

    def sonar(self, obs: np.ndarray) -> list[float]:
        """The four readings the controller acts on (m), L1, L2, R1, R2."""
        readings = obs[contract.SONAR].tolist()
        if not self.ignore_beyond_target:
            return readings
        reach = float(obs[contract.DISTANCE])
        return [self.max_range if d > reach else d for d in readings]

    def sonar_many(self, obs: np.ndarray) -> np.ndarray:
        """``sonar`` for a batch of observations (n, 9) of robots configured like this one."""
        readings = np.asarray(obs[:, contract.SONAR], dtype=float)
        if not self.ignore_beyond_target:
            return readings
        reach = obs[:, contract.DISTANCE, None]
        return np.where(readings > reach, self.max_range, readings)

    def same_setup(self, other: GuidanceController) -> bool:
        """True when ``other`` senses and flies exactly like this controller."""
        return (
            type(other) is type(self)
            and other.pilot.constants == self.pilot.constants
            and (other.max_range, other.ignore_beyond_target)
            == (self.max_range, self.ignore_beyond_target)
        )
