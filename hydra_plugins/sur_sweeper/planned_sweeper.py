"""The basic sweeper, told what the sweep's checks found: ``hydra/sweeper=planned``.

Same grid, batches and launch as Hydra's ``BasicSweeper``; for the jobs ``experiments.schedule``
holds (those ``cli.preflight`` composed and checked before the launch), it starts the longest
first and does not compose them once more to validate them. See ``experiments/schedule.py``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from hydra._internal.core_plugins.basic_sweeper import BasicSweeper

from experiments import schedule


class PlannedSweeper(BasicSweeper):
    """``BasicSweeper`` with the checked jobs' order and validation of ``experiments.schedule``."""

    @staticmethod
    def split_arguments(overrides: list[Any], max_batch_size: int | None) -> list[list[list[str]]]:
        batches = BasicSweeper.split_arguments(overrides, max_batch_size)
        return [schedule.ordered(batch) for batch in batches]

    def validate_batch_is_legal(self, batch: Sequence[Sequence[str]]) -> None:
        if not schedule.checked(batch):
            super().validate_batch_is_legal(batch)
