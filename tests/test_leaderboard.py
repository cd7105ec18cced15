"""``python -m experiments.leaderboard``: the best hand-written planner is each task's reference,
differences are paired by seed, a new checkpoint is played anew, bad input is one line."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from omegaconf import OmegaConf

from experiments import leaderboard
from experiments.launching import cli

ROOT = Path(__file__).resolve().parents[1]


def episodes(task: str, rates: dict[str, list[bool]], contacts: dict[str, list[int]]):
    """Episode rows of one task: one robot per seed, the given success and contacts."""
    rows = []
    for agent, hits in rates.items():
        for seed, (hit, touch) in enumerate(zip(hits, contacts[agent], strict=True)):
            rows.append(
                {
                    "task": task,
                    "scenario": task,
                    "robots": 1,
                    "variant": "",
                    "agent": agent,
                    "seed": seed,
                    "robot": 0,
                    "success": hit,
                    "reached": True,
                    "collisions": touch,
                    "time_s": 30.0 + seed,
                    "path_length_m": 3.0 + 0.1 * seed,
                }
            )
    return pd.DataFrame(rows)


def test_the_reference_is_the_best_planner_by_success_then_contacts():
    frame = episodes(
        "t",
        {
            "fuzzy": [True, True, False, False],
            "basic": [True, True, False, False],  # as successful as fuzzy, fewer contacts
            "learned (p)": [True, True, True, False],
            "random": [False] * 4,
        },
        {
            "fuzzy": [0, 0, 3, 3],
            "basic": [0, 0, 1, 1],
            "learned (p)": [0, 0, 0, 2],
            "random": [0] * 4,
        },
    )
    board = leaderboard.table([frame], ["fuzzy", "basic"]).set_index("agent")
    assert set(board["reference"]) == {"basic"}
    assert np.isnan(board.loc["basic", "success_diff"])  # the reference's own row
    assert board.loc["learned (p)", "success_diff"] == pytest.approx(0.25)
    assert board.loc["fuzzy", "collisions_diff"] == pytest.approx(1.0)
    assert board.loc["random", "success_rate"] == 0
    text = leaderboard.readable(board.reset_index())
    assert list(text.columns)[:4] == ["task", "controller", "n", "success"]
    assert text.set_index("controller").loc["learned (p)", "success"].startswith("75 % [")


def test_a_new_checkpoint_at_the_same_path_gets_a_new_sweep_folder(tmp_path):
    shutil.copytree(ROOT / "checkpoints" / "ppo_solo", tmp_path / "run")
    spec = OmegaConf.create({"agents": ["fuzzy"], "tasks": {}})
    task = OmegaConf.create({"overrides": ["scenario=solo"], "checkpoint": str(tmp_path / "run")})
    before = leaderboard.sweeps("solo", task, spec, 3, tmp_path / "out")
    (tmp_path / "run" / "normalization.npz").write_bytes(b"other statistics")
    after = leaderboard.sweeps("solo", task, spec, 3, tmp_path / "out")
    assert before["planners"] == after["planners"]
    assert before["learned"][0] != after["learned"][0]
    assert f"checkpoint={tmp_path / 'run'}" in after["learned"][1]


def test_every_task_names_a_shipped_checkpoint():
    spec = OmegaConf.load(leaderboard.CONFIG)
    for name, task in spec.tasks.items():
        assert (ROOT / task.checkpoint / "policy.pt").is_file(), name


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--tasks", "solo,nowhere"], "--tasks names ['nowhere']; the tasks are"),
        (["--seeds", "0", "--run", "none"], "--seeds=0 must be a whole number >= 1"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(argv, message, capsys):
    with pytest.raises(SystemExit) as stop, cli.bad_input_exits():
        leaderboard.main(argv)
    err = capsys.readouterr().err
    assert stop.value.code == 2 and message in err and err.strip().count("\n") == 0


def test_the_sweeps_go_under_the_results_root(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("SUR_RESULTS", str(tmp_path))
    with pytest.raises(SystemExit), cli.bad_input_exits():
        leaderboard.main(["--tasks", "solo", "--run", "none"])
    assert f"no episodes.csv in ['{tmp_path}/leaderboard/solo/planners'" in capsys.readouterr().err
