"""Ultrasonic ranging on the hull ring (Sec. 2.3 of the paper): the first sensor of
``sandbox.sensing.sensors``, carried by every robot.

Each beam is a fan of rays across its aperture; it reads the distance from the hull ring to the
first echo of any of its rays, so an obstacle off the beam axis but inside the cone is seen.
An echo is lost when the surface is hit more obliquely than ``max_incidence_deg``. Readings are
clipped to [min_range, max_range] (max_range means no echo), carry seeded Gaussian noise and
dropouts, and are sampled every ``period_s`` and held in between, as a real ranger polled at
100 ms would be.

The paper's sonar has four beams, and so does the default (``conf/sonar/us1000.yaml``): they
are the contract's L1, L2, R1, R2 at observation indices 0-3. A sonar of any other number of
beams reads one field per beam, B1..Bn in ``mount_deg`` order, at indices 0..n-1; the target
and motion fields follow them, so they move with n, and the env's ``observation_fields`` names
every index. The controllers written for the four beams refuse such a sonar
(``require_four_beams``).
"""

from __future__ import annotations

import math

import numpy as np

from sandbox import contract
from sandbox.config.rules import ConfigError, show
from sandbox.params import RobotParams, SonarParams
from sandbox.sensing import raycast
from sandbox.sensing.crosstalk import phantoms, ping_phases


def beam_fields(params: SonarParams) -> tuple[contract.Field, ...]:
    """The observation fields of a sonar: the contract's four, or one per beam, B1..Bn."""
    if len(params.mount_deg) == len(contract.BEAMS):
        return contract.BEAMS
    beam = contract.BEAMS[0]  # every beam's unit, bounds and scale
    return tuple(
        beam._replace(name=f"B{k + 1}", meaning=f"sonar beam {k + 1} ({mount:+g} deg from the bow)")
        for k, mount in enumerate(params.mount_deg)
    )


def require_four_beams(params: SonarParams, who: str) -> None:
    """A one-line ``ConfigError`` unless the sonar has the contract's four beams, for ``who``,
    a controller that reads them as L1, L2, R1, R2."""
    if len(params.mount_deg) != len(contract.BEAMS):
        raise ConfigError(
            f"sonar.mount_deg={show(list(params.mount_deg))} gives {len(params.mount_deg)} "
            f"beam(s); {who} reads four (L1, L2, R1, R2)"
        )


class Sonar:
    """Samples, corrupts and holds the readings of every robot's beams (a ``Sensor``)."""

    params_type = SonarParams

    def __init__(self, params: SonarParams, robot: RobotParams, rng: np.random.Generator):
        self.params = params
        self.fields = beam_fields(params)
        self.hull_radius = robot.radius_m
        self.rng = rng
        self.mounts = np.radians(np.asarray(params.mount_deg, dtype=float))
        half = math.radians(params.aperture_deg) / 2
        self.offsets = np.linspace(-half, half, params.rays) if params.rays > 1 else np.zeros(1)
        inc = params.max_incidence_deg
        self.cos_min = math.cos(math.radians(inc)) if inc is not None else -1.0
        self.readings = np.empty((0, len(self.mounts)))
        self._next_sample_s = 0.0
        self._phases: np.ndarray | None = None  # each robot's ping time, with cross-talk

    @property
    def values(self) -> np.ndarray:
        """The held readings, (n_robots, n_beams) metres: the ``Sensor`` view."""
        return self.readings

    def refresh(self, world) -> None:
        """Sample the beams in ``world`` if a sample is due (``Sensor.refresh``)."""
        self.update(world.time_s, world.poses, world.circles, world.segments)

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
            ranges = self.true_ranges(poses, circles, segments)
            if self.params.crosstalk:
                self._hear_others(poses, ranges)
            self.readings = self._corrupt(ranges)
            self._next_sample_s += self.params.period_s
            while self._next_sample_s <= t_s + 1e-9:
                self._next_sample_s += self.params.period_s
        return self.readings

    def _hear_others(self, poses: np.ndarray, ranges: np.ndarray) -> None:
        """Lower ``ranges`` to the other robots' pings each beam hears (``crosstalk``)."""
        p = self.params
        if self._phases is None or len(self._phases) != len(poses):
            self._phases = ping_phases(p, len(poses), self.rng)
        half = math.radians(p.aperture_deg) / 2
        phantoms(
            poses, self.mounts, half, self.hull_radius, self._phases, p.period_s,
            p.sound_speed_m_s, p.max_range_m, ranges,
        )  # fmt: skip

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
