"""Wall time of the default sweep with 1 and 2 workers, and what two cores can give on its jobs.

Runs ``python -m experiments.sweep obstacles=20,30 hydra.launcher.n_jobs=N`` (or the sweep
``--sweep``) for N = 1 and 2 in alternating rounds, each into its own temporary results root,
and prints every wall time, the medians and their ratio. All runs must write the same
``episodes.csv``, byte for byte, or the benchmark fails.

The ceiling: the same jobs' episodes, composed and run in one plain process (no Hydra launcher,
no tables or figures), alone and two copies at once, in the same alternating rounds. Two copies
do twice the work; if the cores did not slow each other down they would take as long as one.
``2 x alone / together`` (medians) is the most any parallel sweep of these jobs can gain on
this machine: the bound a zero fixed cost and perfectly balanced workers would reach. Both
ratios are also given round by round: a round's runs follow each other, so the machine's
drifting pace (a shared virtual machine) changes less within a pair than between rounds.

Run: ``python benchmarks/sweep_workers.py [--rounds 3] [--sweep agent=fuzzy,basic,apf seeds=10]``.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SWEEP = ["obstacles=20,30"]  # the default sweep, as `make sweep` runs it
ROOT = Path(__file__).resolve().parents[1]


def sweep(n_jobs: int, args: list[str], root: Path) -> tuple[float, str]:
    """Wall time (s) of the sweep ``args`` with ``n_jobs`` workers, and the md5 of its
    episodes.csv."""
    command = [sys.executable, "-m", "experiments.sweep", *args]
    command.append(f"hydra.launcher.n_jobs={n_jobs}")
    env = {**os.environ, "SUR_RESULTS": str(root)}
    start = time.perf_counter()
    subprocess.run(command, env=env, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    return wall, hashlib.md5((root / "latest" / "episodes.csv").read_bytes()).hexdigest()


def jobs_only(args: list[str]) -> None:
    """In a child process: compose the sweep's jobs (as its checks do) and run their
    episodes, nothing else."""
    from experiments import cli, job

    cli.register_resolvers()
    plan = cli.preflight("sweep", args, lambda cfg: None)
    for _, cfg in plan.jobs:
        job.run_episodes(cfg)


def copies(count: int, args: list[str]) -> float:
    """Wall time (s) of ``count`` copies of ``jobs_only`` started at once."""
    # As a module from the project's root: run as a script, this folder's agents.py would
    # shadow the agents package.
    command = [sys.executable, "-m", "benchmarks.sweep_workers", "--jobs-only", "--sweep", *args]
    start = time.perf_counter()
    children = [subprocess.Popen(command, cwd=ROOT) for _ in range(count)]
    if any(child.wait() for child in children):
        raise SystemExit("a --jobs-only copy failed")
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3, help="alternating rounds of 1 and 2")
    parser.add_argument("--sweep", nargs="*", default=SWEEP, help="the sweep's overrides")
    parser.add_argument("--jobs-only", action="store_true", help=argparse.SUPPRESS)
    options = parser.parse_args()
    if options.jobs_only:
        jobs_only(options.sweep)
        return
    walls: dict[int, list[float]] = {1: [], 2: []}
    plain: dict[int, list[float]] = {1: [], 2: []}
    digests = set()
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(options.rounds):
            for n_jobs in walls:
                wall, digest = sweep(n_jobs, options.sweep, Path(tmp) / f"{k}_{n_jobs}")
                walls[n_jobs].append(wall)
                digests.add(digest)
            for count in plain:
                plain[count].append(copies(count, options.sweep))
    if len(digests) != 1:
        raise SystemExit(f"the runs wrote different episodes.csv: md5 {sorted(digests)}")
    print(
        f"python -m experiments.sweep {' '.join(options.sweep)}, episodes.csv md5 "
        f"{digests.pop()[:12]} in every run"
    )
    for n_jobs, times in walls.items():
        print(f"  {n_jobs} worker(s): {shown(times)}")
    ratio = statistics.median(walls[1]) / statistics.median(walls[2])
    print(f"  2 workers are {ratio:.2f} times faster than 1 (medians)")
    print(f"  round by round: {paired(walls[1], walls[2])}")
    print("ceiling, the jobs' episodes in plain processes:")
    print(f"  one alone: {shown(plain[1])}")
    print(f"  two copies at once: {shown(plain[2])}")
    ceiling = 2 * statistics.median(plain[1]) / statistics.median(plain[2])
    print(f"  two cores give at most {ceiling:.2f} times one on these jobs (medians)")
    print(f"  round by round: {paired([2 * t for t in plain[1]], plain[2])}")


def paired(slow: list[float], fast: list[float]) -> str:
    """The ratio of each round's two wall times, and their median: the machine's pace drifts
    less within a round than between rounds, so the pairs compare like with like."""
    ratios = [a / b for a, b in zip(slow, fast, strict=True)]
    return f"{', '.join(f'{r:.2f}' for r in ratios)} (median {statistics.median(ratios):.2f})"


def shown(times: list[float]) -> str:
    """Wall times and their median, for a line of the report."""
    return (
        f"{', '.join(f'{t:.1f}' for t in times)} s wall (median {statistics.median(times):.1f} s)"
    )


if __name__ == "__main__":
    main()
