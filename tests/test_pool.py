"""The sweep's workers, started and warmed while the main process checks the jobs."""

from __future__ import annotations

import multiprocessing
import os
import sys

import pytest
from joblib import Parallel, delayed

from experiments import cli, pool


def master(*overrides: str):
    return cli.master_config("sweep", ["obstacles=20", *overrides])


def worker_state() -> tuple[int, bool]:
    """A worker's pid, and whether it holds what the warm-up imports."""
    return os.getpid(), all(module in sys.modules for module in pool.WORKER_MODULES)


def loky_children() -> list:
    return [p for p in multiprocessing.active_children() if type(p).__name__ == "LokyProcess"]


@pytest.mark.parametrize(
    "overrides",
    [["hydra/launcher=basic"], ["hydra.launcher.n_jobs=1"], ["hydra/launcher=submitit_local"]],
)
def test_only_a_joblib_launcher_with_several_workers_is_warmed(overrides):
    assert pool.parallel_settings(master(*overrides)) is None
    assert pool.warm(master(*overrides)) is None


def test_the_settings_are_the_launchers_own():
    settings = pool.parallel_settings(master("hydra.launcher.n_jobs=2"))
    assert settings["n_jobs"] == 2 and settings["backend"] == "loky"
    assert settings["pre_dispatch"] == "2*n_jobs" and settings["mmap_mode"] == "r"
    assert "_target_" not in settings


@pytest.mark.slow
def test_a_parallel_with_the_launchers_settings_runs_on_the_warm_workers():
    settings = pool.parallel_settings(master("hydra.launcher.n_jobs=2"))
    warming = pool.warm(master("hydra.launcher.n_jobs=2"))
    try:
        warming.join()
        assert len(warming.pids) == 2
        states = Parallel(**settings)(delayed(worker_state)() for _ in range(6))
        assert all(warm for _, warm in states)  # what Hydra's launcher gets: warm workers
        assert {pid for pid, _ in states} <= {p.pid for p in loky_children()}
    finally:
        pool.stop_workers()


@pytest.mark.slow
def test_a_cancelled_warm_up_leaves_no_worker_and_the_next_parallel_runs():
    settings = pool.parallel_settings(master("hydra.launcher.n_jobs=2"))
    warming = pool.warm(master("hydra.launcher.n_jobs=2"))
    warming.cancel()
    for process in loky_children():
        process.join(timeout=10)
    assert not loky_children()
    pids = Parallel(**settings)(delayed(os.getpid)() for _ in range(4))  # a fresh executor
    pool.stop_workers()
    assert os.getpid() not in pids and not loky_children()
