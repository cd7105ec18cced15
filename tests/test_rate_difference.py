"""Paired-by-seed rate differences (experiments.rate_difference) on rows computed by hand."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from experiments.analysis.tables import rate_differences


def rows(agent: str, successes_per_seed: list[list[int]]) -> list[dict]:
    return [
        {
            "scenario": "multi",
            "robots": 2,
            "agent": agent,
            "seed": s,
            "robot": r,
            "success": bool(v),
        }
        for s, values in enumerate(successes_per_seed)
        for r, v in enumerate(values)
    ]


def test_difference_is_the_rate_difference_with_a_ci_over_seeds():
    fuzzy = [[1, 0], [1, 1], [0, 0], [1, 0], [1, 1], [0, 1]]  # 7 / 12
    learned = [[1, 1], [1, 1], [1, 0], [1, 1], [1, 1], [1, 1]]  # 11 / 12
    frame = pd.DataFrame(rows("fuzzy", fuzzy) + rows("learned", learned))
    (row,) = rate_differences(frame).to_dict("records")
    assert row["seeds"] == 6 and row["success_fuzzy"] == pytest.approx(7 / 12)
    assert row["difference"] == pytest.approx(11 / 12 - 7 / 12)
    # per-seed differences 0.5, 0, 0.5, 0.5, 0, 0.5: the CI lies inside their range
    assert 0 <= row["ci_low"] < row["difference"] < row["ci_high"] <= 0.5


def test_a_condition_without_the_reference_is_left_out():
    frame = pd.DataFrame(rows("learned", [[1, 0], [0, 0]]))
    assert rate_differences(frame).empty


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["--reference", "orca"],
            "--reference='orca' is not an agent of {sweep}: ['fuzzy', 'learned']",
        ),
        (
            ["--rate", "agent"],
            "--rate='agent' is not a true/false column of episodes.csv; choose one of ['success']",
        ),
        ([], None),
    ],
)
def test_the_command_prints_the_table_or_one_line_for_bad_input(args, message, tmp_path):
    frame = pd.DataFrame(rows("fuzzy", [[1, 0], [0, 0]]) + rows("learned", [[1, 1], [1, 0]]))
    frame.to_csv(tmp_path / "episodes.csv", index=False)
    done = subprocess.run(
        [sys.executable, "-m", "experiments.rate_difference", str(tmp_path), *args],
        cwd=Path(__file__).resolve().parents[1],
        capture_output=True,
        text=True,
    )
    if message is None:
        assert done.returncode == 0 and "| learned |" in done.stdout
        assert (tmp_path / "rate_difference.md").read_text() == done.stdout.rstrip("\n") + "\n"
    else:
        assert done.returncode == 2 and done.stderr.strip() == "error: " + message.format(
            sweep=tmp_path
        )
        assert not (tmp_path / "rate_difference.md").exists()


def test_a_folder_without_episodes_or_with_the_reference_alone_is_refused(tmp_path):
    from experiments.rate_difference import read_episodes
    from sandbox.config.rules import ConfigError

    with pytest.raises(ConfigError, match=r"holds no episodes\.csv"):
        read_episodes(tmp_path, "fuzzy", "success")
    pd.DataFrame(rows("fuzzy", [[1, 0]])).to_csv(tmp_path / "episodes.csv", index=False)
    with pytest.raises(ConfigError, match="holds no agent but the reference 'fuzzy'"):
        read_episodes(tmp_path, "fuzzy", "success")
