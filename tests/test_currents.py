"""Currents that vary, against solutions worked out by hand or in closed form: the fields
themselves (Lamb-Oseen's speed, peak, gradient, vorticity and acceleration; a grid's bilinear
interpolation), a passive robot carried by each (terminal drift, the response to a tide, the
orbit in a steady eddy, the drift across a shear), the DVL, and bad input in one line."""

from __future__ import annotations

import math

import numpy as np
import pytest

import sandbox
from sandbox.config.rules import ConfigError
from sandbox.params import robot_params
from sandbox.physics import currents
from sandbox.physics.current_config import check_covers, current_from
from sandbox.physics.hydro import WATER
from sandbox.physics.world import RobotSpec, World, WorldSpec

ROBOT = robot_params()
TAU_S = ROBOT.surge_mass_kg / ROBOT.linear_damping_ns_per_m  # 7.67 / 9.78 = 0.784 s
TANK = (0.0, 0.0, 20.0, 20.0)


def water(fields, x, y, t=0.0, bounds=TANK) -> np.ndarray:
    """The water (u_x, u_y, a_x, a_y, spin) at (x, y) and time t under ``fields``."""
    current = currents.combine(fields, bounds)
    out = np.zeros((1, WATER))
    currents.flow_all(current.rows, *current.grid, np.array([[x, y]]), t, out)
    return out[0]


def passive(fields, start, velocity=(0.0, 0.0), bounds=TANK, substeps=5) -> World:
    """A world of one robot at ``start`` moving at ``velocity``, in the current ``fields``."""
    spec = WorldSpec(bounds, [RobotSpec(start, 0.0, (0.0, 0.0))], [], [], (0.0, 0.0))
    spec.current = currents.combine(fields, bounds)
    world = World(spec, ROBOT, substeps=substeps)
    world.bodies[0].velocity = velocity
    world._sync()
    return world


def drift(world: World, seconds: float) -> None:
    for _ in range(round(seconds / world.period)):
        world.step([0.0], [0.0])


# -- the fields ----------------------------------------------------------------------------

VORTEX = currents.Vortex((10.0, 10.0), core_radius_m=0.8, peak_speed_m_s=0.05)


def test_lamb_oseen_speed_peaks_where_and_as_configured():
    radii = np.linspace(0.01, 4.0, 4000)
    speeds = [math.hypot(*water([VORTEX], 10.0 + r, 10.0)[:2]) for r in radii]
    k = int(np.argmax(speeds))
    assert speeds[k] == pytest.approx(0.05, rel=1e-6)
    assert radii[k] == pytest.approx(1.120906 * 0.8, abs=2e-3)
    gamma = VORTEX.circulation_m2_s
    for r in (0.05, 0.8, 2.0):
        expected = gamma / (2 * math.pi * r) * (1 - math.exp(-(r**2) / 0.8**2))
        ux, uy = water([VORTEX], 10.0, 10.0 + r)[:2]  # above the centre: the flow runs -x (CCW)
        assert (ux, uy) == pytest.approx((-expected, 0.0), abs=1e-12)


@pytest.mark.parametrize("r", [0.003, 0.3, 0.9, 2.5])
def test_vortex_acceleration_is_centripetal_and_spin_is_half_the_vorticity(r):
    theta = 0.7
    x, y = 10.0 + r * math.cos(theta), 10.0 + r * math.sin(theta)
    ux, uy, ax, ay, spin = water([VORTEX], x, y)
    speed = math.hypot(ux, uy)
    assert (ax, ay) == pytest.approx(
        (-(speed**2) / r * math.cos(theta), -(speed**2) / r * math.sin(theta)), rel=1e-9, abs=1e-15
    )
    gamma, rc = VORTEX.circulation_m2_s, 0.8
    vorticity = gamma / (math.pi * rc**2) * math.exp(-(r**2) / rc**2)  # Lamb-Oseen's
    assert spin == pytest.approx(vorticity / 2, rel=1e-6)


def test_the_acceleration_of_a_sum_is_taken_from_the_summed_field():
    # Along a water particle's path, du/dt followed by finite differences equals the kernel's a.
    fields = [VORTEX, currents.Shear(0.02, 30.0, 0.01), currents.Tidal(0.03, 90.0, 40.0, 10.0)]
    x, y, t, h = 10.6, 9.7, 3.0, 1e-4
    ux, uy, ax, ay, _ = water(fields, x, y, t)
    ahead = water(fields, x + ux * h, y + uy * h, t + h)
    behind = water(fields, x - ux * h, y - uy * h, t - h)
    numeric = (ahead[:2] - behind[:2]) / (2 * h)
    assert (ax, ay) == pytest.approx(tuple(numeric), rel=1e-5, abs=1e-10)


