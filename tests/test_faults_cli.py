"""Bad input and faults at the command line, found by an adversarial review (issue 9).

The checks before launch run in-process (``preflight.plan``, fast). The error paths that only a
real process shows (exit status, no folder left behind, Ctrl-C, ``kill -9``) run the entry
points as subprocesses, as a user would.
"""

from __future__ import annotations

import json
import logging
import os
import shlex
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from omegaconf import OmegaConf

from experiments import sweep
from experiments.analysis import formats, results
from experiments.launching import aggregate, cli, job, preflight, progress
from sandbox.config.rules import ConfigError
from tests.helpers.commands import sweep as entry

cli.register_resolvers()

TINY = ["seeds=2", "env.max_time_s=20"]


def preflight_error(*argv: str, config: str = "sweep") -> str:
    """The one-line message of the error ``preflight`` raises for ``argv``."""
    with pytest.raises(cli.BAD_INPUT_ERRORS) as caught:
        preflight.plan(config, list(argv), job.check)
    message = cli.one_line(caught.value)
    assert "\n" not in message
    return message


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["robot.jet_thrust_n=inf", "seeds=2", "obstacles=5"], ["robot.jet_thrust_n=inf"]),
        (["scenario.current.speed_m_s=nan"], ["current.speed_m_s=nan"]),
        (["scenario=front", "obstacle_speed=nan"], ["obstacle_speed=nan"]),
        (["sonar.noise_std_m=inf"], ["sonar.noise_std_m=inf"]),
        (["env.max_time_s=nan"], ["max_time_s=nan", "(0, 3600]"]),
        (["robot.added_mass_kg=-7.67"], ["robot.added_mass_kg=-7.67"]),  # was SIGABRT
        (["robot.friction=-5"], ["robot.friction=-5"]),  # was SIGABRT
        (["env.terminate_on_collision=no"], ["terminate_on_collision='no'", "true or false"]),
        (["sonar.rays=2.5"], ["sonar.rays=2.5", "whole number"]),
        (["env.reward.progress_per_m=abc"], ["reward.progress_per_m='abc'"]),  # the dry build
        (["env.substeps=1000000"], ["substeps=1000000"]),
        (["robots=1000000", "scenario=multi"], ["robots=1000000"]),
        (["hydra.launcher.n_jobs=0"], ["hydra.launcher.n_jobs=0", "or -1"]),
        (["hydra.launcher.n_jobs=abc"], ["hydra.launcher.n_jobs=abc"]),
        (["chunk=0"], ["chunk=0"]),
        (["chunk=many"], ["chunk='many'"]),
    ],
)
def test_bad_values_stop_the_sweep_before_anything_is_built(argv, words):
    message = preflight_error(*argv)
    for word in words:
        assert word in message


def test_a_bad_value_for_a_single_run_is_named_without_a_job(tmp_path):
    message = preflight_error("sonar.rays=2.5", config="run")
    assert message.startswith("sonar.rays=2.5 must be") and "(job" not in message


def plan_of(*argv: str) -> preflight.Plan:
    return preflight.plan("sweep", list(argv), job.check)


def test_reference_must_name_an_agent_of_the_sweep():
    with pytest.raises(ConfigError, match=r"reference='foo' must name an agent of the sweep"):
        sweep.check_reference(plan_of("reference=foo"), ["reference=foo"])
    argv = ['reference="fuzzy[table=printed]"', "agent=fuzzy", "agent.table=printed,graded"]
    sweep.check_reference(plan_of(*argv), argv)  # the label with brackets, quoted: accepted


def test_an_unquoted_label_with_brackets_names_the_override_and_how_to_quote_it():
    message = preflight_error("reference=fuzzy[table=printed]")
    assert "cannot parse the override reference=fuzzy[table=printed]" in message
    assert """'reference="fuzzy[table=printed]"'""" in message


@pytest.mark.parametrize("root", ["/proc/sur_sandbox", "{tmp}/a_file/results"])
def test_an_unwritable_results_root_is_one_line(tmp_path, monkeypatch, root):
    (tmp_path / "a_file").write_text("not a folder")
    monkeypatch.setenv("SUR_RESULTS", root.format(tmp=tmp_path))
    message = preflight_error("seeds=1")
    assert "cannot be written" in message and "SUR_RESULTS" in message
    assert not (tmp_path / "a_file").is_dir()


@pytest.mark.skipif(
    os.geteuid() != 0 or shutil.which("chattr") is None, reason="chattr +i needs root"
)
def test_an_immutable_results_root_is_one_line(tmp_path, monkeypatch):
    frozen = tmp_path / "frozen"
    frozen.mkdir()
    if subprocess.run(["chattr", "+i", str(frozen)], capture_output=True).returncode:
        pytest.skip("the file system does not take chattr +i")
    try:
        monkeypatch.setenv("SUR_RESULTS", str(frozen))
        assert "cannot be written (Operation not permitted" in preflight_error("seeds=1")
    finally:
        subprocess.run(["chattr", "-i", str(frozen)], check=True)


