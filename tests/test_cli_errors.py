"""Bad input ends in one line naming the key, the value and what is allowed, exit status 2.

The checks before launch run in-process (``preflight.plan``, fast); a few cases go through the
real command lines to pin the exit status and the absence of a traceback.
"""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
from omegaconf import OmegaConf

from experiments.launching import cli, job, preflight

cli.register_resolvers()


def preflight_error(*argv: str) -> str:
    """The one-line message of the error ``preflight`` raises for ``argv``."""
    with pytest.raises(cli.BAD_INPUT_ERRORS) as caught:
        preflight.plan("sweep", list(argv), job.check)
    return cli.one_line(caught.value)


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["agent=xyz"], ["agent='xyz' is unknown", "'basic'", "'fuzzy'"]),
        (["agent=fuzzy,xyz"], ["agent='xyz' is unknown"]),
        (["scenario=nope"], ["scenario='nope' is unknown", "'front'", "'side'"]),
        (["obstacles=-1"], ["obstacles=-1", "whole number in [0, 10000]"]),
        (["obstacles=20,2.5"], ["obstacles=2.5", "whole number in [0, 10000]"]),
        (["target=[9,9]"], ["target=[9, 9]", "outside the tank", "allowed x in"]),
        (["obstacles=5", "scenario.field.size_range_m=[1.5,2]"], ["no solvable layout"]),
        (["seeds=0"], ["seeds=0", "whole number >= 1"]),
        (["foo=1"], ["Could not override 'foo'"]),
        (["experiment=nope"], ["experiment='nope' is unknown"]),
    ],
)
def test_bad_sweep_input_is_caught_before_any_job_starts(argv, words):
    message = preflight_error(*argv)
    assert "\n" not in message
    for word in words:
        assert word in message


def test_a_good_sweep_passes_the_checks_and_counts_its_jobs():
    plan = preflight.plan("sweep", ["obstacles=20,30"], job.check)
    assert len(plan.jobs) == 4 and plan.multirun


def test_hydra_flags_skip_the_checks():
    assert preflight.plan("sweep", ["--cfg", "job", "agent=xyz"], job.check) is None


def test_grid_lets_the_command_line_replace_a_swept_key():
    jobs = preflight.grid({"agent": "fuzzy,basic"}, ["agent=apf,random", "obstacles=20,30"])
    assert jobs == [
        ["agent=apf", "obstacles=20"],
        ["agent=apf", "obstacles=30"],
        ["agent=random", "obstacles=20"],
        ["agent=random", "obstacles=30"],
    ]


def test_sweep_folder_is_unique_to_the_process_and_under_the_results_root(tmp_path, monkeypatch):
    from hydra import compose, initialize_config_module

    monkeypatch.setenv("SUR_RESULTS", str(tmp_path))
    with initialize_config_module("conf", version_base="1.3"):
        cfg = compose("sweep", return_hydra_config=True)
    folder = OmegaConf.select(cfg, "hydra.sweep.dir")
    assert folder.startswith(f"{tmp_path}/sweep/") and folder.endswith(f"_{os.getpid()}")


@pytest.mark.parametrize(
    ("module", "argv", "words"),
    [
        ("experiments.sweep", ["agent=xyz"], ["agent='xyz' is unknown"]),
        ("experiments.sweep", ["target=[9,9]"], ["target=[9, 9]", "outside the tank"]),
        ("experiments.sweep", ["obstacles=5", "seeds=2,3"], ["both run seed 0 of one condition"]),
        (
            "experiments.sweep",
            ["agent=fuzzy", "seeds=2", "seed_offset=0,1", "chunk=null"],
            ["'agent=fuzzy seeds=2 seed_offset=0 chunk=null'", "both run seed 1"],
        ),
        ("experiments.run", ["obstacles=-3"], ["obstacles=-3", "whole number"]),
        ("experiments.run", ["scenario=nope"], ["scenario='nope' is unknown"]),
    ],
)
def test_the_command_line_prints_one_line_and_exits_2(tmp_path, module, argv, words):
    done = subprocess.run(
        [sys.executable, "-m", module, *argv],
        cwd=tmp_path,
        env={**os.environ, "MPLBACKEND": "Agg", "SDL_VIDEODRIVER": "dummy"},
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 2
    assert done.stderr.startswith("error: ") and done.stderr.count("\n") == 1
    assert "Traceback" not in done.stderr + done.stdout
    for word in words:
        assert word in done.stderr
    assert not (tmp_path / "results" / "sweep").exists()  # nothing was launched


def test_reproduce_help_prints_what_it_does_and_writes_nothing(tmp_path):
    env = {**os.environ, "SUR_RESULTS": str(tmp_path / "r")}
    done = subprocess.run(
        [sys.executable, "-m", "experiments.reproduce", "--help"],
        cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert done.returncode == 0 and "the paper's experiments" in done.stdout
    assert not (tmp_path / "r").exists()


def test_an_empty_sur_results_is_the_default_results_folder(tmp_path, monkeypatch):
    monkeypatch.setenv("SUR_RESULTS", "")
    monkeypatch.chdir(tmp_path)
    assert cli.results_root() == tmp_path / "results"
