"""The sweep's aggregate: its tables and figures, written when it ends; and the ``latest`` link.

``Aggregate`` runs in the sweep's main process. When the multirun starts it writes the progress
file's header; when it ends it gathers every job folder of the sweep (jobs that finished, now
or in an earlier run into the same folder, and jobs that failed) and writes, into the sweep
folder, ``episodes.csv`` (all rows), ``summary``, ``comparison`` (each as .csv, .md, .tex),
``verdict.txt`` and the figures (drawn by forked workers when the sweep has several),
and prints the summary, the verdicts and the failed jobs.
It refuses to pool two rows of the same (condition, agent, seed, robot): that means two studies
share the folder. Hydra 1.3 turns an exception in a callback into a warning, so the sweep's
``failed.json`` records failed jobs and a failed aggregate alike, and the entry point reads
its exit status from that file.
"""

from __future__ import annotations

import dataclasses
import functools
import logging
import os
import sys
from pathlib import Path
from typing import Any

import pandas as pd
from hydra.experimental.callback import Callback
from omegaconf import DictConfig, OmegaConf

from experiments.analysis import formats, tables
from experiments.analysis.results import EPISODES, FAILED, STUDY, collect
from experiments.launching import interrupts, pool, progress
from experiments.launching.preflight import grid
from sandbox.config.rules import first_line

log = logging.getLogger(__name__)

PRINTED_METRICS = (
    "n",
    "success_rate",
    "time_s_mean",
    "path_length_m_mean",
    "min_clearance_obstacles_m_mean",
)
"""Summary columns printed to the terminal, after the condition keys and agent."""


def point_link(link: Path, target: Path) -> None:
    """Make ``link`` a symlink to ``target`` (relative when they share a parent), atomically."""
    link.parent.mkdir(parents=True, exist_ok=True)
    try:
        value = os.path.relpath(target, link.parent)
    except ValueError:  # another drive (Windows)
        value = str(target)
    tmp = link.with_name(f".{link.name}.{os.getpid()}")
    tmp.unlink(missing_ok=True)
    tmp.symlink_to(value, target_is_directory=True)
    os.replace(tmp, link)


class LatestLink(Callback):
    """Points ``link`` (``<results root>/latest``) at the folder of the run or sweep starting."""

    def __init__(self, link: str) -> None:
        self.link = Path(link)

    def on_run_start(self, config: DictConfig, **kwargs: Any) -> None:
        point_link(self.link, Path(config.hydra.run.dir).absolute())

    def on_multirun_start(self, config: DictConfig, **kwargs: Any) -> None:
        point_link(self.link, Path(config.hydra.sweep.dir).absolute())


@dataclasses.dataclass
class Outcome:
    """What the aggregate found: the tables, the failed jobs (name -> error), the verdicts."""

    episodes: pd.DataFrame
    summary: pd.DataFrame
    comparison: pd.DataFrame
    failed: dict[str, str]
    verdicts: list[str]


def write_table(frame: pd.DataFrame, stem: Path, shown: pd.DataFrame | None = None) -> None:
    """``frame`` as ``<stem>.csv``, and ``shown`` (default: ``frame``) as ``.md`` and ``.tex``."""
    formats.write_csv(frame, stem.with_suffix(".csv"))
    shown = frame if shown is None else shown
    stem.with_suffix(".md").write_text(formats.to_markdown(shown))
    stem.with_suffix(".tex").write_text(formats.to_latex(shown))


def figures(
    folder: Path,
    episodes: pd.DataFrame,
    summary: pd.DataFrame,
    scenes,
    workers: int = 1,
) -> None:
    """The figures of ``experiments.analysis.figures`` in ``folder/figures``, drawn by ``workers``
    forked processes (``pool.fork_map``); a warning if they fail."""
    try:
        from experiments.analysis.figures import make_figures

        map_all = functools.partial(pool.fork_map, workers=workers)
        make_figures(folder, episodes, summary, scenes, map_all)
    except (Exception, pool.WorkerDied) as error:  # a figure must never cost the tables
        log.warning("figures failed, tables are written: %s: %s", type(error).__name__, error)


