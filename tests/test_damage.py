"""Every file a user's folders hold, damaged as a disk or a hand can damage it: cut, emptied,
garbage, the wrong content (other columns or keys), or a folder in its place. Each gives the
right result (a job run again to the same rows) or a one-line refusal naming the file; never a
traceback, never a damaged file trusted."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from experiments.analysis import results
from experiments.launching import job, preflight
from sandbox.config import files
from sandbox.config.rules import ConfigError
from tests.helpers.commands import sweep

KINDS = ("cut", "emptied", "garbage", "wrong content", "folder")
"""The kinds of damage, each applied by ``damage``."""

TINY = ["obstacles=5", "seeds=2", "chunk=null"]
"""A sweep of two jobs (fuzzy and basic) of two episodes each."""


def damage(path: Path, kind: str) -> None:
    """Damage the file ``path`` in the way ``kind`` names."""
    if kind == "cut":
        data = path.read_bytes()
        path.write_bytes(data[: len(data) // 2])
    elif kind == "emptied":
        path.write_bytes(b"")
    elif kind == "garbage":
        path.write_bytes(bytes(range(256)) * 8)
    elif kind == "folder":
        path.unlink()
        path.mkdir()
    else:  # a well-formed file of its kind with the wrong content
        wrong_content(path)


def wrong_content(path: Path) -> None:
    """``path`` rewritten as a valid file of its format holding other columns or keys."""
    if path.suffix == ".csv":
        path.write_text("a,b\n1,2\n")
    elif path.suffix == ".json":
        path.write_text('{"a": 1}\n')
    elif path.suffix == ".yaml":
        path.write_text("a: 1\n")
    elif path.suffix == ".npz":
        with open(path, "wb") as f:
            np.savez(f, a=np.zeros(3))
    else:  # .pt
        import torch

        torch.save({"a": torch.zeros(3)}, path)


def one_line(error: pytest.ExceptionInfo) -> str:
    message = str(error.value)
    assert "\n" not in message and message
    return message


@pytest.fixture(scope="module")
def finished(tmp_path_factory) -> Path:
    """A finished sweep folder of ``TINY``."""
    cwd = tmp_path_factory.mktemp("sweep")
    done = sweep(cwd, *TINY, "hydra.sweep.dir=s")
    assert done.returncode == 0, done.stderr[-2000:]
    return cwd / "s"


def train_config(init: Path):
    """The training config of the multi-robot recipe's first run, continuing from ``init``."""
    from hydra import compose, initialize_config_module

    overrides = ["scenario=multi", "robots=4", "sensor=[sonar,neighbours]", f"init={init}"]
    with initialize_config_module("conf", version_base="1.3"):
        return compose("train", overrides=overrides)


def copy_of(finished: Path, tmp_path: Path) -> Path:
    folder = tmp_path / "s"
    shutil.copytree(finished, folder, symlinks=True)
    return folder


def fuzzy_job(folder: Path) -> Path:
    return next(f for f in results.job_folders(folder) if f.name.startswith("agent=fuzzy"))


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("name", [results.EPISODES, results.TRAJECTORIES, results.DONE])
def test_a_damaged_job_file_is_not_trusted_and_the_job_runs_again(finished, tmp_path, name, kind):
    folder = copy_of(finished, tmp_path)
    target = fuzzy_job(folder)
    key = results.read_json(target / results.DONE)["fingerprint"]
    assert results.damage(target) is None and job.finished(target, key, "fuzzy")
    damage(target / name, kind)
    assert results.damage(target) is not None
    assert not job.finished(target, key, "fuzzy")  # so a resumed sweep runs it again
    rows, _, failed = results.collect(folder)
    assert set(rows["agent"]) == {"basic"}  # nothing of the damaged job is pooled
    assert failed[target.name].startswith("damaged: ")


@pytest.mark.parametrize("kind", KINDS)
def test_a_damaged_failure_record_still_reads_as_a_failed_job(finished, tmp_path, kind):
    folder = copy_of(finished, tmp_path)
    target = fuzzy_job(folder)
    for name in (results.DONE, results.EPISODES, results.TRAJECTORIES):
        (target / name).unlink()
    (target / results.FAILED).write_text('{"job": "x", "error": "RuntimeError: boom"}')
    damage(target / results.FAILED, kind)
    _, _, failed = results.collect(folder)
    assert isinstance(failed[target.name], str) and failed[target.name]


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("name", [results.STUDY, "multirun.yaml"])
def test_a_damaged_study_record_refuses_the_resume_in_one_line(finished, tmp_path, name, kind):
    folder = copy_of(finished, tmp_path)
    if name == "multirun.yaml":
        (folder / results.STUDY).unlink()  # a folder from before study.json: Hydra's record
    damage(folder / name, kind)
    parsed = preflight.OverridesParser.create().parse_overrides(TINY)
    try:
        preflight._check_resume(folder, parsed)
    except ConfigError as error:
        assert name in str(error) and "\n" not in str(error)
    else:  # Hydra's YAML, cut where it still parses: it must still hold the study's overrides
        assert (name, kind) == ("multirun.yaml", "cut")
        assert preflight.recorded_overrides(folder) == TINY


