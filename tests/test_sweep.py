"""The sweep entry point end to end: tables, resume, fault isolation, determinism.

Sweeps are tiny (2 seeds of 20 s episodes) and run as subprocesses in a temporary folder, as a
user would run them, so the config tree must be found from outside the repository.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from omegaconf import OmegaConf

from experiments import sweep as sweep_module
from experiments.analysis import tables
from experiments.analysis.metrics import Trajectory, episode_metrics
from experiments.analysis.tables import IDENTITY
from experiments.launching import job, preflight, progress
from experiments.launching.job import CONDITION
from sandbox.config.files import config_names
from sandbox.config.rules import ConfigError
from tests.helpers.commands import sweep
from tests.helpers.configs import SELF_CONTAINED

TINY = ["seeds=2", "env.max_time_s=20", "hydra/launcher=basic"]
JOBS = ("agent=basic,env.max_time_s=20,seeds=2", "agent=fuzzy,env.max_time_s=20,seeds=2")

BOOM = '''
class Boom:
    """A controller that fails when its episode starts."""

    def __init__(self, **kwargs):
        pass

    def reset(self, seed=None):
        raise RuntimeError("boom in reset")

    def act(self, observation):
        return [0.0, 0.0]
'''

KILLER = '''
import os
import signal


class Killer:
    """A controller whose episode kills its process, as the out-of-memory killer would."""

    def __init__(self, **kwargs):
        pass

    def reset(self, seed=None):
        os.kill(os.getpid(), signal.SIGKILL)

    def act(self, observation):
        return [0.0, 0.0]
'''


def metric_columns() -> list[str]:
    """The metric columns of an episode row, in order, then the pass side."""
    traj = Trajectory([0.0, 0.1], [0.0, 0.1], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0])
    row = episode_metrics(
        traj, (0, 0), (1, 0), reached=True, collisions=0, min_clearance_obstacles_m=1.0,
        min_clearance_walls_m=1.0, energy_j=0.0, max_time_s=1.0,
    )  # fmt: skip
    return [*row, "pass_side"]


@pytest.fixture(scope="module")
def swept(tmp_path_factory) -> tuple[Path, subprocess.CompletedProcess]:
    """One tiny fuzzy-and-basic sweep, its folder under ./results and the process."""
    cwd = tmp_path_factory.mktemp("sweep")
    done = sweep(cwd, *TINY)
    assert done.returncode == 0, done.stderr
    (folder,) = (cwd / "results" / "sweep").iterdir()
    return folder, done


def test_sweep_writes_every_table_with_the_documented_columns(swept):
    folder, _ = swept
    for stem in ("summary", "comparison"):
        for suffix in (".csv", ".md", ".tex"):
            assert (folder / f"{stem}{suffix}").stat().st_size > 0
    episodes = pd.read_csv(folder / "episodes.csv")
    assert list(episodes.columns) == [*CONDITION, *IDENTITY, *metric_columns()]
    assert len(episodes) == 2 * 2  # two agents, two seeds, one robot
    assert sorted(episodes["agent"].unique()) == ["basic", "fuzzy"]
    assert episodes["seed"].tolist() == [0, 1, 0, 1]
    assert set(episodes["scenario"]) == {"random"}
    summary = pd.read_csv(folder / "summary.csv")
    assert list(summary.columns[: len(CONDITION) + 2]) == [*CONDITION, "agent", "n"]
    assert "path_length_m_ci_high" in summary.columns
    comparison = pd.read_csv(folder / "comparison.csv")
    assert set(comparison["agent"]) == {"basic"} and set(comparison["reference"]) == {"fuzzy"}
    assert (folder / "verdict.txt").read_text().count("\n") == 1


def test_the_default_sweeps_rows_are_pinned_to_the_byte(swept):
    """The rows of the tiny default sweep, as main wrote them before the env's public views
    (``sandbox.scene``) replaced experiments' reads of the world. A change of behaviour shows
    here as a diff; regenerate ``tests/data/sweep_episodes.csv`` only for a change meant."""
    folder, _ = swept
    pinned = Path(__file__).parent / "data" / "sweep_episodes.csv"
    assert (folder / "episodes.csv").read_text() == pinned.read_text()


def test_every_job_folder_keeps_its_resolved_config(swept):
    folder, _ = swept
    for name in JOBS:
        assert (folder / name / ".hydra" / "config.yaml").is_file()
        assert json.loads((folder / name / "job.json").read_text())["episodes"] == 2


def test_latest_points_at_the_newest_sweep(swept):
    folder, _ = swept
    assert (folder.parent.parent / "latest").resolve() == folder.resolve()


def test_summary_numbers_match_a_recomputation_from_episodes_csv(swept):
    folder, _ = swept
    written = pd.read_csv(folder / "summary.csv")
    again = tables.summary(pd.read_csv(folder / "episodes.csv"))
    assert list(written.columns) == list(again.columns)
    numbers = again.select_dtypes("number").columns
    np.testing.assert_allclose(written[numbers], again[numbers], rtol=1e-8, equal_nan=True)


def test_the_callback_runs_once_per_multirun(swept):
    _, done = swept
    assert done.stdout.count("jobs finished") == 1
    assert done.stdout.count("| scenario |") == 1


def test_jobs_log_their_progress_against_the_sweep_total(swept):
    folder, done = swept
    assert "job 1/2 " in done.stdout and "job 2/2 " in done.stdout
    lines = (folder / progress.FILE).read_text().splitlines()
    assert json.loads(lines[0])["jobs"] == 2 and len(lines) == 3


def test_rerun_skips_finished_jobs_and_recomputes_a_deleted_one(swept, tmp_path):
    folder, _ = swept
    before = (folder / "episodes.csv").read_bytes()
    (folder / JOBS[0] / "episodes.csv").unlink()
    again = sweep(tmp_path, *TINY, f"hydra.sweep.dir={folder}")
    assert again.returncode == 0, again.stderr
    assert f"{JOBS[1]}: finished before, skipped" in again.stdout
    assert f"{JOBS[0]} done: 2 episodes" in again.stdout
    assert (folder / "episodes.csv").read_bytes() == before


def test_a_failing_job_is_listed_the_others_aggregated_and_the_exit_status_is_1(tmp_path):
    (tmp_path / "boom.py").write_text(BOOM)
    targets = "agent._target_=agents.basic.BasicController,boom.Boom"
    done = sweep(tmp_path, *TINY, "agent=basic", targets, PYTHONPATH=str(tmp_path))
    assert done.returncode == 1, done.stderr
    (folder,) = (tmp_path / "results" / "sweep").iterdir()
    failed = json.loads((folder / "failed.json").read_text())
    assert list(failed.values()) == ["RuntimeError: boom in reset"]
    assert "FAILED" in done.stdout and "boom in reset" in done.stdout
    assert len(pd.read_csv(folder / "episodes.csv")) == 2  # the other job's rows
    (broken,) = failed
    assert "Traceback" in json.loads((folder / broken / "failed.json").read_text())["traceback"]


def test_a_killed_worker_stops_the_sweep_with_one_line_and_the_resume_command(tmp_path):
    (tmp_path / "killer.py").write_text(KILLER)
    targets = "agent._target_=agents.basic.BasicController,killer.Killer"
    args = ["seeds=2", "env.max_time_s=20", "agent=basic", targets, "hydra.launcher.n_jobs=2"]
    done = sweep(tmp_path, *args, PYTHONPATH=str(tmp_path))
    assert done.returncode == 1, done.stderr
    assert "Traceback" not in done.stderr
    line = done.stderr.strip().splitlines()[-1]
    assert line.startswith("error: a worker process (pid ") and "killed by SIGKILL" in line
    assert " of 2 jobs finished in " in line  # 2 conditions on 2 workers: a job each
    assert "resume with: python -m experiments.sweep" in line


LAUNCHERS = {
    "forked1": ["hydra.launcher.n_jobs=1"],  # the default launcher, in the main process
    "forked2": ["hydra.launcher.n_jobs=2"],
    "joblib2": ["hydra/launcher=joblib", "hydra.launcher.n_jobs=2"],
    "submitit": ["hydra/launcher=submitit_local"],
    "chunks_basic": ["chunk=1", "hydra/launcher=basic"],  # one seed per job
    "chunks_forked2": ["chunk=1", "hydra.launcher.n_jobs=2"],
}
"""Launchers (and chunkings) whose sweep must write the basic launcher's bytes."""