def test_shear_flows_along_its_heading_faster_to_the_left():
    shear = currents.Shear(0.02, 90.0, 0.01)  # along +y; left of it is -x
    centre = water([shear], 10.0, 5.0)
    left = water([shear], 7.0, 5.0)  # 3 m to the left
    assert centre[:2] == pytest.approx((0.0, 0.02), abs=1e-15)
    assert left[:2] == pytest.approx((0.0, 0.05), abs=1e-15)
    assert left[2:4] == pytest.approx((0.0, 0.0), abs=1e-18)  # parallel flow: no acceleration


def test_a_grid_of_a_linear_field_is_interpolated_exactly_in_space_and_time():
    xs, ys, ts = np.linspace(-1, 21, 12), np.linspace(-2, 22, 9), np.array([0.0, 10.0, 30.0])
    T, Y, X = np.meshgrid(ts, ys, xs, indexing="ij")
    u = 0.01 + 0.002 * X - 0.001 * Y + 0.0005 * T
    v = -0.02 + 0.001 * X + 0.003 * Y - 0.0002 * T
    grid = currents.Grid(u, v, xs, ys, ts, periodic=False)
    x, y, t = 7.3, 12.9, 17.0
    ux, uy, ax, ay, spin = water([grid], x, y, t)
    eu = 0.01 + 0.002 * x - 0.001 * y + 0.0005 * t
    ev = -0.02 + 0.001 * x + 0.003 * y - 0.0002 * t
    assert (ux, uy) == pytest.approx((eu, ev), abs=1e-15)
    assert ax == pytest.approx(0.0005 + 0.002 * eu - 0.001 * ev, abs=1e-15)
    assert ay == pytest.approx(-0.0002 + 0.001 * eu + 0.003 * ev, abs=1e-15)
    assert spin == pytest.approx((0.001 + 0.001) / 2, abs=1e-15)
    late = water([grid], x, y, 99.0)  # clamp: the last frame, held
    assert late[0] == pytest.approx(0.01 + 0.002 * x - 0.001 * y + 0.0005 * 30.0, abs=1e-15)
    wrapped = currents.Grid(u, v, xs, ys, ts, periodic=True)
    assert water([wrapped], x, y, 47.0)[0] == pytest.approx(water([grid], x, y, 17.0)[0])


# -- a passive robot -------------------------------------------------------------------------


def test_a_passive_robot_reaches_a_uniform_currents_speed_with_the_surge_time_constant():
    world = passive([currents.Uniform(0.03, 0.0)], (5.0, 5.0))
    for _ in range(4):
        drift(world, 0.5)
        expected = 0.03 * (1 - math.exp(-world.time_s / TAU_S))
        assert world.velocities()[0, 0] == pytest.approx(expected, rel=1e-9)


def test_a_passive_robot_follows_a_tide_after_the_first_order_transient():
    amplitude, period, phase = 0.03, 40.0, math.radians(30.0)
    world = passive([currents.Tidal(amplitude, 0.0, period, 30.0)], (5.0, 5.0))
    omega = 2 * math.pi / period
    # The water is sampled once a control period (T_p = 0.1 s) and advanced along its
    # acceleration within it, so the robot trails the tide's curvature by up to
    # A omega^2 T_p tau / 2 = 2.9e-5 m/s here; without the acceleration term it would lag by
    # about A omega tau = 3.7e-3 m/s.
    bound = 0.6 * amplitude * omega**2 * 0.1 * TAU_S
    for _ in range(6):
        drift(world, 5.0)
        t = world.time_s
        tide = amplitude * math.sin(omega * t + phase)
        transient = amplitude * math.sin(phase) * math.exp(-t / TAU_S)  # w(0) e^(-t/tau)
        assert world.velocities()[0, 0] == pytest.approx(tide - transient, abs=bound)


