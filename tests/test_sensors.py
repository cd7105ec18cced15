"""Sensors as a list (``sandbox.sensing.sensors``): the default observation is the contract's, other
sensors add fields after index 8, the compass reads headings set by hand, a sonar may have any
number of beams, bad settings get one-line errors, and ``conf/sensor`` composes under Hydra."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from omegaconf import OmegaConf
from pettingzoo.test import api_test, parallel_api_test

import agents
import sandbox
from experiments.launching import job
from sandbox import contract
from sandbox.config.files import config_names, load_yaml
from sandbox.config.rules import ConfigError
from sandbox.params import sonar_params
from sandbox.physics.shapes import Rect
from sandbox.sensing import sensors
from tests.helpers.worlds import lone_robot

COMPASS = ["sonar", "compass"]
HEADING = [contract.OBS_SIZE, contract.OBS_SIZE + 1]  # the compass's cos psi, sin psi


def rollout(steps: int = 40, **config) -> list[np.ndarray]:
    """sur_0's observations over a seeded episode of full surge and a little yaw, until it
    ends or ``steps`` have passed."""
    env = sandbox.parallel_env(**config)
    obs, _ = env.reset(seed=3)
    seen = [obs["sur_0"]]
    for _ in range(steps):
        if "sur_0" not in env.agents:
            break
        obs, *_ = env.step({a: np.array([1.0, 0.3], np.float32) for a in env.agents})
        seen.append(obs["sur_0"])
    return seen


def compass_world(heading: float, noise_std_rad: float = 0.0, seed: int = 0):
    """A robot alone at ``heading`` carrying the sonar and a compass."""
    (mount,) = sensors.configure({"sonar": {}, "compass": {"noise_std_rad": noise_std_rad}})
    world = lone_robot(heading=heading, seed=seed)
    return world, mount.build(world.robot, np.random.default_rng(seed))


def test_the_default_sensors_give_the_contract():
    env = sandbox.parallel_env(scenario="front")
    assert env.observation_fields == contract.OBSERVATION
    assert env.observation_space("sur_0").shape == (contract.OBS_SIZE,)


@pytest.mark.parametrize("normalize", [False, True])
def test_a_compass_leaves_indices_0_to_8_as_they_were(normalize):
    # Noisy sonar and a noisy compass: their random streams must not share draws.
    config = {"scenario": "random", "obstacles": 10, "sonar": "noisy", "normalize_obs": normalize}
    plain = rollout(**config)
    noisy_compass = {"sonar": {}, "compass": {"noise_std_rad": 0.1}}
    carried = rollout(**config, sensors=noisy_compass)
    for a, b in zip(plain, carried, strict=True):
        assert b.shape == (contract.OBS_SIZE + 2,)
        np.testing.assert_array_equal(a, b[: contract.OBS_SIZE])


def test_the_compass_fields_follow_index_8_in_the_listed_order():
    env = sandbox.parallel_env(scenario="front", sensors=COMPASS)
    names = [field.name for field in env.observation_fields]
    assert names == [*(f.name for f in contract.OBSERVATION), "HEADING_COS", "HEADING_SIN"]
    space = env.observation_space("sur_0")
    assert space.shape == (11,)
    np.testing.assert_array_equal(space.low[HEADING], [-1, -1])
    np.testing.assert_array_equal(space.high[HEADING], [1, 1])


@pytest.mark.parametrize("heading_deg", [0.0, 90.0, -135.0, 180.0, 33.0])
def test_a_robot_placed_at_a_heading_reads_its_cosine_and_sine(heading_deg):
    psi = math.radians(heading_deg)
    world, compass = compass_world(psi)
    compass.refresh(world)
    np.testing.assert_allclose(compass.values, [[math.cos(psi), math.sin(psi)]], atol=1e-12)


def test_the_env_reads_the_heading_the_infos_report():
    env = sandbox.parallel_env(scenario="front", sensors=COMPASS)
    obs, infos = env.reset(seed=0)
    for _ in range(30):  # turning, so the heading changes
        psi = infos["sur_0"]["heading_rad"]
        expected = [math.cos(psi), math.sin(psi)]
        np.testing.assert_allclose(obs["sur_0"][HEADING], expected, atol=1e-6)
        obs, _, _, _, infos = env.step({"sur_0": [0.5, 1.0]})


def test_compass_noise_has_the_configured_spread_and_no_bias():
    psi = math.radians(170.0)  # near the wrap, where an angle's noise would jump
    world, compass = compass_world(psi, noise_std_rad=0.05, seed=4)
    errors = []
    for _ in range(4000):
        compass.refresh(world)
        cos, sin = compass.values[0]
        assert math.hypot(cos, sin) == pytest.approx(1.0)
        errors.append(math.remainder(math.atan2(sin, cos) - psi, math.tau))
    # 4000 draws: the sample spread is within 3 % of sigma and the mean within 3 sigma/sqrt(n).
    assert np.std(errors) == pytest.approx(0.05, rel=0.03)
    assert abs(np.mean(errors)) < 3 * 0.05 / math.sqrt(4000)


def test_normalized_observations_stay_inside_the_space_with_a_compass():
    env = sandbox.parallel_env(scenario="front", sensors=COMPASS, normalize_obs=True)
    space = env.observation_space("sur_0")
    for obs in rollout(200, scenario="front", sensors=COMPASS, normalize_obs=True):
        assert space.contains(obs)
    np.testing.assert_array_equal(env.obs_scale[HEADING], [1, 1])


def test_pettingzoo_parallel_and_aec_api_with_a_compass():
    parallel_api_test(sandbox.parallel_env(scenario="multi", sensors=COMPASS), num_cycles=200)
    api_test(sandbox.env(scenario="multi", sensors=COMPASS), num_cycles=50)


def test_a_one_beam_sonar_reads_the_gap_to_a_wall_ahead():
    # The wall at x = 2, the robot at x = 1.5 facing it: the hull is 2 - 1.5 - R from it.
    one = sonar_params(mount_deg=[0.0])
    world = lone_robot(bounds=(-20.0, -20.0, 2.0, 20.0), start=(1.5, 0.0), sonar=one)
    assert world.readings.shape == (1, 1)
    assert world.readings[0, 0] == pytest.approx(0.5 - world.robot.radius_m, abs=1e-3)


def test_a_six_beam_sonar_sees_a_box_behind_and_leads_the_observation():
    # Beams every 60 deg; a box's face 0.3 m behind the robot's hull (robot at the origin,
    # facing +x): only the beam at 180 deg sees it.
    six = [0.0, 60.0, 120.0, 180.0, -120.0, -60.0]
    env = sandbox.parallel_env(scenario="front", sonar={"mount_deg": six}, sensors=COMPASS)
    names = [field.name for field in env.observation_fields]
    assert names[:6] == ["B1", "B2", "B3", "B4", "B5", "B6"]
    assert names[6:] == ["ALPHA", "DISTANCE", "U", "V", "R", "HEADING_COS", "HEADING_SIN"]
    assert env.observation_space("sur_0").shape == (13,)
    r = sandbox.params.robot_params().radius_m
    box = Rect(x=-(r + 0.3) - 0.05, y=0.0, hw=0.05, hh=0.2)  # its right face at x = -(r + 0.3)
    world = lone_robot(obstacles=[box], sonar=sonar_params(mount_deg=six))
    far = world.sonar.params.max_range_m
    np.testing.assert_allclose(world.readings[0], [far, far, far, 0.3, far, far], atol=1e-3)


def test_the_other_fields_mean_the_same_whatever_the_beam_count():
    default = rollout(scenario="front")
    three = rollout(scenario="front", sonar={"mount_deg": [90.0, 0.0, -90.0]})
    for a, b in zip(default, three, strict=True):
        np.testing.assert_array_equal(a[contract.ALPHA :], b[3:])


@pytest.mark.parametrize("agent", ["fuzzy", "basic", "apf", "orca"])
def test_the_four_beam_controllers_refuse_another_beam_count(agent):
    with pytest.raises(ConfigError, match=r"gives 3 beam\(s\); \w+ reads four") as err:
        agents.make(agent, sonar={"mount_deg": [60.0, 0.0, -60.0]})
    assert "\n" not in str(err.value)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"sensors": ["compass"]}, "sensors=['compass'] must include 'sonar'"),
        ({"sensors": ["sonar", "sonar"]}, "lists ['sonar'] more than once"),
        ({"sensors": ["sonar", "lidar"]}, "sensor='lidar' is unknown; choose one of"),
        ({"sensors": "compass"}, "sensors='compass' must be a list of conf/sensor names"),
        ({"sensors": [3]}, "sensors=[3] must be a list of conf/sensor names"),
        ({"sensors": {"sonar": {"noise_std_m": 0.1}}}, "the sonar's parameters are the sonar"),
        (
            {"sensors": {"sonar": {}, "compass": {"noise_std_rad": -1}}},
            "sensor.compass.noise_std_rad=-1 must be a finite number in [0, 3.14159] (rad)",
        ),
        (
            {"sensors": [{"name": "compass", "noise_std_rad": float("nan")}, "sonar"]},
            "sensor.compass.noise_std_rad=nan must be a finite number",
        ),
        (
            {"sensors": {"sonar": None, "compass": {"bias_rad": 0.1}}},
            "sensor.compass: unknown key(s) ['bias_rad']; allowed: ['noise_std_rad']",
        ),
        (
            {"sensors": {"sonar": {}, "compass": {"_target_": "sandbox.nowhere.Compass"}}},
            "sensor.compass._target_='sandbox.nowhere.Compass' must name a sensor class",
        ),
        ({"sonar": {"mount_deg": []}}, "sonar.mount_deg=[] must be a list of 1 to 64 beam"),
        ({"sonar": {"mount_deg": [90, 200]}}, "sonar.mount_deg=[90, 200] must be a list of 1"),
        ({"sonar": {"mount_deg": 90}}, "sonar.mount_deg=90 must be a list of 1 to 64"),
        ({"sonar": {"mount_deg": "left"}}, "sonar.mount_deg='left' must be a list of 1"),
        ({"sonar": {"mount_deg": [0.0] * 65}}, "must be a list of 1 to 64 beam angles, each"),
    ],
)
def test_bad_sensor_settings_give_a_one_line_error(kwargs, message):
    with pytest.raises(ConfigError) as err:
        sandbox.parallel_env(scenario="front", **kwargs)
    assert message in str(err.value) and "\n" not in str(err.value)


def test_clashing_field_names_are_refused():
    world, compass = compass_world(0.0)
    with pytest.raises(ConfigError, match=r"\['HEADING_COS', 'HEADING_SIN'\] appear more"):
        sensors.observation_fields([world.sonar, compass, compass])


def follows_the_protocol(sensor, world) -> None:
    """``sensor`` has what ``sandbox.sensing.sensors.Sensor`` asks, and its refresh fills
    ``values``."""
    assert dataclasses.is_dataclass(sensor.params_type)
    assert sensor.fields and all(isinstance(f, contract.Field) for f in sensor.fields)
    sensor.refresh(world)
    assert sensor.values.shape == (len(world.bodies), len(sensor.fields))
    assert np.isfinite(sensor.values).all()


def test_the_sonar_and_every_conf_sensor_follow_the_protocol():
    world = lone_robot()
    follows_the_protocol(world.sonar, world)
    assert world.sensors[0] is world.sonar
    assert load_yaml("sensor", sensors.SONAR) == {"sonar": {}}  # its parameters: conf/sonar
    others = [name for name in config_names("sensor") if name != sensors.SONAR]
    assert "compass" in others
    for name in others:
        (mount,) = sensors.configure(["sonar", name])
        follows_the_protocol(mount.build(world.robot, np.random.default_rng(0)), world)


def test_conf_sensor_composes_with_hydra_and_reaches_the_env():
    from hydra import compose, initialize_config_module

    overrides = ["sensor=[sonar,compass]", "sensor.compass.noise_std_rad=0.02", "scenario=front"]
    with initialize_config_module("conf", version_base="1.3"):
        default = compose("job")
        carried = compose("job", overrides=overrides)
        train = compose("train", overrides=["sensor=[sonar,compass]"])
    assert OmegaConf.to_container(default.sensor) == {"sonar": {}}
    assert (
        OmegaConf.to_container(train.sensor)["compass"] == load_yaml("sensor", "compass")["compass"]
    )
    kwargs = job.env_kwargs(carried)
    env = sandbox.parallel_env(**kwargs)
    assert env.observation_space("sur_0").shape == (11,)
    (mount,) = sensors.configure(kwargs["sensors"])
    assert mount.params.noise_std_rad == 0.02