def test_resuming_with_other_overrides_is_refused_naming_the_keys(tmp_path):
    folder = tmp_path / "old_sweep"
    folder.mkdir()
    task = ["obstacles=10,20,30", "seeds=10"]
    OmegaConf.save({"hydra": {"overrides": {"task": task}}}, folder / "multirun.yaml")
    message = preflight_error("seeds=5", "obstacles=10", f"hydra.sweep.dir={folder}")
    assert "holds a sweep run with other overrides" in message
    assert "obstacles: 10,20,30 then, 10 now" in message and "seeds: 10 then, 5 now" in message
    plan = plan_of(*task, f"hydra.sweep.dir={folder}", "hydra/launcher=basic")  # same: resumes
    assert len(plan.jobs) == 6


def write_job(sweep_dir: Path, name: str, rows: pd.DataFrame) -> None:
    folder = sweep_dir / name
    (folder / ".hydra").mkdir(parents=True)
    formats.write_csv(rows, folder / results.EPISODES)
    (folder / results.TRAJECTORIES).write_bytes(b"")
    record = results.record_of(folder, len(rows), 1, fingerprint=name)
    formats.write_json(record, folder / results.DONE)


def test_the_aggregate_refuses_duplicate_rows_and_the_sweep_fails(tmp_path, monkeypatch):
    rows = pd.DataFrame(
        [{**dict.fromkeys(job.CONDITION, "x"), "agent": "fuzzy", "seed": 0, "robot": 0}]
    )
    write_job(tmp_path, "seeds=10", rows)
    write_job(tmp_path, "seeds=5", rows)
    monkeypatch.setattr(results, "load_episodes", lambda path: {})
    with pytest.raises(results.DuplicateRows, match=r"2 rows repeat .*\['seeds=10', 'seeds=5'\]"):
        results.collect(tmp_path)
    config = OmegaConf.create({"hydra": {"sweep": {"dir": str(tmp_path)}}})
    aggregate.Aggregate().on_multirun_end(config)
    assert "DuplicateRows" in json.loads((tmp_path / results.FAILED).read_text())["aggregate"]
    assert not (tmp_path / results.EPISODES).exists()  # nothing pooled


def test_a_ctrl_c_inside_a_compiled_kernel_is_not_a_job_failure(tmp_path, monkeypatch):
    def interrupted_kernel(*args, **kwargs):
        try:
            raise KeyboardInterrupt
        except KeyboardInterrupt as error:  # what numba reports for it
            raise SystemError(
                "CPUDispatcher(<function>) returned a result with an error"
            ) from error

    monkeypatch.setattr(job, "run_episodes", interrupted_kernel)
    cfg = OmegaConf.create({"seeds": 2, "seed_offset": 0, "agent": {"label": "fuzzy"}})
    with pytest.raises(KeyboardInterrupt):
        job.run_job(cfg, tmp_path, "a_job")
    assert not (tmp_path / results.FAILED).exists()


def test_a_long_episode_still_logs_progress_every_few_seconds(caplog):
    caplog.set_level(logging.INFO, logger=progress.__name__)
    with progress.Heartbeat("a_job", total=100_000, every_s=0.2) as beat:
        time.sleep(0.9)  # one long episode
        beat.episode(1, 100_000)  # not a fifth of them: no line of its own
        time.sleep(0.5)
    running = [r.message for r in caplog.records if "running" in r.message]
    assert len(running) >= 5
    assert running[0].startswith("a_job: episode 0/100000, episode 1 running")
    assert "episode 1/100000, episode 2 running" in running[-1] and "ETA" in running[-1]


# -- real processes ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("module", "args", "words"),
    [
        ("experiments.run", ["sonar.rays=2.5"], ["sonar.rays=2.5 must be a whole number"]),
        ("experiments.sweep", ["hydra.launcher.n_jobs=0"], ["hydra.launcher.n_jobs=0"]),
        ("experiments.sweep", ["reference=foo"], ["reference='foo' must name an agent"]),
    ],
)
def test_bad_input_leaves_no_folder_and_does_not_move_latest(tmp_path, module, args, words):
    done = entry(tmp_path, *args, module=module)
    assert done.returncode == 2
    assert done.stderr.startswith("error: ") and done.stderr.count("\n") == 1
    assert "Traceback" not in done.stderr + done.stdout
    for word in words:
        assert word in done.stderr
    assert not (tmp_path / "results").exists()


def test_an_unwritable_results_root_exits_2_with_one_line(tmp_path):
    (tmp_path / "a_file").write_text("")
    done = entry(tmp_path, "seeds=1", module="experiments.run", SUR_RESULTS=f"{tmp_path}/a_file/x")
    assert done.returncode == 2 and done.stderr.count("\n") == 1
    assert "cannot be written (Not a directory" in done.stderr