def aggregate(
    sweep_dir: Path,
    reference: str = "fuzzy",
    correction: str = "holm",
    workers: int = 1,
) -> Outcome:
    """Gather the sweep's job folders and write its tables and figures into ``sweep_dir``, the
    figures drawn by ``workers`` forked processes."""
    episodes, scenes, failed = collect(sweep_dir)
    summary = comparison = pd.DataFrame()
    verdicts: list[str] = []
    if not episodes.empty:
        rows = episodes.drop(columns="job")
        formats.write_csv(rows, sweep_dir / EPISODES)
        summary = tables.summary(rows)
        comparison = tables.comparison(rows, reference=reference, correction=correction)
        verdicts = tables.verdict(comparison)
        write_table(summary, sweep_dir / "summary", tables.compact_summary(summary))
        write_table(comparison, sweep_dir / "comparison")
        (sweep_dir / "verdict.txt").write_text("".join(f"{line}\n" for line in verdicts))
        figures(sweep_dir, episodes, summary, scenes, workers)
    marker = sweep_dir / FAILED
    if failed:
        formats.write_json(failed, marker)
    else:
        marker.unlink(missing_ok=True)
    return Outcome(episodes, summary, comparison, failed, verdicts)


def report(outcome: Outcome, sweep_dir: Path) -> str:
    """What the terminal shows when a sweep ends: summary, verdicts, failures, where it went."""
    lines = []
    if not outcome.summary.empty:
        keys = tables.condition_keys(outcome.summary)
        shown = [c for c in (*keys, "agent", *PRINTED_METRICS) if c in outcome.summary.columns]
        lines += ["", formats.to_markdown(outcome.summary[shown])]
        lines += [*outcome.verdicts, ""]
    for name, error in outcome.failed.items():
        lines.append(f"FAILED {name}: {error}")
    done = outcome.episodes["job"].nunique() if not outcome.episodes.empty else 0
    lines.append(f"{done} jobs finished, {len(outcome.failed)} failed; results in {sweep_dir}")
    return "\n".join(lines)


class Aggregate(Callback):
    """Writes and prints the sweep's tables when the multirun ends (see the module's doc)."""

    def __init__(self, reference: str = "fuzzy", correction: str = "holm") -> None:
        self.reference, self.correction = reference, correction

    def on_multirun_start(self, config: DictConfig, **kwargs: Any) -> None:
        params = OmegaConf.to_container(config.hydra.sweeper.params or {})
        overrides = list(config.hydra.overrides.task)
        jobs = grid(params, overrides)
        sweep_dir = Path(config.hydra.sweep.dir)
        progress.start(sweep_dir, None if jobs is None else len(jobs))
        if not (sweep_dir / STUDY).exists():  # the folder's study, which a resume must repeat
            formats.write_json({"overrides": overrides}, sweep_dir / STUDY)

    def on_multirun_end(self, config: DictConfig, **kwargs: Any) -> None:
        sweep_dir = Path(config.hydra.sweep.dir)
        try:
            with interrupts.let_through():
                self.finish(sweep_dir, pool.workers(config))
        except Exception as error:  # recorded for the exit status, said in one line
            message = f"{type(error).__name__}: {first_line(error)}"
            formats.write_json({"aggregate": message}, sweep_dir / FAILED)
            print(f"error: the tables were not written: {message}", file=sys.stderr, flush=True)

    def finish(self, sweep_dir: Path, workers: int = 1) -> Outcome:
        """Aggregate the sweep, its figures drawn by ``workers`` forked processes, and print
        its report; what it found."""
        outcome = aggregate(sweep_dir, self.reference, self.correction, workers)
        print(report(outcome, sweep_dir), flush=True)
        return outcome
