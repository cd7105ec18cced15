"""Property tests (hypothesis) of the env's input checks: whatever a user passes, either a
``ConfigError`` or ``ValueError`` comes back, or the env runs with finite numbers; a NaN never
enters the world.

Values are drawn from every class that broke something before: finite, non-finite, negative,
huge, tiny and of the wrong type, for one key at a time of the robot, the sonar, the episode
settings, the reward and the scenario overrides; actions likewise.
"""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import sandbox
from sandbox.config.files import load_yaml
from sandbox.config.rules import ConfigError

VALUES = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -1.0, 1e-300, 1e300, 0.5, 2.0, 10.0, 100.0]),
    st.integers(-5, 12),
    st.just(10**9),
    st.booleans(),
    st.none(),
    st.text(max_size=3),
    st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=5),
)
"""A value of any kind that a config key or keyword argument might be given."""

ROBOT = sorted(load_yaml("robot", "sur"))
SONAR = sorted(load_yaml("sonar", "us1000"))
EPISODE = sorted(k for k in load_yaml("env", "default") if k != "reward")
REWARD = sorted(load_yaml("env", "default")["reward"])
SCENARIO = ["obstacles", "obstacle_speed", "target", "start", "robots"]


@st.composite
def one_override(draw) -> dict:
    """The env's keyword arguments with one key, of any group, set to a drawn value."""
    group = draw(st.sampled_from(["robot", "sonar", "episode", "reward", "scenario"]))
    value = draw(VALUES)
    if group in ("robot", "sonar"):
        key = draw(st.sampled_from(ROBOT if group == "robot" else SONAR))
        return {group: {key: value}}
    if group == "reward":
        return {"reward": {draw(st.sampled_from(REWARD)): value}}
    key = draw(st.sampled_from(EPISODE if group == "episode" else SCENARIO))
    return {key: value}


def finite_run(env, steps: int = 20) -> None:
    """Reset and step ``env``; every observation, reward and state must be finite."""
    obs, _ = env.reset(seed=0)
    for _ in range(steps):
        if not env.agents:
            break
        assert np.isfinite(env.state()).all()
        assert all(np.isfinite(o).all() for o in obs.values())
        obs, rewards, *_ = env.step({a: np.array([1.0, 0.3]) for a in env.agents})
        assert all(np.isfinite(r) for r in rewards.values())
    assert np.isfinite(env.state()).all()


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenario=st.sampled_from(["front", "multi"]), override=one_override())
def test_any_config_value_is_refused_or_runs_finite(scenario, override):
    if scenario == "multi" and isinstance(override.get("robots"), int):
        override["robots"] = min(override["robots"], 6)  # keep the ring small enough to be fast
    try:
        env = sandbox.parallel_env(scenario=scenario, **override)
    except ConfigError as error:
        assert "\n" not in str(error)
        return
    finite_run(env)


ACTIONS = st.one_of(
    hnp.arrays(np.float64, 2, elements=st.floats(allow_nan=True, allow_infinity=True)),
    hnp.arrays(np.float32, st.integers(0, 4), elements=st.floats(-2, 2, width=32)),
    st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=3),
    st.floats(allow_nan=True),
    st.integers(-3, 3),
    st.text(max_size=2),
    st.none(),
    st.tuples(st.integers(-2, 2), st.integers(-2, 2)),
)


@settings(max_examples=100, deadline=None)
@given(actions=st.lists(ACTIONS, min_size=1, max_size=20))
def test_any_action_is_refused_or_keeps_the_world_finite(actions):
    env = sandbox.parallel_env(scenario="front")
    env.reset(seed=0)
    for action in actions:
        if not env.agents:
            break
        before = env.state().copy()
        try:
            obs, rewards, *_ = env.step({"sur_0": action})
        except ValueError:
            assert np.array_equal(env.state(), before)  # refused before the world moved
            continue
        assert np.isfinite(obs["sur_0"]).all() and np.isfinite(rewards["sur_0"])
        assert np.isfinite(env.state()).all()
