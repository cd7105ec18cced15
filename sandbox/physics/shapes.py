"""Static obstacle shapes: circles and rotated rectangles, with the geometry the world needs."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from sandbox.config.rules import ConfigError, Rule


@dataclasses.dataclass(frozen=True)
class Circle:
    """A round obstacle (a pillar, a rock) of radius ``r`` metres centred at (x, y)."""

    x: float
    y: float
    r: float

    @property
    def bounding_radius(self) -> float:
        """Radius (m) of the smallest circle about the centre that holds the shape."""
        return self.r

    def distance(self, px: np.ndarray, py: np.ndarray) -> np.ndarray:
        """Distance from points to the surface (0 inside)."""
        return np.maximum(np.hypot(px - self.x, py - self.y) - self.r, 0.0)


@dataclasses.dataclass(frozen=True)
class Rect:
    """A box: centre (x, y), half sizes ``hw`` x ``hh`` (m), rotated by ``angle`` (rad)."""

    x: float
    y: float
    hw: float
    hh: float
    angle: float = 0.0

    @property
    def bounding_radius(self) -> float:
        """Radius (m) of the smallest circle about the centre that holds the shape."""
        return math.hypot(self.hw, self.hh)

    def corners(self) -> list[tuple[float, float]]:
        """The four corners (m), counter-clockwise."""
        c, s = math.cos(self.angle), math.sin(self.angle)
        local = [(-self.hw, -self.hh), (self.hw, -self.hh), (self.hw, self.hh), (-self.hw, self.hh)]
        return [(self.x + c * u - s * v, self.y + s * u + c * v) for u, v in local]

    def distance(self, px: np.ndarray, py: np.ndarray) -> np.ndarray:
        """Distance from points to the surface (0 inside)."""
        c, s = math.cos(self.angle), math.sin(self.angle)
        dx, dy = px - self.x, py - self.y
        qx = np.abs(c * dx + s * dy) - self.hw
        qy = np.abs(-s * dx + c * dy) - self.hh
        return np.hypot(np.maximum(qx, 0.0), np.maximum(qy, 0.0))

    def segments(self) -> list[tuple[float, float, float, float]]:
        """The four sides as (ax, ay, bx, by) rows (m), for the ray caster."""
        pts = self.corners()
        return [(*pts[i], *pts[(i + 1) % 4]) for i in range(4)]


Obstacle = Circle | Rect


def make_obstacle(spec: dict) -> Obstacle:
    """Build an obstacle from a config entry: ``{circle: [x, y, r]}`` or
    ``{rect: [x, y, width, height]}`` / ``{rect: [x, y, width, height, angle_deg]}`` (m, deg),
    every number finite and every size above zero."""
    kind = "circle" if "circle" in spec else "rect"
    values = spec.get(kind)
    sizes = {"circle": (3,), "rect": (4, 5)}[kind]
    if isinstance(values, list | tuple) and len(values) in sizes:
        try:
            numbers = Rule(length=len(values)).check(values, kind)
        except ConfigError:
            numbers = None
        if numbers is not None and min(numbers[2:4]) > 0:
            if kind == "circle":
                return Circle(*numbers)
            x, y, w, h, *rest = numbers
            return Rect(x, y, w / 2, h / 2, math.radians(rest[0]) if rest else 0.0)
    raise ConfigError(
        f"obstacle {spec!r} must be {{circle: [x, y, r]}} or {{rect: [x, y, w, h(, angle_deg)]}}"
        ", finite numbers with r, w, h > 0 (m)"
    )
