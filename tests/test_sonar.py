"""Sonar readings against ray geometry computed by hand, and the caster against pymunk's own."""

import math

import numpy as np
import pymunk
import pytest

from sandbox.params import robot_params, sonar_params
from sandbox.physics.motion import make_script
from sandbox.physics.shapes import Circle, Rect
from sandbox.physics.world import MoverSpec, RobotSpec, World, WorldSpec
from sandbox.sensing import raycast
from tests.helpers.worlds import Sensed, lone_robot, sensed

R = robot_params().radius_m
IDEAL = sonar_params()
L1, L2, R1, R2 = range(4)


def wall_world(x0: float, heading: float, sonar=IDEAL) -> World:
    # The right wall at x = 2.0; the others far away.
    return lone_robot(
        bounds=(-20.0, -20.0, 2.0, 20.0), start=(x0, 0.0), heading=heading, sonar=sonar
    )


@pytest.mark.parametrize("x0", [1.5, 1.6, 1.75])
def test_beam_square_to_a_wall_reads_the_gap_from_the_hull(x0):
    world = wall_world(x0, heading=math.radians(-30))  # L2 (+30 deg) now points along +x
    assert world.readings[0, L2] == pytest.approx(2.0 - x0 - R, abs=1e-3)


@pytest.mark.parametrize("heading_deg", [-20.0, -45.0, 10.0])
def test_oblique_wall_reads_the_shortest_ray_of_the_cone(heading_deg):
    x0 = 1.5
    world = wall_world(x0, math.radians(heading_deg))
    axis = math.radians(heading_deg + 30.0)
    half = math.radians(IDEAL.aperture_deg) / 2
    rays = axis + np.linspace(-half, half, IDEAL.rays)
    gap = 2.0 - x0 - R * math.cos(axis)
    expected = min(gap / math.cos(a) for a in rays if math.cos(a) > 0)
    assert world.readings[0, L2] == pytest.approx(min(expected, IDEAL.max_range_m), abs=1e-3)


def test_circle_on_the_beam_axis_reads_centre_distance_minus_radius():
    axis = math.radians(-90)  # R2
    origin = np.array([R * math.cos(axis), R * math.sin(axis)])
    centre = origin + 0.5 * np.array([math.cos(axis), math.sin(axis)])
    world = lone_robot(obstacles=[Circle(*centre, 0.1)])
    assert world.readings[0, R2] == pytest.approx(0.4, abs=1e-3)
    assert world.readings[0, [L1, L2, R1]] == pytest.approx([IDEAL.max_range_m] * 3)


def test_readings_are_clipped_to_the_blind_zone_and_the_range():
    near = lone_robot(obstacles=[Circle(0.0, R + 0.01 + 0.05, 0.05)])  # 1 cm off the L1 sensor
    assert near.readings[0, L1] == pytest.approx(IDEAL.min_range_m)
    far = lone_robot(obstacles=[Circle(0.0, R + 1.5, 0.05)])
    assert far.readings[0, L1] == pytest.approx(IDEAL.max_range_m)


NARROW = sonar_params(aperture_deg=15.0, rays=5)  # rays 3.75 deg apart


@pytest.mark.parametrize(
    ("sonar", "off_axis_deg", "seen"),
    [
        (NARROW, 0.0, True),
        (NARROW, 6.0, True),
        (NARROW, 14.0, False),
        (IDEAL, 20.0, True),
        (IDEAL, 45.0, False),
    ],
)
def test_cone_sees_inside_the_aperture_and_not_outside(sonar, off_axis_deg, seen):
    # A post 3.4 deg wide as seen, 0.5 m from the L1 sensor, off the beam axis.
    a = math.radians(90 + off_axis_deg)
    origin = np.array([0.0, R])
    post = origin + 0.5 * np.array([math.cos(a), math.sin(a)])
    world = lone_robot(obstacles=[Circle(*post, 0.03)], sonar=sonar)
    assert bool(world.readings[0, L1] < sonar.max_range_m) is seen


