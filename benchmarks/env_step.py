"""Env steps per second against the bare world, MPE2's simple_spread and VMAS's navigation.

For ``front`` and for ``multi`` with 4 and 16 robots (and with 4 robots carrying the neighbour
tracker beside the sonar) it prints the PettingZoo env's steps/s
and agent-steps/s next to the world's own steps/s (the same world stepped directly with the
same thrust). Then, in the same run, the peers of the ``bench`` extra
(``pip install -e .[bench]``): MPE2 ``simple_spread`` (N=3, continuous, random actions; named
``simple_spread_v3`` before mpe2 1.2, ``simple_spread_v4`` since) and VMAS ``navigation`` on the
CPU (4 agents with 12-ray lidars and collisions, random actions) with 1 and with 64 vectorised
envs. A peer that is missing or fails stops the run with exit status 1 and says why: a
comparison that silently disappears is worse than none. ``--no-peers`` leaves them out on
purpose. Run: ``python -m benchmarks.env_step``.
"""

from __future__ import annotations

import argparse
import importlib
import sys

import numpy as np

import sandbox
from benchmarks.world_step import rate

MPE2_NAMES = ("simple_spread_v4", "simple_spread_v3")  # newest first
VMAS_AGENTS = 4


class PeerError(RuntimeError):
    """A comparator of the bench extra is missing or broken."""


def env_rates(config: dict) -> tuple[float, float, int]:
    """(env steps/s, world steps/s, robots), each from a fresh env reset with the same seed."""

    def fresh():
        env = sandbox.parallel_env(**config, max_time_s=3600.0)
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
    return env_rate, rate(lambda: world.step(surge, yaw)), n


def _peer_module(name: str):
    try:
        return importlib.import_module(name)
    except ImportError as err:
        raise PeerError(f"{name} is not installed ({err}): pip install -e '.[bench]'") from err


def mpe_rate() -> tuple[float, str]:
    """(env steps/s, the module's name) of MPE2's simple_spread under whichever name it has."""
    mpe2 = _peer_module("mpe2")
    for name in MPE2_NAMES:
        try:
            module = importlib.import_module(f"mpe2.{name}")
        except ImportError:
            continue
        break
    else:
        version = getattr(mpe2, "__version__", "?")
        raise PeerError(f"mpe2 {version} has none of {MPE2_NAMES}; add its new name to MPE2_NAMES")
    env = module.parallel_env(N=3, continuous_actions=True, max_cycles=10**9)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    spaces = {a: env.action_space(a) for a in env.agents}

    def step():
        env.step({a: rng.uniform(s.low, s.high).astype(np.float32) for a, s in spaces.items()})

    return rate(step), name


def vmas_rate(num_envs: int) -> float:
    """Batched steps/s of VMAS navigation on the CPU with ``num_envs`` vectorised envs."""
    vmas = _peer_module("vmas")
    torch = _peer_module("torch")
    torch.set_num_threads(1)  # one core, as our env uses
    env = vmas.make_env("navigation", num_envs=num_envs, device="cpu", seed=0, n_agents=VMAS_AGENTS)
    env.reset()
    generator = torch.Generator().manual_seed(0)

    def step():
        env.step([torch.rand(num_envs, 2, generator=generator) * 2 - 1 for _ in env.agents])

    return rate(step)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-peers", action="store_true", help="skip MPE2 and VMAS on purpose")
    args = parser.parse_args()
    print(
        f"{'case':<22} {'env steps/s':>12} {'agent-steps/s':>14} {'world steps/s':>14} "
        f"{'env/world':>10}"
    )
    ours = {}
    for name, config in [
        ("front", {"scenario": "front"}),
        ("multi-4", {"scenario": "multi", "robots": 4}),
        ("multi-4 tracker", {"scenario": "multi", "robots": 4, "sensors": ["sonar", "neighbours"]}),
        ("multi-16", {"scenario": "multi", "robots": 16}),
    ]:
        env_rate, world_rate, n = env_rates(config)
        ours[name] = env_rate * n
        print(
            f"{name:<22} {env_rate:>12,.0f} {env_rate * n:>14,.0f} {world_rate:>14,.0f} "
            f"{env_rate / world_rate:>10.2f}"
        )
    if args.no_peers:
        return
    try:
        mpe, mpe_name = mpe_rate()
        vmas = {k: vmas_rate(k) for k in (1, 64)}
    except PeerError as err:
        print(f"error: {err}", file=sys.stderr)
        sys.exit(1)
    print(f"{'MPE2 ' + mpe_name:<22} {mpe:>12,.0f} {3 * mpe:>14,.0f}   (N=3, continuous)")
    for k, batch_rate in vmas.items():
        print(
            f"{f'VMAS navigation x{k}':<22} {batch_rate * k:>12,.0f} "
            f"{batch_rate * k * VMAS_AGENTS:>14,.0f}   ({VMAS_AGENTS} agents, CPU, {k} envs)"
        )
    print("agent-steps/s, ours against each peer:")
    for name, agent_rate in ours.items():
        versus = [f"MPE2 {agent_rate / (3 * mpe):.2f}"]
        versus += [f"VMAS x{k} {agent_rate / (r * k * VMAS_AGENTS):.2f}" for k, r in vmas.items()]
        print(f"  {name:<10} " + ", ".join(versus))


if __name__ == "__main__":
    main()
