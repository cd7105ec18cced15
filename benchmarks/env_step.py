"""Env steps per second against the bare world and against MPE2's simple_spread.

For ``front`` and for ``multi`` with 4 and 16 robots it prints the PettingZoo env's steps/s
next to the world's own steps/s (the same world stepped directly with the same thrust), and
MPE2 ``simple_spread_v3`` (N=3, continuous actions, random actions; install with
``pip install -e .[bench]``) stepped in the same run. Run: ``python benchmarks/env_step.py``.
"""

from __future__ import annotations

import numpy as np
from world_step import rate  # this folder is on the path when run as a script

import sandbox


def env_rates(config: dict) -> tuple[float, float]:
    """(env steps/s, world steps/s), each from a fresh env reset with the same seed."""

    def fresh():
        env = sandbox.parallel_env(**config, max_time_s=1e9)
        env.reset(seed=0)
        return env

    env = fresh()
    action = np.array([0.5, 0.1], dtype=np.float32)
    actions = {a: action for a in env.agents}  # a finished robot's action is ignored

    def step():
        if env.agents:
            env.step(actions)
        else:  # every robot has finished: the env takes no step after the end
            env.reset(seed=0)

    env_rate = rate(step)
    world = fresh().world
    n = len(world.bodies)
    surge = [0.5 * world.robot.max_surge_n] * n
    yaw = [0.1 * world.robot.max_yaw_nm] * n
    return env_rate, rate(lambda: world.step(surge, yaw))


def mpe_rate() -> float | None:
    try:
        from mpe2 import simple_spread_v3
    except ImportError:
        return None
    env = simple_spread_v3.parallel_env(N=3, continuous_actions=True, max_cycles=10**9)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    spaces = {a: env.action_space(a) for a in env.agents}

    def step():
        env.step({a: rng.uniform(s.low, s.high).astype(np.float32) for a, s in spaces.items()})

    return rate(step)


def main() -> None:
    mpe = mpe_rate()
    print(
        f"{'case':<10} {'env steps/s':>12} {'world steps/s':>14} {'env/world':>10} {'env/MPE2':>9}"
    )
    for name, config in [
        ("front", {"scenario": "front"}),
        ("multi-4", {"scenario": "multi", "robots": 4}),
        ("multi-16", {"scenario": "multi", "robots": 16}),
    ]:
        env_rate, world_rate = env_rates(config)
        versus = f"{env_rate / mpe:>9.2f}" if mpe else f"{'n/a':>9}"
        print(
            f"{name:<10} {env_rate:>12,.0f} {world_rate:>14,.0f} "
            f"{env_rate / world_rate:>10.2f} {versus}"
        )
    if mpe:
        print(f"{'MPE2':<10} {mpe:>12,.0f}   (simple_spread_v3, N=3, continuous, random actions)")
    else:
        print("MPE2 not installed: pip install -e '.[bench]'")


if __name__ == "__main__":
    main()
