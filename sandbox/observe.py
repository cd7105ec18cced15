"""The observation kernel: every robot's observation row (``sandbox.contract``) in one call.

It does in one compiled pass what a dozen small numpy operations would do, which matters for
an env step that should cost little more than the world step beneath it. The kernel computes
``KERNEL_FIELDS`` in its own order and writes each to the column ``sandbox.contract`` gives
that name (``COLUMNS``, passed in as data so that a compiled, cached kernel never holds a stale
layout).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from sandbox import contract

KERNEL_FIELDS = ("L1", "L2", "R1", "R2", "ALPHA", "DISTANCE", "U", "V", "R")
"""The kernel's values in the order it computes them: the sonar's beams as ``World.readings``
holds them, the target's bearing and distance, the body velocities u, v and the yaw rate."""
COLUMNS = np.array([contract.INDEX[name] for name in KERNEL_FIELDS], dtype=np.int64)


@njit(cache=True)
def observe(states, targets, readings, low, high, columns, out):
    """Fill ``out`` (n, obs size) float32 from robot states (x, y, psi, vx, vy, r), targets
    and held sonar readings, value k into column ``columns[k]``, clipped to that column's
    [low, high]."""
    for i in range(states.shape[0]):
        x, y, psi, vx, vy, r = (
            states[i, 0],
            states[i, 1],
            states[i, 2],
            states[i, 3],
            states[i, 4],
            states[i, 5],
        )
        dx, dy = targets[i, 0] - x, targets[i, 1] - y
        alpha = math.atan2(dy, dx) - psi
        alpha = math.atan2(math.sin(alpha), math.cos(alpha))  # wrap to [-pi, pi]
        c, s = math.cos(psi), math.sin(psi)
        row = (
            readings[i, 0],
            readings[i, 1],
            readings[i, 2],
            readings[i, 3],
            alpha,
            math.hypot(dx, dy),
            c * vx + s * vy,
            c * vy - s * vx,
            r,
        )
        for k in range(columns.shape[0]):
            j = columns[k]
            out[i, j] = min(max(row[k], low[j]), high[j])
    return out
