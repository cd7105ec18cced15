"""Wall time of the default sweep with 1 and 2 workers, and what two cores can give on its jobs.

Runs ``python -m experiments.sweep obstacles=20,30 hydra.launcher.n_jobs=N`` (or the sweep
``--sweep``) for N = 1 and 2 in alternating rounds, each into its own temporary results root,
and prints every wall time, the medians and their ratio. With the default ``chunk=auto`` the
two-worker sweep splits its conditions' seeds into chunks, the one-worker sweep does not. All
runs must write the same ``episodes.csv``, byte for byte, or the benchmark fails.

The ceiling: the same jobs' episodes, composed and run in one plain process (no Hydra launcher,
no tables or figures), alone and two copies at once, in the same alternating rounds. Two copies
do twice the work; if the cores did not slow each other down they would take as long as one.
``2 x alone / together`` (medians) is the most any parallel sweep of these jobs can gain on
the host: the bound a zero fixed cost and perfectly balanced workers would reach. Both
ratios are also given round by round: a round's runs follow each other, so the machine's
drifting pace (a shared virtual machine) changes less within a pair than between rounds.

Where each sweep's time goes, from the moment each of its output lines arrives: the start to
Hydra's ``Launching`` line, the wait of the worker that ends first (between the last two jobs'
``done`` lines), the last job to the printed tables (tables and figures written), and the
exit.

Run: ``python -m benchmarks.sweep_workers [--rounds 3] [--sweep agent=fuzzy,basic,apf seeds=10]``.
"""

from __future__ import annotations

import argparse
import dataclasses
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


PHASES = {
    "launch": "start to the jobs' launch",
    "wait": "the worker that ends first waits for the other",
    "tail": "last job to the tables printed",
    "exit": "to the exit",
}
"""What ``Run.phases`` holds (s), as the report names it."""


@dataclasses.dataclass
class Run:
    """One sweep: its wall time (s), the md5 of its episodes.csv, and its ``PHASES``."""

    wall: float
    digest: str
    phases: dict[str, float]


def sweep(n_jobs: int, args: list[str], root: Path) -> Run:
    """The sweep ``args`` with ``n_jobs`` workers, timed."""
    command = [sys.executable, "-m", "experiments.sweep", *args]
    command.append(f"hydra.launcher.n_jobs={n_jobs}")
    env = {**os.environ, "SUR_RESULTS": str(root)}
    start = time.perf_counter()
    launched, done, table = None, [], None
    with subprocess.Popen(command, env=env, stdout=subprocess.PIPE, text=True) as child:
        for line in child.stdout:
            now = time.perf_counter() - start
            if launched is None and "Launching" in line:
                launched = now
            elif " done: " in line:
                done.append(now)
            elif table is None and line.startswith("| scenario"):
                table = now
    wall = time.perf_counter() - start
    if child.returncode:
        raise SystemExit(f"the sweep {' '.join(command)} failed (exit status {child.returncode})")
    if launched is None or not done or table is None:
        raise SystemExit(f"the sweep {' '.join(command)} printed no launch, job or table line")
    phases = {"launch": launched, "tail": table - done[-1], "exit": wall - table}
    if len(done) > 1 and n_jobs > 1:
        phases["wait"] = done[-1] - done[-2]
    digest = hashlib.md5((root / "latest" / "episodes.csv").read_bytes()).hexdigest()
    return Run(wall, digest, phases)


def jobs_only(args: list[str]) -> None:
    """In a child process: compose the sweep's jobs (as its checks do) and run their
    episodes, nothing else."""
    from experiments import sweep
    from experiments.launching import cli, job, preflight

    cli.register_resolvers()
    args = sweep.chunked(args, preflight.master_config("sweep", args))  # chunk=: every part's seeds
    plan = preflight.plan("sweep", args, lambda cfg: None)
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
    runs: dict[int, list[Run]] = {1: [], 2: []}
    plain: dict[int, list[float]] = {1: [], 2: []}
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(options.rounds):
            for n_jobs in runs:
                runs[n_jobs].append(sweep(n_jobs, options.sweep, Path(tmp) / f"{k}_{n_jobs}"))
            for count in plain:
                plain[count].append(copies(count, options.sweep))
    walls = {n_jobs: [run.wall for run in done] for n_jobs, done in runs.items()}
    digests = {run.digest for done in runs.values() for run in done}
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
    print("where the time goes (range over the runs):")
    for key, name in PHASES.items():
        if spans := phase_spans(runs, key):  # a sweep of one job has no wait
            print(f"  {name}: {spans}")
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


def phase_spans(runs: dict[int, list[Run]], key: str) -> str:
    """The range of phase ``key`` in the runs of each worker count that have it."""
    spans = {n: [run.phases[key] for run in done if key in run.phases] for n, done in runs.items()}
    return "; ".join(f"{n} worker(s) {spread(times)}" for n, times in spans.items() if times)


def spread(times: list[float]) -> str:
    """The range of ``times`` (s)."""
    low, high = min(times), max(times)
    return f"{low:.2f} s" if f"{low:.2f}" == f"{high:.2f}" else f"{low:.2f}-{high:.2f} s"


def shown(times: list[float]) -> str:
    """Wall times and their median, for a line of the report."""
    return (
        f"{', '.join(f'{t:.1f}' for t in times)} s wall (median {statistics.median(times):.1f} s)"
    )


if __name__ == "__main__":
    main()
