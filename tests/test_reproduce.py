"""The reproduction: the paper's numbers and claims come from config, the physical bounds from
the robot and sonar configs, and the report gives every claim a verdict under each reading."""

from __future__ import annotations

import math
import os
import subprocess
import sys

import pandas as pd
import pytest

from experiments import reproduce
from experiments.analysis import report

TINY = ("seeds=2", "env.max_time_s=20", "hydra/launcher=basic")
ENV = {**os.environ, "MPLBACKEND": "Agg", "SDL_VIDEODRIVER": "dummy"}


def test_the_papers_numbers_and_claims_live_in_config():
    numbers, statements = report.paper("numbers")
    times = {(c["scenario"], c["agent"]): c["value"] for c in numbers if c["metric"] == "time_s"}
    assert times == {
        ("front", "fuzzy"): 23.5,
        ("front", "basic"): 38.3,
        ("side", "fuzzy"): 23.6,
        ("side", "basic"): 36.9,
    }
    kinds = [s["kind"] for s in statements]
    assert kinds.count("ordering") == 4 and kinds.count("within") == 11
    assert all(s["claim"] and s["source"] for s in statements)


def test_the_physical_bounds_are_the_ones_derived_by_hand():
    assert report.head_on_offset_m() == pytest.approx(0.31)  # two 0.155 m hulls
    assert report.head_on_speed_m_s() == pytest.approx(0.1 * math.hypot(1, 0.8 / 0.31))
    cross_track = {"bound": "head_on_offset_m", "value": 0.1}
    assert "0.31 m" in report.infeasible(cross_track)
    assert report.infeasible({**cross_track, "value": 0.4}) is None
    speed = {"bound": "head_on_speed_m_s", "value": 1.0}
    assert report.infeasible({**speed, "obstacle_speed": 0.5}) is not None
    assert report.infeasible({**speed, "obstacle_speed": 0.2}) is None  # allowed: measure it


def summary_row(**values) -> dict:
    base = {"scenario": "front", "reading": "paper", "variant": "", "obstacles": 0,
            "obstacle_speed": 0.03, "n": 30, "n_reached": 30}  # fmt: skip
    return base | values


def test_claims_get_a_verdict_and_a_statistic_per_reading():
    ablation = pd.DataFrame(
        [
            summary_row(agent="fuzzy", path_length_m_mean=2.2, path_length_m_ci_low=2.19,
                        path_length_m_ci_high=2.21),
            summary_row(agent="fuzzy", reading="previous", path_length_m_mean=2.5,
                        path_length_m_ci_low=2.49, path_length_m_ci_high=2.51),
        ]
    )  # fmt: skip
    comparison = pd.DataFrame(
        [
            {"scenario": "front", "reading": r, "variant": "", "agent": "basic",
             "reference": "fuzzy", "metric": "time_s", "reference_mean": f, "agent_mean": 30.0,
             "mannwhitney_p": p, "vd_a": a}
            for r, f, p, a in (("paper", 25.0, 1e-6, 0.9), ("previous", 40.0, 1e-6, 0.1))
        ]
    )  # fmt: skip
    statements = [
        {"kind": "ordering", "scenario": "front", "metric": "time_s", "better": "lower",
         "claim": "faster", "source": "T4"},
        {"kind": "within", "scenario": "front", "agent": "fuzzy", "metric": "path_length_m",
         "value": 2.18, "tolerance": 0.05, "claim": "path", "source": "F16"},
        {"kind": "at_most", "scenario": "front", "agent": "fuzzy", "metric": "path_length_m",
         "value": 0.1, "bound": "head_on_offset_m", "claim": "bounded", "source": "F18"},
    ]  # fmt: skip
    data = {"ablation": ablation}
    table = report.claims_table(statements, ["paper", "previous"], data, comparison)
    assert table["paper: verdict"].tolist() == ["reproduced", "reproduced", "infeasible"]
    assert table["previous: verdict"].tolist() == ["not reproduced", "not reproduced", "infeasible"]
    assert "p_Holm = 1e-06" in table.loc[0, "paper: statistic"]
    assert "A(basic > fuzzy) = 0.90" in table.loc[0, "paper: statistic"]
    assert "(+0.9%)" in table.loc[1, "paper: statistic"]


