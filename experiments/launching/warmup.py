"""Compile and cache every numba kernel once, before any sweep or test needs it.

The kernels are compiled with ``cache=True``: the first process that calls one compiles it and
writes it beside its module (``__pycache__``), later processes load it in milliseconds. Without
a warm-up, a fresh clone's first sweep compiles everything in each of its parallel workers at
once. ``make install`` runs ``python -m experiments.launching.warmup``: short episodes of the world
with 1 and 3 robots and every controller on observations of the env's layout, which reach every
kernel of a sweep with a sweep's argument types.
"""

from __future__ import annotations

import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np

CONTROLLERS = ("fuzzy", "basic", "apf", "random")  # conf/agent, but the outside one
# Observation rows in the env's layout (sandbox/contract.py): open water, echoes on both sides,
# a near wall ahead; float32 as the env gives them.
OBSERVATIONS = np.array(
    [
        [0.8, 0.8, 0.8, 0.8, 0.3, 2.0, 0.05, 0.0, 0.1],
        [0.3, 0.5, 0.8, 0.2, -1.0, 0.5, 0.08, 0.01, -0.2],
        [0.1, 0.8, 0.25, 0.8, 2.5, 0.04, 0.0, 0.0, 0.0],
    ],
    dtype=np.float32,
)


def warm_world() -> None:
    """The world's and the env's kernels: short episodes of the random controller, which has
    none of its own, with 1 robot and 3 (one robot's arrays and a batch's), with the neighbour
    tracker too, and in water that moves (every field kind, a grid among them)."""
    import agents
    import sandbox
    from experiments.analysis.episode import run_episode

    for robots in (1, 3):
        for current in (None, ["vortex", "tidal", "shear", "eddy_grid"]):
            env = sandbox.parallel_env(
                scenario="multi",
                robots=robots,
                max_time_s=0.3,
                sensors=["sonar", "neighbours"],
                current=current,
            )
            run_episode(env, [agents.make("random") for _ in range(robots)], seed=0)
            env.close()


def warm_controllers() -> None:
    """The controllers' kernels, one robot and a batch, as ``agents.act_all`` calls them."""
    import agents

    for name in CONTROLLERS:
        for robots in (1, 3):
            controllers = [agents.make(name) for _ in range(robots)]
            for k, controller in enumerate(controllers):
                controller.reset(k)
            agents.act_all(controllers, OBSERVATIONS[:robots])


def run() -> None:
    """Compile whatever is not cached yet, the world's and the controllers' kernels in two
    processes at once (two cores: half the wall time)."""
    with ProcessPoolExecutor(max_workers=2) as pool:
        for job in [pool.submit(warm_world), pool.submit(warm_controllers)]:
            job.result()


def main() -> None:
    start = time.perf_counter()
    run()
    print(f"numba kernels compiled and cached in {time.perf_counter() - start:.1f} s")


if __name__ == "__main__":
    main()