def launched(folder: Path, name: str, launcher: list[str]) -> tuple[bytes, dict[str, bytes]]:
    """A small two-condition sweep on ``launcher`` in ``folder/name``: its episodes.csv and
    figures, as bytes."""
    args = ["seeds=2", "env.max_time_s=20", "obstacles=20,30", *launcher]
    done = sweep(folder, *args, f"hydra.sweep.dir={name}")
    assert done.returncode == 0, done.stderr
    drawn = sorted((folder / name / "figures").iterdir())
    return (folder / name / "episodes.csv").read_bytes(), {p.name: p.read_bytes() for p in drawn}


@pytest.fixture(scope="module")
def basic_sweep(tmp_path_factory) -> tuple[bytes, dict[str, bytes]]:
    """The reference: the sweep on Hydra's basic launcher, one job after the other."""
    rows, figures = launched(tmp_path_factory.mktemp("basic"), "basic", ["hydra/launcher=basic"])
    assert rows.count(b"\n") == 1 + 2 * 2 * 2  # header, 2 agents x 2 counts x 2 seeds
    assert len(figures) == 10  # 5 figures, PNG and PDF
    return rows, figures


@pytest.mark.slow
@pytest.mark.parametrize("name", LAUNCHERS)
def test_episodes_csv_is_byte_identical_whatever_the_launcher_and_workers(
    name, basic_sweep, tmp_path
):
    rows, figures = launched(tmp_path, name, LAUNCHERS[name])
    assert rows == basic_sweep[0]
    assert figures == basic_sweep[1]  # forked2: drawn by workers


