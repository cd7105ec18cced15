"""The pilot: guidance (a heading change and a speed) in, the env's jet action out.

Guidance controllers, the fuzzy planner and the basic switcher, say where to head and how fast;
the pilot flies that on the robot model of Eq. 8. A heading change theta asks for the yaw rate
``heading_gain_per_s * theta`` (capped at the jets' top rate); the yaw moment is the damping's
feedforward ``N_r r_d`` plus a proportional term that closes the rate loop in
``yaw_time_constant_s``. The speed loop does the same with the surge damping, and ramps the
speed down near the target so that a robot with a 0.16 m turning radius does not circle a
target of 5 cm tolerance. One compiled kernel serves one robot and a batch alike.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from sandbox import contract
from sandbox.params import RobotParams


@njit(cache=True)
def _fly(theta, speed_fraction, u, r, distance, k):
    """(surge, yaw) fractions for one robot; ``k`` holds the pilot's constants."""
    gain, top_rate, yaw_lin, yaw_quad, yaw_fb = k[0], k[1], k[2], k[3], k[4]
    slow_radius, min_speed, top_speed, lin, quad = k[5], k[6], k[7], k[8], k[9]
    surge_fb, max_surge, max_yaw = k[10], k[11], k[12]
    rate = min(max(gain * theta, -top_rate), top_rate)
    yaw = rate * (yaw_lin + yaw_quad * abs(rate)) + yaw_fb * (rate - r)
    if distance < slow_radius:
        speed_fraction *= max(min_speed, distance / slow_radius)
    speed = speed_fraction * top_speed
    surge = speed * (lin + quad * abs(speed)) + surge_fb * (speed - u)
    return min(max(surge / max_surge, -1.0), 1.0), min(max(yaw / max_yaw, -1.0), 1.0)


U, R, DISTANCE = contract.U, contract.R, contract.DISTANCE  # compile-time constants for numba


@njit(cache=True)
def _fly_many(theta, speed_fraction, obs, k, out):
    for i in range(obs.shape[0]):
        out[i, 0], out[i, 1] = _fly(
            theta[i], speed_fraction[i], obs[i, U], obs[i, R], obs[i, DISTANCE], k
        )
    return out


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
        self.gain = heading_gain_per_s
        self.constants = np.array(
            [
                heading_gain_per_s,
                robot.top_yaw_rate_rad_s,
                robot.yaw_damping_nms,
                robot.quadratic_yaw_damping_nms2,
                robot.yaw_inertia_kgm2 / yaw_time_constant_s,
                slow_radius_m,
                min_speed_fraction,
                robot.top_speed_m_s,
                robot.linear_damping_ns_per_m,
                robot.quadratic_damping_ns2_per_m2,
                robot.surge_mass_kg / surge_time_constant_s,
                robot.max_surge_n,
                robot.max_yaw_nm,
            ]
        )

    def command(self, theta_rad: float, speed_fraction: float, obs: np.ndarray) -> np.ndarray:
        """Action (surge, yaw fractions) that turns by ``theta_rad`` at ``speed_fraction``."""
        surge, yaw = _fly(
            float(theta_rad),
            float(speed_fraction),
            float(obs[contract.U]),
            float(obs[contract.R]),
            float(obs[contract.DISTANCE]),
            self.constants,
        )
        return np.array([surge, yaw], dtype=np.float32)

    def command_many(
        self, theta_rad: np.ndarray, speed_fraction: np.ndarray, obs: np.ndarray
    ) -> np.ndarray:
        """Actions (n, 2) for n robots flown by pilots with this pilot's constants."""
        out = np.empty((obs.shape[0], 2), dtype=np.float32)
        return _fly_many(
            np.asarray(theta_rad, dtype=float),
            np.asarray(speed_fraction, float),
            np.asarray(obs, dtype=float),
            self.constants,
            out,
        )
