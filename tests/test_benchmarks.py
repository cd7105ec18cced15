"""The benchmark scripts run, and their reference paths compute what the project computes.

Their times are printed, never asserted (docs/performance.md); what is checked here is that a
script still starts after a module moves, and that a benchmark's reference agrees with the code
it times.
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_the_compile_time_benchmark_runs():
    done = subprocess.run(
        [sys.executable, "-m", "benchmarks.compile_times", "--cached", "--top", "1"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert "total compile" in done.stdout


@pytest.mark.parametrize("inputs", [(10.0, 10.0, -49.5), (20.0, 20.0, -58.5), (20.0, 10.0, -49.5)])
def test_the_speed_benchmarks_skfuzzy_planner_picks_the_side_the_planner_does(inputs):
    pytest.importorskip("skfuzzy")
    from agents.fuzzy import RuleBase, infer_one
    from benchmarks.fuzzy_speed import SkfuzzyPlanner

    rules = RuleBase.from_yaml("graded", "nearest_side")
    d_left_cm, d_right_cm, alpha_deg = inputs  # on the lattice of the tests' oracle
    theta_deg, step = SkfuzzyPlanner(rules).decide(d_left_cm, d_right_cm, alpha_deg)
    ours = infer_one(d_left_cm / 100, d_right_cm / 100, -math.radians(alpha_deg), rules)
    assert -math.degrees(ours[0]) == pytest.approx(theta_deg, abs=1e-6)
    assert ours[1] == pytest.approx(step, abs=1e-9)


def test_the_training_benchmark_trains_with_the_trainers_config():
    pytest.importorskip("stable_baselines3")
    import sandbox
    from benchmarks import train_step
    from experiments.launching import job

    cfg = train_step.recipe()
    venv = sandbox.vec_env(cfg.n_envs, **job.env_kwargs(cfg))
    rate, share = train_step.train_rate(cfg, venv, 1024, ("success",))
    assert rate > 0 and 0 < share < 1