@pytest.mark.parametrize(("seeds", "chunk"), [(30, 10), (30, 7), (5, 1), (3, 5)])
def test_chunks_split_the_seeds_once_each_in_order(seeds, chunk):
    cfg = OmegaConf.create({"seeds": seeds, "seed_offset": 4, "chunk": chunk, "part": 0})
    runs = [job.seeds_of(OmegaConf.merge(cfg, {"part": k})) for k in range(job.parts(cfg))]
    assert [s for run in runs for s in run] == list(range(4, 4 + seeds))
    assert max(len(run) for run in runs) - min(len(run) for run in runs) <= chunk - 1
    with pytest.raises(ConfigError, match="is past the last"):
        job.seeds_of(OmegaConf.merge(cfg, {"part": job.parts(cfg)}))


def test_a_multirun_flag_out_of_hydra_habit_is_ignored_wherever_it_stands(tmp_path):
    done = sweep(tmp_path, "agent=fuzzy", "-m", *TINY)
    assert done.returncode == 0, done.stderr
    assert "1 jobs finished, 0 failed" in done.stdout + done.stderr


def test_a_swept_seed_offset_adds_seeds_to_the_same_condition(tmp_path):
    tiny = [arg for arg in TINY if not arg.startswith("seeds=")]
    (tmp_path / "parts").mkdir(), (tmp_path / "whole").mkdir()
    parts = sweep(tmp_path / "parts", *tiny, "agent=fuzzy", "seeds=1", "seed_offset=0,1")
    whole = sweep(tmp_path / "whole", *tiny, "agent=fuzzy", "seeds=2")
    assert parts.returncode == whole.returncode == 0, parts.stderr + whole.stderr
    rows = [next((tmp_path / run / "results" / "sweep").glob("*/episodes.csv")).read_bytes()
            for run in ("parts", "whole")]  # fmt: skip
    assert rows[0] == rows[1]


def chunked(*argv: str) -> list[str]:
    """What the sweep adds to ``argv`` for its chunks of seeds."""
    master = preflight.master_config("sweep", list(argv))
    return [arg for arg in sweep_module.chunked(list(argv), master) if arg not in argv]


