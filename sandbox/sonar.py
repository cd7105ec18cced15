"""Four-beam ultrasonic ranging on the hull ring (Sec. 2.3 of the paper).

Each beam is a fan of rays across its aperture; it reads the distance from the hull ring to the
first echo of any of its rays, so an obstacle off the beam axis but inside the cone is seen.
An echo is lost when the surface is hit more obliquely than ``max_incidence_deg``. Readings are
clipped to [min_range, max_range] (max_range means no echo), carry seeded Gaussian noise and
dropouts, and are sampled every ``period_s`` and held in between, as a real ranger polled at
100 ms would be.
"""

from __future__ import annotations

import math

import numpy as np

from sandbox import raycast
from sandbox.params import SonarParams

BEAMS = ("L1", "L2", "R1", "R2")


class Sonar:
    """Samples, corrupts and holds the readings of every robot's beams."""

    def __init__(self, params: SonarParams, hull_radius_m: float, rng: np.random.Generator):
        self.params = params
        self.hull_radius = hull_radius_m
        self.rng = rng
        self.mounts = np.radians(np.asarray(params.mount_deg, dtype=float))
        half = math.radians(params.aperture_deg) / 2
        self.offsets = np.linspace(-half, half, params.rays) if params.rays > 1 else np.zeros(1)
        inc = params.max_incidence_deg
        self.cos_min = math.cos(math.radians(inc)) if inc is not None else -1.0
        self.readings = np.empty((0, len(self.mounts)))
        self._next_sample_s = 0.0

    def true_ranges(
        self, poses: np.ndarray, circles: np.ndarray, segments: np.ndarray
    ) -> np.ndarray:
        """Noise-free first-echo ranges, (n_robots, n_beams), in metres."""
        return raycast.sense(
            poses,
            self.mounts,
            self.offsets,
            self.hull_radius,
            circles,
            segments,
            self.params.max_range_m,
            self.cos_min,
        )

    def update(
        self, t_s: float, poses: np.ndarray, circles: np.ndarray, segments: np.ndarray
    ) -> np.ndarray:
        """Take a new sample if one is due at time ``t_s``; return the held readings."""
        if t_s + 1e-9 >= self._next_sample_s or self.readings.shape[0] != poses.shape[0]:
            self.readings = self._corrupt(self.true_ranges(poses, circles, segments))
            self._next_sample_s += self.params.period_s
            while self._next_sample_s <= t_s + 1e-9:
                self._next_sample_s += self.params.period_s
        return self.readings

    def _corrupt(self, ranges: np.ndarray) -> np.ndarray:
        p = self.params
        if p.noise_std_m == 0 and p.dropout_prob == 0:
            return np.maximum(ranges, p.min_range_m, out=ranges)
        echo = ranges < p.max_range_m
        if p.noise_std_m > 0:
            ranges = ranges + echo * self.rng.normal(0.0, p.noise_std_m, ranges.shape)
        if p.dropout_prob > 0:
            ranges = np.where(self.rng.random(ranges.shape) < p.dropout_prob, p.max_range_m, ranges)
        return np.clip(ranges, p.min_range_m, p.max_range_m)
