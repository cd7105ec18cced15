"""A results folder as the analysis reads it: its job folders, their files, and their rows
pooled into one table.

A job folder (``experiments.launching.job`` writes one) holds ``episodes.csv`` (its rows),
``trajectories.npz`` (its episodes' tracks and scenes) and, last, ``job.json``: a job is
finished when ``job.json`` is there and the two files are whole, byte for byte what the job
wrote (``job.json`` records their SHA-256 and the row count; ``damage`` checks them). A file cut
by a full disk, emptied, edited by hand or replaced is not trusted: a resumed sweep runs that job
again, and a reader of the folder reports it with the failed jobs. A job that failed holds
``failed.json`` instead.
"""

from __future__ import annotations

import hashlib
import io
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from experiments.analysis.episode import load_episodes
from experiments.analysis.tables import DEFAULT_KEYS, IDENTITY
from sandbox.config.rules import ConfigError, first_line

EPISODES, TRAJECTORIES, DONE, FAILED = "episodes.csv", "trajectories.npz", "job.json", "failed.json"
"""A job folder's files."""

STUDY = "study.json"
"""A sweep folder's record of its study: the command line's overrides it was started with."""

SWEEP_FILES = (
    STUDY,
    "multirun.yaml",
    "progress.jsonl",
    EPISODES,
    FAILED,
    *(f"{stem}.{ext}" for stem in ("summary", "comparison") for ext in ("csv", "md", "tex")),
    "verdict.txt",
)
"""The files a sweep folder holds beside its job folders (Hydra's, the progress file, and what
the aggregate writes when the sweep ends)."""


def sort_rows(frame: pd.DataFrame) -> pd.DataFrame:
    """Rows in condition, agent, seed, robot order: the same table whatever ran it, and when."""
    return frame.sort_values([*DEFAULT_KEYS, *IDENTITY], kind="stable", ignore_index=True)


def digest(path: Path) -> str:
    """The SHA-256 of the file ``path``, in hex."""
    with open(path, "rb") as f:
        return hashlib.file_digest(f, "sha256").hexdigest()


def record_of(folder: Path, rows: int, episodes: int, **facts: Any) -> dict[str, Any]:
    """What a finished job's ``job.json`` holds beside ``facts``: its row and episode counts
    and the checksums of the files it wrote into ``folder``."""
    sums = {name: digest(folder / name) for name in (EPISODES, TRAJECTORIES)}
    return {**facts, "rows": rows, "episodes": episodes, "sha256": sums}


def read_json(path: Path) -> dict[str, Any] | None:
    """The JSON object in ``path``, or None when the file is missing, unreadable or not an
    object (cut, emptied, garbage, a folder in its place)."""
    try:
        data = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def damage(folder: Path) -> str | None:
    """Why the finished job in ``folder`` cannot be trusted, in a few words, or None when its
    files are whole (see the module docstring)."""
    done = read_json(folder / DONE)
    if done is None:
        return f"{DONE} is not readable JSON"
    sums = done.get("sha256")
    if not isinstance(sums, dict):
        return f"{DONE} holds no checksums"
    for name in (EPISODES, TRAJECTORIES):
        path = folder / name
        if not path.is_file():
            return f"{name} is missing"
        if digest(path) != sums.get(name):
            return f"{name} is not what the job wrote (cut, emptied or changed)"
    return None


def read_rows(path: Path, columns: Sequence[str] = ()) -> pd.DataFrame:
    """The episode rows of ``path`` (a sweep's or a job's ``episodes.csv``); a one-line
    ``ConfigError`` naming the file when it is missing, a folder, empty, cut in a row, not CSV,
    or lacks one of ``columns`` or of the rows' identity (agent, seed, robot)."""
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise ConfigError(f"{path} does not exist: not a finished sweep's folder") from None
    except OSError as error:  # a folder in its place, unreadable
        raise ConfigError(f"{path} cannot be read ({error.strerror})") from None
    if not data:
        raise ConfigError(f"{path} is empty")
    try:
        frame = pd.read_csv(io.BytesIO(data))
    except (UnicodeDecodeError, ValueError) as error:
        raise ConfigError(f"{path} is not a table of episode rows ({first_line(error)})") from None
    if not data.endswith(b"\n"):  # the tables the project writes end their last row
        raise ConfigError(f"{path} ends in the middle of a row: it was cut")
    missing = [c for c in (*IDENTITY, *columns) if c not in frame.columns]
    if missing:
        raise ConfigError(f"{path} lacks the column(s) {missing}: not a sweep's episode rows")
    return frame


def job_folders(sweep_dir: Path) -> list[Path]:
    """Every job folder of a sweep: those Hydra gave a ``.hydra`` folder, in sorted order."""
    return sorted(p.parent for p in sweep_dir.rglob(".hydra") if p.parent != sweep_dir)


def finished_jobs(sweep_dir: Path) -> list[Path]:
    """The job folders of a sweep that hold a finished job, whole."""
    return [f for f in job_folders(sweep_dir) if (f / DONE).is_file() and damage(f) is None]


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


def collect(
    sweep_dir: Path, trajectories: bool = True
) -> tuple[pd.DataFrame, dict[str, Any], dict[str, str]]:
    """The sweep's rows (with a ``job`` column, the job folder's path in the sweep), scenes and
    trajectories by ``"<job>/<agent>/<seed>"`` (none unless ``trajectories``), and the jobs that
    failed, never finished, or whose files are damaged (``damage``): none of their rows is
    pooled."""
    frames, scenes, failed = [], {}, {}
    for folder in job_folders(sweep_dir):
        name = folder.relative_to(sweep_dir).as_posix()
        if (folder / DONE).exists():
            why = damage(folder)
            if why is not None:
                failed[name] = f"damaged: {why}; resume the sweep to run it again"
                continue
            frames.append(pd.read_csv(folder / EPISODES).assign(job=name))
            if trajectories:
                stored = load_episodes(folder / TRAJECTORIES)
                scenes.update({f"{name}/{key}": value for key, value in stored.items()})
        elif (folder / FAILED).exists():
            error = (read_json(folder / FAILED) or {}).get("error")
            failed[name] = str(error) if error else f"failed ({FAILED} is not readable JSON)"
        else:
            failed[name] = "did not finish (no episodes.csv, no failed.json)"
    episodes = sort_rows(pd.concat(frames, ignore_index=True)) if frames else pd.DataFrame()
    if not episodes.empty:
        check_unique(episodes)
    return episodes, scenes, failed


def sweep_rows(sweep_dir: Path) -> pd.DataFrame:
    """A finished sweep's rows, for a reader of its folder: pooled from its job folders, each
    checked whole (``collect``), so that a damaged ``episodes.csv`` of the sweep's own misleads
    no one; a folder that holds only an ``episodes.csv`` (no job folders) is read as it is.

    Raises:
        ConfigError: in one line, a job that failed, never finished or is damaged, or a table
            that cannot be read.
    """
    if not job_folders(sweep_dir):
        return read_rows(sweep_dir / EPISODES)
    rows, _, failed = collect(sweep_dir, trajectories=False)
    if failed:
        name, why = next(iter(failed.items()))
        raise ConfigError(
            f"{sweep_dir}: {len(failed)} job(s) not whole, e.g. {name}: {why}; resume the sweep "
            "to finish them (the same command with hydra.sweep.dir=<this folder>)"
        )
    if rows.empty:
        raise ConfigError(f"{sweep_dir} holds no finished job")
    return rows.drop(columns="job")
