"""Forked worker processes: how a sweep runs its jobs, and draws its figures, on every core.

A forked process starts with everything its parent holds: the modules, the kernels the checks
loaded, the episodes gathered. The forked launcher (``hydra_plugins/sur_launcher``) forks its
workers once the sweep's checks have run, so that no worker imports the project again or is
sent more than its next job's index; the aggregate draws the figures the same way.
``fork_map`` is a pool of its own, not ``concurrent.futures``': no thread runs in the main
process (a fork copies no thread, and a lock one held would stay locked in the child), a worker
that dies is named, and an interrupted sweep ends every worker at once, through pipes it owns.
Only Linux forks here (on macOS a forked process may crash in the system's libraries; Windows
cannot fork); elsewhere ``fork_map`` runs everything in the calling process, in order.
"""

from __future__ import annotations

import ctypes
import multiprocessing
import os
import signal
import sys
from collections.abc import Callable, Sequence
from multiprocessing.connection import Connection, wait
from multiprocessing.process import BaseProcess
from typing import Any, TypeVar

from omegaconf import DictConfig, OmegaConf

from experiments.launching import interrupts

T = TypeVar("T")
R = TypeVar("R")

FORKS = sys.platform.startswith("linux") and "fork" in multiprocessing.get_all_start_methods()
"""Whether ``fork_map`` forks on this platform (see the module's doc)."""

PARALLEL_LAUNCHERS = ("forked", "joblib")
"""Launchers that run ``hydra.launcher.n_jobs`` workers on the sweep's own host."""

PR_SET_PDEATHSIG = 1
"""prctl(2) option: the signal the kernel sends a process when the thread that forked it ends."""

END_GRACE_S = 5.0
"""How long an ended worker may take to exit before it is killed (s)."""


class WorkerDied(BaseException):
    """A forked worker ended without sending back its item's result (killed, out of memory, or
    crashed in compiled code): a ``BaseException``, so that it passes Hydra's report of a job's
    errors and reaches the sweep's entry point, which says so in one line."""


def cores(n_jobs: int) -> int:
    """The worker count ``n_jobs`` stands for: itself, or one per core for -1 (as joblib counts
    them: the CPUs this process may use, within its container's quota)."""
    from joblib import cpu_count

    return cpu_count() if n_jobs == -1 else n_jobs


def valid_n_jobs(n_jobs: Any) -> bool:
    """Whether ``n_jobs`` is a worker count: a whole number >= 1, or -1 for one per core."""
    whole = isinstance(n_jobs, int) and not isinstance(n_jobs, bool)
    return whole and (n_jobs >= 1 or n_jobs == -1)


def workers(master: DictConfig) -> int:
    """How many workers the sweep of master config ``master`` runs on its host: the forked or
    joblib launcher's ``n_jobs``; else 1 (basic, submitit's process per job, a Ray or SLURM
    cluster whose size the sweep does not know, or a bad ``n_jobs``)."""
    launcher = OmegaConf.select(master, "hydra.runtime.choices.hydra/launcher")
    n_jobs = OmegaConf.select(master, "hydra.launcher.n_jobs")
    return cores(n_jobs) if launcher in PARALLEL_LAUNCHERS and valid_n_jobs(n_jobs) else 1


