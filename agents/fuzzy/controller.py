"""The fuzzy planner as a controller: sonar minima per side and the bearing in, jets out.

Two readings of the paper live here as options (``conf/reading/`` sets them together):

- ``speed_mode``, how the motion step S_a becomes a speed. ``proportional``: S_a / 6 of the
  cruise speed (open water then flies the VF centroid, about 80 % of it). ``normalised``: S_a
  over the open-water step (the step the rule base gives with nothing in range and the target
  ahead), so open water flies the cruise speed and nearer obstacles slow the robot in
  proportion. ``constant``: the cruise speed always; S_a is then read as a step length only.
  With ``replan_step_m`` (only with ``constant``) a decision holds until the robot has flown
  S_a x ``replan_step_m`` metres, as in the step-optimal planner of the paper's ref. [16]: the
  heading change still to make and the distance flown are integrated from the observed yaw
  rate and surge speed over ``control_period_s``; null (default) decides at every read.
- ``side_gate_m``, how far the side beams (L1 at +90 deg, R2 at -90 deg) count: an echo beyond
  the gate reads as no echo. None: the full sonar range; ``eq14``: Eq. 14's side safety
  distance (``guidance.safety_distances_m``, 0.249 m by default); or a number of metres.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from agents.base import valid_observation
from agents.fuzzy.inference import infer, infer_one
from agents.fuzzy.rulebase import STEP_HI, RuleBase
from agents.fuzzy.table import ResponseTable
from agents.guidance import CRUISE, GuidanceController, safety_distances_m
from sandbox import contract
from sandbox.config.rules import ConfigError

INFERENCES = ("exact", "table")
SPEED_MODES = ("proportional", "normalised", "constant")
SIDE_BEAMS = (0, 3)  # L1 and R2 among the readings L1, L2, R1, R2


class FuzzyController(GuidanceController):
    """The paper's Mamdani planner (Sec. 3.1) for one robot.

    d_left = min(L1, L2), d_right = min(R1, R2) and the target bearing alpha go through the rule
    base and give a heading change theta and a motion step S_a; the pilot flies theta at the
    speed that ``speed_mode`` makes of S_a (a fraction of top speed, at most ``cruise_speed``).
    The options are the readings of the paper's ambiguous passages (``docs/paper.md``); their
    defaults are ``reading=paper``'s, so ``agents.make("fuzzy")`` is the planner a sweep runs.

    Args:
        pilot: the pilot's gains (``conf/pilot/default.yaml``).
        table: rule table of ``conf/fuzzy/rules.yaml``: ``graded``, ``amended``, ``mirrored``
            or ``printed``.
        combine: ``nearest_side`` (the nearer side's table fires) or ``all_rules`` (one
            18-rule system).
        vz: how to read the printed "VZ": ``VS`` or ``stop``.
        tie: which table fires on equal readings: ``target`` (the side away from the target)
            or ``left``.
        inference: ``exact`` (compiled Mamdani) or ``table`` (the precomputed response table).
        speed_mode: how S_a becomes a speed: ``normalised``, ``proportional`` or ``constant``.
        cruise_speed: top of the speed range, a fraction of top speed in (0, 1].
        side_gate_m: how far the +-90 deg beams count: ``"eq14"`` (Eq. 14's side safety
            distance), ``None`` (the sonar's range) or a distance (m).
        turning_radius_m: R at top speed (Eq. 13-14), for ``side_gate_m="eq14"``.
        side_turn_deg: theta of Eq. 14, for ``side_gate_m="eq14"``.
        lag_m: distance run in one read interval, added to Eq. 14's distance.
        replan_step_m: with ``speed_mode="constant"``, hold each decision for S_a times this
            many metres; ``None`` decides at every read.
        control_period_s: the env's control period (s), to integrate motion between decisions.
        robot: the robot the pilot is tuned on (a config name or a dict of overrides).
        sonar: the sonar whose range means "no echo"; it must have four beams.
        ignore_beyond_target: read an echo farther than the target as no echo.

    Raises:
        ConfigError: for an unknown option, a value out of its range, or a sonar of other than
            four beams.
    """

    def __init__(
        self,
        pilot: dict[str, Any],
        table: str = "graded",
        combine: str = "nearest_side",
        vz: str = "VS",
        tie: str = "target",
        inference: str = "exact",
        speed_mode: str = "normalised",
        cruise_speed: float = 1.0,
        side_gate_m: float | str | None = "eq14",
        turning_radius_m: float = 0.158,
        side_turn_deg: float = 60.0,
        lag_m: float = 0.015,
        replan_step_m: float | None = None,
        control_period_s: float = 0.1,
        robot: str | dict = "sur",
        sonar: str | dict = "us1000",
        ignore_beyond_target: bool = True,
    ):
        super().__init__(pilot, robot, sonar, ignore_beyond_target)
        if inference not in INFERENCES:
            raise ConfigError(f"inference={inference!r} is unknown; choose one of {INFERENCES}")
        if speed_mode not in SPEED_MODES:
            raise ConfigError(f"speed_mode={speed_mode!r} is unknown; choose one of {SPEED_MODES}")
        cruise_speed = CRUISE.check(cruise_speed, "agent.cruise_speed")
        self.rules = RuleBase.from_yaml(table=table, combine=combine, vz=vz, tie=tie)
        self.table = ResponseTable.build(self.rules) if inference == "table" else None
        self.speed_mode, self.cruise_speed = speed_mode, cruise_speed
        self.open_water_step = infer_one(self.max_range, self.max_range, 0.0, self.rules)[1]
        eq14 = safety_distances_m(turning_radius_m, side_turn_deg, self.hull_radius_m, lag_m)[1]
        self.side_gate_m = _gate(side_gate_m, eq14, self.max_range)
        if replan_step_m is not None and (
            speed_mode != "constant" or not 0.0 < replan_step_m <= 1.0 or control_period_s <= 0
        ):
            raise ConfigError(
                f"replan_step_m={replan_step_m!r} needs speed_mode=constant, a step in (0, 1] m "
                f"and control_period_s > 0 (got {speed_mode!r}, {control_period_s!r})"
            )
        self.replan_step_m, self.period_s = replan_step_m, control_period_s
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        """Forget the decision held (``replan_step_m``)."""
        self._theta_left, self._step_left_m = 0.0, 0.0

    def speed_fraction(self, step: np.ndarray | float) -> np.ndarray | float:
        """The speed (fraction of top speed) at which to fly a motion step S_a."""
        if self.speed_mode == "constant":
            return self.cruise_speed + 0.0 * np.asarray(step, dtype=float)
        top_step = self.rules.bounds[STEP_HI]  # 6, the universe's end
        per_step = 1.0 / (top_step if self.speed_mode == "proportional" else self.open_water_step)
        return np.minimum(self.cruise_speed, self.cruise_speed * per_step * np.asarray(step))

    def gated(self, readings: np.ndarray) -> np.ndarray:
        """Readings (..., 4) with side-beam echoes beyond ``side_gate_m`` read as no echo."""
        readings = np.array(readings, dtype=float)
        if self.side_gate_m is not None:
            side = readings[..., SIDE_BEAMS]
            readings[..., SIDE_BEAMS] = np.where(side > self.side_gate_m, self.max_range, side)
        return readings

    def decide(self, obs: np.ndarray) -> tuple[float, float]:
        """(theta_rad, S_a) for one observation."""
        l1, l2, r1, r2 = self.gated(self.sonar(obs)).tolist()
        d_left, d_right = min(l1, l2), min(r1, r2)
        alpha = float(obs[contract.ALPHA])
        if self.table is not None:
            return self.table.infer_one(d_left, d_right, alpha)
        return infer_one(d_left, d_right, alpha, self.rules)

    def act(self, observation: np.ndarray) -> np.ndarray:
        """Infer theta and S_a and let the pilot fly them."""
        observation = valid_observation(observation)
        if self.replan_step_m is not None:
            return self._act_held(observation)
        theta, step = self.decide(observation)
        return self.pilot.command(theta, float(self.speed_fraction(step)), observation)

    def _act_held(self, obs: np.ndarray) -> np.ndarray:
        """Fly the held decision's remaining turn; decide anew once its step is flown."""
        self._theta_left -= float(obs[contract.R]) * self.period_s
        self._step_left_m -= max(float(obs[contract.U]), 0.0) * self.period_s
        if self._step_left_m <= 0.0:
            self._theta_left, step = self.decide(obs)
            self._step_left_m = step * self.replan_step_m
        return self.pilot.command(self._theta_left, self.cruise_speed, obs)

    def same_plan(self, other: FuzzyController) -> bool:
        """True when ``other`` decides exactly like this controller, by exact inference."""
        return (
            self.same_setup(other)
            and other.rules is self.rules
            and other.table is None
            and other.replan_step_m is None
            and (other.speed_mode, other.cruise_speed, other.side_gate_m)
            == (self.speed_mode, self.cruise_speed, self.side_gate_m)
        )

    @classmethod
    def act_many(
        cls, controllers: Sequence[FuzzyController], observations: np.ndarray
    ) -> np.ndarray:
        """One batched inference and one batched pilot call for robots configured alike."""
        first = controllers[0]
        if not all(first.same_plan(c) for c in controllers):
            return super().act_many(controllers, observations)
        obs = np.asarray(observations)
        readings = first.gated(first.sonar_many(obs))
        d_left = readings[:, :2].min(axis=1)
        d_right = readings[:, 2:].min(axis=1)
        theta, step = infer(d_left, d_right, obs[:, contract.ALPHA], first.rules)
        return first.pilot.command_many(theta, first.speed_fraction(step), obs)


def _gate(value: float | str | None, eq14_m: float, max_range_m: float) -> float | None:
    """``side_gate_m`` as metres (None: off), checked."""
    if value is None:
        return None
    if value == "eq14":
        return eq14_m
    if (
        isinstance(value, bool)
        or not isinstance(value, int | float)
        or not 0 < value <= max_range_m
    ):
        raise ConfigError(
            f"side_gate_m={value!r} must be null, 'eq14' or a distance in (0, {max_range_m:g}] m"
        )
    return float(value)
