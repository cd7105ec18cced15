"""Motion scripts for moving obstacles: each says, once per control period, how fast to move.

Moving obstacles are pymunk kinematic bodies: they follow their script whatever they touch,
push the robots they hit, and are seen by every sonar. Kinematic bodies do not collide with
static ones, so a script handles the tank walls itself; it ignores static obstacles, and a
scenario keeps the paths of its movers clear of them.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

from sandbox.config.rules import ConfigError

Bounds = tuple[float, float, float, float]


@dataclasses.dataclass
class Line:
    """Straight line at ``speed_m_s`` along ``heading_rad``; at a wall it reflects or stops."""

    speed_m_s: float
    heading_rad: float
    at_wall: str = "reflect"  # "reflect" | "stop"
    delay_s: float = 0.0  # stays still until this time

    def __post_init__(self) -> None:
        if self.at_wall not in ("reflect", "stop"):
            raise ConfigError(f"at_wall={self.at_wall!r} must be 'reflect' or 'stop'")
        self._vx = self.speed_m_s * math.cos(self.heading_rad)
        self._vy = self.speed_m_s * math.sin(self.heading_rad)

    def velocity(
        self, t: float, x: float, y: float, radius: float, bounds: Bounds, period_s: float
    ) -> tuple[float, float]:
        """Velocity (m/s) for the next ``period_s`` of a hull of ``radius`` (m) at (x, y) m."""
        if t < self.delay_s:
            return 0.0, 0.0
        xmin, ymin, xmax, ymax = bounds
        nx, ny = x + self._vx * period_s, y + self._vy * period_s
        hit_x = (nx - radius < xmin and self._vx < 0) or (nx + radius > xmax and self._vx > 0)
        hit_y = (ny - radius < ymin and self._vy < 0) or (ny + radius > ymax and self._vy > 0)
        if (hit_x or hit_y) and self.at_wall == "stop":
            self._vx = self._vy = 0.0
        if hit_x:
            self._vx = -self._vx
        if hit_y:
            self._vy = -self._vy
        return self._vx, self._vy


@dataclasses.dataclass
class Waypoints:
    """Visits ``points`` in order at ``speed_m_s``; a closed loop, so two points shuttle."""

    points: Sequence[tuple[float, float]]
    speed_m_s: float
    delay_s: float = 0.0

    def __post_init__(self) -> None:
        if len(self.points) < 2:
            raise ConfigError(f"waypoints={list(self.points)} needs at least two points")
        self._next = 1

    def velocity(
        self, t: float, x: float, y: float, radius: float, bounds: Bounds, period_s: float
    ) -> tuple[float, float]:
        """Velocity (m/s) towards the next waypoint, never overshooting it within a period."""
        if t < self.delay_s or self.speed_m_s == 0:
            return 0.0, 0.0
        gx, gy = self.points[self._next]
        dist = math.hypot(gx - x, gy - y)
        if dist < 1e-9 or dist <= 0.5 * self.speed_m_s * period_s:
            self._next = (self._next + 1) % len(self.points)
            gx, gy = self.points[self._next]
            dist = math.hypot(gx - x, gy - y)
        # Never overshoot the waypoint within one period.
        speed = min(self.speed_m_s, dist / period_s)
        return speed * (gx - x) / max(dist, 1e-12), speed * (gy - y) / max(dist, 1e-12)


Script = Line | Waypoints


def make_script(kind: str, speed_m_s: float, **params) -> Script:
    """A script by name: ``line`` (heading_deg, at_wall), ``shuttle`` (a, b), ``loop`` (points);
    every kind also takes ``delay_s``."""
    if speed_m_s < 0:
        raise ConfigError(f"obstacle_speed={speed_m_s} must be >= 0 (m/s)")
    allowed = {"line": {"heading_deg", "at_wall"}, "shuttle": {"a", "b"}, "loop": {"points"}}
    if kind not in allowed:
        raise ConfigError(f"motion={kind!r} is unknown; choose one of {sorted(allowed)}")
    unknown = sorted(set(params) - allowed[kind] - {"delay_s"})
    if unknown:
        raise ConfigError(
            f"motion {kind!r}: unknown key(s) {unknown}; allowed: "
            f"{sorted(allowed[kind] | {'delay_s'})}"
        )
    delay = float(params.get("delay_s", 0.0))
    if kind == "line":
        heading = math.radians(float(params.get("heading_deg", 0.0)))
        return Line(speed_m_s, heading, params.get("at_wall", "reflect"), delay)
    if kind == "shuttle":
        return Waypoints([tuple(params["a"]), tuple(params["b"])], speed_m_s, delay)
    return Waypoints([tuple(p) for p in params["points"]], speed_m_s, delay)
