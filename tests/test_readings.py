"""The paper's readings as options: speed modes, the side gate, the basic method's turn, the
scenario variants, and the conf/reading group that sets them together."""

import math

import numpy as np
import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

import agents
import sandbox
from agents.fuzzy import infer_one
from sandbox import contract
from sandbox.config.files import load_yaml
from sandbox.config.rules import ConfigError
from sandbox.params import robot_params
from sandbox.scenarios.builders import build, scenario_config


def observation(l1=0.8, l2=0.8, r1=0.8, r2=0.8, alpha=0.0, distance=2.0, u=0.0, r=0.0):
    return np.array([l1, l2, r1, r2, alpha, distance, u, 0.0, r], dtype=np.float32)


def open_water_speed(**fuzzy) -> float:
    """Surge speed (m/s) of the fuzzy planner after 20 s in open water, target far ahead."""
    env = sandbox.parallel_env(scenario="random", obstacles=0, start=[0.5, 2.5], target=[5.5, 2.5])
    obs, _ = env.reset(seed=0)
    controller = agents.make("fuzzy", **fuzzy)
    for _ in range(200):
        obs, *_ = env.step({"sur_0": controller.act(obs["sur_0"])})
    return float(obs["sur_0"][contract.U])


@pytest.mark.parametrize("mode", ["constant", "normalised"])
def test_constant_and_normalised_speeds_fly_top_speed_in_open_water(mode):
    assert open_water_speed(speed_mode=mode) == pytest.approx(
        robot_params().top_speed_m_s, rel=0.02
    )


def test_proportional_speed_flies_the_open_water_step_over_six():
    step = infer_one(0.8, 0.8, 0.0)[1]  # the VF centroid, about 4.9 of 6
    expected = step / 6 * robot_params().top_speed_m_s
    assert open_water_speed(speed_mode="proportional") == pytest.approx(expected, rel=0.02)


def test_speed_modes_map_a_step_to_a_fraction_of_top_speed():
    normalised = agents.make("fuzzy", speed_mode="normalised")
    clear = normalised.open_water_step
    assert normalised.speed_fraction(clear) == pytest.approx(1.0)
    assert normalised.speed_fraction(clear / 2) == pytest.approx(0.5)  # nearer is slower
    assert agents.make("fuzzy", speed_mode="proportional").speed_fraction(3.0) == pytest.approx(0.5)
    assert agents.make("fuzzy", speed_mode="constant").speed_fraction(0.5) == 1.0


@pytest.mark.parametrize("beam", ["l1", "r2"])
def test_a_side_echo_beyond_the_gate_is_ignored_and_one_inside_it_is_not(beam):
    gated = agents.make("fuzzy", side_gate_m="eq14")
    assert gated.side_gate_m == pytest.approx(0.158 * (1 - math.cos(math.radians(60))) + 0.17)
    clear = gated.decide(observation())
    assert gated.decide(observation(**{beam: 0.30})) == clear  # 0.30 m > 0.249 m: no echo
    assert gated.decide(observation(**{beam: 0.20})) != clear
    ungated = agents.make("fuzzy", side_gate_m=None)
    assert ungated.decide(observation(**{beam: 0.30})) != clear
    front = gated.decide(observation(l2=0.30))  # the front beams are never gated
    assert front != clear


def test_the_batched_path_gates_like_the_single_one():
    controllers = [agents.make("fuzzy") for _ in range(3)]
    obs = np.stack([observation(l1=0.3), observation(r2=0.2), observation(l1=0.1, alpha=0.4)])
    batched = agents.act_all(controllers, obs)
    single = np.array([c.act(o) for c, o in zip(controllers, obs, strict=True)])
    np.testing.assert_allclose(batched, single, atol=1e-6)


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("speed_mode", "fast", "speed_mode='fast' is unknown"),
        ("side_gate_m", 2.0, r"side_gate_m=2.0 must be null, 'eq14' or a distance in \(0, 0.8\]"),
        ("side_gate_m", "wide", "side_gate_m='wide'"),
        ("cruise_speed", math.nan, r"agent.cruise_speed=nan must be a finite number in \(0, 1\]"),
        ("tie", "right", "tie='right' is unknown"),
    ],
)
def test_bad_reading_options_are_one_line_config_errors(key, value, message):
    with pytest.raises(ConfigError, match=message):
        agents.make("fuzzy", **{key: value})


def test_basic_avoid_turn_acts_against_the_target_bearing():
    # target 45 deg to the left, obstacle nearer on the left: a 45 deg course off the target
    # line is the current heading; a 90 deg one is 45 deg to the right
    obs = observation(l2=0.2, alpha=math.radians(45), u=0.05)
    at_45 = agents.make("basic", avoid_reference="target", avoid_turn_deg=45.0)
    at_90 = agents.make("basic", avoid_reference="target", avoid_turn_deg=90.0)
    assert at_45.avoid_theta(-1.0, math.radians(45)) == pytest.approx(0.0)
    assert at_90.avoid_theta(-1.0, math.radians(45)) == pytest.approx(-math.pi / 4)
    assert abs(at_45.act(obs)[contract.YAW]) < 1e-6 < -at_90.act(obs)[contract.YAW]
    # never towards the nearer side: target far left, obstacle left -> hold the heading
    assert at_45.avoid_theta(-1.0, math.radians(80)) == 0.0


