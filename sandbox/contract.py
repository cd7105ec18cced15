"""The observation and action layout every controller relies on. Add fields, never reorder.

``OBSERVATION`` declares each observation index once: its name, meaning, unit, bounds and the
physical scale ``normalize_obs`` divides it by. The env's observation space, its clipping
bounds, its normalisation and the observation kernel's column order (``sandbox.sensing.observe``)
are all built from it, and a test checks the env docstring's table against it. That is the
observation of the default sensors; other sensors add their own fields after index 8
(``sandbox.sensing.sensors``). A bound or scale is a number or the name of a quantity the env knows
only once it is built (``QUANTITIES``), optionally negated with a leading ``-``.

Action (float32 in [-1, 1], one row per robot): SURGE, the surge force X as a fraction of its
limit (forward > 0), and YAW, the yaw moment N as a fraction of its limit (CCW, i.e. turning
left, > 0).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import NamedTuple


class Field(NamedTuple):
    """One observation index: ``low`` and ``high`` clip it, ``scale`` normalises it."""

    name: str
    meaning: str
    unit: str
    low: float | str
    high: float | str
    scale: float | str


QUANTITIES = {
    "max_range": "the sonar's max range (m); a reading of it means no echo",
    "diagonal": "the tank's diagonal (m)",
    "speed_bound": "the bound on u and v (m/s), ten times the robot's top speed",
    "yaw_rate_bound": "the bound on r (rad/s)",
    "top_speed": "the robot's top speed (m/s)",
    "top_yaw_rate": "the robot's top yaw rate (rad/s)",
}
"""The env's quantities a bound or scale may name."""

_RANGE = ("m", 0.0, "max_range", "max_range")
_SPEED = ("m/s", "-speed_bound", "speed_bound", "top_speed")
OBSERVATION = (
    Field("L1", "left sonar (+90 deg from the bow)", *_RANGE),
    Field("L2", "front-left sonar (+30 deg)", *_RANGE),
    Field("R1", "front-right sonar (-30 deg)", *_RANGE),
    Field("R2", "right sonar (-90 deg)", *_RANGE),
    Field("ALPHA", "target bearing from the bow, left > 0", "rad", -math.pi, math.pi, math.pi),
    Field("DISTANCE", "centre to target distance", "m", 0.0, "diagonal", "diagonal"),
    Field("U", "surge velocity over ground, body frame", *_SPEED),
    Field("V", "sway velocity over ground, body frame (left > 0)", *_SPEED),
    Field(
        "R", "yaw rate, CCW positive", "rad/s", "-yaw_rate_bound", "yaw_rate_bound", "top_yaw_rate"
    ),
)
"""Every observation index, in order."""

INDEX = {field.name: k for k, field in enumerate(OBSERVATION)}
L1, L2, R1, R2 = INDEX["L1"], INDEX["L2"], INDEX["R1"], INDEX["R2"]
ALPHA, DISTANCE, U, V, R = INDEX["ALPHA"], INDEX["DISTANCE"], INDEX["U"], INDEX["V"], INDEX["R"]
OBS_SIZE = len(OBSERVATION)
SONAR = slice(L1, R2 + 1)
BEAMS = OBSERVATION[SONAR]
"""The default four-beam sonar's fields; a sonar of another beam count names its own."""
NAVIGATION = OBSERVATION[ALPHA:]
"""What follows the sonar's beams whatever the sensors: the target and the robot's motion."""

SURGE, YAW = 0, 1
ACT_SIZE = 2


def resolve(value: float | str, quantities: Mapping[str, float]) -> float:
    """A bound or scale as a number: itself, or the named quantity (negated after a ``-``)."""
    if not isinstance(value, str):
        return float(value)
    sign, name = (-1.0, value[1:]) if value.startswith("-") else (1.0, value)
    return sign * float(quantities[name])


def bounds(
    quantities: Mapping[str, float], fields: Sequence[Field] = OBSERVATION
) -> tuple[list[float], list[float], list[float]]:
    """Every field's (low, high, scale), each a list in the order of ``fields`` (the default
    observation, or an env's ``observation_fields``), for the env's ``quantities`` (a value for
    each name in ``QUANTITIES``)."""
    missing = set(QUANTITIES) - set(quantities)
    if missing:
        raise KeyError(f"quantities lack {sorted(missing)}")
    low = [resolve(f.low, quantities) for f in fields]
    high = [resolve(f.high, quantities) for f in fields]
    return low, high, [resolve(f.scale, quantities) for f in fields]
