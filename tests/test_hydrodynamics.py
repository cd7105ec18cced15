"""The robot's motion against the closed-form solutions of Eq. 8, on both forcing paths."""

import functools
import math
import sys

import numpy as np
import pytest

from sandbox.params import robot_params
from sandbox.physics import bodies
from tests.helpers import worlds
from tests.helpers.worlds import lone_robot


@pytest.fixture(autouse=True, params=["batched", "python"])
def forcing(request, monkeypatch):
    """Every test here runs on both paths: ``lone_robot`` builds its world with each (the
    batched one where pymunk has its API)."""
    if request.param == "batched" and not bodies.AVAILABLE:
        pytest.skip("this pymunk has no pymunk.batch.get_body_layout (pymunk >= 7.4)")
    here = sys.modules[__name__]
    monkeypatch.setattr(
        here, "lone_robot", functools.partial(worlds.lone_robot, forcing=request.param)
    )
    assert lone_robot().forcing == request.param
    return request.param


P = robot_params()
M, J = P.surge_mass_kg, P.yaw_inertia_kgm2
D, DR = P.linear_damping_ns_per_m, P.yaw_damping_nms


def test_default_jets_give_the_papers_top_speed_and_turning_radius():
    assert pytest.approx(0.784, abs=1e-3) == M / D  # surge time constant (docs/paper.md)
    assert pytest.approx(0.0577, abs=1e-4) == J / DR  # yaw time constant
    assert P.top_speed_m_s == pytest.approx(0.10, rel=1e-3)
    assert P.top_speed_m_s / P.top_yaw_rate_rad_s == pytest.approx(0.158, rel=1e-3)


@pytest.mark.parametrize("substeps", [1, 5, 20])
def test_surge_speed_follows_thrust_over_damping_exponential(substeps):
    world = lone_robot(substeps=substeps)
    thrust = 0.6
    for k in range(1, 41):
        world.step([thrust], [0.0])
        t = k * 0.1
        expected = thrust / D * (1 - math.exp(-t * D / M))
        u = world.body_velocities()[0, 0]
        assert u == pytest.approx(expected, rel=0.01)
    assert world.poses[0, 1] == pytest.approx(0.0, abs=1e-12)  # no sideways drift


def test_terminal_speed_matches_thrust_over_damping():
    world = lone_robot()
    for _ in range(100):  # 10 s, about 13 time constants
        world.step([P.max_surge_n], [0.0])
    assert world.body_velocities()[0, 0] == pytest.approx(P.max_surge_n / D, rel=1e-4)


@pytest.mark.parametrize("substeps", [1, 5])
def test_yaw_rate_follows_moment_over_damping_even_with_steps_longer_than_its_time_constant(
    substeps,
):
    # One sub-step of 0.1 s is 1.7 yaw time constants: explicit Euler would oscillate.
    world = lone_robot(substeps=substeps)
    moment = 0.5
    for k in range(1, 11):
        world.step([0.0], [moment])
        expected = moment / DR * (1 - math.exp(-k * 0.1 * DR / J))
        assert world.body_velocities()[0, 2] == pytest.approx(expected, rel=0.01)


def test_without_thrust_the_robot_drifts_with_the_current():
    heading = math.radians(30)
    current = (0.05 * math.cos(heading), 0.05 * math.sin(heading))
    world = lone_robot(current=current)
    for _ in range(100):
        world.step([0.0], [0.0])
    np.testing.assert_allclose(world.velocities()[0, :2], current, rtol=1e-4)


def test_kinetic_energy_never_grows_without_thrust():
    world = lone_robot()
    body = world.bodies[0]
    body.velocity = (0.3, -0.2)
    body.angular_velocity = 2.0
    energies = []
    for _ in range(50):
        world.step([0.0], [0.0])
        vx, vy, r = world.velocities()[0]
        energies.append(0.5 * M * (vx * vx + vy * vy) + 0.5 * J * r * r)
    assert np.all(np.diff(energies) <= 0)
    assert energies[-1] < 1e-3 * energies[0]


def test_quadratic_damping_sets_the_terminal_speed_of_the_quadratic_law():
    robot = robot_params(quadratic_damping_ns2_per_m2=40.0)
    world = lone_robot(robot=robot)
    for _ in range(150):
        world.step([robot.max_surge_n], [0.0])
    u = world.body_velocities()[0, 0]
    assert D * u + 40.0 * u * u == pytest.approx(robot.max_surge_n, rel=0.01)
    assert u == pytest.approx(robot.top_speed_m_s, rel=0.01)


def test_commands_are_saturated_at_the_jet_limits():
    surging, turning = lone_robot(), lone_robot()
    for _ in range(100):
        surging.step([50.0], [0.0])
        turning.step([0.0], [-50.0])
    assert surging.body_velocities()[0, 0] == pytest.approx(P.top_speed_m_s, rel=1e-4)
    assert turning.body_velocities()[0, 2] == pytest.approx(-P.top_yaw_rate_rad_s, rel=1e-4)


def test_steady_turn_speed_and_drift_angle_match_the_rotating_frame_solution():
    # In a steady turn at rate r the velocity lags the bow by atan(r M / D) and has magnitude
    # X / (D sqrt(1 + (r M / D)^2)): the Coriolis coupling of Eq. 8 at work.
    world = lone_robot()
    for _ in range(150):
        world.step([P.max_surge_n], [P.max_yaw_nm])
    u, v, r = world.body_velocities()[0]
    k = r * M / D
    assert r == pytest.approx(P.top_yaw_rate_rad_s, rel=1e-4)
    assert math.hypot(u, v) == pytest.approx(P.max_surge_n / (D * math.sqrt(1 + k * k)), rel=0.01)
    assert math.atan2(-v, u) == pytest.approx(math.atan(k), rel=0.02)


def test_energy_counts_the_work_of_the_jets():
    world = lone_robot()
    for _ in range(100):
        world.step([P.max_surge_n], [0.0])
    # Work X * u integrated; u approaches 0.1 m/s with time constant 0.784 s.
    tau, t = M / D, 10.0
    expected = P.max_surge_n * P.top_speed_m_s * (t - tau * (1 - math.exp(-t / tau)))
    assert world.energy_j[0] == pytest.approx(expected, rel=0.02)
