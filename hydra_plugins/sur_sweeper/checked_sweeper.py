"""The basic sweeper's grid, launched without composing every job once more first.

Hydra's basic sweeper composes each job's config in the sweep's main process, one after the
other, before it launches them; the sweep's entry point has composed and checked every job
already (``experiments.preflight.plan``). ``hydra/sweeper=checked`` launches the same grid
(``preflight.grid``, in the basic sweeper's order) as one batch, without that composition, on
Hydra's public ``Sweeper`` interface. Hydra's plugin scan imports this module in every Hydra
process, so the project's own modules are imported only when it runs.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from hydra.core.plugins import Plugins
from hydra.errors import HydraException
from hydra.plugins.sweeper import Sweeper
from hydra.types import HydraContext, TaskFunction
from omegaconf import DictConfig, OmegaConf


class CheckedSweeper(Sweeper):
    """Launches the grid of ``params`` and the command line's overrides as one batch."""

    def __init__(self, params: dict[str, str] | None = None) -> None:
        self.params = dict(params or {})
        self.config: DictConfig | None = None
        self.launcher: Any = None

    def setup(
        self, *, hydra_context: HydraContext, task_function: TaskFunction, config: DictConfig
    ) -> None:
        self.config = config
        self.launcher = Plugins.instance().instantiate_launcher(
            hydra_context=hydra_context, task_function=task_function, config=config
        )

    def sweep(self, arguments: list[str]) -> Any:
        from experiments.preflight import grid

        assert self.config is not None, "setup() comes first"
        jobs = grid(self.params, arguments)
        if jobs is None:
            raise HydraException("a glob() sweep needs hydra/sweeper=basic")
        sweep_dir = Path(self.config.hydra.sweep.dir)
        sweep_dir.mkdir(parents=True, exist_ok=True)
        OmegaConf.save(self.config, sweep_dir / "multirun.yaml")
        results = self.launcher.launch(jobs, initial_job_idx=0)
        for result in results:
            _ = result.return_value  # raises a job's exception, as the basic sweeper does
        return [results]
