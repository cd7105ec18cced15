"""A Doppler velocity log: each robot's velocity through the water, surge and sway in its own
frame, with Gaussian noise and dropouts.

A DVL measures the water's Doppler shift along its beams, so it reads the robot's motion
relative to the water (water-track), not over the ground: in a current the two differ by the
water's own velocity at the robot, which the observation's U and V (indices 6-7, over the
ground) and this sensor's DVL_U and DVL_V together reveal. ``noise_std_m_s`` perturbs each
component; with probability ``dropout_prob`` a reading is lost (no return: both components read
0 and DVL_VALID reads 0), each drawn anew every control period from the DVL's own stream.
Carry it with ``sensor=[sonar,dvl]`` (``conf/sensor/dvl.yaml``).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from sandbox.config.rules import ruled, validate
from sandbox.contract import Field
from sandbox.params import RobotParams


@dataclasses.dataclass(frozen=True)
class DVLParams:
    """The DVL's noise and dropouts; see ``conf/sensor/dvl.yaml`` for the defaults."""

    noise_std_m_s: float = ruled(ge=0, le=1, unit="m/s")
    dropout_prob: float = ruled(ge=0, lt=1)

    def __post_init__(self) -> None:
        validate(self, "sensor.dvl")


_SPEED = ("m/s", "-speed_bound", "speed_bound", "top_speed")


class DVL:
    """Reads every robot's velocity through the water (a ``sandbox.sensing.sensors.Sensor``)."""

    params_type = DVLParams
    fields = (
        Field("DVL_U", "surge velocity through the water (forward > 0)", *_SPEED),
        Field("DVL_V", "sway velocity through the water (left > 0)", *_SPEED),
        Field("DVL_VALID", "1 when the DVL has a return, 0 on a dropout", "1", 0, 1, 1),
    )

    def __init__(self, params: DVLParams, robot: RobotParams, rng: np.random.Generator):
        self.params = params
        self.rng = rng
        self.values = np.empty((0, len(self.fields)))

    def refresh(self, world) -> None:
        """Read ``world``'s robots' velocities relative to the water at their centres."""
        psi = world.poses[:, 2]
        relative = world.robot_states[:, 3:5] - world.water[:, :2]
        c, s = np.cos(psi), np.sin(psi)
        u = c * relative[:, 0] + s * relative[:, 1]
        v = -s * relative[:, 0] + c * relative[:, 1]
        p = self.params
        if p.noise_std_m_s > 0:
            u = u + self.rng.normal(0.0, p.noise_std_m_s, u.shape)
            v = v + self.rng.normal(0.0, p.noise_std_m_s, v.shape)
        valid = np.ones_like(u)
        if p.dropout_prob > 0:
            valid = (self.rng.random(u.shape) >= p.dropout_prob).astype(float)
        self.values = np.column_stack([u * valid, v * valid, valid])
