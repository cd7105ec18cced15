"""Paired-by-seed rate differences (experiments.rate_difference) on rows computed by hand."""

from __future__ import annotations

import pandas as pd
import pytest

from experiments.rate_difference import rate_differences


def rows(agent: str, successes_per_seed: list[list[int]]) -> list[dict]:
    return [
        {"scenario": "multi", "robots": 2, "agent": agent, "seed": s, "robot": r, "success": v}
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