def wait_for(predicate, timeout: float) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.2)
    return False


def group_alive(group: int) -> bool:
    """Whether a process of process group ``group`` still runs."""
    try:
        os.killpg(group, 0)
    except ProcessLookupError:
        return False
    return True


def default_sigint() -> None:
    """In the sweep's child process: Ctrl-C's default action, even when the tests were started
    in the background of a shell (which starts them with SIGINT ignored, and Python then sets no
    KeyboardInterrupt handler)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.mark.parametrize(
    ("launcher", "jobs"),
    [
        ([*TINY, "hydra/launcher=basic"], 4),
        # forked workers, long jobs; 4 conditions, enough for 2 workers (chunk=auto)
        (["seeds=4", "env.max_time_s=60", "hydra.launcher.n_jobs=2"], 4),
    ],
    ids=["basic", "forked"],
)
def test_ctrl_c_prints_the_resume_command_exits_130_and_records_no_failure(
    tmp_path, launcher, jobs
):
    args = [*launcher, "obstacles=10,20"]
    env = {**os.environ, "MPLBACKEND": "Agg", "SDL_VIDEODRIVER": "dummy"}
    process = subprocess.Popen(
        [sys.executable, "-m", "experiments.sweep", *args],
        cwd=tmp_path,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=default_sigint,
        start_new_session=True,  # its own process group: the sweep and its workers
    )
    try:
        assert wait_for(lambda: list(tmp_path.glob("results/sweep/*/*/job.json")), 120)
        os.killpg(process.pid, signal.SIGINT)  # to the whole group, as a terminal's Ctrl-C
        _, err = process.communicate(timeout=60)
        assert wait_for(lambda: not group_alive(process.pid), 10.0)  # no worker left behind
    finally:
        process.kill()
    assert process.returncode == 130, err
    assert "Traceback" not in err
    line = err.strip().splitlines()[-1]
    assert line.startswith("interrupted: ") and f" of {jobs} jobs finished in " in line
    assert not list(tmp_path.glob("results/**/failed.json"))
    command = shlex.split(line.split("resume with: ", 1)[1])
    assert command[:3] == ["python", "-m", "experiments.sweep"]
    resumed = entry(tmp_path, *command[3:])
    assert resumed.returncode == 0, resumed.stderr
    assert f"{jobs} jobs finished, 0 failed" in resumed.stdout


def test_no_worker_outlives_a_killed_sweep_by_more_than_10_s(tmp_path):
    args = ["seeds=3", "env.max_time_s=30", "obstacles=10,20,30", "hydra.launcher.n_jobs=2"]
    process = subprocess.Popen(
        [sys.executable, "-m", "experiments.sweep", *args],
        cwd=tmp_path,
        env={**os.environ, "MPLBACKEND": "Agg", "SDL_VIDEODRIVER": "dummy"},
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,  # its own process group: the sweep and its workers
    )
    group = process.pid
    try:
        # Workers are running jobs once a job has logged into its folder.
        assert wait_for(lambda: list(tmp_path.glob("results/sweep/*/*/sweep.log")), 120)
        process.kill()  # kill -9 of the main process only
        process.wait()
        assert wait_for(lambda: not group_alive(group), 10.0)
    finally:
        if group_alive(group):
            os.killpg(group, signal.SIGKILL)


def test_jobs_that_differ_in_plain_values_are_composed_once_and_as_hydra_would(monkeypatch):
    import hydra

    calls = []
    compose = hydra.compose
    monkeypatch.setattr(hydra, "compose", lambda *a, **k: calls.append(k) or compose(*a, **k))
    argv = ["agent=fuzzy,basic", "obstacles=10,20", "seeds=2,3", "target=[3.0,2.5]"]
    plan = plan_of(*argv)
    assert len(plan.jobs) == 8 and len(calls) == 1 + 2  # the master, then once per agent
    with hydra.initialize_config_module("conf", version_base="1.3"):
        for overrides, cfg in plan.jobs:
            again = OmegaConf.to_container(compose("sweep", overrides=overrides))
            again.pop("hydra", None)
            assert OmegaConf.to_container(cfg) == again


@pytest.mark.parametrize(
    "overrides",
    [["target=[1,2]", "target.0=5"], ["obstacles=[{x:1.0,y:2.0,r:0.3}]", "obstacles.0.r=0.5"]],
)
def test_a_value_set_in_parts_is_composed_in_order_as_hydra_does(overrides):
    import hydra

    with hydra.initialize_config_module("conf", version_base="1.3"):
        keys = preflight.value_keys(preflight._master("sweep", []))
        cfg = preflight._composed("sweep", overrides, keys, {})
        again = OmegaConf.to_container(hydra.compose("sweep", overrides=overrides))
    again.pop("hydra", None)
    assert OmegaConf.to_container(cfg) == again
