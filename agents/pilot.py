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

from typing import NamedTuple

import numpy as np
from numba import njit

from sandbox import contract
from sandbox.config.rules import Rule, checked
from sandbox.params import RobotParams


class Constants(NamedTuple):
    """The pilot's gains and the robot's limits, in SI units, as the kernel reads them."""

    gain: float  # heading gain (1/s): yaw rate asked per radian of heading change
    top_rate: float  # the jets' top yaw rate (rad/s)
    yaw_lin: float  # linear yaw damping N_r (N m s)
    yaw_quad: float  # quadratic yaw damping (N m s^2)
    yaw_fb: float  # yaw-rate loop gain, inertia over its time constant (N m s)
    slow_radius: float  # distance to the target where the speed ramp starts (m)
    min_speed: float  # the ramp's floor, fraction of the asked speed
    top_speed: float  # the robot's top speed (m/s)
    lin: float  # linear surge damping (N s/m)
    quad: float  # quadratic surge damping (N s^2/m^2)
    surge_fb: float  # surge loop gain, mass over its time constant (N s/m)
    max_surge: float  # the jets' largest surge force (N)
    max_yaw: float  # the jets' largest yaw moment (N m)


@njit(cache=True)
def _fly(theta, speed_fraction, u, r, distance, k):
    """(surge, yaw) fractions for one robot; ``k`` holds the pilot's ``Constants``."""
    rate = min(max(k.gain * theta, -k.top_rate), k.top_rate)
    yaw = rate * (k.yaw_lin + k.yaw_quad * abs(rate)) + k.yaw_fb * (rate - r)
    if distance < k.slow_radius:
        speed_fraction *= max(k.min_speed, distance / k.slow_radius)
    speed = speed_fraction * k.top_speed
    surge = speed * (k.lin + k.quad * abs(speed)) + k.surge_fb * (speed - u)
    return min(max(surge / k.max_surge, -1.0), 1.0), min(max(yaw / k.max_yaw, -1.0), 1.0)


U, R, DISTANCE = contract.U, contract.R, contract.DISTANCE  # compile-time constants for numba


@njit(cache=True)
def _fly_many(theta, speed_fraction, obs, k, out):
    for i in range(obs.shape[0]):
        out[i, 0], out[i, 1] = _fly(
            theta[i], speed_fraction[i], obs[i, U], obs[i, R], obs[i, DISTANCE], k
        )
    return out


GAINS = {
    "heading_gain_per_s": Rule(gt=0, le=1000, unit="rad/s per rad"),
    "yaw_time_constant_s": Rule(gt=0, le=100, unit="s"),
    "surge_time_constant_s": Rule(gt=0, le=100, unit="s"),
    "slow_radius_m": Rule(ge=0, le=100, unit="m"),
    "min_speed_fraction": Rule(ge=0, le=1, unit="of top speed"),
}
"""What each of the pilot's gains (``conf/pilot/default.yaml``) may be."""


class Pilot:
    """Heading-rate and speed loops with the jets' limits; every gain checked (``GAINS``)."""

    def __init__(
        self,
        robot: RobotParams,
        heading_gain_per_s: float,
        yaw_time_constant_s: float,
        surge_time_constant_s: float,
        slow_radius_m: float,
        min_speed_fraction: float,
    ):
        (
            heading_gain_per_s,
            yaw_time_constant_s,
            surge_time_constant_s,
            slow_radius_m,
            min_speed_fraction,
        ) = checked(
            GAINS,
            "agent.pilot",
            heading_gain_per_s=heading_gain_per_s,
            yaw_time_constant_s=yaw_time_constant_s,
            surge_time_constant_s=surge_time_constant_s,
            slow_radius_m=slow_radius_m,
            min_speed_fraction=min_speed_fraction,
        )
        constants = Constants(
            gain=heading_gain_per_s,
            top_rate=robot.top_yaw_rate_rad_s,
            yaw_lin=robot.yaw_damping_nms,
            yaw_quad=robot.quadratic_yaw_damping_nms2,
            yaw_fb=robot.yaw_inertia_kgm2 / yaw_time_constant_s,
            slow_radius=slow_radius_m,
            min_speed=min_speed_fraction,
            top_speed=robot.top_speed_m_s,
            lin=robot.linear_damping_ns_per_m,
            quad=robot.quadratic_damping_ns2_per_m2,
            surge_fb=robot.surge_mass_kg / surge_time_constant_s,
            max_surge=robot.max_surge_n,
            max_yaw=robot.max_yaw_nm,
        )
        self.constants = Constants(*map(float, constants))  # one numba type for every pilot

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
