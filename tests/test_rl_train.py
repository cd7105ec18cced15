"""``python -m experiments.train`` end to end, and its checkpoint through ``agent=learned``."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sandbox.config.rules import ConfigError
from tests.helpers.commands import RunsCode

pytest.importorskip("stable_baselines3")

ROOT = Path(__file__).resolve().parents[1]
SMOKE = ["steps=20000", "n_envs=2", "train.n_steps=256", "log_every=4096", "env.max_time_s=60"]
"""About 20k agent-steps on multi with 4 robots, episodes of 60 s so that some end."""


def entry(module: str, args: list[str], results: Path) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != "OMP_NUM_THREADS"}  # torch's default
    env.update(SUR_RESULTS=str(results), SDL_VIDEODRIVER="dummy")
    return subprocess.run(
        [sys.executable, "-m", module, *args],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory) -> Path:
    results = tmp_path_factory.mktemp("results")
    done = entry("experiments.train", SMOKE, results)
    assert done.returncode == 0, done.stderr[-2000:]
    return (results / "train" / "latest").resolve()


def test_training_writes_a_complete_run_folder(checkpoint):
    for name in ("policy.pt", "normalization.npz", "checkpoint.json", "config.yaml"):
        assert (checkpoint / name).is_file(), name
    assert not list(checkpoint.glob("*.pkl")) and not list(checkpoint.glob("*.zip"))
    assert (checkpoint / "curve.png").stat().st_size > 10_000
    curve = pd.read_csv(checkpoint / "curve.csv")
    assert curve["agent_steps"].tolist() == [4096 * k for k in range(1, 6)]  # 2 x 4 x 256 a rollout
    assert curve["episodes"].iloc[-1] > 0 and curve["success_rate"].between(0, 1).any()
    meta = json.loads((checkpoint / "checkpoint.json").read_text())
    assert meta["obs_size"] == 9 and meta["normalize_obs"] and meta["robots"] == 4
    network = {"obs_size": 9, "hidden": [64, 64], "activation": "tanh", "action_size": 2}
    assert meta["policy"] == network
    assert meta["observation_fields"][:4] == ["L1", "L2", "R1", "R2"]
    log = (checkpoint / "train.log").read_text()
    assert "steps/s" in log and "ETA" in log
    assert "torch on 1 thread(s)" in log  # without OMP_NUM_THREADS or train.torch_threads


def test_the_checkpoint_runs_through_experiments_run(checkpoint, tmp_path):
    args = ["scenario=multi", "robots=4", "agent=learned", f"checkpoint={checkpoint}", "seeds=2"]
    done = entry("experiments.run", args, tmp_path)
    assert done.returncode == 0, done.stderr[-2000:]
    rows = pd.read_csv(tmp_path / "latest" / "episodes.csv")
    assert rows["agent"].unique().tolist() == ["learned"] and len(rows) == 8


def test_the_checkpoint_runs_in_a_sweep_on_forked_workers(checkpoint, tmp_path):
    # The checks load the policy (torch) in the sweep's main process; the workers forked after
    # them run it.
    args = ["scenario=multi", "robots=2,4", "agent=learned", f"checkpoint={checkpoint}"]
    args += ["seeds=2", "reference=learned", "hydra.launcher.n_jobs=2"]
    done = entry("experiments.sweep", args, tmp_path)
    assert done.returncode == 0, done.stderr[-2000:]
    rows = pd.read_csv(tmp_path / "latest" / "episodes.csv")
    assert rows.groupby("robots").size().to_dict() == {2: 4, 4: 8}


def test_training_is_repeatable_for_a_seed(checkpoint, tmp_path):
    import torch

    done = entry("experiments.train", SMOKE, tmp_path)
    assert done.returncode == 0, done.stderr[-2000:]
    again = tmp_path / "train" / "latest"
    assert (again / "curve.csv").read_bytes() == (checkpoint / "curve.csv").read_bytes()
    a = torch.load(checkpoint / "policy.pt", weights_only=True)
    b = torch.load(again / "policy.pt", weights_only=True)
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    for name in ("normalization.npz", "checkpoint.json"):
        assert (again / name).read_bytes() == (checkpoint / name).read_bytes(), name


def test_a_checkpoint_for_another_observation_is_refused(checkpoint, tmp_path):
    import torch

    from agents.checkpoint import network, save
    from agents.learned import LearnedController

    meta = json.loads((checkpoint / "checkpoint.json").read_text())
    spec = {**meta["policy"], "obs_size": 10}
    for folder, size in (("nine", 9), ("ten", 10)):  # checkpoint.json's size, the policy's is 10
        (tmp_path / folder).mkdir()
        torch.manual_seed(0)
        weights = network(spec).state_dict()
        info = {**meta, "obs_size": size, "normalize_obs": False}
        save(tmp_path / folder, spec, weights, np.zeros(10), np.ones(10), info)
    with pytest.raises(
        ConfigError, match=r"policy takes observations of size 10 and its checkpoint\.json says 9"
    ):
        LearnedController(str(tmp_path / "nine"))  # its parts disagree
    ten = LearnedController(str(tmp_path / "ten"))  # one sensor field more: for an env with it
    assert ten.decide(np.zeros((2, 11), np.float32)).shape == (2, 2)
    with pytest.raises(ConfigError, match="observations of size 10, the env gives 9"):
        ten.decide(np.zeros((2, 9), np.float32))
    with pytest.raises(ConfigError, match=r"sonar range \(m\) of 0\.8, this condition has 1\.2"):
        LearnedController(str(checkpoint), sonar={"max_range_m": 1.2})


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["agent=learned"], "agent=learned needs checkpoint="),
        (["agent=learned", "checkpoint=/no/such/run"], "is not a folder"),
    ],
)
def test_a_missing_checkpoint_is_a_one_line_error(args, message, tmp_path):
    done = entry("experiments.run", ["scenario=multi", "seeds=1", *args], tmp_path)
    assert done.returncode == 2
    assert done.stderr.strip().count("\n") == 0 and message in done.stderr


def test_a_run_continues_from_the_learners_state_of_another(checkpoint, tmp_path):
    from omegaconf import OmegaConf

    import sandbox
    from experiments.learning.ppo import load_trainer, make_model

    cfg = OmegaConf.load(checkpoint / "config.yaml")
    fresh, venv = make_model(cfg, sandbox.vec_env(1, scenario="multi", robots=4), seed=9)
    assert load_trainer(str(checkpoint), fresh, venv) == 20480  # the agent-steps it had trained
    import torch

    saved = torch.load(checkpoint / "trainer.pt", weights_only=True)
    assert "log_std" in saved and any("value_net" in key for key in saved)  # critic, noise too
    ours = fresh.policy.state_dict()
    assert all(torch.equal(ours[k], saved[k]) for k in saved)
    with np.load(checkpoint / "trainer.npz") as stats:
        np.testing.assert_array_equal(venv.obs_rms.mean, stats["obs_mean"])
        assert venv.ret_rms.count == stats["ret_count"] > 20000
    args = [*SMOKE[1:], "steps=4096", f"init={checkpoint}", "train.torch_threads=2"]
    done = entry("experiments.train", args, tmp_path)
    assert done.returncode == 0, done.stderr[-2000:]
    meta = json.loads((tmp_path / "train" / "latest" / "checkpoint.json").read_text())
    assert meta["init"] == {"run": str(checkpoint), "steps": 20480} and meta["steps"] == 4096
    assert "torch on 2 thread(s)" in (tmp_path / "train" / "latest" / "train.log").read_text()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["init=/no/such/run"], "must be a run folder of python -m experiments.train"),
        (["init={run}", "sensor=[sonar,compass]"], "its policy is not this run's network"),
    ],
)
def test_a_run_that_cannot_continue_is_a_one_line_error(checkpoint, args, message, tmp_path):
    args = [*SMOKE, *(arg.format(run=checkpoint) for arg in args)]
    done = entry("experiments.train", args, tmp_path)
    assert done.returncode == 2 and done.stderr.strip().count("\n") == 0
    assert message in done.stderr, done.stderr
    assert not (tmp_path / "train").exists()  # refused before the run folder and its link


def test_the_log_says_how_many_agent_steps_it_trains_when_it_rounds_up(checkpoint):
    log = (checkpoint / "train.log").read_text()
    assert "training 20480 agent-steps (steps=20000 rounded up to whole rollouts of 2048)" in log
    assert json.loads((checkpoint / "checkpoint.json").read_text())["steps"] == 20480


def test_a_checkpoint_brings_its_sensors_and_a_contradicting_sensor_is_refused():
    from hydra import compose, initialize_config_module

    from experiments.launching import job

    neighbours = ROOT / "checkpoints" / "ppo_multi4_neighbours"
    learned = ["scenario=multi", "robots=4", "agent=learned", f"checkpoint={neighbours}"]
    with initialize_config_module("conf", version_base="1.3"):
        plain = compose("job", learned)
        same = compose("job", [*learned, "sensor=[sonar,neighbours]"])
        other = compose("job", [*learned, "sensor=[sonar,compass]"])
    assert list(job.env_kwargs(plain)["sensors"]) == ["sonar", "neighbours"]
    assert job.env_kwargs(same)["sensors"] == job.env_kwargs(plain)["sensors"]
    with pytest.raises(ConfigError, match=r"sensor=\[sonar,compass\] differs from what"):
        job.env_kwargs(other)


def test_a_sweep_of_two_checkpoints_labels_each_learned_row_by_its_checkpoint():
    from experiments import sweep
    from experiments.launching import job, preflight

    argv = ["agent=learned", "checkpoint=checkpoints/ppo_solo,checkpoints/ppo_multi4_default"]
    master = preflight.master_config("sweep", argv)
    assert sweep.labelled(argv, master)[-1] == "label_checkpoint=true"
    one = ["agent=learned", "checkpoint=checkpoints/ppo_solo"]
    assert sweep.labelled(one, preflight.master_config("sweep", one)) == one
    cfg = preflight.job_config(
        "sweep", [*argv[:1], "checkpoint=a/ppo_solo", "label_checkpoint=true"]
    )
    assert job.agent_label(cfg, []) == "learned[ppo_solo]"


def test_training_without_the_rl_extra_is_one_line_and_exit_2(tmp_path):
    (tmp_path / "sitecustomize.py").write_text(
        "import sys\nsys.modules['stable_baselines3'] = None\n"
    )
    env = {**os.environ, "PYTHONPATH": str(tmp_path), "SUR_RESULTS": str(tmp_path / "r")}
    done = subprocess.run(
        [sys.executable, "-m", "experiments.train", "steps=100"],
        cwd=ROOT, env=env, capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert done.returncode == 2 and done.stderr.strip().count("\n") == 0
    assert "training needs the rl extra" in done.stderr and not (tmp_path / "r").exists()


def test_a_learners_state_carrying_a_pickle_payload_is_refused(checkpoint, tmp_path):
    import shutil

    import torch

    run, marker = tmp_path / "run", tmp_path / "ran"
    shutil.copytree(checkpoint, run)
    state = torch.load(run / "trainer.pt", weights_only=True)
    torch.save({**state, "log_std": RunsCode(marker)}, run / "trainer.pt")
    done = entry("experiments.train", [*SMOKE, f"init={run}"], tmp_path)
    assert done.returncode == 2 and "learner's state refused" in done.stderr
    assert "Traceback" not in done.stderr and not marker.exists()


@pytest.mark.parametrize(
    ("arg", "message"),
    [
        ("steps=-5", "steps=-5 must be a whole number >= 1"),
        ("train.learning_rate=nan", "train.learning_rate=nan must be a finite number in (0, 1]"),
        ("train.bogus=1", "Could not override 'train.bogus'. Key 'bogus' is not in struct"),
    ],
)
def test_bad_training_input_is_one_line_before_any_run_folder(arg, message, tmp_path):
    done = entry("experiments.train", [arg], tmp_path)
    assert done.returncode == 2 and done.stderr.strip() == f"error: {message}"
    assert not (tmp_path / "train").exists()  # no folder made, latest not moved


def test_init_through_a_link_is_the_run_the_link_points_at(tmp_path, monkeypatch):
    from experiments.train import resolved_init

    (tmp_path / "run_a").mkdir()
    (tmp_path / "latest").symlink_to(tmp_path / "run_a")
    monkeypatch.chdir(tmp_path)
    assert resolved_init("init=latest") == "init=run_a"  # fixed before Hydra moves the link
    assert resolved_init("init=run_a") == "init=run_a"
    assert resolved_init("init=null") == "init=null" and resolved_init("seed=1") == "seed=1"


def test_a_multirun_of_trainings_is_checked_before_any_folder(tmp_path):
    done = entry("experiments.train", ["-m", "seed=0,-1", "steps=512"], tmp_path)
    assert done.returncode == 2 and done.stderr.startswith("error: seed=-1 must be a whole number")
    assert not (tmp_path / "train").exists()


def test_training_writes_tensorboard_scalars_that_tensorboard_reads_and_no_temp_folder(
    checkpoint, tmp_path
):
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    events = EventAccumulator(str(checkpoint / "tensorboard"))
    events.Reload()
    tags = set(events.Tags()["scalars"])
    expected = {"rollout/success_rate", "rollout/contacts_mean", "rollout/ep_rew_mean"}
    assert expected | {"rollout/ep_len_mean", "train/value_loss", "train/loss"} <= tags
    success = [event.value for event in events.Scalars("rollout/success_rate")]
    assert success and all(0.0 <= v <= 1.0 for v in success)
    steps = [event.step for event in events.Scalars("train/value_loss")]
    assert steps == sorted(steps) and steps[-1] <= 20480  # agent-steps, as the curve counts
    temp = tmp_path / "tmp"
    temp.mkdir()
    env = {**os.environ, "TMPDIR": str(temp), "SUR_RESULTS": str(tmp_path / "r")}
    done = subprocess.run(
        [sys.executable, "-m", "experiments.train", "steps=2048", "n_envs=2", "train.n_steps=256"],
        cwd=ROOT, env=env, capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr[-2000:]
    assert not list(temp.glob("SB3-*"))  # SB3's logger, left unconfigured, made one every run
