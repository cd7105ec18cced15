"""The observation kernel: every robot's observation row (``sandbox.contract``) in one call.

It does in one compiled pass what a dozen small numpy operations would do, which matters for
an env step that should cost little more than the world step beneath it.
"""

from __future__ import annotations

import math

from numba import njit


@njit(cache=True)
def observe(states, targets, readings, low, high, out):
    """Fill ``out`` (n, 9) float32 from robot states (x, y, psi, vx, vy, r), targets and held
    sonar readings; values are clipped to [low, high]."""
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
        for k in range(9):
            out[i, k] = min(max(row[k], low[k]), high[k])
    return out
