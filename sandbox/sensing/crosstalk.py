"""Sonar cross-talk: a robot's beam hears another robot's ping as if it were its own echo.

Robots whose rangers share a frequency hear each other. Robot A's beam hears robot B's ping
when each transducer lies in the other's beam (inside the receiver's cone and inside the
sender's) and the ping arrives while A listens for its own echo: from A's ping time until
its farthest echo could return, 2 max_range / c. A ranger times the first return and halves
it, so a ping sent by B at ``dt`` after A's and travelling the distance d between the two
transducers reads as the range (c dt + d) / 2: with both pinging at once, half the distance.
The first return wins, the true echo or a phantom. When the robots ping is ``sonar.ping``:
``same`` (all at once), ``random`` (a phase per robot and episode, uniform over the period) or
``slots`` (robot i at i / n of the period: slots at least a listening window apart never
overlap, the usual mitigation). Assumptions: every beam of a robot pings at once; the water
between the transducers is clear (obstacles cast no acoustic shadow on a ping); the robots'
motion during a ping's millisecond of flight is neglected.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from sandbox.params import SonarParams


def ping_phases(params: SonarParams, robots: int, rng: np.random.Generator) -> np.ndarray:
    """Each robot's ping time within the period (s), by ``params.ping``."""
    if params.ping == "random":
        return rng.uniform(0.0, params.period_s, robots)
    if params.ping == "slots":
        return np.arange(robots) * (params.period_s / robots)
    return np.zeros(robots)


@njit(cache=True)
def phantoms(poses, mounts, half_aperture, hull_radius, phases, period, speed, max_range, readings):
    """Lower ``readings`` (n_robots, n_beams, m) to the range each beam reads from another
    robot's ping, where that is nearer than its echo (see the module docstring). The pings
    repeat every ``period`` (s), so a ping of the period before can arrive too."""
    n, beams = readings.shape
    cos_half = math.cos(half_aperture)
    window = 2.0 * max_range / speed
    for a in range(n):
        for ja in range(beams):
            axis_a = poses[a, 2] + mounts[ja]
            ca, sa = math.cos(axis_a), math.sin(axis_a)
            ax, ay = poses[a, 0] + hull_radius * ca, poses[a, 1] + hull_radius * sa
            for b in range(n):
                if b == a:
                    continue
                for jb in range(beams):
                    axis_b = poses[b, 2] + mounts[jb]
                    cb, sb = math.cos(axis_b), math.sin(axis_b)
                    dx = poses[b, 0] + hull_radius * cb - ax
                    dy = poses[b, 1] + hull_radius * sb - ay
                    d = math.hypot(dx, dy)
                    if d <= 0.0 or d > 2.0 * max_range:
                        continue
                    # the sender inside the receiver's cone, the receiver inside the sender's
                    if (dx * ca + dy * sa) < d * cos_half or -(dx * cb + dy * sb) < d * cos_half:
                        continue
                    lead = (phases[b] - phases[a]) % period  # B's ping after A's, in [0, period)
                    for arrival in (lead + d / speed, lead - period + d / speed):
                        if 0.0 <= arrival <= window:
                            heard = 0.5 * speed * arrival
                            if heard < readings[a, ja]:
                                readings[a, ja] = heard