@pytest.mark.parametrize(
    ("argv", "added"),
    [
        (["agent=fuzzy", "obstacles=30"], ["chunk=15", "part=0,1"]),  # 1 job -> 2
        (["obstacles=30"], []),  # 2 conditions: one job per worker already
        (["agent=fuzzy,basic,apf", "obstacles=30"], ["chunk=15", "part=0,1"]),  # 3 -> 6 jobs
        (["obstacles=20,30"], []),  # 4 conditions
        (["obstacles=10,20,30,40"], []),  # 8 conditions
        (["agent=fuzzy", "obstacles=30", "seeds=1"], ["chunk=1"]),  # no job of no seed
        (["obstacles=30", "seeds=10,20"], []),  # a swept seeds=: one job per condition
        (["obstacles=30", "chunk=null"], []),
        (["agent=fuzzy", "obstacles=30", "chunk=auto"], ["chunk=15", "part=0,1"]),
        (["obstacles=30", "chunk=12"], ["part=0,1,2"]),
    ],
)
def test_auto_chunks_give_every_worker_jobs_to_the_end(argv, added):
    assert chunked(*argv, "hydra.launcher.n_jobs=2") == added
    alone = added if "chunk=12" in argv else []  # one worker: chunks only when asked for
    assert chunked(*argv, "hydra.launcher.n_jobs=1") == alone
    assert chunked(*argv, "hydra/launcher=basic") == alone


@pytest.mark.parametrize(
    ("argv", "added"),
    [
        (["agent=fuzzy", "obstacles=30"], ["chunk=8", "part=0,1,2,3"]),  # 1 job -> 4
        (["obstacles=30"], ["chunk=15", "part=0,1"]),  # 2 conditions -> 4 jobs
        (["agent=fuzzy,basic,apf", "obstacles=30"], ["chunk=10", "part=0,1,2"]),  # 9 jobs
        (["agent=fuzzy", "obstacles=30", "seeds=5"], ["chunk=2", "part=0,1,2"]),  # not 4 parts
        (["agent=fuzzy,basic,apf,random,orca", "obstacles=30"], ["chunk=15", "part=0,1"]),
    ],
)
def test_auto_chunks_share_out_evenly_with_at_most_about_two_jobs_a_worker(argv, added):
    assert chunked(*argv, "hydra.launcher.n_jobs=4") == added


def test_a_resumed_sweep_keeps_its_chunks_whatever_the_workers_now(tmp_path):
    task = ["obstacles=30", "chunk=15", "part=0,1"]
    OmegaConf.save({"hydra": {"overrides": {"task": task}}}, tmp_path / "multirun.yaml")
    resume = ["obstacles=30", f"hydra.sweep.dir={tmp_path}"]
    assert chunked(*resume, "hydra.launcher.n_jobs=4") == ["chunk=15", "part=0,1"]
    assert chunked(*task, f"hydra.sweep.dir={tmp_path}") == []  # the resume command's own


def test_agent_and_other_overrides_keep_conditions_apart():
    own, variant = job.split_overrides(
        [
            "agent=fuzzy",
            "agent.table=printed",
            "+agent.gain=2",
            "obstacles=20",
            "sonar.dropout_prob=0.1",
            "seeds=5",
            "robot.jet_thrust_n=0.2",
        ]
    )
    assert own == "gain=2,table=printed"
    assert variant == "robot.jet_thrust_n=0.2,sonar.dropout_prob=0.1"


def test_the_agents_that_need_input_are_the_expected_ones():
    assert sorted(set(config_names("agent")) - set(SELF_CONTAINED)) == ["external", "learned"]


@pytest.mark.parametrize("agent", SELF_CONTAINED)
def test_every_agent_builds_from_a_composed_condition(agent):
    from hydra import compose, initialize_config_module

    with initialize_config_module("conf", version_base="1.3"):
        cfg = compose("job", overrides=[f"agent={agent}", "robot.jet_thrust_n=0.2"])
    (controller,) = job.make_controllers(cfg, 1)
    if hasattr(controller, "pilot"):  # tuned on the condition's robot, not the default one
        assert controller.pilot.constants.max_surge == pytest.approx(4 * 0.2)


@pytest.mark.slow
def test_the_ray_launcher_writes_the_same_rows_as_the_basic_one(tmp_path):
    pytest.importorskip("hydra_plugins.hydra_ray_launcher", reason="pip install -e '.[ray]'")
    rows = {}
    for name in ("basic", "ray"):
        args = ["seeds=2", "env.max_time_s=20", f"hydra/launcher={name}"]
        if name == "ray":
            args.append("+hydra.launcher.ray.init.num_cpus=2")
        done = sweep(tmp_path, *args, f"hydra.sweep.dir={name}")
        assert done.returncode == 0, done.stderr
        rows[name] = (tmp_path / name / "episodes.csv").read_bytes()
    assert rows["ray"] == rows["basic"]
