"""Env steps per second in water that moves and with sonar cross-talk, against the same
scenario in still water without it.

``multi`` with 4 robots (by default), every robot on the same constant command as in
``benchmarks.env_step`` (a new episode, the same seed, when the last has ended): still water,
then each
current of ``CURRENTS`` (the eddy of ``conf/current/vortex.yaml``, the eddy with a tide, the
grid ``conf/current/eddy_grid.nc``), then cross-talk on with each ``sonar.ping`` mode. The
cases take turns over ``--rounds`` rounds, so that all see the same load on the machine, and it
prints each one's median steps/s (per CPU second) and its ratio to the first case, measured in
the same run. Run: ``python -m benchmarks.ocean [--robots 4] [--rounds 5]``.
"""

from __future__ import annotations

import argparse
import statistics

import numpy as np

import sandbox
from benchmarks.world_step import rate

CASES = {
    "still water": {},
    "vortex": {"current": "vortex"},
    "vortex + tidal": {"current": ["vortex", "tidal"]},
    "grid (eddy_grid.nc)": {"current": "eddy_grid"},
    "cross-talk, same": {"sonar": {"crosstalk": True}},
    "cross-talk, random": {"sonar": {"crosstalk": True, "ping": "random"}},
    "cross-talk, slots": {"sonar": {"crosstalk": True, "ping": "slots"}},
}


def stepper(robots: int, config: dict):
    """A call that steps one env of ``multi`` with ``config``, resetting after its last robot."""
    env = sandbox.parallel_env(scenario="multi", robots=robots, **config)
    env.reset(seed=0)
    action = np.array([0.5, 0.2], dtype=np.float32)

    def step() -> None:
        if not env.agents:
            env.reset(seed=0)
        env.step({agent: action for agent in env.agents})

    return step


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, default=4)
    parser.add_argument("--rounds", type=int, default=5, help="rounds the cases take in turn")
    parser.add_argument("--seconds", type=float, default=1.0, help="length of one round (s)")
    args = parser.parse_args()
    steps = {name: stepper(args.robots, config) for name, config in CASES.items()}
    rates: dict[str, list[float]] = {name: [] for name in steps}
    for _ in range(args.rounds):
        for name, step in steps.items():
            rates[name].append(rate(step, args.seconds))
    still = statistics.median(rates["still water"])
    print(f"multi, {args.robots} robots: env steps/s (median of {args.rounds} rounds)")
    print(f"{'case':<22} {'steps/s':>10} {'vs still':>9}")
    for name, values in rates.items():
        median = statistics.median(values)
        print(f"{name:<22} {median:>10,.0f} {median / still:>9.2f}")


if __name__ == "__main__":
    main()
