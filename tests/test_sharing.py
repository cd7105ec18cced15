"""Workers with no job left run episodes of a running one: the same results, in order."""

from __future__ import annotations

import contextlib
import os
import time

import pytest

from experiments import pool, sharing
from tests.test_sweep import sweep

forks = pytest.mark.skipif(not pool.FORKS, reason="fork_map forks on Linux only")


@contextlib.contextmanager
def slow_squares(nap_s: float, owner: int | None = None):
    """A recipe's function: ``run(k)`` is ``(k * k, pid)`` after a nap; given the pid of the
    ``owner``, it raises in any other process."""

    def run(k: int) -> tuple[int, int]:
        time.sleep(nap_s)
        if owner is not None and os.getpid() != owner:
            raise ValueError(f"helper boom at {k}")
        return k * k, os.getpid()

    yield run


def run_shared(board: sharing.Board, count: int, fail_elsewhere: bool = False):
    """Item 0 of a batch: a job that shares its ``count`` results."""

    def owner(_: int):
        with sharing.owned(board, 0):
            recipe = (slow_squares, (0.05, os.getpid() if fail_elsewhere else None))
            return sharing.map_shared(recipe, count)

    return pool.fork_map(owner, [0], 2, share=lambda slot: sharing.assist(board, slot))


@forks
def test_a_worker_with_no_job_runs_part_of_the_running_one_and_the_results_keep_their_order():
    board = sharing.Board(1)
    try:
        ((results),) = run_shared(board, 12)
    finally:
        board.remove()
    assert [square for square, _ in results] == [k * k for k in range(12)]
    pids = [pid for _, pid in results]
    assert len(set(pids)) == 2 and os.getpid() not in pids  # the owner and its helper
    assert not board.folder.exists()


@forks
def test_an_error_in_a_helper_fails_the_job_with_its_message():
    board = sharing.Board(1)
    try:
        with pytest.raises(ValueError, match="helper boom at"):
            run_shared(board, 12, fail_elsewhere=True)
    finally:
        board.remove()


@forks
def test_a_helper_leaves_a_job_that_ends_without_sharing():
    board = sharing.Board(2)

    def job(slot: int) -> int:
        with sharing.owned(board, slot):  # skipped, as a finished job is: never opened
            time.sleep(0.2)
            return slot

    start = time.perf_counter()
    try:
        results = pool.fork_map(job, [0, 1], 2, share=lambda slot: sharing.assist(board, slot))
    finally:
        board.remove()
    assert results == [0, 1] and time.perf_counter() - start < 5


def test_outside_a_forked_job_the_results_are_made_here_in_order():
    done = []
    results = sharing.map_shared((slow_squares, (0.0,)), 3, lambda n, total: done.append(n))
    assert results == [(k * k, os.getpid()) for k in range(3)] and done == [1, 2, 3]


@forks
@pytest.mark.slow
def test_a_one_job_sweep_on_two_workers_shares_its_episodes_and_writes_the_same_bytes(tmp_path):
    args = ["seeds=6", "env.max_time_s=20", "agent=basic", "obstacles=20"]
    files = {}
    for name, launcher in {
        "alone": ["hydra.launcher.n_jobs=1"],
        "shared": ["hydra.launcher.n_jobs=2"],
        "unshared": ["hydra.launcher.n_jobs=2", "hydra.launcher.share_seeds=false"],
    }.items():
        done = sweep(tmp_path, *args, *launcher, f"hydra.sweep.dir={name}")
        assert done.returncode == 0, done.stderr
        assert ("of the job's 6 episodes ran on other workers" in done.stdout) == (name == "shared")
        (folder,) = (p for p in (tmp_path / name).iterdir() if p.is_dir() and "=" in p.name)
        files[name] = [(folder / f).read_bytes() for f in ("episodes.csv", "trajectories.npz")]
        files[name].append((tmp_path / name / "episodes.csv").read_bytes())
    assert files["alone"] == files["shared"] == files["unshared"]
