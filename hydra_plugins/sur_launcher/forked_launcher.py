"""A sweep's jobs on every core, in processes forked from its main process.

With ``hydra/launcher=forked`` each job runs as Hydra's basic launcher runs it (its config
composed, then ``run_job``) in one of ``n_jobs`` processes forked once the sweep's checks have
run (``experiments.launching.pool.fork_map``): a worker starts with every module, kernel and config
the main process holds, and takes the next job when it ends one. Where the platform does not fork
(not Linux), Hydra's joblib launcher runs the jobs. Hydra's plugin scan imports this module in
every Hydra process, so the project's own modules are imported only when the launcher runs.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from pathlib import Path

from hydra.core.utils import JobReturn, configure_log, filter_overrides, run_job, setup_globals
from hydra.plugins.launcher import Launcher
from hydra.types import HydraContext, TaskFunction
from omegaconf import DictConfig, open_dict

log = logging.getLogger(__name__)


class ForkedLauncher(Launcher):
    """Runs a batch of jobs on ``n_jobs`` forked workers (-1: one per core)."""

    def __init__(self, n_jobs: int = -1) -> None:
        self.n_jobs = n_jobs
        self.config: DictConfig | None = None
        self.hydra_context: HydraContext | None = None
        self.task_function: TaskFunction | None = None

    def setup(
        self, *, hydra_context: HydraContext, task_function: TaskFunction, config: DictConfig
    ) -> None:
        self.config, self.hydra_context, self.task_function = config, hydra_context, task_function

    def launch(
        self, job_overrides: Sequence[Sequence[str]], initial_job_idx: int
    ) -> Sequence[JobReturn]:
        from experiments.launching import pool

        workers = min(pool.cores(self.n_jobs), len(job_overrides))
        if workers > 1 and not pool.FORKS:
            return self._joblib(job_overrides, initial_job_idx)
        setup_globals()
        assert self.config is not None, "setup() comes first"
        configure_log(self.config.hydra.hydra_logging, self.config.hydra.verbose)
        Path(str(self.config.hydra.sweep.dir)).mkdir(parents=True, exist_ok=True)
        where = f"{workers} forked workers" if workers > 1 else "the main process"
        log.info(f"Launching {len(job_overrides)} jobs in {where}")
        jobs = list(enumerate(map(list, job_overrides), start=initial_job_idx))
        for idx, overrides in jobs:
            log.info(f"\t#{idx} : {' '.join(filter_overrides(overrides))}")
        try:
            return pool.fork_map(self._run, jobs, workers)
        finally:  # jobs run here log to their own files: back to the main process's logging
            configure_log(self.config.hydra.hydra_logging, self.config.hydra.verbose)

    def _joblib(self, job_overrides: Sequence[Sequence[str]], initial_job_idx: int):
        """The batch on Hydra's joblib launcher with the same ``n_jobs``: where nothing forks."""
        from hydra_plugins.hydra_joblib_launcher.joblib_launcher import JoblibLauncher

        assert self.hydra_context is not None and self.task_function is not None
        log.info("no fork on this platform: the jobs go to the joblib launcher")
        joblib = JoblibLauncher(n_jobs=self.n_jobs)
        joblib.setup(
            hydra_context=self.hydra_context, task_function=self.task_function, config=self.config
        )
        return joblib.launch(job_overrides, initial_job_idx)

    def _run(self, job: tuple[int, list[str]]) -> JobReturn:
        """Job number ``idx`` with its ``overrides``, as Hydra's basic launcher runs it."""
        idx, overrides = job
        assert self.config is not None and self.hydra_context is not None
        assert self.task_function is not None
        sweep_config = self.hydra_context.config_loader.load_sweep_config(self.config, overrides)
        with open_dict(sweep_config):
            sweep_config.hydra.job.id = idx
            sweep_config.hydra.job.num = idx
        return run_job(
            hydra_context=self.hydra_context,
            task_function=self.task_function,
            config=sweep_config,
            job_dir_key="hydra.sweep.dir",
            job_subdir_key="hydra.sweep.subdir",
        )