def test_basic_heading_turns_saturate_the_yaw_rate_above_24_deg():
    obs = observation(l2=0.2, u=0.05)
    yaws = [agents.make("basic", avoid_turn_deg=d).act(obs)[contract.YAW] for d in (30, 45, 90)]
    assert yaws[0] == yaws[1] == yaws[2] == -1.0  # the top yaw moment, whatever the angle
    assert agents.make("basic", avoid_turn_deg=10).act(obs)[contract.YAW] > -1.0
    with pytest.raises(ConfigError, match="avoid_reference='bow' is unknown"):
        agents.make("basic", avoid_reference="bow")


def test_agent_defaults_follow_reading_paper():
    paper = load_yaml("reading", "paper")["reading"]
    fuzzy, basic = agents.config("fuzzy"), agents.config("basic")
    assert {k: fuzzy[k] for k in paper["fuzzy"]} == paper["fuzzy"]
    assert {k: basic[k] for k in paper["basic"]} == paper["basic"]
    assert scenario_config("front")["mover_variant"] == paper["front_mover"]


@pytest.mark.parametrize("name", ["previous", "constant", "crossing", "basic_target"])
def test_a_reading_reaches_the_agent_and_scenario_configs_through_hydra(name):
    with initialize_config_module("conf", version_base="1.3"):
        fuzzy = compose("job", overrides=[f"reading={name}", "scenario=front"])
        basic = compose("job", overrides=[f"reading={name}", "agent=basic"])
    reading = OmegaConf.to_container(fuzzy.reading, resolve=True)
    agent = OmegaConf.to_container(fuzzy.agent, resolve=True)
    assert reading["name"] == name
    assert {k: agent[k] for k in reading["fuzzy"]} == reading["fuzzy"]
    basic_agent = OmegaConf.to_container(basic.agent, resolve=True)
    assert {k: basic_agent[k] for k in reading["basic"]} == reading["basic"]
    scenario = OmegaConf.to_container(fuzzy.scenario, resolve=True)
    assert scenario["mover_variant"] == reading["front_mover"]


def test_the_crossing_mover_crosses_the_start_target_line():
    cfg = scenario_config("front")
    head_on = build(cfg, np.random.default_rng(0), 0.155).movers[0]
    crossing = build({**cfg, "mover_variant": "crossing"}, np.random.default_rng(0), 0.155)
    mover = crossing.movers[0]
    assert head_on.start[1] == pytest.approx(0.95)  # on the line
    assert mover.start[1] < 0.95 and mover.script.heading_rad == pytest.approx(math.pi / 2)
    with pytest.raises(ConfigError, match="mover_variant='diagonal' is unknown"):
        build({**cfg, "mover_variant": "diagonal"}, np.random.default_rng(0), 0.155)


@pytest.mark.parametrize("scenario", ["front", "side"])
def test_a_lateral_start_offset_moves_the_start_across_its_line(scenario):
    cfg = {**scenario_config(scenario), "jitter": {}}
    base = build(cfg, np.random.default_rng(0), 0.155).robots[0]
    moved = build({**cfg, "start_lateral_offset_m": 0.15}, np.random.default_rng(0), 0.155).robots[
        0
    ]
    shift = np.subtract(moved.start, base.start)
    line = np.subtract(base.target, base.start)
    assert np.hypot(*shift) == pytest.approx(0.15)
    assert np.dot(shift, line) == pytest.approx(0.0, abs=1e-12)
    assert line[0] * shift[1] - line[1] * shift[0] > 0  # to the left


def test_replan_step_holds_a_decision_until_its_step_is_flown():
    held = agents.make("fuzzy", speed_mode="constant", replan_step_m=0.05)
    held.reset(seed=0)
    clear = observation(alpha=0.5, u=0.1)
    blocked = observation(l2=0.1, alpha=0.5, u=0.1)  # an echo appears after the decision
    first = held.act(clear)
    step_m = held.decide(clear)[1] * 0.05  # S_a x 5 cm, about 0.25 m
    assert np.array_equal(held.act(blocked), first)  # 1 cm flown: the decision holds
    for _ in range(int(step_m / 0.01)):
        action = held.act(blocked)
    assert not np.array_equal(action, first)  # flown its step: decided anew, on the echo
    every_read = agents.make("fuzzy", speed_mode="constant")
    assert not np.array_equal(every_read.act(blocked), every_read.act(clear))
    with pytest.raises(ConfigError, match=r"replan_step_m=0\.05 needs speed_mode=constant"):
        agents.make("fuzzy", speed_mode="normalised", replan_step_m=0.05)
