"""Controllers: the shared protocol, the pilot on the robot model, and each rule by hand."""

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import agents
import sandbox
from agents.base import act_all
from agents.fuzzy import infer_one
from sandbox import contract
from sandbox.config.files import config_names
from sandbox.config.rules import ConfigError
from sandbox.params import robot_params
from tests.helpers.configs import SELF_CONTAINED

ROOT = Path(__file__).resolve().parents[1]


def observation(l1=0.8, l2=0.8, r1=0.8, r2=0.8, alpha=0.0, distance=2.0, u=0.0, v=0.0, r=0.0):
    return np.array([l1, l2, r1, r2, alpha, distance, u, v, r], dtype=np.float32)


@pytest.mark.parametrize("name", SELF_CONTAINED)
def test_every_controller_maps_observations_into_the_action_space(name):
    env = sandbox.parallel_env(scenario="random")
    env.reset(seed=0)
    controller = agents.make(name)
    controller.reset(seed=0)
    controller.attach(env, 0)  # every project controller has it; orca reads env.scene()
    space, rng = env.action_space("sur_0"), np.random.default_rng(0)
    for _ in range(200):
        obs = env.observation_space("sur_0").sample()
        action = controller.act(obs)
        assert action.shape == (2,) and space.contains(action.astype(np.float32))
    assert not np.isnan(controller.act(observation(alpha=rng.uniform(-3, 3)))).any()


def test_the_random_policy_is_reproducible_from_its_seed():
    a, b = agents.make("random"), agents.make("random")
    a.reset(seed=4)
    b.reset(seed=4)
    obs = observation()
    assert np.array_equal([a.act(obs) for _ in range(20)], [b.act(obs) for _ in range(20)])


def test_batched_fuzzy_decisions_equal_one_by_one_decisions():
    controllers = [agents.make("fuzzy") for _ in range(6)]
    rng = np.random.default_rng(1)
    obs = np.array(
        [observation(*rng.uniform(0, 0.8, 4), alpha=rng.uniform(-2, 2), u=0.05) for _ in range(6)]
    )
    batched = act_all(controllers, obs)
    single = np.array([c.act(o) for c, o in zip(controllers, obs, strict=True)])
    np.testing.assert_allclose(batched, single, atol=1e-6)


def test_fuzzy_controller_feeds_the_nearer_reading_of_each_side():
    controller = agents.make("fuzzy")
    obs = observation(l1=0.6, l2=0.3, r1=0.7, r2=0.5, alpha=0.2)
    assert controller.decide(obs) == pytest.approx(infer_one(0.3, 0.5, 0.2, controller.rules))


def test_echoes_beyond_the_target_are_ignored_and_nearer_ones_kept():
    controller = agents.make("basic")
    masked = controller.sonar(observation(l1=0.2, l2=0.55, alpha=0.0, distance=0.5))
    np.testing.assert_allclose(masked, [0.2, 0.8, 0.8, 0.8])  # 0.55 > 0.5: past the target
    kept = controller.sonar(observation(l1=0.45, distance=0.5))
    np.testing.assert_allclose(kept, [0.45, 0.8, 0.8, 0.8])  # nearer than the target
    keep = agents.make("basic", ignore_beyond_target=False)
    np.testing.assert_allclose(keep.sonar(observation(l2=0.7, distance=0.5)), [0.8, 0.7, 0.8, 0.8])


def test_basic_thresholds_are_the_safety_distances_of_eq_13_and_14():
    basic = agents.make("basic")
    assert basic.front_m == pytest.approx(0.158 + 0.155 + 0.015)  # Eq. 13 + time lag
    assert basic.side_m == pytest.approx(0.158 * (1 - math.cos(math.radians(60))) + 0.17)


def test_basic_turns_away_from_the_nearer_side_slower_and_goes_straight_when_clear():
    basic = agents.make("basic")
    left = basic.act(observation(l2=0.2, r1=0.6, u=0.1))
    right = basic.act(observation(l2=0.6, r1=0.2, u=0.1))
    clear = basic.act(observation(alpha=0.0, u=0.1))
    assert left[contract.YAW] < 0 < right[contract.YAW]  # away from the obstacle
    assert left[contract.SURGE] < clear[contract.SURGE]  # slower while avoiding
    assert clear[contract.YAW] == pytest.approx(0.0, abs=1e-6)