def test_a_job_folder_that_became_a_file_refuses_the_resume(finished, tmp_path):
    folder = copy_of(finished, tmp_path)
    target = fuzzy_job(folder)
    shutil.rmtree(target)
    target.write_text("x")
    parsed = preflight.OverridesParser.create().parse_overrides(TINY)
    with pytest.raises(ConfigError, match="must be a job folder, and it is a file"):
        preflight._check_resume(folder, parsed)


@pytest.mark.parametrize("kind", KINDS)
def test_a_damaged_sweep_table_misleads_no_reader_of_the_folder(finished, tmp_path, kind):
    folder = copy_of(finished, tmp_path)
    whole = results.sweep_rows(finished)
    damage(folder / results.EPISODES, kind)
    assert results.sweep_rows(folder).equals(whole)  # pooled again from the whole job folders
    alone = tmp_path / "alone"  # the table without its job folders: refused, naming it
    alone.mkdir()
    shutil.copy(finished / results.EPISODES, alone / results.EPISODES)
    damage(alone / results.EPISODES, kind)
    with pytest.raises(ConfigError) as error:
        results.sweep_rows(alone)
    assert "episodes.csv" in one_line(error)


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("name", ["checkpoint.json", "policy.pt", "normalization.npz"])
def test_a_damaged_checkpoint_file_is_refused_in_one_line(tmp_path, name, kind):
    pytest.importorskip("torch")
    from agents import checkpoint

    folder = tmp_path / "ck"
    shutil.copytree(Path(__file__).parents[1] / "checkpoints" / "ppo_solo", folder)
    damage(folder / name, kind)
    with pytest.raises(ConfigError) as error:
        checkpoint.load(folder)
    assert name in one_line(error)


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("name", ["trainer.pt", "trainer.npz", "checkpoint.json"])
def test_a_damaged_learners_state_is_refused_in_one_line(tmp_path, name, kind):
    pytest.importorskip("stable_baselines3")
    from experiments import train

    folder = tmp_path / "run"
    stage = Path(__file__).parents[1] / "checkpoints" / "ppo_multi4_neighbours" / "stage1"
    shutil.copytree(stage, folder)
    cfg = train_config(folder)
    train.check(cfg)  # whole: it continues
    damage(folder / name, kind)
    with pytest.raises(ConfigError) as error:
        train.check(cfg)
    one_line(error)


@pytest.mark.parametrize("kind", ["cut", "emptied", "garbage", "folder"])
def test_a_damaged_config_file_is_a_one_line_error(tmp_path, monkeypatch, kind):
    conf = tmp_path / "conf"
    shutil.copytree(Path(files.__file__).parents[2] / "conf" / "robot", conf / "robot")
    damage(conf / "robot" / "sur.yaml", kind)
    monkeypatch.setattr(files.resources, "files", lambda package: conf)
    if kind in ("emptied", "cut"):  # still YAML, with keys missing: the robot's rules say which
        with pytest.raises(ConfigError) as error:
            from sandbox.params import robot_params

            robot_params("sur")
    else:
        with pytest.raises(ConfigError) as error:
            files.load_yaml("robot", "sur")
    one_line(error)


def test_a_cut_job_table_is_run_again_on_resume_and_the_rows_are_the_same(finished, tmp_path):
    folder = copy_of(finished, tmp_path)
    before = (finished / results.EPISODES).read_bytes()
    damage(fuzzy_job(folder) / results.EPISODES, "cut")
    done = sweep(tmp_path, *TINY, f"hydra.sweep.dir={folder}")
    assert done.returncode == 0, done.stderr[-2000:]
    said = done.stdout + done.stderr
    assert "is not what the job wrote (cut, emptied or changed): running it again" in said
    assert (folder / results.EPISODES).read_bytes() == before


def test_a_folder_without_its_study_record_refuses_another_study(finished, tmp_path):
    folder = copy_of(finished, tmp_path)
    (folder / results.STUDY).unlink()
    (folder / "multirun.yaml").unlink()
    listing = sorted(p.relative_to(folder) for p in folder.rglob("*"))
    done = sweep(tmp_path, "obstacles=10", "seeds=4", f"hydra.sweep.dir={folder}")
    assert done.returncode == 2 and "no record of their study" in done.stderr
    assert done.stderr.strip().count("\n") == 0
    assert sorted(p.relative_to(folder) for p in folder.rglob("*")) == listing  # nothing written
