"""Forked workers: the sweep's jobs and figures on every core, with nothing sent but results."""

from __future__ import annotations

import multiprocessing
import os
import signal
import threading
import time

import pytest
from hydra.utils import get_method
from joblib import cpu_count

from experiments import callbacks, cli, pool

forks = pytest.mark.skipif(not pool.FORKS, reason="fork_map forks on Linux only")


def master(*overrides: str):
    return cli.master_config("sweep", ["obstacles=20", *overrides])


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
    pids = pool.fork_map(pid_after, [1.5, 0.1, 0.1, 0.1], workers=2)
    assert pids[0] not in pids[1:] and len(set(pids[1:])) == 1  # the other worker ran all three


@forks
def test_the_function_and_items_are_not_pickled():
    lock = threading.Lock()  # cannot be pickled; a fork copies it
    results = pool.fork_map(lambda item: (lock.locked(), item[1]), [(lock, 1), (lock, 2)], 2)
    assert results == [(False, 1), (False, 2)]


@forks
def test_workers_leave_ctrl_c_to_the_main_process():
    handlers = pool.fork_map(lambda _: signal.getsignal(signal.SIGINT), [0, 1], workers=2)
    assert handlers == [signal.SIG_IGN, signal.SIG_IGN]
    assert signal.getsignal(signal.SIGINT) is not signal.SIG_IGN


@forks
def test_idle_runs_once_when_fewer_items_are_left_than_workers(tmp_path):
    def work(seconds: float) -> None:
        time.sleep(seconds)
        (tmp_path / f"{os.getpid()}_{time.monotonic_ns()}").touch()

    ended_at_idle = []
    pool.fork_map(
        work, [0.3, 0.3, 0.3], 2, idle=lambda: ended_at_idle.append(len(os.listdir(tmp_path)))
    )
    assert len(ended_at_idle) == 1 and ended_at_idle[0] >= 2  # 1 left for 2 workers
    ended_at_idle.clear()
    pool.fork_map(work, [0.3, 0.3], 3, idle=lambda: ended_at_idle.append(len(os.listdir(tmp_path))))
    assert ended_at_idle == [3]  # a core free from the start: before any of these two ended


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
def test_an_interrupted_main_process_ends_running_workers_at_once():
    def interrupt() -> None:
        raise KeyboardInterrupt

    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        pool.fork_map(time.sleep, [60, 60, 60], workers=4, idle=interrupt)
    assert time.monotonic() - start < 30 and not multiprocessing.active_children()


def test_one_worker_or_no_fork_runs_everything_here_in_order(monkeypatch):
    idle = []
    assert pool.fork_map(pid_after, [0, 0], 1, idle=lambda: idle.append(1)) == [os.getpid()] * 2
    monkeypatch.setattr(pool, "FORKS", False)
    assert pool.fork_map(pid_after, [0, 0, 0], 2) == [os.getpid()] * 3
    assert idle == []


@pytest.mark.parametrize(
    ("overrides", "count"),
    [
        ([], cpu_count()),  # the default: forked, one per core
        (["hydra.launcher.n_jobs=2"], 2),
        (["hydra/launcher=joblib", "hydra.launcher.n_jobs=3"], 3),
        (["hydra/launcher=basic"], 1),
        (["hydra/launcher=submitit_local"], 1),
    ],
)
def test_the_sweeps_worker_count_is_its_launchers(overrides, count):
    assert pool.workers(master(*overrides)) == count


def test_the_forked_launcher_imports_the_aggregates_modules_when_a_core_is_free():
    launcher = master().hydra.launcher
    assert launcher.n_jobs == -1
    assert get_method(launcher.when_idle) is callbacks.import_aggregate
