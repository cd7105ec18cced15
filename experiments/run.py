"""``python -m experiments.run scenario=front agent=fuzzy``: one condition, its metrics printed.

The same job as one point of a sweep (``experiments.launching.job``), run in this process with
Hydra's single-run mode (``conf/run.yaml``), so every key of ``conf/job.yaml`` can be set on the
command line. It writes ``episodes.csv`` and ``summary.csv`` (and ``.md``) into
``results/run/<timestamp>_<pid>/`` and prints each metric's mean with its 95 % CI. With
``render=gif`` (or ``mp4``) the first episode is also saved as an animation, and the figures of
``experiments.analysis.figures`` (trajectories, path and time, cross-track) go to ``figures/``. Bad
input ends with one line and exit status 2, found before the run folder is made
(``preflight.plan``).
"""

from __future__ import annotations

import logging
import sys
from pathlib import Path

import hydra
import pandas as pd
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig

from experiments.analysis import formats, results, tables
from experiments.analysis.metrics import REACHED_ONLY
from experiments.launching import aggregate, cli, interrupts, job, preflight, progress
from sandbox.config.rules import ConfigError
from sandbox.drawing.record import Frames, check_path, save_animation

log = logging.getLogger(__name__)

cli.register_resolvers()

RENDER = (None, "gif", "mp4")
"""Values of ``render``."""


def animation_path(cfg: DictConfig, folder: Path) -> Path | None:
    """Where the first episode's animation goes, checked before anything runs; None without
    ``render``."""
    if cfg.render not in RENDER:
        raise ConfigError(f"render={cfg.render!r} must be one of {list(RENDER)}")
    if cfg.render is None:
        return None
    try:
        return check_path(folder / f"episode.{cfg.render}")
    except (ValueError, ImportError) as error:
        raise ConfigError(f"render={cfg.render}: {error}") from None


def metrics_table(summary: pd.DataFrame) -> pd.DataFrame:
    """A one-condition summary as rows of metric, mean (or rate), 95 % CI and count."""
    row = summary.iloc[0]
    lines = []
    for column in summary.columns:
        metric, suffix = column[:-5], column[-5:]
        if suffix not in ("_rate", "_mean"):
            continue
        n = row["n_reached"] if metric in REACHED_ONLY and suffix == "_mean" else row["n"]
        lines.append(
            {
                "metric": metric,
                "mean": row[column],
                "ci_low": row[f"{metric}_ci_low"],
                "ci_high": row[f"{metric}_ci_high"],
                "n": int(n),
            }
        )
    return pd.DataFrame(lines)


@hydra.main(version_base="1.3", config_path="pkg://conf", config_name="run")
def run(cfg: DictConfig) -> None:
    """The Hydra task: ``run_condition``; a bad value found only now still ends in one line."""
    with cli.bad_input_exits(), interrupts.let_through():
        run_condition(cfg)


def check(cfg: DictConfig) -> None:
    """What ``preflight`` runs: the job's dry build and the ``render`` setting."""
    job.check(cfg)
    animation_path(cfg, Path("."))


def launch(argv: list[str]) -> int:
    """Check the run with the command line ``argv``, then run it; the exit status."""
    preflight.plan("run", argv, check)
    sys.argv[1:] = argv  # what hydra.main reads
    with interrupts.held():  # let through in run_condition
        run()
    return 0


def run_condition(cfg: DictConfig) -> None:
    """Run the condition, write its tables (and animation, figures) and print its metrics."""
    hc = HydraConfig.get()
    folder = Path(hc.runtime.output_dir)
    animation = animation_path(cfg, folder)
    frames = Frames() if animation else None

    with progress.Heartbeat("run", cfg.seeds) as beat:
        rows, episodes = job.run_episodes(cfg, frames=frames, on_episode=beat.episode)
    formats.write_csv(rows, folder / results.EPISODES)
    summary = tables.summary(rows)
    formats.write_csv(summary, folder / "summary.csv")
    (folder / "summary.md").write_text(formats.to_markdown(summary))
    keys = [*tables.condition_keys(rows), "agent"]
    head = ", ".join(f"{key}={rows[key].iloc[0]}" for key in keys)
    print(f"\n{head}: {len(episodes)} episodes\n\n{formats.to_markdown(metrics_table(summary))}")
    if animation:
        save_animation(frames.frames, animation, frames.fps)
        data = {
            f"run/{cfg.agent.label}/{e.rows[0]['seed']}": (e.scene, e.trajectories)
            for e in episodes
        }
        aggregate.figures(folder, rows.assign(job="run"), summary, data)
    print(f"results in {folder}")


if __name__ == "__main__":
    cli.main(lambda: launch(sys.argv[1:]))