def test_echo_is_lost_beyond_the_incidence_limit():
    grazing = sonar_params(aperture_deg=15.0, rays=5, max_incidence_deg=60.0)
    # The L2 axis hits the wall at 70 deg from its normal; the cone spans 62.5-77.5 deg.
    heading = math.radians(70 - 30)
    assert wall_world(1.9, heading, grazing).readings[0, L2] == IDEAL.max_range_m
    assert wall_world(1.9, heading, NARROW).readings[0, L2] < IDEAL.max_range_m


def test_a_robot_alone_never_sees_its_own_hull():
    world = lone_robot()
    np.testing.assert_array_equal(world.readings, IDEAL.max_range_m)


def test_robots_and_moving_obstacles_appear_on_the_sonar():
    mover = MoverSpec((0.0, -0.6), make_script("line", 0.0), 0.155)
    spec = WorldSpec(
        (-5, -5, 5, 5),
        [RobotSpec((0, 0), 0.0, (1, 0)), RobotSpec((0.0, 0.6), 0.0, (1, 0))],
        [],
        [mover],
    )
    world = sensed(spec, sonar=IDEAL)
    assert world.readings[0, L1] == pytest.approx(0.6 - 2 * R, abs=1e-3)  # the other robot
    assert world.readings[0, R2] == pytest.approx(0.6 - 2 * R, abs=1e-3)  # the mover


def test_noise_has_the_configured_mean_and_spread():
    noisy = sonar_params(noise_std_m=0.01)
    world = wall_world(1.5, math.radians(-30), noisy)
    samples = []
    for _ in range(3000):
        world.step([0.0], [0.0])
        samples.append(world.readings[0, L2])
    samples = np.array(samples)
    truth = 2.0 - 1.5 - R
    assert samples.mean() == pytest.approx(truth, abs=4 * 0.01 / math.sqrt(len(samples)))
    assert samples.std() == pytest.approx(0.01, rel=0.06)


def test_dropouts_read_max_range_at_the_configured_rate():
    lossy = sonar_params(dropout_prob=0.2)
    world = wall_world(1.5, math.radians(-30), lossy)
    lost = 0
    for _ in range(2000):
        world.step([0.0], [0.0])
        lost += world.readings[0, L2] == IDEAL.max_range_m
    assert lost / 2000 == pytest.approx(0.2, abs=0.03)


def test_readings_are_held_between_samples():
    slow = sonar_params(noise_std_m=0.01, period_s=0.3)
    world = wall_world(1.5, math.radians(-30), slow)
    history = []
    for _ in range(9):
        world.step([0.0], [0.0])
        history.append(world.readings[0, L2])
    changes = np.flatnonzero(np.diff(history)) + 1
    np.testing.assert_array_equal(changes, [2, 5, 8])  # new samples at t = 0.3, 0.6, 0.9 s


def test_compiled_caster_matches_pymunk_segment_queries():
    rng = np.random.default_rng(7)
    space = pymunk.Space()
    circles = []
    for _ in range(15):
        x, y, r = rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(0.05, 0.3)
        space.add(pymunk.Circle(space.static_body, r, (x, y)))
        circles.append((x, y, r, -1.0))
    box = Rect(0.5, -0.5, 0.3, 0.2, 0.4)
    space.add(pymunk.Poly(space.static_body, box.corners()))
    segments = np.array(box.segments())
    origins = rng.uniform(-2.5, 2.5, (400, 2))
    angles = rng.uniform(-math.pi, math.pi, 400)
    directions = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    ours = raycast.cast(
        origins, directions, np.full(400, -2.0), np.array(circles), segments, 3.0, -1.0
    )
    checked = 0
    for k in range(400):
        start = tuple(origins[k])
        if space.point_query_nearest(start, 0.0, pymunk.ShapeFilter()) is not None:
            continue  # pymunk reports inside starts differently
        end = tuple(origins[k] + 3.0 * directions[k])
        hit = space.segment_query_first(start, end, 0.0, pymunk.ShapeFilter())
        expected = 3.0 if hit is None else hit.alpha * 3.0
        assert ours[k] == pytest.approx(expected, abs=1e-6)
        checked += 1
    assert checked > 300


