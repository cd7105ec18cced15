"""Random static obstacle fields that a robot of the hull radius can always get through.

A layout is drawn obstacle by obstacle (rejection sampling against the tank edge, the gap to the
obstacles already placed and keep-out discs around starts and targets), then checked: on an
occupancy grid whose free cells are those a hull-sized disc can stand on, every start must share
a connected component with its target (a flood fill, ``scipy.ndimage.label``). Layouts that fail
are redrawn, a bounded number of times.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np

from sandbox.config.rules import ConfigError, Rule, ruled, show, validate
from sandbox.physics.shapes import Circle, Obstacle, Rect

Bounds = tuple[float, float, float, float]  # xmin, ymin, xmax, ymax (m)
Point = tuple[float, float]


class LayoutError(ConfigError):
    """No solvable layout could be drawn with the requested parameters."""


@dataclasses.dataclass(frozen=True)
class FieldSpec:
    """How to draw a random field: counts and sizes in metres, each checked by its rule."""

    count: int = ruled(kind=int, ge=0, le=10_000)
    size_range_m: tuple[float, float] = ruled((0.08, 0.2), gt=0, le=10, unit="m", length=2)
    rect_fraction: float = ruled(0.3, ge=0, le=1)  # share of rectangles among the obstacles
    min_gap_m: float = ruled(0.05, ge=0, le=10, unit="m")  # between bounding circles
    wall_gap_m: float = ruled(0.05, ge=0, le=10, unit="m")  # between an obstacle and the wall
    keepout_m: float = ruled(0.45, ge=0, le=10, unit="m")  # clear around starts and targets
    max_layouts: int = ruled(50, kind=int, ge=1, le=10_000)  # layouts drawn before giving up
    cell_m: float = ruled(0.02, ge=0.005, le=1, unit="m")  # solvability grid resolution

    def __post_init__(self) -> None:
        try:
            object.__setattr__(self, "count", COUNT.check(self.count, "obstacles"))
        except ConfigError:
            raise ConfigError(f"obstacles={show(self.count)} must be a whole number >= 0") from None
        validate(self, "scenario.field")
        lo, hi = self.size_range_m
        if not lo <= hi:
            raise ConfigError(
                f"scenario.field.size_range_m={show(list(self.size_range_m))} must be "
                "[min, max] with 0 < min <= max (m)"
            )


COUNT = Rule(int, ge=0, le=10_000)


def free_space(
    obstacles: Sequence[Obstacle], bounds: Bounds, radius: float, cell_m: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Boolean grid of cells where a disc of ``radius`` fits, and the cell centres' x and y.

    Each obstacle is measured only in the window of cells around it that it could cover: a
    cell centre more than its bounding radius + ``radius`` (+ two cells of slack) away is free
    of it, so the grid is the same as measuring every obstacle at every cell."""
    xmin, ymin, xmax, ymax = bounds
    xs = np.arange(xmin + cell_m / 2, xmax, cell_m)
    ys = np.arange(ymin + cell_m / 2, ymax, cell_m)
    px, py = np.meshgrid(xs, ys, indexing="xy")
    free = (px >= xmin + radius) & (px <= xmax - radius) & (py >= ymin + radius)
    free &= py <= ymax - radius
    for ob in obstacles:
        reach = ob.bounding_radius + radius + 2 * cell_m
        j = slice(*np.searchsorted(xs, (ob.x - reach, ob.x + reach)))
        i = slice(*np.searchsorted(ys, (ob.y - reach, ob.y + reach)))
        free[i, j] &= ob.distance(px[i, j], py[i, j]) > radius
    return free, xs, ys


