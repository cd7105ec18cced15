"""Forked workers: the sweep's jobs and figures on every core, with nothing sent but results."""

from __future__ import annotations

import multiprocessing
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest
from hydra_plugins.hydra_joblib_launcher.joblib_launcher import JoblibLauncher
from joblib import cpu_count
from omegaconf import OmegaConf

from experiments.launching import pool, preflight
from experiments.sweep import alive
from hydra_plugins.sur_launcher.forked_launcher import ForkedLauncher

forks = pytest.mark.skipif(not pool.FORKS, reason="fork_map forks on Linux only")


def master(*overrides: str):
    return preflight.master_config("sweep", ["obstacles=20", *overrides])


def pid_after(seconds: float) -> int:
    time.sleep(seconds)
    return os.getpid()


@forks
def test_results_come_in_item_order_from_other_processes():
    results = pool.fork_map(lambda n: (n * n, os.getpid()), range(6), workers=2)
    assert [square for square, _ in results] == [n * n for n in range(6)]
    pids = {pid for _, pid in results}
    assert os.getpid() not in pids and 1 <= len(pids) <= 2
    assert not multiprocessing.active_children()  # the workers are gone


@forks
def test_a_worker_takes_the_next_item_when_it_ends_one():
    pids = pool.fork_map(pid_after, [3.0, 0.1, 0.1, 0.1], workers=2)
    assert pids[0] not in pids[1:] and len(set(pids[1:])) == 1  # the other worker ran all three


@forks
def test_the_function_and_items_are_not_pickled():
    lock = threading.Lock()  # cannot be pickled; a fork copies it
    results = pool.fork_map(lambda item: (lock.locked(), item[1]), [(lock, 1), (lock, 2)], 2)
    assert results == [(False, 1), (False, 2)]


@forks
def test_workers_leave_ctrl_c_to_the_main_process():
    before = signal.signal(signal.SIGINT, signal.default_int_handler)  # as a terminal's Python
    try:
        handlers = pool.fork_map(lambda _: signal.getsignal(signal.SIGINT), [0, 1], workers=2)
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    finally:
        signal.signal(signal.SIGINT, before)
    assert handlers == [signal.SIG_IGN, signal.SIG_IGN]
    assert signal.SIGINT not in signal.pthread_sigmask(signal.SIG_BLOCK, [])  # not held back


@forks
def test_an_error_in_a_worker_is_raised_here_and_ends_the_others():
    def work(n: int) -> int:
        if n == 1:
            raise ValueError("bad item 1")
        time.sleep(0.2)
        return n

    with pytest.raises(ValueError, match="bad item 1"):
        pool.fork_map(work, [0, 1, 2, 3], workers=2)
    assert not multiprocessing.active_children()


@forks
def test_a_killed_worker_is_named_and_ends_the_others():
    def work(n: int) -> int:
        if n == 1:
            os.kill(os.getpid(), signal.SIGKILL)
        time.sleep(0.5)
        return n

    with pytest.raises(pool.WorkerDied, match=r"ended without its result: killed by SIGKILL"):
        pool.fork_map(work, [0, 1, 2, 3], workers=2)
    assert not multiprocessing.active_children()


@forks
def test_what_does_not_pickle_comes_back_as_an_error_and_system_exit_as_itself():
    with pytest.raises(RuntimeError, match="item 1's result cannot be sent back"):
        pool.fork_map(lambda n: threading.Lock() if n == 1 else n, [0, 1], workers=2)
    with pytest.raises(SystemExit) as exited:
        pool.fork_map(lambda n: n if n == 0 else sys.exit(n), [0, 3], workers=2)
    assert exited.value.code == 3


@forks
def test_workers_die_with_the_main_process(tmp_path):
    script = textwrap.dedent(
        f"""
        import os, time
        from pathlib import Path
        from experiments.launching import pool
        def work(n):
            (Path({str(tmp_path)!r}) / str(os.getpid())).touch()
            time.sleep(120)
        pool.fork_map(work, [0, 1, 2], 2)
        """
    )
    main = subprocess.Popen([sys.executable, "-c", script])
    try:
        deadline = time.monotonic() + 60
        while len(os.listdir(tmp_path)) < 2 and time.monotonic() < deadline:
            time.sleep(0.1)
        pids = [int(name) for name in os.listdir(tmp_path)]
        assert len(pids) == 2
        main.kill()  # kill -9: no clean-up of its own runs
        main.wait()
        deadline = time.monotonic() + 10
        while any(alive(pid) for pid in pids) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not any(alive(pid) for pid in pids)
    finally:
        main.kill()


def test_one_worker_or_no_fork_runs_everything_here_in_order(monkeypatch):
    assert pool.fork_map(pid_after, [0, 0], 1) == [os.getpid()] * 2
    monkeypatch.setattr(pool, "FORKS", False)
    assert pool.fork_map(pid_after, [0, 0, 0], 2) == [os.getpid()] * 3


@pytest.mark.parametrize(
    ("overrides", "count"),
    [
        ([], cpu_count()),  # the default: forked, one per core
        (["hydra.launcher.n_jobs=2"], 2),
        (["hydra/launcher=joblib", "hydra.launcher.n_jobs=3"], 3),
        (["hydra/launcher=basic"], 1),
        (["hydra/launcher=submitit_local"], 1),  # a process per job
        (["hydra.launcher.n_jobs=0"], 1),  # refused by the checks
    ],
)
def test_the_sweeps_worker_count_is_its_launchers(overrides, count):
    assert pool.workers(master(*overrides)) == count


def test_where_nothing_forks_the_launcher_hands_the_jobs_to_joblib(monkeypatch):
    handed = []

    def launch(self, job_overrides, initial_job_idx):
        handed.append((self.joblib, self.config, job_overrides, initial_job_idx))
        return ["returns"]

    monkeypatch.setattr(pool, "FORKS", False)
    # the module's class now: Hydra's plugin scan may have run the module anew since the import
    current = sys.modules[JoblibLauncher.__module__].JoblibLauncher
    monkeypatch.setattr(current, "launch", launch)
    config = OmegaConf.create({"hydra": {}})
    launcher = ForkedLauncher(n_jobs=2)
    launcher.setup(hydra_context=object(), task_function=print, config=config)
    assert launcher.launch([["a=1"], ["a=2"]], 4) == ["returns"]
    assert handed == [({"n_jobs": 2}, config, [["a=1"], ["a=2"]], 4)]