def _brute_force_sense(world: World) -> np.ndarray:
    """Every ray of every beam cast against every shape (``raycast.cast``): the caster of the
    sonar before culling, ray for ray the same arithmetic."""
    sonar, poses = world.sonar, world.poses
    origins, directions, owners = [], [], []
    for i, (x, y, psi) in enumerate(poses):
        for mount in sonar.mounts:
            a = psi + mount
            for o in sonar.offsets:
                origins.append((x + R * math.cos(a), y + R * math.sin(a)))
                directions.append((math.cos(a + o), math.sin(a + o)))
                owners.append(float(i))
    ranges = raycast.cast(
        np.array(origins),
        np.array(directions),
        np.array(owners),
        world.circles,
        world.segments,
        sonar.params.max_range_m,
        sonar.cos_min,
    )
    return ranges.reshape(len(poses), len(sonar.mounts), len(sonar.offsets)).min(axis=2)


def _brute_force_clearance(world: World) -> np.ndarray:
    """The clearance kernel's own gap measured against every shape, before culling."""
    every_s = np.arange(len(world.segments))
    out = []
    for i, (px, py) in enumerate(world.poses[:, :2]):
        every_c = np.flatnonzero(world.circles[:, 3] != i)
        gap = raycast._gap(
            px, py, world.circles, every_c, len(every_c), world.segments, every_s, len(every_s)
        )
        out.append(gap - R)
    return np.array(out)


def _hand_clearance(world: World, i: int) -> float:
    px, py = world.poses[i, :2]
    gaps = [math.hypot(px - x, py - y) - r for x, y, r, owner in world.circles if owner != i]
    for ax, ay, bx, by in world.segments:
        ex, ey = bx - ax, by - ay
        u = min(max(((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey), 0.0), 1.0)
        gaps.append(math.hypot(px - ax - u * ex, py - ay - u * ey))
    return min(gaps) - R


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("n_robots, n_obstacles", [(1, 0), (4, 30), (16, 200)])
def test_culled_sonar_and_clearance_equal_casting_against_every_shape(seed, n_robots, n_obstacles):
    # Random fields of circles and boxes, robots at random headings and, after some steps,
    # touching each other and the obstacles: every reading must be the brute-force one, bit
    # for bit, and so must every clearance.
    from benchmarks.world_step import build

    world = Sensed(*build(n_robots, n_obstacles, seed=seed))
    sonar = sonar_params(max_incidence_deg=70.0) if seed % 2 else IDEAL
    world.sonar.cos_min = math.cos(math.radians(sonar.max_incidence_deg or 180.0))
    rng = np.random.default_rng(seed)
    echoes = 0
    for _ in range(40):
        world.step(
            rng.uniform(0, world.robot.max_surge_n, n_robots), rng.uniform(-0.3, 0.3, n_robots)
        )
        culled = world.sonar.true_ranges(world.poses, world.circles, world.segments)
        np.testing.assert_array_equal(culled, _brute_force_sense(world))
        echoes += int((culled < IDEAL.max_range_m).sum())
        np.testing.assert_array_equal(world.clearance, _brute_force_clearance(world))
        gaps = [_hand_clearance(world, i) for i in range(n_robots)]
        np.testing.assert_allclose(world.clearance, gaps, rtol=0, atol=1e-12)
    assert echoes > 0


def test_fan_box_holds_every_ray_of_the_fan_at_any_heading():
    rng = np.random.default_rng(11)
    for _ in range(2000):
        ox, oy = rng.uniform(-3, 3, 2)
        lo = rng.uniform(-4 * math.pi, 4 * math.pi)  # unwrapped headings, as pymunk keeps them
        hi = lo + rng.uniform(0, math.pi)
        edges = math.cos(lo), math.sin(lo), math.cos(hi), math.sin(hi)
        box = np.array(raycast._fan_box(ox, oy, *edges, 0.8))
        angles = np.linspace(lo, hi, 40)
        ends = np.column_stack([ox + 0.8 * np.cos(angles), oy + 0.8 * np.sin(angles)])
        assert (ends >= box[:2]).all() and (ends <= box[2:]).all()
        assert box[0] <= ox <= box[2] and box[1] <= oy <= box[3]
        assert box[2] - box[0] <= 1.6 + 1e-5 and box[3] - box[1] <= 1.6 + 1e-5  # no wider
