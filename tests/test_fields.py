"""Random obstacle fields: keep-outs, solvability, and a clear error when none can be drawn."""

import itertools
import math

import numpy as np
import pytest

from sandbox.config.rules import ConfigError
from sandbox.physics.shapes import Circle, Rect
from sandbox.scenarios.obstacle_fields import (
    FieldSpec,
    LayoutError,
    free_space,
    is_solvable,
    random_field,
)

R = 0.155
TANK = (0.0, 0.0, 2.5, 2.0)
PAIRS = [((0.4, 1.0), (2.1, 1.0))]


def test_free_space_measures_each_obstacle_near_it_only_and_gives_the_full_grid():
    # The reference: every obstacle measured at every cell centre.
    rng = np.random.default_rng(0)
    bounds = (0.0, 0.0, 4.0, 3.0)
    for _ in range(100):
        obstacles = [
            Circle(rng.uniform(-0.5, 4.5), rng.uniform(-0.5, 3.5), rng.uniform(0.01, 0.3))
            if rng.random() < 0.5
            else Rect(*rng.uniform(-0.5, 4.5, 2), *rng.uniform(0.01, 0.3, 2), rng.uniform(-3, 3))
            for _ in range(rng.integers(0, 40))
        ]
        cell, radius = rng.choice([0.01, 0.02, 0.05]), rng.uniform(0.0, 0.3)
        free, xs, ys = free_space(obstacles, bounds, radius, cell)
        px, py = np.meshgrid(xs, ys, indexing="xy")
        expected = (px >= radius) & (px <= 4.0 - radius) & (py >= radius) & (py <= 3.0 - radius)
        for ob in obstacles:
            expected &= ob.distance(px, py) > radius
        np.testing.assert_array_equal(free, expected)


def test_a_wall_of_obstacles_with_no_gap_is_unsolvable_and_a_hull_wide_gap_is_solvable():
    def wall(gap):
        # Two boxes across x = 1.25 leaving one opening of `gap` metres around y = 1.
        low, high = 1.0 - gap / 2, 1.0 + gap / 2
        return [
            Rect(1.25, low / 2, 0.05, low / 2),
            Rect(1.25, (2.0 + high) / 2, 0.05, (2.0 - high) / 2),
        ]

    assert not is_solvable(wall(0.0), TANK, R, PAIRS)
    assert not is_solvable(wall(0.25), TANK, R, PAIRS)  # narrower than the 0.31 m hull
    assert is_solvable(wall(0.6), TANK, R, PAIRS)


def test_a_target_inside_an_obstacle_is_unsolvable():
    assert not is_solvable([Rect(2.1, 1.0, 0.2, 0.2)], TANK, R, PAIRS)


@pytest.mark.parametrize("seed", range(10))
def test_generated_fields_respect_keepouts_walls_and_are_solvable(seed):
    spec = FieldSpec(count=12, size_range_m=(0.05, 0.12))
    field = random_field(spec, TANK, PAIRS, np.random.default_rng(seed), R)
    assert len(field) == 12
    for ob in field:
        for p in PAIRS[0]:
            assert math.hypot(ob.x - p[0], ob.y - p[1]) >= spec.keepout_m + ob.bounding_radius
        assert TANK[0] + ob.bounding_radius <= ob.x <= TANK[2] - ob.bounding_radius
        assert TANK[1] + ob.bounding_radius <= ob.y <= TANK[3] - ob.bounding_radius
    for a, b in itertools.combinations(field, 2):
        gap = math.hypot(a.x - b.x, a.y - b.y) - a.bounding_radius - b.bounding_radius
        assert gap >= spec.min_gap_m
    assert is_solvable(field, TANK, R, PAIRS)


def test_the_same_seed_draws_the_same_field_and_another_seed_another():
    spec = FieldSpec(count=10, size_range_m=(0.05, 0.12))
    a = random_field(spec, TANK, PAIRS, np.random.default_rng(3), R)
    b = random_field(spec, TANK, PAIRS, np.random.default_rng(3), R)
    c = random_field(spec, TANK, PAIRS, np.random.default_rng(4), R)
    assert a == b and a != c


def test_an_impossible_field_raises_a_one_line_error_naming_the_parameters():
    with pytest.raises(LayoutError) as err:
        random_field(
            FieldSpec(count=40, max_layouts=5),
            (0, 0, 1, 1),
            [((0.2, 0.2), (0.8, 0.8))],
            np.random.default_rng(0),
            R,
        )
    message = str(err.value)
    assert "obstacles=40" in message and "1 m x 1 m" in message and "\n" not in message


@pytest.mark.parametrize("count", [-1, 2.5, "many"])
def test_a_bad_obstacle_count_is_refused(count):
    with pytest.raises(ConfigError, match="obstacles="):
        FieldSpec(count=count)