def test_potential_field_is_pushed_away_from_an_echo_and_pulled_to_the_target():
    apf = agents.make("apf")
    assert apf.act(observation(l2=0.25, alpha=0.0))[contract.YAW] < 0
    assert apf.act(observation(alpha=0.5))[contract.YAW] > 0


def test_pilot_holds_the_commanded_speed_and_yaw_rate_on_the_robot_model():
    env = sandbox.parallel_env(scenario="random", obstacles=0, start=[1.0, 2.5], target=[5.0, 2.5])
    obs, _ = env.reset(seed=0)
    pilot = agents.make("fuzzy").pilot
    robot = robot_params()
    for _ in range(100):  # straight at 60 % of top speed
        obs, *_ = env.step({"sur_0": pilot.command(0.0, 0.6, obs["sur_0"])})
    assert obs["sur_0"][contract.U] == pytest.approx(0.6 * robot.top_speed_m_s, rel=0.02)
    theta = 0.2  # a held heading error asks for gain x theta rad/s
    for _ in range(30):
        obs, *_ = env.step({"sur_0": pilot.command(theta, 0.6, obs["sur_0"])})
    assert obs["sur_0"][contract.R] == pytest.approx(pilot.constants.gain * theta, rel=0.02)


def test_unknown_agents_and_targets_give_one_line_errors():
    with pytest.raises(ConfigError, match=r"agent='nobody' is unknown"):
        agents.make("nobody")
    with pytest.raises(ConfigError, match=r"agent\._target_ is not set"):
        agents.make("external")
    with pytest.raises(ConfigError, match=r"no_such\.Module"):
        agents.instantiate({"_target_": "no_such.Module"})


@pytest.mark.parametrize(
    ("name", "params", "message"),
    [
        (
            "apf",
            {"cruise_speed": math.nan},
            "agent.cruise_speed=nan must be a finite number in (0, 1]",
        ),
        (
            "apf",
            {"attraction": "abc"},
            "agent.attraction='abc' must be a finite number in [0, 1e+06]",
        ),
        (
            "apf",
            {"influence_m": -1},
            "agent.influence_m=-1 must be a finite number in (0, 100] (m)",
        ),
        (
            "basic",
            {"avoid_speed": math.nan},
            "agent.avoid_speed=nan must be a finite number in (0, 1]",
        ),
        (
            "basic",
            {"avoid_turn_deg": 1e9},
            "agent.avoid_turn_deg=1e+09 must be a finite number in [0, 180]",
        ),
        ("basic", {"lag_m": math.nan}, "agent.lag_m=nan must be a finite number in [0, 1] (m)"),
        (
            "fuzzy",
            {"turning_radius_m": -1},
            "agent.turning_radius_m=-1 must be a finite number in (0, 10]",
        ),
        ("fuzzy", {"cruise_speed": 2}, "agent.cruise_speed=2 must be a finite number in (0, 1]"),
        (
            "fuzzy",
            {"pilot": {"heading_gain_per_s": math.inf}},
            "agent.pilot.heading_gain_per_s=inf",
        ),
        (
            "fuzzy",
            {"ignore_beyond_target": "no"},
            "agent.ignore_beyond_target='no' must be true or false",
        ),
        (
            "orca",
            {"max_neighbors": 2.5},
            "agent.max_neighbors=2.5 must be a whole number in [0, 10000]",
        ),
        ("random", {"hold_steps": 0}, "agent.hold_steps=0 must be a whole number >= 1"),
    ],
)
def test_a_controller_parameter_out_of_range_is_a_one_line_error(name, params, message):
    if name == "orca":
        pytest.importorskip("pyrvo")
    with pytest.raises(ConfigError) as raised:
        agents.make(name, **params)
    assert str(raised.value).startswith(message) and "\n" not in str(raised.value)


def test_a_controller_of_your_own_plugs_in_through_instantiate():
    result = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "03_own_controller.py")],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    )
    assert "'reached'" in result.stdout


