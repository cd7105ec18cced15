"""The joblib launcher's workers, started and warmed while the sweep's main process checks its jobs.

Hydra's joblib launcher runs a sweep's jobs with ``joblib.Parallel`` on loky's reusable
executor, which a later ``Parallel`` with the same settings takes over, workers and all. Left
to the launcher, each worker starts only once every job has been checked, then imports the
job's modules and loads the compiled kernels at its first job: one to two seconds per worker
in which no episode runs. ``warm`` starts the same executor at once, from a thread, with the
launcher's own settings, and has every worker do that work while the main process composes and
checks the jobs (``cli.preflight``). ``Warm.join`` waits for it before Hydra launches.
"""

from __future__ import annotations

import importlib
import logging
import multiprocessing
import os
import threading
from typing import Any

from omegaconf import DictConfig, OmegaConf

log = logging.getLogger(__name__)

WORKER_MODULES = ("experiments.sweep", "experiments.figures")
"""What a worker imports: the jobs' task function's module, and the figures it draws at the end."""


def parallel_settings(master: DictConfig) -> dict[str, Any] | None:
    """The ``joblib.Parallel`` keyword arguments the sweep's joblib launcher will use, made as
    Hydra's launcher makes them; None for another launcher, or for a single worker."""
    if OmegaConf.select(master, "hydra.runtime.choices.hydra/launcher") != "joblib":
        return None
    import joblib
    from hydra_plugins.hydra_joblib_launcher._core import process_joblib_cfg

    settings = OmegaConf.to_container(master.hydra.launcher, resolve=True)
    settings.pop("_target_", None)
    settings["backend"] = "loky"  # as the launcher hard-codes it
    process_joblib_cfg(settings)
    n_jobs = settings.get("n_jobs")
    if not isinstance(n_jobs, int) or n_jobs == 0 or n_jobs < -1:
        return None  # refused by cli.preflight, with the allowed values
    return settings if joblib.effective_n_jobs(n_jobs) > 1 else None


def workers(master: DictConfig) -> int:
    """How many joblib workers the sweep whose master config is ``master`` runs its jobs in;
    1 for a single one, or for another launcher."""
    from joblib import effective_n_jobs

    settings = parallel_settings(master)
    return 1 if settings is None else effective_n_jobs(settings["n_jobs"])


class Warm:
    """The thread that starts and warms the workers (``warm``)."""

    def __init__(self, settings: dict[str, Any]) -> None:
        self.settings = settings
        self.pids: list[int] = []
        self._cancelled = False
        self._thread = threading.Thread(target=self._run, name="sur-pool-warm", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        from joblib import Parallel, delayed, effective_n_jobs

        workers = effective_n_jobs(self.settings["n_jobs"])
        if self._cancelled:
            return
        try:
            self.pids = Parallel(**self.settings)(delayed(warm_worker)() for _ in range(workers))
        except Exception as error:  # the jobs themselves will meet and report any real problem
            if not self._cancelled:
                log.warning("the workers were not warmed: %s: %s", type(error).__name__, error)

    def join(self) -> None:
        """Wait until every worker is warm (or the warm-up failed)."""
        self._thread.join()

    def cancel(self) -> None:
        """End the workers now, warm or not: the sweep stops before it launches (bad input,
        Ctrl-C), and its exit must not wait for a warm-up nobody needs."""
        self._cancelled = True
        while self._thread.is_alive():  # it may be starting workers right now
            stop_workers()
            self._thread.join(timeout=0.1)
        stop_workers()


def stop_workers() -> None:
    """End the workers this process started, at once: at the end of a sweep, instead of
    waiting at exit for the idle executor to wind down, and when a warm-up is cancelled.
    loky's reusable executor is shut down, so that a later ``Parallel`` starts a new one."""
    from joblib.externals.loky import reusable_executor
    from joblib.externals.loky.backend.process import LokyProcess

    executor = getattr(reusable_executor, "_executor", None)  # loky's module-level executor
    if executor is not None:
        executor.shutdown(wait=True, kill_workers=True)
    for process in multiprocessing.active_children():  # any the executor did not own yet
        if isinstance(process, LokyProcess):
            process.terminate()


def warm(master: DictConfig) -> Warm | None:
    """Start and warm the workers of the sweep whose master config is ``master``, if its
    launcher is joblib with several workers; the running warm-up, else None."""
    settings = parallel_settings(master)
    return None if settings is None else Warm(settings)


def warm_worker() -> int:
    """In a worker: import what a job runs and load every compiled kernel; the worker's pid.
    From then on the worker ends itself if the sweep's main process dies (``exit_with_sweep``)."""
    for module in WORKER_MODULES:
        importlib.import_module(module)
    from experiments.sweep import exit_with_sweep
    from sandbox import warmup

    exit_with_sweep()
    warmup.warm_world()
    warmup.warm_controllers()
    return os.getpid()
