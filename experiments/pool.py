"""Forked worker processes: how a sweep runs its jobs, and draws its figures, on every core.

A process forked from the sweep's main process starts with everything the main process holds:
the modules it imported, the kernels it loaded and the data it gathered. The sweep's launcher
(``hydra/launcher=forked``, ``hydra_plugins/sur_launcher``) forks its workers once the checks
have run, so that no worker imports, compiles or is sent anything but the index of its next
job; the aggregate draws the figures the same way, each worker finding the episodes in its
memory. A spawned worker (loky's, the joblib launcher's) starts a new interpreter instead and
spends 1.6 s of CPU on imports and kernels before its first job.

Only Linux forks here: on macOS a forked process may crash in the system's libraries, and
Windows cannot fork. Elsewhere ``fork_map`` runs everything in the calling process, in order.
"""

from __future__ import annotations

import logging
import multiprocessing
import signal
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import Any, TypeVar

from omegaconf import DictConfig, OmegaConf

log = logging.getLogger(__name__)

T = TypeVar("T")
R = TypeVar("R")

FORKS = sys.platform.startswith("linux") and "fork" in multiprocessing.get_all_start_methods()
"""Whether ``fork_map`` forks on this platform (see the module's doc)."""

PARALLEL_LAUNCHERS = ("forked", "joblib")
"""Launchers whose ``n_jobs`` workers run on this machine."""

_work: tuple[Callable[[Any], Any], Sequence[Any]] | None = None
"""In a worker of ``fork_map``: the function and the items it maps."""


def cores(n_jobs: int) -> int:
    """The worker count ``n_jobs`` stands for: itself, or one per core for -1 (as joblib counts
    them: the CPUs this process may use, within its container's quota)."""
    from joblib import cpu_count

    return cpu_count() if n_jobs == -1 else n_jobs


def workers(master: DictConfig) -> int:
    """How many processes of this machine the sweep whose master config is ``master`` runs its
    jobs in: the forked or joblib launcher's ``n_jobs``; 1 for another launcher (basic,
    submitit, ray) or a value ``cli.preflight`` refuses."""
    if OmegaConf.select(master, "hydra.runtime.choices.hydra/launcher") not in PARALLEL_LAUNCHERS:
        return 1
    n_jobs = OmegaConf.select(master, "hydra.launcher.n_jobs")
    if isinstance(n_jobs, bool) or not isinstance(n_jobs, int) or n_jobs == 0 or n_jobs < -1:
        return 1
    return cores(n_jobs)


def fork_map(
    function: Callable[[T], R],
    items: Sequence[T],
    workers: int,
    idle: Callable[[], None] | None = None,
) -> list[R]:
    """``[function(item) for item in items]``, run by up to ``workers`` processes forked from
    this one, each taking the next item when it ends one (so items listed first start first).

    ``function`` and ``items`` reach the workers through the fork: nothing is pickled but the
    results. ``idle`` runs in this process once fewer items are left than ``workers``, on the
    core a worker leaves free. Workers ignore Ctrl-C; this process, interrupted or failing,
    ends them before it raises. With one worker, one item, or no fork (``FORKS``), everything
    runs here, in order, and ``idle`` is not called."""
    if workers <= 1 or len(items) <= 1 or not FORKS:
        return [function(item) for item in items]
    sys.stdout.flush()  # or each worker would write what is buffered once more
    sys.stderr.flush()
    others = set(multiprocessing.active_children())
    executor = ProcessPoolExecutor(
        min(workers, len(items)),
        mp_context=multiprocessing.get_context("fork"),
        initializer=_adopt,
        initargs=(function, items),
    )
    futures = [executor.submit(_call, index) for index in range(len(items))]  # forks them all
    forked = [p for p in multiprocessing.active_children() if p not in others]
    try:
        pending = set(futures)
        while idle is not None and len(pending) >= workers:
            _, pending = wait(pending, return_when=FIRST_COMPLETED)
        if idle is not None:
            idle()
        results = [future.result() for future in futures]
    except BaseException:
        executor.shutdown(wait=False, cancel_futures=True)
        for process in forked:
            process.terminate()
        for process in forked:
            process.join()
        raise
    executor.shutdown()
    return results


def _adopt(function: Callable[[Any], Any], items: Sequence[Any]) -> None:
    """In a new worker: keep the work it was forked with, and leave Ctrl-C to the main process."""
    global _work
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _work = function, items


def _call(index: int) -> Any:
    """In a worker: the result of the function on item ``index``."""
    assert _work is not None, "called outside a worker of fork_map"
    function, items = _work
    return function(items[index])
