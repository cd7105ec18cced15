"""``python -m experiments.leaderboard``: every controller on every named task, in one table.

The tasks, the controllers and the learned policy of each task are in ``conf/leaderboard.yaml``.
For each task it runs two sweeps through the public entry point (``python -m
experiments.sweep``): the hand-written controllers and random, and the learned policy with the
sensors it was trained with, each into a fixed folder, ``<out>/<task>/planners`` and
``<out>/<task>/learned-<hash of the checkpoint's files>``. A sweep folder that holds a finished
job skips it (the sweep's own resume), so running the command again only runs what changed,
e.g. a new checkpoint. ``--run planners`` runs the planners' sweeps alone (no table), ``--run
none`` writes the table of the sweeps already there.

The table, one row per task and controller: success (reached without contact) with its 95 %
Wilson interval, contacts per robot, time to target and path length (over the robots that
arrived) with 95 % bootstrap intervals (``experiments.analysis.tables.summary``), and each
controller's difference from the task's best hand-written planner (highest success, then fewest
contacts) in success and in contacts per robot, with the seed-paired 95 % bootstrap interval
(``experiments.rate_difference``). It is written as ``<out>/leaderboard.csv`` (every number)
and ``<out>/leaderboard.md``, and with ``--publish PATH`` also to PATH (the docs' copy).
Exit status: 0, 2 for bad input, otherwise the first failing sweep's.
"""

from __future__ import annotations

import argparse
import hashlib
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path

import pandas as pd
from omegaconf import OmegaConf

from agents import checkpoint as checkpoint_format
from experiments.analysis import formats, tables
from experiments.analysis.results import sweep_rows
from experiments.launching import cli
from sandbox.config.rules import ConfigError

CONFIG = Path(__file__).resolve().parents[1] / "conf" / "leaderboard.yaml"
METRICS = ("success", "collisions", "time_s", "path_length_m")
"""The summarised columns of the episode rows."""
INTERVAL = ("mean", "ci_low", "ci_high")
"""A summarised metric's columns, as ``tables.summary`` names them after the metric."""
DIFFERENCES = ("success", "collisions")
"""The columns compared with the best hand-written planner, seed by seed."""


def digest(folder: Path) -> str:
    """A short hash of a checkpoint's files, naming the folder of the sweep that played it."""
    sha = hashlib.sha256()
    for name in checkpoint_format.FILES:
        path = folder / name
        sha.update(path.read_bytes() if path.is_file() else b"")
    return sha.hexdigest()[:10]


def sweeps(name: str, task, spec, seeds: int, out: Path) -> dict[str, tuple[Path, list[str]]]:
    """The task's two sweeps, ``planners`` and ``learned``: (folder, overrides) of each. The
    learned sweep's folder is named by its checkpoint's content, so that a new checkpoint at
    the same path is played anew, not taken for the finished job of the old one."""
    base = [*task.overrides, f"seeds={seeds}", f"name=leaderboard_{name}"]
    planners = [*base, f"agent={','.join(spec.agents)}"]
    learned = [*base, "agent=learned", "reference=learned", f"checkpoint={task.checkpoint}"]
    if task.get("sensors"):
        learned.append(f"sensor=[{','.join(task.sensors)}]")
    played = out / name / f"learned-{digest(Path(task.checkpoint))}"
    return {"planners": (out / name / "planners", planners), "learned": (played, learned)}


def run_sweep(folder: Path, overrides: Sequence[str]) -> None:
    """Run one sweep into ``folder``; a failed sweep exits with its own status."""
    argv = [*overrides, f"hydra.sweep.dir={cli.hydra_value(str(folder))}"]
    print("$", cli.command("experiments.sweep", argv), flush=True)
    done = subprocess.run([sys.executable, "-m", "experiments.sweep", *argv], check=False)
    if done.returncode:
        raise SystemExit(done.returncode)


def task_episodes(name: str, task, folders: Sequence[Path]) -> pd.DataFrame:
    """The task's episode rows from its sweep folders, the learned label naming its policy and
    the sensors (which only the learned sweep changes) out of the condition."""
    frame = pd.concat([sweep_rows(folder) for folder in folders])
    policy = Path(str(task.checkpoint)).name
    frame["agent"] = frame["agent"].replace({"learned": f"learned ({policy})"})
    frame["variant"] = ""
    frame.insert(0, "task", name)
    return frame


def best_planner(summary: pd.DataFrame, hand_written: Sequence[str]) -> str:
    """The hand-written controller with the highest success, then the fewest contacts."""
    planners = summary[summary["agent"].isin(list(hand_written))]
    ranked = planners.sort_values(["success_rate", "collisions_mean"], ascending=[False, True])
    return str(ranked["agent"].iloc[0])