def test_a_passive_robot_orbits_a_steady_eddy_and_its_radius_holds_to_the_step_error():
    # The model carries a neutrally buoyant robot exactly with the water. pymunk moves a body
    # with the velocity it had at the start of each sub-step (explicit Euler for the path),
    # which widens a circle of speed V by about pi V dt a revolution: 3.1 mm at dt = 0.02 s,
    # half that at half the step.
    r0 = 1.0
    speed = math.hypot(*water([VORTEX], 10.0 + r0, 10.0)[:2])
    revolution = 2 * math.pi * r0 / speed
    for substeps in (5, 10):
        world = passive([VORTEX], (10.0 + r0, 10.0), (0.0, speed), substeps=substeps)
        drift(world, revolution)
        x, y = world.poses[0, :2]
        widened = math.hypot(x - 10.0, y - 10.0) - r0
        assert widened == pytest.approx(math.pi * speed * world.dt, rel=0.1)
        assert widened < 0.004 * r0  # a passive robot stays on its orbit: not flung out


def test_a_passive_robot_drifts_along_a_shear_at_its_own_lines_speed_and_not_across():
    shear = currents.Shear(0.02, 0.0, 0.005)  # along +x; 2 m left of the centre line: 0.03 m/s
    world = passive([shear], (5.0, 12.0))
    drift(world, 10.0)
    n, dt, u = world._ticks, world.dt, 0.03
    q = math.exp(-dt / TAU_S)  # the velocity is u (1 - q^k) after k sub-steps, exactly
    travelled = u * dt * (n - (1 - q**n) / (1 - q))  # each sub-step moves at its start's speed
    x, y = world.poses[0, :2]
    assert x - 5.0 == pytest.approx(travelled, rel=1e-9)
    t = world.time_s  # the continuous solution, to the step error dt u / 2
    assert x - 5.0 == pytest.approx(u * (t - TAU_S * (1 - math.exp(-t / TAU_S))), abs=dt * u)
    assert y == pytest.approx(12.0, abs=1e-12)  # no lift across the shear in this model


def test_a_drifting_mover_is_carried_by_the_water():
    env = sandbox.parallel_env(
        scenario={
            "name": "drift",
            "builder": "fixed",
            "tank_m": [0.0, 0.0, 6.0, 4.0],
            "robots": [{"start": [0.5, 0.5], "target": [1.5, 0.5], "heading_deg": None}],
            "obstacles": [],
            "movers": [
                {"start": [3.0, 2.0], "motion": "line", "heading_deg": 0.0, "at_wall": "stop",
                 "radius_m": 0.1, "drift": True},
            ],
            "jitter": {"start_m": 0.0, "heading_deg": 0.0, "mover_delay_s": 0.0},
            "current": {"speed_m_s": 0.0, "heading_deg": 0.0},
            "obstacle_speed": 0.0,
            "max_time_s": 30.0,
        },
        current={"kind": "uniform", "speed_m_s": 0.05, "heading_deg": 90.0},
    )  # fmt: skip
    env.reset(seed=0)
    for _ in range(20):
        env.step({a: [0.0, 0.0] for a in env.agents})
    (x, y) = env.scene().mover_positions[0]
    assert (x, y) == pytest.approx((3.0, 2.0 + 0.05 * 2.0), abs=1e-9)


# -- the env: infos, the DVL, the default ----------------------------------------------------


def test_infos_hold_the_water_at_each_robot_and_the_dvl_reads_the_velocity_through_it():
    env = sandbox.parallel_env(
        scenario="multi", robots=2, sensors=["sonar", "dvl"], current="cross"
    )
    obs, infos = env.reset(seed=0)
    assert infos["sur_0"]["current_m_s"] == pytest.approx((0.0, 0.02), abs=1e-15)
    for _ in range(40):
        obs, _, _, _, infos = env.step({a: [0.6, 0.0] for a in env.agents})
    fields = [f.name for f in env.observation_fields]
    row = obs["sur_0"]
    u, v = row[fields.index("U")], row[fields.index("V")]
    psi = infos["sur_0"]["heading_rad"]
    cu = 0.02 * math.sin(psi)  # the cross current (0, 0.02) in the body frame
    cv = 0.02 * math.cos(psi)
    assert row[fields.index("DVL_U")] == pytest.approx(u - cu, abs=1e-6)
    assert row[fields.index("DVL_V")] == pytest.approx(v - cv, abs=1e-6)
    assert row[fields.index("DVL_VALID")] == 1.0