def fork_map(function: Callable[[T], R], items: Sequence[T], workers: int) -> list[R]:
    """``[function(item) for item in items]``, run by up to ``workers`` processes forked from
    this one, each taking the next waiting item when it ends one.

    ``function`` and ``items`` reach the workers through the fork: only results and indices are
    pickled. The first exception of ``function`` is raised here; a worker that dies raises
    ``WorkerDied``. Workers ignore Ctrl-C and die with this process; interrupted (even inside
    ``interrupts.held``) or failing, it ends them before it raises. With one worker or item,
    or no fork (``FORKS``), everything runs here, in order."""
    if workers <= 1 or len(items) <= 1 or not FORKS:
        return [function(item) for item in items]
    results: list[Any] = [None] * len(items)
    waiting = iter(range(len(items)))
    busy: dict[Connection, BaseProcess] = {}
    forked: list[BaseProcess] = []

    def start(conn: Connection) -> None:
        """Give the worker of ``conn`` its next item, or a stop."""
        index = next(waiting, None)
        _send(conn, index, busy)
        if index is None:
            del busy[conn]

    try:
        _fork(function, items, min(workers, len(items)), busy, forked)
        with interrupts.let_through():
            for conn in list(busy):
                start(conn)
            while busy:
                for conn in wait(list(busy)):
                    index, failed, value = _receive(conn, busy)
                    if failed:
                        raise value
                    results[index] = value
                    start(conn)
    except BaseException:
        _end(forked)
        raise
    for process in forked:
        process.join()
    return results


def _fork(
    function: Callable[[Any], Any],
    items: Sequence[Any],
    count: int,
    busy: dict[Connection, BaseProcess],
    forked: list[BaseProcess],
) -> None:
    """Fork ``count`` workers, each with its end of a pipe, into ``busy`` and ``forked``.
    Ctrl-C is held back meanwhile, so that no worker is forked before it ignores it."""
    context = multiprocessing.get_context("fork")
    held = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        for _ in range(count):
            conn, child_end = context.Pipe()
            inherited = list(busy)  # the pipes of earlier workers, which this one closes
            args = (function, items, child_end, inherited, os.getpid())
            process = context.Process(target=_serve, args=args, name="sur-worker")
            process.start()
            forked.append(process)
            child_end.close()  # so that the worker's death closes its pipe
            busy[conn] = process
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, held)


def _serve(
    function: Callable[[Any], Any],
    items: Sequence[Any],
    conn: Connection,
    inherited: list[Connection],
    parent: int,
) -> None:
    """A worker's life: an index in, ``(index, failed, result or error)`` out, until None."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    ctypes.CDLL(None).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
    if os.getppid() != parent:  # the sweep died before the line above
        os._exit(1)
    for other in inherited:
        other.close()
    while (index := conn.recv()) is not None:
        try:
            message = (index, False, function(items[index]))
        except BaseException as error:  # SystemExit too: raised in the main process, as there
            message = (index, True, error)
        try:
            conn.send(message)
        except Exception as error:  # a result or an error that does not pickle
            why = f"item {index}'s {'error' if message[1] else 'result'} cannot be sent back"
            conn.send((index, True, RuntimeError(f"{why}: {type(error).__name__}: {error}")))


def _send(conn: Connection, index: int | None, busy: dict[Connection, BaseProcess]) -> None:
    """Give the worker of ``conn`` item ``index`` to run; None: stop."""
    try:
        conn.send(index)
    except OSError:
        raise WorkerDied(_death(busy[conn])) from None


def _receive(conn: Connection, busy: dict[Connection, BaseProcess]) -> tuple[int, bool, Any]:
    """The message the worker of ``conn`` sent."""
    try:
        return conn.recv()
    except (EOFError, OSError):
        raise WorkerDied(_death(busy[conn])) from None


def _death(process: BaseProcess) -> str:
    """How worker ``process`` ended, in words."""
    process.join(END_GRACE_S)
    code = process.exitcode
    if code is not None and code < 0:
        name = signal.Signals(-code).name
        how = f"killed by {name}" + (" (out of memory?)" if name == "SIGKILL" else "")
    else:
        how = f"exit status {code}"
    return f"a worker process (pid {process.pid}) ended without its result: {how}"


def _end(forked: list[BaseProcess]) -> None:
    """End every worker now, busy or not, and wait until each is gone."""
    for process in forked:
        process.terminate()
    for process in forked:
        process.join(END_GRACE_S)
        if process.is_alive():
            process.kill()
            process.join()
