"""World control steps per second from 1 to 128 robots: batched forcing against the Python one.

For every robot count (1, 4, 16, 64, 128) and static obstacle count (0, 30, 200) it builds the
same world twice, with ``forcing="batched"`` and with ``forcing="python"`` (the reference), and
steps the two in alternating rounds, so that both see the same load on the machine. It prints
robot-steps/s of each (per CPU second, the median of the rounds) and their ratio. A world step is
the full control period: mover scripts, 5 physics sub-steps with hydrodynamics, 4 x 7-ray sonar
and clearance.

The world: robots in the cells of a 1 m grid with random headings, at half thrust and a tenth
of the yaw moment (so they circle, meet and touch), in a tank of at least 6 m x 5 m; the
obstacles drawn by ``sandbox.scenarios.obstacle_fields.random_field`` among them (radius 4-8 cm);
one mover at 0.2 m/s. Run: ``python -m benchmarks.world_step [--robots 1 16] [--obstacles 30]
[--rounds 5]``.
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

import numpy as np

from sandbox.params import robot_params, sonar_params

ROBOTS = (1, 4, 16, 64, 128)
OBSTACLES = (0, 30, 200)


def build(n_robots: int, n_obstacles: int = 30, forcing: str | None = "batched", seed: int = 0):
    """The benchmark world described in the module docstring, the same for every ``forcing``
    (None: the World's own default, for a revision that predates the option), and the rig its
    robots carry: ``(world, rig)``. A revision from before the rig (``against_revision.py``)
    has its sonar in the world: there the rig is None."""
    try:
        from sandbox.physics.motion import make_script
        from sandbox.physics.world import MoverSpec, RobotSpec, World, WorldSpec
        from sandbox.scenarios.obstacle_fields import FieldSpec, random_field
        from sandbox.sensing.rig import Rig
    except ImportError:  # an earlier revision's layout
        from sandbox.fields import FieldSpec, random_field
        from sandbox.motion import make_script
        from sandbox.world import MoverSpec, RobotSpec, World, WorldSpec

        Rig = None
    cols = math.ceil(math.sqrt(n_robots))
    rows = math.ceil(n_robots / cols)
    bounds = (0.0, 0.0, float(max(cols, 6)), float(max(rows, 5)))
    rng = np.random.default_rng(seed)
    robots = []
    for i in range(n_robots):
        start = (i % cols + 0.5, i // cols + 0.5)
        robots.append(RobotSpec(start, float(rng.uniform(-math.pi, math.pi)), start))
    pairs = [(r.start, r.target) for r in robots]
    spec = FieldSpec(count=n_obstacles, size_range_m=(0.04, 0.08), keepout_m=0.3)
    field = random_field(spec, bounds, pairs, rng, 0.155)
    mover = MoverSpec((0.3, 0.3), make_script("line", 0.2, heading_deg=40), 0.155)
    world = WorldSpec(bounds, robots, field, [mover])
    options = {} if forcing is None else {"forcing": forcing}
    if Rig is None:
        return World(world, robot_params(), sonar_params(), seed, **options), None
    return World(world, robot_params(), **options), Rig(sonar_params(), robot_params(), seed=seed)


def rate(fn, seconds: float = 1.5) -> float:
    """Calls of ``fn`` per CPU second of this process, over ``seconds`` after one warm-up call.

    CPU time, not wall time: everything measured here runs on one thread, so on an idle
    machine the two agree, and on a shared one other processes' load does not count."""
    fn()
    n, start = 0, time.process_time()
    while time.process_time() - start < seconds:
        for _ in range(10):
            fn()
        n += 10
    return n / (time.process_time() - start)


def stepper(world, rig):
    """A call that steps ``world`` one control period with the benchmark's commands, then
    refreshes ``rig`` (the sonar and the clearances), as the env does."""
    n = len(world.bodies)
    surge = [0.5 * world.robot.max_surge_n] * n
    yaw = [0.1 * world.robot.max_yaw_nm] * n
    if rig is None:
        return lambda: world.step(surge, yaw)

    def step() -> None:
        world.step(surge, yaw)
        rig.refresh(world)

    return step


def compare(n_robots: int, n_obstacles: int, rounds: int, seconds: float) -> tuple[float, float]:
    """Median world steps/s of the batched and the Python forcing, in alternating rounds."""
    steps = {mode: stepper(*build(n_robots, n_obstacles, mode)) for mode in ("batched", "python")}
    rates: dict[str, list[float]] = {mode: [] for mode in steps}
    for _ in range(rounds):
        for mode, step in steps.items():
            rates[mode].append(rate(step, seconds))
    return statistics.median(rates["batched"]), statistics.median(rates["python"])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", type=int, nargs="+", default=ROBOTS)
    parser.add_argument("--obstacles", type=int, nargs="+", default=OBSTACLES)
    parser.add_argument("--rounds", type=int, default=5, help="alternating rounds per mode")
    parser.add_argument("--seconds", type=float, default=0.2, help="length of one round (s)")
    args = parser.parse_args()
    print(
        f"{'robots':>6} {'obstacles':>9} {'batched robot-steps/s':>22} "
        f"{'python robot-steps/s':>21} {'batched/python':>14}"
    )
    for n in args.robots:
        for m in args.obstacles:
            batched, python = compare(n, m, args.rounds, args.seconds)
            print(
                f"{n:>6} {m:>9} {batched * n:>22,.0f} {python * n:>21,.0f} "
                f"{batched / python:>14.2f}"
            )


if __name__ == "__main__":
    main()
