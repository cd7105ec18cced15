"""What the default sweep's main process does before its jobs and after them, piece by piece.

Most of what ``python -m experiments.sweep obstacles=20,30`` runs before Hydra launches its
jobs, and after the last one ends, no second worker can share. This process does the same
steps one by one, with the project's own functions, for ``--rounds`` rounds, and prints the
time of each: the first round's apart, as it loads what later rounds find loaded, and the
median of the others.

- before (with the chunks of two workers, ``chunk=auto``): importing ``experiments.sweep``;
  composing the master config (``preflight.master_config``); the checks (``preflight.plan``:
  the jobs' compositions, and each job's ``check``, a dry build of its environment and agent,
  timed one by one); one more composition of the sweep's config, as ``hydra.main`` makes two
  (for the run mode, then for the multirun); every job composed once more, what Hydra's basic
  sweeper does before the launch (and about what the checks would cost if they composed each
  job instead of each condition once);
- after, on the folder of a sweep it runs first (``--seeds`` episodes per condition, the
  default launcher): collecting the job folders (``results.collect``), the tables, and the
  figures drawn by one and by two forked workers (``aggregate.figures``).

Run: ``python -m benchmarks.sweep_overhead [--rounds 3] [--seeds 30] [--sweep agent=fuzzy
obstacles=30 hydra.launcher.n_jobs=2]``.
"""

from __future__ import annotations

import argparse
import importlib
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from experiments.analysis import results

SWEEP = ["obstacles=20,30", "hydra.launcher.n_jobs=2"]  # the default sweep on two workers


def timed(step: Callable[..., Any], *args: Any, **kwargs: Any) -> tuple[float, Any]:
    """Wall time (s) of ``step(*args, **kwargs)``, and what it returned."""
    start = time.perf_counter()
    result = step(*args, **kwargs)
    return time.perf_counter() - start, result


def before(steps: dict[str, list[float]], args: list[str]) -> None:
    """One round of the steps of the sweep's main process before its launch, into ``steps``."""
    from hydra import compose, initialize_config_module

    from experiments import sweep
    from experiments.launching import job, preflight

    seconds, master = timed(preflight.master_config, "sweep", args)
    steps.setdefault("master config (preflight.master_config)", []).append(seconds)
    argv = sweep.chunked(list(args), master)  # the chunks of two workers (chunk=auto)
    checks: list[float] = []
    built: set[str] = set()  # what the round's checks built, shared by its jobs as in a sweep

    def check(cfg: Any) -> None:
        checks.append(timed(job.check, cfg, built)[0])

    seconds, plan = timed(preflight.plan, "sweep", argv, check, master)
    steps.setdefault("checks (preflight.plan), all of it", []).append(seconds)
    steps.setdefault("  of it, the jobs' check calls", []).append(sum(checks))
    steps.setdefault("  of it, the first job's check", []).append(checks[0])
    with initialize_config_module(preflight.CONFIG_MODULE, version_base="1.3"):
        seconds, _ = timed(compose, "sweep", [], return_hydra_config=True)
        steps.setdefault("one more composition (hydra.main makes two)", []).append(seconds)
        every = [overrides for overrides, _ in plan.jobs]
        seconds, _ = timed(lambda: [compose("sweep", o, return_hydra_config=True) for o in every])
    name = f"every one of the {len(every)} jobs composed (Hydra's basic sweeper, before the launch)"
    steps.setdefault(name, []).append(seconds)


def after(steps: dict[str, list[float]], folder: Path) -> None:
    """One round of what the aggregate does after the last job of the sweep in ``folder``."""
    from experiments.analysis import tables
    from experiments.launching import aggregate

    seconds, (episodes, scenes, _) = timed(results.collect, folder)
    steps.setdefault("collect the job folders", []).append(seconds)
    rows = episodes.drop(columns="job")
    seconds, summary = timed(tables.summary, rows)
    more, comparison = timed(tables.comparison, rows, reference="fuzzy", correction="holm")
    seconds += more + timed(tables.verdict, comparison)[0]
    steps.setdefault("tables (summary, comparison, verdicts)", []).append(seconds)
    for workers in (1, 2):
        seconds, _ = timed(aggregate.figures, folder, episodes, summary, scenes, workers)
        steps.setdefault(f"figures, {workers} worker(s)", []).append(seconds)


def report(steps: dict[str, list[float]]) -> None:
    """Print each step's time: the first round's apart, as it loads what later rounds find
    loaded, and the median of the others."""
    for name, (first, *rest) in steps.items():
        then = f", then {statistics.median(rest):.2f} s" if rest else ""
        print(f"  {name}: first {first:.2f} s{then}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3, help="rounds of each step")
    parser.add_argument("--seeds", type=int, default=30, help="episodes per condition")
    parser.add_argument("--sweep", nargs="*", default=SWEEP, help="the sweep's overrides")
    options = parser.parse_args()
    seconds, _ = timed(importlib.import_module, "experiments.sweep")
    print(f"python -m experiments.sweep {' '.join(options.sweep)}, its main process")
    print(f"before the launch: import experiments.sweep {seconds:.2f} s")
    steps: dict[str, list[float]] = {}
    for _ in range(options.rounds):
        before(steps, options.sweep)
    report(steps)
    with tempfile.TemporaryDirectory() as root:
        command = [sys.executable, "-m", "experiments.sweep", *options.sweep]
        command.append(f"seeds={options.seeds}")
        env = {**os.environ, "SUR_RESULTS": root}
        subprocess.run(command, env=env, check=True, stdout=subprocess.DEVNULL)
        print(f"after the last job ({options.seeds} seeds per condition):")
        steps = {}
        for _ in range(options.rounds):
            after(steps, (Path(root) / "latest").resolve())
        report(steps)


if __name__ == "__main__":
    main()
