"""The reproduction: the paper's numbers come from config, and the report sets ours beside them."""

from __future__ import annotations

import math
import os
import subprocess
import sys

import pandas as pd
import pytest

from experiments import reproduce

TINY = ("seeds=2", "env.max_time_s=20", "hydra/launcher=basic")


def test_the_papers_numbers_live_in_config():
    claims = reproduce.claims("numbers")
    times = {(c["scenario"], c["agent"]): c["value"] for c in claims if c["metric"] == "time_s"}
    assert times == {
        ("front", "fuzzy"): 23.5,
        ("front", "basic"): 38.3,
        ("side", "fuzzy"): 23.6,
        ("side", "basic"): 36.9,
    }
    assert all(c["source"] for c in claims)


@pytest.mark.parametrize(
    ("claim", "low", "high", "word"),
    [
        ({"value": 2.18}, 2.0, 2.3, "no"),
        ({"value": 2.18}, 2.3, 2.5, "yes"),
        ({"at_most": 0.1}, 0.02, 0.08, "no"),
        ({"at_most": 0.1}, 0.05, 0.15, "partly"),
        ({"at_most": 0.1}, 0.2, 0.3, "yes"),
        ({"value": 1.0}, 0.886, 1.0 - 1e-16, "no"),
        ({"value": 1.0}, math.nan, math.nan, "n/a"),
    ],
)
def test_differs_compares_the_papers_number_with_our_ci(claim, low, high, word):
    assert reproduce.differs(claim, low, high) == word


def test_beside_matches_claims_to_their_condition_and_agent():
    summary = pd.DataFrame(
        {
            "scenario": ["front", "front", "random"],
            "obstacles": [0, 0, 20],
            "agent": ["basic", "fuzzy", "fuzzy"],
            "n": [3, 3, 3],
            "n_reached": [3, 3, 3],
            "time_s_mean": [40.0, 24.0, 90.0],
            "time_s_ci_low": [39.0, 23.0, 80.0],
            "time_s_ci_high": [41.0, 25.0, 99.0],
            "success_rate": [1.0, 1.0, 2 / 3],
            "success_ci_low": [0.44, 0.44, 0.2],
            "success_ci_high": [1.0, 1.0, 0.94],
        }
    )
    claims = [
        {"scenario": "front", "agent": "fuzzy", "metric": "time_s", "value": 23.5, "source": "T4"},
        {"scenario": "front", "agent": None, "metric": "time_s", "value": 38.3, "source": "x"},
        {"scenario": "random", "obstacles": 20, "agent": "fuzzy", "metric": "success",
         "value": 1.0, "source": "F8"},
        {"scenario": "random", "obstacles": 30, "agent": "fuzzy", "metric": "success",
         "value": 1.0, "source": "F8"},
    ]  # fmt: skip
    table = reproduce.beside(summary, claims)
    assert table[["agent", "differs"]].values.tolist() == [
        ["fuzzy", "no"],
        ["basic", "yes"],
        ["fuzzy", "yes"],
        ["fuzzy", "yes"],
    ]
    assert table["scenario"].tolist() == ["front", "front", "front", "random 20"]


def test_reproduce_writes_a_report_beside_the_papers_numbers(tmp_path):
    done = subprocess.run(
        [sys.executable, "-m", "experiments.reproduce", *TINY],
        cwd=tmp_path,
        env={**os.environ, "MPLBACKEND": "Agg", "SDL_VIDEODRIVER": "dummy"},
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    (folder,) = (tmp_path / "results" / "reproduce").iterdir()
    report = (folder / "report.md").read_text()
    assert "| scenario | agent | metric | paper | ours |" in report
    for number in ("23.5", "38.3", "23.6", "36.9", "2.18", "1.537", "<= 0.1"):
        assert f"| {number} |" in report
    episodes = pd.read_csv(folder / "episodes.csv")
    assert set(episodes["scenario"]) == {"front", "side", "random"}
    noisy = episodes.groupby("scenario")["noise"].first()
    assert noisy["front"] > 0 and noisy["side"] > 0 and noisy["random"] == 0
    assert sorted(episodes.loc[episodes["scenario"] == "random", "obstacles"].unique()) == [20, 30]