def table(frames: Sequence[pd.DataFrame], hand_written: Sequence[str]) -> pd.DataFrame:
    """One row per task and controller: summary, best planner and paired differences."""
    rows = []
    for frame in frames:
        summary = tables.summary(frame, ["task"], columns=list(METRICS))
        best = best_planner(summary, hand_written)
        summary["reference"] = best
        for column in DIFFERENCES:
            diff = tables.rate_differences(frame, reference=best, rate=column)[
                ["agent", "difference", "ci_low", "ci_high"]
            ]
            diff.columns = ["agent", *(f"{column}_{k}" for k in ("diff", "diff_low", "diff_high"))]
            summary = summary.merge(diff, on="agent", how="left")
        rows.append(summary)
    return pd.concat(rows, ignore_index=True)


def _cell(mean: float, low: float, high: float, percent: bool = False) -> str:
    """``mean [low, high]``, as percentages with ``percent``; blank without a mean."""
    if pd.isna(mean):
        return ""
    scale, unit = (100.0, " %") if percent else (1.0, "")
    if pd.isna(low) or pd.isna(high):
        return f"{mean * scale:.3g}{unit}"
    return f"{mean * scale:.3g}{unit} [{low * scale:.3g}, {high * scale:.3g}]"


def _column(board: pd.DataFrame, centre: str, low: str, high: str, percent: bool = False):
    """The cells ``centre [low, high]`` of three columns of ``board``."""
    cells = zip(board[centre], board[low], board[high], strict=True)
    return [_cell(*cell, percent=percent) for cell in cells]


def readable(board: pd.DataFrame) -> pd.DataFrame:
    """The table for reading: one text cell per measure, the reference's differences blank."""
    out = pd.DataFrame({"task": board["task"], "controller": board["agent"], "n": board["n"]})
    out["success"] = _column(board, "success_rate", "success_ci_low", "success_ci_high", True)
    diff = ("success_diff", "success_diff_low", "success_diff_high")
    out["success vs best"] = _column(board, *diff, percent=True)
    out["contacts per robot"] = _column(board, *(f"collisions_{k}" for k in INTERVAL))
    diff = ("collisions_diff", "collisions_diff_low", "collisions_diff_high")
    out["contacts vs best"] = _column(board, *diff)
    out["time (s)"] = _column(board, *(f"time_s_{k}" for k in INTERVAL))
    out["path (m)"] = _column(board, *(f"path_length_m_{k}" for k in INTERVAL))
    out["best hand-written"] = board["reference"]
    return out


def main(argv: Sequence[str] | None = None) -> None:
    """Run the sweeps that are not finished, then write the table."""
    parser = argparse.ArgumentParser(
        prog="python -m experiments.leaderboard", description=__doc__.splitlines()[0]
    )
    parser.add_argument("--tasks", help="comma-separated task names (default: every task)")
    parser.add_argument("--seeds", type=int, help="episodes per task and controller")
    parser.add_argument(
        "--out",
        type=Path,
        default=cli.results_root() / "leaderboard",
        help="folder of the sweeps and the table (default: $SUR_RESULTS/leaderboard, or "
        "results/leaderboard)",
    )
    parser.add_argument("--publish", type=Path, help="also write the Markdown table here")
    parser.add_argument(
        "--run",
        choices=["all", "planners", "learned", "none"],
        default="all",
        help="which sweeps to run before the table (none: the table of what is there)",
    )
    args = parser.parse_args(argv)
    spec = OmegaConf.load(CONFIG)
    names = args.tasks.split(",") if args.tasks else list(spec.tasks)
    unknown = [name for name in names if name not in spec.tasks]
    if unknown:
        raise ConfigError(f"--tasks names {unknown}; the tasks are {list(spec.tasks)}")
    seeds = spec.seeds if args.seeds is None else args.seeds
    if seeds < 1:
        raise ConfigError(f"--seeds={seeds} must be a whole number >= 1")
    runs = {name: sweeps(name, spec.tasks[name], spec, seeds, args.out.resolve()) for name in names}
    for name in names:
        for part, (folder, overrides) in runs[name].items():
            if args.run in ("all", part):
                run_sweep(folder, overrides)
    if args.run == "planners":
        return
    frames = []
    for name in names:
        folders = [folder for folder, _ in runs[name].values()]
        missing = [str(f) for f in folders if not (f / "episodes.csv").is_file()]
        if missing:
            raise ConfigError(f"no episodes.csv in {missing}: run their sweeps (--run all)")
        frames.append(task_episodes(name, spec.tasks[name], folders))
    board = table(frames, list(spec.hand_written))
    args.out.mkdir(parents=True, exist_ok=True)
    formats.write_csv(board, args.out / "leaderboard.csv")
    text = formats.to_markdown(readable(board))
    (args.out / "leaderboard.md").write_text(text)
    if args.publish:
        args.publish.parent.mkdir(parents=True, exist_ok=True)
        args.publish.write_text(text)
    print(text)


if __name__ == "__main__":
    with cli.bad_input_exits():
        main()
