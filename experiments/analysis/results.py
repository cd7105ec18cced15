"""A results folder as the analysis reads it: its job folders, their files, and their rows
pooled into one table.

A job folder (``experiments.launching.job`` writes one) holds ``episodes.csv`` (its rows),
``trajectories.npz`` (its episodes' tracks and scenes) and, last, ``job.json``: a job is
finished when ``job.json`` is there. A job that failed holds ``failed.json`` instead.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pandas as pd

from experiments.analysis.episode import load_episodes
from experiments.analysis.tables import DEFAULT_KEYS, IDENTITY

EPISODES, TRAJECTORIES, DONE, FAILED = "episodes.csv", "trajectories.npz", "job.json", "failed.json"
"""A job folder's files."""


def sort_rows(frame: pd.DataFrame) -> pd.DataFrame:
    """Rows in condition, agent, seed, robot order: the same table whatever ran it, and when."""
    return frame.sort_values([*DEFAULT_KEYS, *IDENTITY], kind="stable", ignore_index=True)


def job_folders(sweep_dir: Path) -> list[Path]:
    """Every job folder of a sweep: those Hydra gave a ``.hydra`` folder, in sorted order."""
    return sorted(p.parent for p in sweep_dir.rglob(".hydra") if p.parent != sweep_dir)


def finished_jobs(sweep_dir: Path) -> list[Path]:
    """The job folders of a sweep that hold a finished job."""
    return [f for f in job_folders(sweep_dir) if (f / DONE).is_file()]


class DuplicateRows(ValueError):
    """Two job folders of one sweep hold rows of the same condition, agent, seed and robot."""


def check_unique(episodes: pd.DataFrame) -> None:
    """Raise ``DuplicateRows`` if any (condition, agent, seed, robot) appears twice."""
    keys = [*DEFAULT_KEYS, *IDENTITY]
    twice = episodes[episodes.duplicated(keys, keep=False)]
    if not twice.empty:
        raise DuplicateRows(
            f"{len(twice)} rows repeat a (condition, agent, seed, robot), in jobs "
            f"{sorted(twice['job'].unique())}: the folder holds two runs with different "
            "overrides; nothing was pooled"
        )


def collect(sweep_dir: Path) -> tuple[pd.DataFrame, dict[str, Any], dict[str, str]]:
    """The sweep's rows (with a ``job`` column, the job folder's path in the sweep), scenes and
    trajectories by ``"<job>/<agent>/<seed>"``, and the jobs that failed or never finished."""
    frames, scenes, failed = [], {}, {}
    for folder in job_folders(sweep_dir):
        name = folder.relative_to(sweep_dir).as_posix()
        if (folder / DONE).is_file() and (folder / EPISODES).is_file():
            frames.append(pd.read_csv(folder / EPISODES).assign(job=name))
            stored = load_episodes(folder / TRAJECTORIES)
            scenes.update({f"{name}/{key}": value for key, value in stored.items()})
        elif (folder / FAILED).is_file():
            failed[name] = json.loads((folder / FAILED).read_text())["error"]
        else:
            failed[name] = "did not finish (no episodes.csv, no failed.json)"
    episodes = sort_rows(pd.concat(frames, ignore_index=True)) if frames else pd.DataFrame()
    if not episodes.empty:
        check_unique(episodes)
    return episodes, scenes, failed