def test_a_rate_claim_holds_when_its_value_is_inside_the_wilson_ci():
    claim = {"kind": "rate", "metric": "success", "value": 1.0}
    every = pd.Series({"success_rate": 1.0, "success_ci_low": 0.886,
                       "success_ci_high": 1 - 1e-16, "n": 30, "n_reached": 30})  # fmt: skip
    assert report._verdict_value(claim, every) == ("reproduced", "30/30 (Wilson 0.89-1.00)")
    one_short = every.copy()
    one_short[["success_rate", "success_ci_low", "success_ci_high"]] = 29 / 30, 0.83, 0.994
    assert report._verdict_value(claim, one_short)[0] == "not reproduced"


def test_the_ablation_table_starts_with_the_papers_row():
    numbers, _ = report.paper("numbers")
    summary = pd.DataFrame([
        summary_row(agent=a, reading=r, **{f"{m}_{k}": 1.0 for m in
            ("path_length_m", "time_s", "min_clearance_obstacles_m") for k in
            ("mean", "ci_low", "ci_high")}, success_rate=1.0, success_ci_low=0.9,
            success_ci_high=1.0)
        for a in ("fuzzy", "basic") for r in ("previous", "paper")
    ])  # fmt: skip
    table = report.ablation_table(summary, numbers, "front", ["paper", "previous"])
    assert table["reading"].tolist()[1:] == ["paper", "previous"]
    assert table.loc[0, "fuzzy time (s)"] == "23.5" and table.loc[0, "basic path (m)"] == "2.3"
    assert table.loc[1, "fuzzy success"] == "1 [0.9, 1]"


def test_only_selects_parts_and_rejects_unknown_ones():
    parts = {"ablation": ["experiment=readings"], "fig18": ["experiment=fig18"]}
    chosen, rest = reproduce.selected(parts, ["only=fig18", "seeds=2"])
    assert list(chosen) == ["fig18"] and rest == ["seeds=2"]
    with pytest.raises(Exception, match="only='tank': choose parts among"):
        reproduce.selected(parts, ["only=tank"])


def test_reproduce_writes_the_report_and_its_tables(tmp_path):
    small = ["only=fig18", "condition=sim_side,real_side", "agent=fuzzy", "reading=paper"]
    done = subprocess.run(
        [sys.executable, "-m", "experiments.reproduce", *TINY, *small],
        cwd=tmp_path, env=ENV, capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    (folder,) = (tmp_path / "results" / "reproduce").iterdir()
    assert (tmp_path / "results" / "latest").resolve() == folder.resolve()
    text = (folder / "report.md").read_text()
    for heading in ("## Claims", "## Reading ablation", "## Fig. 18", "## Robustness"):
        assert heading in text
    assert "part `ablation`: did not run" in text
    claims = pd.read_csv(folder / "claims.csv")
    side = claims[claims["claim"] == "Fig. 18: sim-real deviation <= 0.1 m, side"].iloc[0]
    assert side["paper: verdict"] in ("reproduced", "not reproduced")
    assert "n = 2" in side["paper: statistic"]
    pairs = pd.read_csv(folder / "fig18_pairs.csv")
    assert len(pairs) == 2 and (pairs["sim_vs_real_dev_m"] >= 0).all()


@pytest.mark.parametrize(
    ("arg", "start"),
    [
        ("seeds=-1", "error: seeds=-1 must be a whole number >= 1"),
        ("seeds=2,3", "error: jobs '"),  # two jobs of a condition would run seeds 0 and 1
    ],
)
def test_bad_input_stops_the_reproduction_before_any_part_runs(arg, start, tmp_path):
    done = subprocess.run(
        [sys.executable, "-m", "experiments.reproduce", arg],
        cwd=tmp_path, env=ENV, capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert done.returncode == 2
    (line,) = done.stderr.strip().splitlines()
    assert line.startswith(start)
    assert line.endswith("(part ablation)")
    assert not (tmp_path / "results").exists()


def test_every_claim_scored_on_success_says_that_a_contact_fails_it():
    from importlib import resources

    import yaml

    claims = yaml.safe_load((resources.files("conf") / "paper" / "numbers.yaml").read_text())
    scored = [c for c in claims["statements"] if c.get("metric") == "success"]
    assert scored and all(("contact" in c["claim"] or "collision" in c["claim"]) for c in scored)
