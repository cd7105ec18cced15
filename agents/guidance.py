"""Shared plumbing of the controllers that steer through the pilot."""

from __future__ import annotations

from typing import Any

import numpy as np

from agents.base import Controller
from agents.pilot import Pilot
from sandbox import contract
from sandbox.params import robot_from, sonar_from


class GuidanceController(Controller):
    """A controller that decides a heading change and a speed and lets the pilot fly them.

    ``robot`` and ``sonar`` name the models the pilot is tuned on and whose range means "no
    echo" (config names, dicts of overrides, or composed configs); the experiment entry points
    pass the condition's own, so ``robot.jet_thrust_n=0.2`` retunes the pilot too.

    With ``ignore_beyond_target`` (our amendment; the paper is silent), an echo from farther
    away than the target itself (hull-to-echo range plus the hull radius beyond the target
    distance) is read as no echo: a wall behind the target is not in the way, and without this
    a robot whose target lies 5 cm from a wall, as in the paper's tank, is turned away from it.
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
        self.hull_radius = params.radius_m
        self.max_range = sonar_from(sonar).max_range_m
        self.ignore_beyond_target = ignore_beyond_target

    def sonar(self, obs: np.ndarray) -> list[float]:
        """The four readings the controller acts on (m), L1, L2, R1, R2."""
        readings = obs[contract.SONAR].tolist()
        if not self.ignore_beyond_target:
            return readings
        reach = float(obs[contract.DISTANCE]) - self.hull_radius
        return [self.max_range if d > reach else d for d in readings]

    def sonar_many(self, obs: np.ndarray) -> np.ndarray:
        """``sonar`` for a batch of observations (n, 9) of robots configured like this one."""
        readings = np.asarray(obs[:, contract.SONAR], dtype=float)
        if not self.ignore_beyond_target:
            return readings
        reach = obs[:, contract.DISTANCE, None] - self.hull_radius
        return np.where(readings > reach, self.max_range, readings)

    def same_setup(self, other: GuidanceController) -> bool:
        """True when ``other`` senses and flies exactly like this controller."""
        return (
            type(other) is type(self)
            and np.array_equal(other.pilot.constants, self.pilot.constants)
            and (other.hull_radius, other.max_range, other.ignore_beyond_target)
            == (self.hull_radius, self.max_range, self.ignore_beyond_target)
        )