def is_solvable(
    obstacles: Sequence[Obstacle],
    bounds: Bounds,
    radius: float,
    pairs: Sequence[tuple[Point, Point]],
    cell_m: float = 0.02,
) -> bool:
    """True when every (start, target) pair is joined by free space for a disc of ``radius``."""
    from scipy import ndimage  # here, not at the top: it is a quarter of `import sandbox`

    free, xs, ys = free_space(obstacles, bounds, radius, cell_m)
    labels, _ = ndimage.label(free)

    def label_at(p: Point) -> int:
        i = int(np.clip(np.searchsorted(ys, p[1]) - 1, 0, len(ys) - 1))
        j = int(np.clip(np.searchsorted(xs, p[0]) - 1, 0, len(xs) - 1))
        # The nearest cell centre may sit a hair inside an inflated obstacle: look around it.
        window = labels[max(i - 1, 0) : i + 2, max(j - 1, 0) : j + 2]
        found = window[window > 0]
        return int(found[0]) if found.size else 0

    for start, target in pairs:
        a, b = label_at(start), label_at(target)
        if a == 0 or a != b:
            return False
    return True


def _draw(
    spec: FieldSpec, bounds: Bounds, keepouts: Sequence[Point], rng: np.random.Generator
) -> list[Obstacle] | None:
    xmin, ymin, xmax, ymax = bounds
    placed: list[Obstacle] = []
    attempts = 0
    while len(placed) < spec.count:
        attempts += 1
        if attempts > 200 * max(spec.count, 1):
            return None
        size = rng.uniform(*spec.size_range_m)
        if rng.random() < spec.rect_fraction:
            aspect = rng.uniform(0.5, 1.0)
            ob: Obstacle = Rect(0.0, 0.0, size, size * aspect, rng.uniform(0, math.pi))
        else:
            ob = Circle(0.0, 0.0, size)
        br = ob.bounding_radius
        margin = br + spec.wall_gap_m
        if xmax - xmin <= 2 * margin or ymax - ymin <= 2 * margin:
            return None
        x = rng.uniform(xmin + margin, xmax - margin)
        y = rng.uniform(ymin + margin, ymax - margin)
        if any(math.hypot(x - kx, y - ky) < spec.keepout_m + br for kx, ky in keepouts):
            continue
        if any(
            math.hypot(x - o.x, y - o.y) < br + o.bounding_radius + spec.min_gap_m for o in placed
        ):
            continue
        placed.append(dataclasses.replace(ob, x=x, y=y))
    return placed


def _packs(spec: FieldSpec, width_m: float, height_m: float) -> bool:
    """False when the obstacles cannot fit at all: even at their smallest, each with half the
    gap around it, they would cover more of the tank than the densest packing of discs
    (pi / sqrt(12), about 0.907) allows. Saves drawing layouts that cannot exist."""
    footprint = math.pi * (spec.size_range_m[0] + spec.min_gap_m / 2) ** 2
    usable = max(width_m - 2 * spec.wall_gap_m, 0.0) * max(height_m - 2 * spec.wall_gap_m, 0.0)
    return spec.count * footprint <= math.pi / math.sqrt(12) * usable


def random_field(
    spec: FieldSpec,
    bounds: Bounds,
    pairs: Sequence[tuple[Point, Point]],
    rng: np.random.Generator,
    hull_radius: float,
    keep_clear: Sequence[Point] = (),
) -> list[Obstacle]:
    """A random solvable field for the (start, target) pairs, or a one-line ``LayoutError``;
    the keep-out discs surround every start and target and the ``keep_clear`` points."""
    keepouts = [p for pair in pairs for p in pair] + list(keep_clear)
    w, h = bounds[2] - bounds[0], bounds[3] - bounds[1]
    if _packs(spec, w, h):
        for _ in range(spec.max_layouts):
            field = _draw(spec, bounds, keepouts, rng)
            if field is not None and is_solvable(field, bounds, hull_radius, pairs, spec.cell_m):
                return field
    tried = f"after {spec.max_layouts} tries" if _packs(spec, w, h) else "(they cannot fit)"
    raise LayoutError(
        f"no solvable layout of obstacles={spec.count} (size {spec.size_range_m} m, gap "
        f"{spec.min_gap_m} m) in a {w:g} m x {h:g} m tank {tried}; "
        "use fewer or smaller obstacles or a larger tank"
    )