@pytest.mark.parametrize("example", ["01_random_rollout.py", "02_fuzzy_front.py"])
def test_examples_run(example):
    subprocess.run(
        [sys.executable, str(ROOT / "examples" / example)],
        check=True,
        capture_output=True,
        timeout=120,
    )


def reach_without_contact(scenario: str, name: str, seeds: range, **kwargs) -> list[bool]:
    outcomes = []
    for seed in seeds:
        env = sandbox.parallel_env(scenario=scenario, **kwargs)
        obs, _ = env.reset(seed=seed)
        controller = agents.make(name)
        controller.reset(seed)
        while env.agents:
            obs, _, _, _, infos = env.step({"sur_0": controller.act(obs["sur_0"])})
        outcomes.append(infos["sur_0"]["reached"] and infos["sur_0"]["contacts"] == 0)
    return outcomes


@pytest.mark.parametrize("scenario", ["front", "side"])
@pytest.mark.parametrize("name", ["fuzzy", "basic"])
def test_paper_methods_reach_the_target_without_contact_in_the_paper_scenarios(scenario, name):
    assert all(reach_without_contact(scenario, name, range(20)))


def test_fuzzy_reaches_most_random_targets_among_20_obstacles():
    outcomes = reach_without_contact("random", "fuzzy", range(10), obstacles=20)
    assert sum(outcomes) > len(outcomes) / 2


def test_the_scenario_pictures_example_writes_one_picture_per_scenario(tmp_path):
    script = ROOT / "examples" / "04_scenario_pictures.py"
    subprocess.run(
        [sys.executable, str(script), str(tmp_path)], check=True, capture_output=True, timeout=180
    )
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == [f"scenario_{s}.png" for s in config_names("scenario")]
    assert {"front", "side", "random", "multi"} <= set(config_names("scenario"))


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["--vz", "bogus", "--plot", "x.png"], "vz='bogus' is unknown"),
        (["--plot", "no_such_folder/x.png"], "the folder 'no_such_folder' does not exist"),
        (["--plot", "x.xyz"], "matplotlib writes no '.xyz' files"),
    ],
)
def test_the_fuzzy_inspector_refuses_bad_input_before_plotting(args, words, tmp_path):
    done = subprocess.run(
        [sys.executable, "-m", "agents.fuzzy", *args],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    last = done.stderr.strip().splitlines()[-1]
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert last.startswith("python -m agents.fuzzy: error: ") and words in last
    assert not list(tmp_path.iterdir())


class Plain:
    """A controller of the minimal protocol: ``reset`` and ``act``, no ``attach``."""

    def reset(self, seed=None):
        pass

    def act(self, observation):
        return np.zeros(2, np.float32)


def test_attach_reaches_a_controller_that_declares_it_and_skips_one_that_does_not():
    env = sandbox.parallel_env(scenario="multi", robots=2)
    env.reset(seed=0)
    orca = agents.make("orca")
    agents.attach(orca, env, 1)
    assert orca.env is env and orca.index == 1
    agents.attach(Plain(), env, 0)  # no attach: nothing to call, no error
    assert agents.base.Controller.attach(agents.make("fuzzy"), env, 0) is None


@pytest.mark.parametrize("name", SELF_CONTAINED)
def test_act_takes_a_list_and_refuses_a_short_nan_or_non_numeric_observation_in_one_line(name):
    env = sandbox.parallel_env(scenario="random")
    observations, _ = env.reset(seed=0)
    controller = agents.make(name)
    controller.reset(seed=0)
    controller.attach(env, 0)
    good, twin = observations["sur_0"], agents.make(name)
    twin.reset(seed=0)
    twin.attach(env, 0)
    assert np.array_equal(controller.act(good.tolist()), twin.act(good))  # a list is numbers
    nan = good.copy()
    nan[4] = np.nan
    for bad, words in ((good[:3], "shape (3,)"), (nan, "nan at index 4"), ("abc", "numbers")):
        with pytest.raises(ValueError) as error:
            controller.act(bad)
        assert words in str(error.value) and "\n" not in str(error.value)
