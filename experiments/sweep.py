"""``python -m experiments.sweep obstacles=20,30``: the study as one Hydra multirun.

``conf/sweep.yaml`` sets ``hydra.mode: MULTIRUN``, so no ``-m`` is needed, and sweeps
``agent=fuzzy,basic`` on the random scenario with 30 seeds per condition. Any key of
``conf/job.yaml`` can be swept from the command line (``scenario=front,side``,
``agent=fuzzy,basic,apf,random``, ``obstacle_speed=0.1,0.3``, ``sonar=noisy``,
``sonar.noise_std_m=0,0.01``, ``seeds=10``); a study is ``experiment=paper_fig8``.

Before Hydra launches anything, every job's config is composed and its environment and
controller built once (``cli.preflight``), so bad input stops the sweep with one line. Each
Hydra job is one condition (``job.run_job``) and runs in the launcher's workers (joblib, one
per core, by default; ``hydra/launcher=basic|submitit_local|submitit_slurm|ray``). Results
go to ``results/<name>/<timestamp>_<pid>/`` and the ``Aggregate`` callback writes the tables.
Exit status: 0, 1 if a job failed (the tables hold the others), 2 for bad input.
"""

from __future__ import annotations

import logging
import sys
from pathlib import Path

import hydra
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig, open_dict

from experiments import callbacks, cli, job, progress

log = logging.getLogger(__name__)

cli.register_resolvers()


def run_one(cfg: DictConfig) -> None:
    """The Hydra task: one condition into its job folder; logs a progress line when done."""
    hc = HydraConfig.get()
    own, variant = job.split_overrides(hc.overrides.task)
    with open_dict(cfg):
        cfg.agent.label = f"{cfg.agent.label}[{own}]" if own else cfg.agent.label
        cfg.variant = variant
    folder, sweep_dir = Path(hc.runtime.output_dir), Path(hc.sweep.dir)
    name = folder.relative_to(sweep_dir.absolute()).as_posix()
    result = job.run_job(cfg, folder, hc.runtime.choices.scenario, name)
    log.info(progress.job_ended(sweep_dir, name, result.status, result.episodes, result.seconds))


def launch(config_name: str, argv: list[str]) -> int:
    """Check every job of the sweep ``config_name`` with the command line ``argv``, run the
    multirun, and return the exit status: 1 if some job failed, else 0."""
    cli.preflight(config_name, argv, lambda cfg, choices: job.check(cfg, choices.scenario))
    hydra.main(version_base="1.3", config_path="pkg://conf", config_name=config_name)(run_one)()
    return cli.FAILED if callbacks.failures() else 0


if __name__ == "__main__":
    cli.main(lambda: launch("sweep", sys.argv[1:]))
