"""Decisions per second of every controller, next to scikit-fuzzy on the same inputs.

Observations come from a real rollout of the ``random`` scenario (20 obstacles), so sonar
readings, bearings and speeds are the ones controllers meet. For each agent config it prints
the cost of one ``act`` call and of ``act_many`` for 16 robots at once; for the fuzzy planner
also the bare exact inference (``infer_one``) and scikit-fuzzy's ``ControlSystemSimulation``
on the same (d_left, d_right, alpha) inputs, with their ratio. Times are printed, never
asserted. Run: ``python -m benchmarks.controllers``.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

# This file's folder, first on the path when run as a script, would shadow the ``agents``
# package: import from the repo root instead.
import agents
import sandbox
from agents.fuzzy import infer_one
from benchmarks.fuzzy_speed import SkfuzzyPlanner, per_call_us
from sandbox import contract

N_ROBOTS = 16
CASES = [
    ("fuzzy", {}),
    ("fuzzy", {"inference": "table"}),
    ("fuzzy", {"combine": "all_rules"}),
    ("basic", {}),
    ("apf", {}),
    ("random", {}),
]


def rollout_observations(n: int = 2000) -> np.ndarray:
    """Observations met by the fuzzy controller in the random scenario."""
    env = sandbox.parallel_env(scenario="random", obstacles=20)
    controller = agents.make("fuzzy")
    seen, seed = [], 0
    while len(seen) < n:
        obs, _ = env.reset(seed=seed)
        while env.agents and len(seen) < n:
            seen.append(obs["sur_0"])
            obs, *_ = env.step({"sur_0": controller.act(obs["sur_0"])})
        seed += 1
    return np.array(seen)


def main() -> None:
    observations = rollout_observations()
    stream = itertools.cycle(observations)
    batches = itertools.cycle(
        observations[: len(observations) // N_ROBOTS * N_ROBOTS].reshape(
            -1, N_ROBOTS, contract.OBS_SIZE
        )
    )
    print(
        f"{'agent':<28} {'act us':>8} {'decisions/s':>12} {f'act_many x{N_ROBOTS} us':>16} "
        f"{'per robot us':>13}"
    )
    for name, params in CASES:
        controllers = [agents.make(name, **params) for _ in range(N_ROBOTS)]
        one = per_call_us(lambda c=controllers[0]: c.act(next(stream)), 500)
        many = per_call_us(lambda cs=controllers: agents.act_all(cs, next(batches)), 50)
        label = name + "".join(f" {k}={v}" for k, v in params.items())
        print(f"{label:<28} {one:>8.1f} {1e6 / one:>12,.0f} {many:>16.1f} {many / N_ROBOTS:>13.1f}")

    rules = agents.make("fuzzy").rules
    readings = observations[:, contract.SONAR]
    inputs = list(
        zip(
            readings[:, :2].min(axis=1),
            readings[:, 2:].min(axis=1),
            observations[:, contract.ALPHA],
            strict=True,
        )
    )
    exact = itertools.cycle(inputs)
    exact_us = per_call_us(lambda: infer_one(*next(exact), rules), 1000)
    planner = SkfuzzyPlanner(rules)
    paper = itertools.cycle([(100 * dl, 100 * dr, -math.degrees(a)) for dl, dr, a in inputs])
    skfuzzy_us = per_call_us(lambda: planner.decide(*next(paper)), 20)
    print(f"\nfuzzy exact infer_one      {exact_us:8.2f} us  ({1e6 / exact_us:,.0f} decisions/s)")
    print(f"scikit-fuzzy simulation    {skfuzzy_us:8.0f} us  ({1e6 / skfuzzy_us:,.0f} decisions/s)")
    print(f"ratio skfuzzy / exact      {skfuzzy_us / exact_us:8.0f} x")


if __name__ == "__main__":
    main()
