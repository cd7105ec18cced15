"""``python -m experiments.bound``: every robot-episode gets exactly one end, success as the
episode rows count it, and a bad key is a one-line error."""

from __future__ import annotations

import pytest
from hydra import compose, initialize_config_module

from experiments import bound
from experiments.analysis import census
from experiments.analysis.episode import run_episode
from experiments.launching import cli, job


def test_every_robot_episode_has_one_end_and_success_matches_the_rows():
    with initialize_config_module("conf", version_base="1.3"):
        cfg = compose("job", ["scenario=multi", "robots=4", "agent=basic"])
    env = job.make_env(cfg)
    controllers = job.make_controllers(cfg, 4)
    for seed in (0, 1):
        outcomes = census.episode_outcomes(env, controllers, seed)
        rows = run_episode(env, controllers, seed).rows
        assert [kind for kind, *_ in outcomes if kind in census.KINDS] == [k for k, *_ in outcomes]
        assert [k == "success" for k, *_ in outcomes] == [bool(r["success"]) for r in rows]
        assert [c for *_, c in outcomes] == [r["collisions"] for r in rows]


def test_a_bad_key_is_a_one_line_error(capsys):
    with pytest.raises(SystemExit) as stop, cli.bad_input_exits():
        bound.main(["seeds=0"])
    assert stop.value.code == 2
    assert capsys.readouterr().err.strip().count("\n") == 0


def test_help_prints_what_the_bound_is(capsys):
    bound.main(["--help"])
    assert "mover from behind" in capsys.readouterr().out
