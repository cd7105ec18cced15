"""The single-condition entry point: its printed table, its files, its animation."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pandas as pd

from experiments.launching.job import CONDITION


def run(cwd: Path, *args: str, **env: str) -> subprocess.CompletedProcess:
    """``python -m experiments.run`` in ``cwd``; the finished process."""
    return subprocess.run(
        [sys.executable, "-m", "experiments.run", *args],
        cwd=cwd,
        env={**os.environ, "MPLBACKEND": "Agg", "SDL_VIDEODRIVER": "dummy", **env},
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_run_prints_the_metrics_and_writes_them_under_the_working_directory(tmp_path):
    done = run(tmp_path, "scenario=front", "agent=fuzzy", "seeds=2", "env.max_time_s=20")
    assert done.returncode == 0, done.stderr
    assert "| metric | mean | ci_low | ci_high | n |" in done.stdout
    assert "| path_length_m |" in done.stdout and "agent=fuzzy" in done.stdout
    (folder,) = (tmp_path / "results" / "run").iterdir()
    episodes = pd.read_csv(folder / "episodes.csv")
    assert list(episodes.columns[: len(CONDITION) + 3]) == [*CONDITION, "agent", "seed", "robot"]
    assert episodes["scenario"].tolist() == ["front", "front"]
    assert (folder / "summary.csv").is_file() and (folder / ".hydra" / "config.yaml").is_file()
    assert (tmp_path / "results" / "latest").resolve() == folder.resolve()


def test_results_root_follows_sur_results(tmp_path):
    done = run(tmp_path, "scenario=side", "seeds=1", "env.max_time_s=5", SUR_RESULTS="out")
    assert done.returncode == 0, done.stderr
    assert len(list((tmp_path / "out" / "run").iterdir())) == 1
    assert not (tmp_path / "results").exists()


def test_render_gif_saves_the_first_episode_and_its_trajectory_figure(tmp_path):
    done = run(tmp_path, "scenario=front", "seeds=1", "env.max_time_s=3", "render=gif")
    assert done.returncode == 0, done.stderr
    (folder,) = (tmp_path / "results" / "run").iterdir()
    assert (folder / "episode.gif").stat().st_size > 0
    assert list((folder / "figures").glob("trajectories_*.png"))


def test_a_controller_of_your_own_runs_through_the_entry_point(tmp_path):
    examples = Path(__file__).resolve().parents[1] / "examples"
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "experiments.run",
            "agent=external",
            "agent._target_=my_controller.Bug0",
            "+agent.gain=2.0",
            "scenario=side",
            "seeds=1",
            "env.max_time_s=30",
        ],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
        env={**os.environ, "PYTHONPATH": str(examples), "MPLBACKEND": "Agg"},
    )
    assert done.returncode == 0, done.stderr
    rows = pd.read_csv(next(tmp_path.glob("results/run/*/episodes.csv")))
    assert set(rows["agent"]) == {"external"} and len(rows) == 1
