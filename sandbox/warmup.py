"""Compile and cache every numba kernel once, before any sweep or test needs it.

The kernels are compiled with ``cache=True``: the first process that calls one compiles it and
writes it beside its module (``__pycache__``), later processes load it in milliseconds. Without
a warm-up, a fresh clone's first sweep compiles everything in each of its parallel workers at
once. ``make install`` runs ``python -m sandbox.warmup``: one short episode of every controller
in a multi-robot random field, which reaches every kernel with the argument types of a sweep
and of the tests (batched and Python forcing alike).
"""

from __future__ import annotations

import time

CONTROLLERS = ("fuzzy", "basic", "apf", "random")  # conf/agent, but the outside one


def run() -> None:
    """One short episode per controller; compiles whatever is not cached yet."""
    import agents
    import sandbox
    from experiments.episode import run_episode

    for robots in (1, 3):  # 1 robot: Python forcing; 3: the batched kernel
        env = sandbox.parallel_env(scenario="multi", robots=robots, max_time_s=0.3)
        for name in CONTROLLERS:
            run_episode(env, [agents.make(name) for _ in range(robots)], seed=0)
        env.close()


def main() -> None:
    start = time.perf_counter()
    run()
    print(f"numba kernels compiled and cached in {time.perf_counter() - start:.1f} s")


if __name__ == "__main__":
    main()