def test_dvl_noise_and_dropouts_have_the_configured_rates():
    env = sandbox.parallel_env(
        scenario="multi",
        robots=8,
        sensors=["sonar", {"name": "dvl", "noise_std_m_s": 0.01, "dropout_prob": 0.25}],
    )
    env.reset(seed=0)
    fields = [f.name for f in env.observation_fields]
    valid, noise = [], []
    for _ in range(200):
        obs, *_ = env.step({a: [0.0, 0.0] for a in env.agents})
        for row in obs.values():
            valid.append(row[fields.index("DVL_VALID")])
            if valid[-1]:
                noise.append(row[fields.index("DVL_U")] - row[fields.index("U")])
    assert 1 - np.mean(valid) == pytest.approx(0.25, abs=0.03)  # 1600 draws: 3 sigma < 0.033
    assert np.std(noise) == pytest.approx(0.01, rel=0.08)


def test_no_current_is_the_scenarios_own_and_the_same_bits_as_before():
    a = sandbox.parallel_env(scenario="multi", robots=4)
    b = sandbox.parallel_env(scenario="multi", robots=4, current=None)
    for env in (a, b):
        env.reset(seed=3)
        for _ in range(30):
            env.step({x: [1.0, 0.2] for x in env.agents})
    np.testing.assert_array_equal(a.world.robot_states, b.world.robot_states)


# -- bad input -----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("current", "words"),
    [
        ({"kind": "vortex", "center_m": [1, 1], "core_radius_m": -1, "peak_speed_m_s": 0.1},
         "core_radius_m=-1"),
        ({"kind": "uniform", "speed_m_s": float("nan"), "heading_deg": 0}, "speed_m_s=nan"),
        ({"kind": "swirl"}, "kind='swirl' is unknown"),
        ({"kind": "grid", "file": "no/such.nc"}, "does not exist"),
        (["vortex", {"kind": "tidal", "speed_m_s": 0.1}], "missing key(s) ['heading_deg',"),
        ("nope", "current='nope' is unknown"),
        (3.5, "must be a conf/current name"),
    ],
)  # fmt: skip
def test_a_bad_current_is_a_one_line_error(current, words):
    with pytest.raises(ConfigError) as error:
        sandbox.parallel_env(scenario="multi", current=current)
    assert words in str(error.value) and "\n" not in str(error.value)


def test_a_grid_that_does_not_cover_the_tank_or_holds_nan_in_it_is_refused(tmp_path):
    xs, ys = np.linspace(0, 3, 4), np.linspace(0, 3, 4)
    u = np.zeros((1, 4, 4))
    path = tmp_path / "small.npz"
    np.savez(path, u=u, v=u, x=xs, y=ys)
    (field,) = current_from({"kind": "grid", "file": str(path)})
    with pytest.raises(ConfigError, match="must cover the tank"):
        check_covers([field], (0.0, 0.0, 6.0, 5.0))
    bad = u.copy()
    bad[0, 1, 1] = np.nan
    np.savez(path, u=bad, v=u, x=xs, y=ys)
    (field,) = current_from({"kind": "grid", "file": str(path)})
    with pytest.raises(ConfigError, match="NaN or inf inside the tank"):
        check_covers([field], (0.0, 0.0, 3.0, 3.0))
    path.write_bytes(b"garbage")
    with pytest.raises(ConfigError, match="cannot be read as a grid"):
        current_from({"kind": "grid", "file": str(path)})


def test_the_shipped_grid_is_what_its_script_makes_and_samples_the_eddy_it_stores(tmp_path):
    import subprocess
    import sys
    from pathlib import Path

    import xarray

    root = Path(__file__).resolve().parents[1]
    made = tmp_path / "eddy.nc"
    subprocess.run([sys.executable, str(root / "examples" / "13_current_grid.py"), str(made)],
                   check=True, capture_output=True)  # fmt: skip
    with (
        xarray.open_dataset(made) as ours,
        xarray.open_dataset(root / "conf" / "current" / "eddy_grid.nc") as shipped,
    ):
        np.testing.assert_array_equal(ours["u"].values, shipped["u"].values)
    (grid,) = current_from("eddy_grid")
    eddy = currents.Vortex((2.0, 2.0), 0.8, 0.04 + 0.02 * math.sin(2 * math.pi * 15.0 / 60.0))
    for x, y in ((2.9, 2.3), (1.2, 2.8)):  # between grid points: the bilinear error is small
        assert water([grid], x, y, 15.0)[:2] == pytest.approx(water([eddy], x, y)[:2], abs=5e-4)
