"""The observation kernel: every robot's sonar, target and motion fields in one call.

It does in one compiled pass what a dozen small numpy operations would do, which matters for
an env step that should cost little more than the world step beneath it. The kernel computes
the sonar's beams, as ``Rig.readings`` holds them, then ``NAVIGATION``, and writes each value
to the column the env's layout gives its field (``columns``, passed in as data so that a
compiled, cached kernel never holds a stale layout; ``COLUMNS`` for the default sensors). The
other sensors' fields (``sandbox.sensing.sensors``) are copied in by the env after it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
from numba import njit

from sandbox import contract

NAVIGATION = tuple(field.name for field in contract.NAVIGATION)
"""What the kernel computes after the beams, in its order: the target's bearing and distance,
the body velocities u, v and the yaw rate."""
KERNEL_FIELDS = (*(field.name for field in contract.BEAMS), *NAVIGATION)
"""The kernel's values for the default four-beam sonar."""


def columns(index: Mapping[str, int], beams: Sequence[str]) -> np.ndarray:
    """Where the kernel writes each value: the column ``index`` gives each of the sonar's
    ``beams`` and each ``NAVIGATION`` field."""
    return np.array([index[name] for name in (*beams, *NAVIGATION)], dtype=np.int64)


COLUMNS = columns(contract.INDEX, KERNEL_FIELDS[: len(contract.BEAMS)])


@njit(cache=True)
def observe(states, targets, readings, low, high, columns, out):
    """Fill ``out`` (n, obs size) float32 from robot states (x, y, psi, vx, vy, r), targets
    and held sonar readings (n, beams): value k into column ``columns[k]``, clipped to that
    column's [low, high]."""
    beams = readings.shape[1]
    for i in range(states.shape[0]):
        x, y, psi, vx, vy, r = (
            states[i, 0],
            states[i, 1],
            states[i, 2],
            states[i, 3],
            states[i, 4],
            states[i, 5],
        )
        for k in range(beams):
            j = columns[k]
            out[i, j] = min(max(readings[i, k], low[j]), high[j])
        dx, dy = targets[i, 0] - x, targets[i, 1] - y
        alpha = math.atan2(dy, dx) - psi
        alpha = math.atan2(math.sin(alpha), math.cos(alpha))  # wrap to [-pi, pi]
        c, s = math.cos(psi), math.sin(psi)
        row = (alpha, math.hypot(dx, dy), c * vx + s * vy, c * vy - s * vx, r)
        for k in range(len(row)):
            j = columns[beams + k]
            out[i, j] = min(max(row[k], low[j]), high[j])
    return out
