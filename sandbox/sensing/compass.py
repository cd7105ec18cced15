"""A heading compass: each robot's heading psi as (cos psi, sin psi), with Gaussian noise.

The second sensor of ``sandbox.sensing.sensors`` and the example of adding one (this module and
``conf/sensor/compass.yaml``). The heading is read in the tank frame, counter-clockwise from
the +x axis, as the robot's pose holds it; its cosine and sine, rather than the angle, have no
jump at +-pi for a learning agent to stumble on. ``noise_std_rad`` perturbs the angle before
its cosine and sine are taken, drawn anew every control period from the compass's own stream,
so carrying a compass leaves every other reading as it was.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from sandbox.config.rules import ruled, validate
from sandbox.contract import Field
from sandbox.params import RobotParams


@dataclasses.dataclass(frozen=True)
class CompassParams:
    """The compass's noise; see ``conf/sensor/compass.yaml`` for the default."""

    noise_std_rad: float = ruled(ge=0, le=math.pi, unit="rad")

    def __post_init__(self) -> None:
        validate(self, "sensor.compass")


class Compass:
    """Reads every robot's heading (a ``sandbox.sensing.sensors.Sensor``)."""

    params_type = CompassParams
    fields = (
        Field("HEADING_COS", "cosine of the heading psi (CCW from the tank's +x)", "1", -1, 1, 1),
        Field("HEADING_SIN", "sine of the heading psi (CCW from the tank's +x)", "1", -1, 1, 1),
    )

    def __init__(self, params: CompassParams, robot: RobotParams, rng: np.random.Generator):
        self.params = params
        self.rng = rng
        self.values = np.empty((0, len(self.fields)))

    def refresh(self, world) -> None:
        """Read the headings of ``world``'s robots."""
        psi = world.poses[:, 2]
        if self.params.noise_std_rad > 0:
            psi = psi + self.rng.normal(0.0, self.params.noise_std_rad, psi.shape)
        self.values = np.column_stack([np.cos(psi), np.sin(psi)])
