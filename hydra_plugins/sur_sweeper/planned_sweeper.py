"""The basic sweeper, told what the sweep's checks found: ``hydra/sweeper=planned``.

Same grid, batches and launch as Hydra's ``BasicSweeper``; for the jobs ``experiments.schedule``
holds (those ``cli.preflight`` composed and checked before the launch), it starts the longest
first and does not compose them once more to validate them. See ``experiments/schedule.py``.
Hydra's plugin scan imports this module in every Hydra process of the environment, so the
project's own modules are imported only when the sweeper runs.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from hydra._internal.core_plugins.basic_sweeper import BasicSweeper


class PlannedSweeper(BasicSweeper):
    """``BasicSweeper`` with the checked jobs' order and validation of ``experiments.schedule``."""

    @staticmethod
    def split_arguments(overrides: list[Any], max_batch_size: int | None) -> list[list[list[str]]]:
        """The basic sweeper's batches, each ordered by ``schedule.ordered``."""
        from experiments import schedule

        batches = BasicSweeper.split_arguments(overrides, max_batch_size)
        return [schedule.ordered(batch) for batch in batches]

    def validate_batch_is_legal(self, batch: Sequence[Sequence[str]]) -> None:
        """Hydra's check that every job composes, for a batch the sweep's checks did not
        compose already."""
        from experiments import schedule

        if not schedule.checked(batch):
            super().validate_batch_is_legal(batch)
