"""The pilot: guidance (a heading change and a speed) in, the env's jet action out.

Guidance controllers, the fuzzy planner and the basic switcher, say where to head and how fast;
the pilot flies that on the robot model of Eq. 8. A heading change theta asks for the yaw rate
``heading_gain_per_s * theta`` (capped at the jets' top rate); the yaw moment is the damping's
feedforward ``N_r r_d`` plus a proportional term that closes the rate loop in
``yaw_time_constant_s``. The speed loop does the same with the surge damping, and ramps the
speed down near the target so that a robot with a 0.16 m turning radius does not circle a
target of 5 cm tolerance.
"""

from __future__ import annotations

import numpy as np

from sandbox import contract
from sandbox.params import RobotParams


class Pilot:
    """Heading-rate and speed loops with the jets' limits."""

    def __init__(
        self,
        robot: RobotParams,
        heading_gain_per_s: float,
        yaw_time_constant_s: float,
        surge_time_constant_s: float,
        slow_radius_m: float,
        min_speed_fraction: float,
    ):
        self.robot = robot
        self.gain = heading_gain_per_s
        self.yaw_feedback = robot.yaw_inertia_kgm2 / yaw_time_constant_s
        self.surge_feedback = robot.surge_mass_kg / surge_time_constant_s
        self.slow_radius = slow_radius_m
        self.min_speed = min_speed_fraction
        self.top_rate = robot.top_yaw_rate_rad_s
        self.top_speed = robot.top_speed_m_s

    def command(self, theta_rad: float, speed_fraction: float, obs: np.ndarray) -> np.ndarray:
        """Action (surge, yaw fractions) that turns by ``theta_rad`` at ``speed_fraction``."""
        p = self.robot
        u, r = float(obs[contract.U]), float(obs[contract.R])
        rate = min(max(self.gain * theta_rad, -self.top_rate), self.top_rate)
        yaw = rate * (p.yaw_damping_nms + p.quadratic_yaw_damping_nms2 * abs(rate))
        yaw += self.yaw_feedback * (rate - r)
        distance = float(obs[contract.DISTANCE])
        if distance < self.slow_radius:
            speed_fraction *= max(self.min_speed, distance / self.slow_radius)
        speed = speed_fraction * self.top_speed
        surge = speed * (p.linear_damping_ns_per_m + p.quadratic_damping_ns2_per_m2 * abs(speed))
        surge += self.surge_feedback * (speed - u)
        return np.array(
            [min(max(surge / p.max_surge_n, -1.0), 1.0), min(max(yaw / p.max_yaw_nm, -1.0), 1.0)],
            dtype=np.float32,
        )
