"""World control steps per second for 1, 4 and 16 robots among 30 static obstacles.

Prints, for each size, the full world step (hydrodynamics forcing, movers, pymunk sub-steps,
5-ray sonar, clearance) next to the bare ``space.step`` sub-steps of the same space, measured
in the same run. Run: ``python benchmarks/world_step.py``.
"""

from __future__ import annotations

import math
import time

import numpy as np

from sandbox.layout import FieldSpec, random_field
from sandbox.motion import make_script
from sandbox.params import robot_params, sonar_params
from sandbox.world import MoverSpec, RobotSpec, World, WorldSpec


def build(n_robots: int, seed: int = 0) -> World:
    side = 2.0 + 0.5 * math.sqrt(n_robots)
    bounds = (0.0, 0.0, 2.5 * side / 2.0, side)
    rng = np.random.default_rng(seed)
    robots = []
    for i in range(n_robots):
        a = 2 * math.pi * i / n_robots
        cx, cy, rad = bounds[2] / 2, bounds[3] / 2, 0.4 * bounds[3]
        start = (cx + rad * math.cos(a), cy + rad * math.sin(a))
        target = (cx - rad * math.cos(a), cy - rad * math.sin(a))
        robots.append(RobotSpec(start, a + math.pi, target))
    pairs = [(r.start, r.target) for r in robots]
    spec = FieldSpec(count=30, size_range_m=(0.04, 0.08), keepout_m=0.3)
    field = random_field(spec, bounds, pairs, rng, 0.155)
    mover = MoverSpec((0.3, 0.3), make_script("line", 0.2, heading_deg=40), 0.155)
    return World(WorldSpec(bounds, robots, field, [mover]), robot_params(), sonar_params(), seed)


def rate(fn, seconds: float = 1.5) -> float:
    """Calls of ``fn`` per second, over ``seconds`` after one warm-up call."""
    fn()
    n, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        for _ in range(100):
            fn()
        n += 100
    return n / (time.perf_counter() - start)


def main() -> None:
    print(
        f"{'robots':>6} {'world steps/s':>14} {'robot-steps/s':>14} {'bare steps/s':>13} "
        f"{'world/bare':>10}"
    )
    for n in (1, 4, 16):
        world = build(n)
        surge = [0.5 * world.robot.max_surge_n] * n
        yaw = [0.1 * world.robot.max_yaw_nm] * n
        full = rate(lambda w=world, s=surge, y=yaw: w.step(s, y))
        space, dt, k = world.space, world.dt, world.substeps

        def bare(space=space, dt=dt, k=k):
            for _ in range(k):
                space.step(dt)

        raw = rate(bare)
        print(f"{n:>6} {full:>14,.0f} {full * n:>14,.0f} {raw:>13,.0f} {full / raw:>10.2f}")


if __name__ == "__main__":
    main()
