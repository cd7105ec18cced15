"""A training run's learning curve: the progress lines and curve rows an SB3 callback gathers,
their figure, and the same curves with the learner's losses as TensorBoard scalars.

``tensorboard_logger`` points SB3's logger at ``<run folder>/tensorboard``: SB3 writes its own
scalars there every rollout (``rollout/ep_rew_mean``, ``rollout/ep_len_mean``, ``train/*``
losses, ``time/fps``), and the callback adds the robot-episodes' ``rollout/success_rate`` and
``rollout/contacts_mean``; ``tensorboard --logdir results/train`` shows every run. (Left
unconfigured, SB3 would leave an empty folder in the system's temp folder at every run.)
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

log = logging.getLogger("experiments.train")

CURVE = ["agent_steps", "episodes", "return_mean", "success_rate"]
"""Columns of ``curve.csv``."""


TENSORBOARD = "tensorboard"
"""The run folder's sub-folder of TensorBoard event files."""


def tensorboard_logger(folder: Path):
    """SB3's logger writing TensorBoard scalars into ``folder/tensorboard``."""
    from stable_baselines3.common.logger import configure

    return configure(str(folder / TENSORBOARD), ["tensorboard"])


def progress_callback(total: int, every: int, rows: list[dict[str, Any]], save: Callable[[], None]):
    """An SB3 callback: gathers finished robot-episodes, and every ``every`` agent-steps logs a
    progress line, appends a curve row to ``rows`` and calls ``save``."""
    from stable_baselines3.common.callbacks import BaseCallback

    class Progress(BaseCallback):
        def _on_training_start(self) -> None:
            self.start, self.next = time.perf_counter(), every
            self.returns: list[float] = []
            self.successes: list[bool] = []
            self.episodes = 0
            self.rollout: dict[str, list[float]] = {"success_rate": [], "contacts_mean": []}

        def _on_step(self) -> bool:
            for info in self.locals["infos"]:
                if "episode" in info:
                    self.returns.append(float(info["episode"]["r"]))
                    self.successes.append(bool(info["episode"]["success"]))
                    self.rollout["success_rate"].append(float(info["episode"]["success"]))
                    self.rollout["contacts_mean"].append(float(info["episode"]["contacts"]))
            if self.num_timesteps >= self.next:
                self.row()
                self.next += every
            return True

        def _on_rollout_end(self) -> None:
            """The rollout's robot-episodes as TensorBoard scalars, with SB3's own."""
            for name, values in self.rollout.items():
                if values:
                    self.logger.record(f"rollout/{name}", float(np.mean(values)))
                values.clear()

        def _on_training_end(self) -> None:
            if self.returns:
                self.row()

        def row(self) -> None:
            self.episodes += len(self.returns)
            mean = float(np.mean(self.returns)) if self.returns else math.nan
            success = float(np.mean(self.successes)) if self.successes else math.nan
            rows.append(
                dict(zip(CURVE, (self.num_timesteps, self.episodes, mean, success), strict=False))
            )
            rate = self.num_timesteps / (time.perf_counter() - self.start)
            eta = max(total - self.num_timesteps, 0) / rate
            log.info(
                "%d/%d agent-steps, %.0f steps/s, ETA %.0f s; %d episodes, return %.2f, "
                "success %.3f",
                self.num_timesteps,
                total,
                rate,
                eta,
                len(self.returns),
                mean,
                success,
            )
            self.returns, self.successes = [], []
            save()

    return Progress()


def plot_curve(curve: pd.DataFrame, path: Path, title: str) -> None:
    """Mean return and success rate against agent-steps, one panel each."""
    import matplotlib as mpl

    mpl.use("Agg")
    import matplotlib.pyplot as plt

    from experiments.analysis.figure_style import PAGE_WIDTH_IN, STYLE

    with mpl.rc_context(STYLE):
        fig, (left, right) = plt.subplots(1, 2, figsize=(PAGE_WIDTH_IN, 2.4))
        steps = curve["agent_steps"] / 1e6
        left.plot(steps, curve["return_mean"], color="#0072B2")
        left.set(xlabel="agent-steps (millions)", ylabel="mean robot-episode return")
        right.plot(steps, curve["success_rate"], color="#009E73")
        right.set(xlabel="agent-steps (millions)", ylabel="success rate", ylim=(-0.02, 1.02))
        fig.suptitle(title)
        fig.tight_layout()
        fig.savefig(path, format="png", metadata={"Software": None})
        plt.close(fig)
