"""The fuzzy planner as a controller: sonar minima per side and the bearing in, jets out."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from agents.fuzzy.inference import infer, infer_one
from agents.fuzzy.rulebase import RuleBase
from agents.fuzzy.table import ResponseTable
from agents.guidance import GuidanceController
from sandbox import contract
from sandbox.params import ConfigError

INFERENCES = ("exact", "table")


class FuzzyController(GuidanceController):
    """d_left = min(L1, L2), d_right = min(R1, R2) and alpha through the Mamdani rule base give
    a heading change theta and a motion step S_a; the pilot flies theta at S_a x
    ``speed_per_step`` of the top speed."""

    def __init__(
        self,
        pilot: dict[str, Any],
        table: str = "graded",
        combine: str = "nearest_side",
        vz: str = "VS",
        inference: str = "exact",
        speed_per_step: float = 1 / 6,
        robot: str | dict = "sur",
        sonar: str | dict = "us1000",
        ignore_beyond_target: bool = True,
    ):
        super().__init__(pilot, robot, sonar, ignore_beyond_target)
        if inference not in INFERENCES:
            raise ConfigError(f"inference={inference!r} is unknown; choose one of {INFERENCES}")
        self.rules = RuleBase.from_yaml(table=table, combine=combine, vz=vz)
        self.table = ResponseTable.build(self.rules) if inference == "table" else None
        self.speed_per_step = speed_per_step

    def decide(self, obs: np.ndarray) -> tuple[float, float]:
        """(theta_rad, S_a) for one observation."""
        l1, l2, r1, r2 = self.sonar(obs)
        d_left, d_right = min(l1, l2), min(r1, r2)
        alpha = float(obs[contract.ALPHA])
        if self.table is not None:
            return self.table.infer_one(d_left, d_right, alpha)
        return infer_one(d_left, d_right, alpha, self.rules)

    def act(self, observation: np.ndarray) -> np.ndarray:
        """Infer theta and S_a and let the pilot fly them."""
        theta, step = self.decide(observation)
        return self.pilot.command(theta, step * self.speed_per_step, observation)

    @classmethod
    def act_many(
        cls, controllers: Sequence[FuzzyController], observations: np.ndarray
    ) -> np.ndarray:
        """One batched inference and one batched pilot call for robots configured alike."""
        first = controllers[0]
        alike = all(
            first.same_setup(c)
            and c.rules is first.rules
            and c.table is None
            and c.speed_per_step == first.speed_per_step
            for c in controllers
        )
        if not alike:
            return super().act_many(controllers, observations)
        obs = np.asarray(observations)
        readings = first.sonar_many(obs)
        d_left = readings[:, :2].min(axis=1)
        d_right = readings[:, 2:].min(axis=1)
        theta, step = infer(d_left, d_right, obs[:, contract.ALPHA], first.rules)
        return first.pilot.command_many(theta, step * first.speed_per_step, obs)
