"""The learner's hyperparameters (experiments.learning.ppo_settings): the shipped file passes as
written, and every value SB3 would take without a word but train on NaN with is a one-line error."""

from __future__ import annotations

from pathlib import Path

import pytest
from omegaconf import OmegaConf

from experiments.learning.ppo_settings import ppo_settings
from sandbox.config.rules import ConfigError

PPO_YAML = OmegaConf.load(Path(__file__).resolve().parents[1] / "conf" / "train" / "ppo.yaml")


def with_value(key: str, value) -> dict:
    values = OmegaConf.to_container(PPO_YAML)
    *parents, leaf = key.split(".")
    node = values
    for parent in parents:
        node = node[parent]
    node[leaf] = value
    return values


def test_the_shipped_file_passes_as_written():
    settings = ppo_settings(PPO_YAML)
    kwargs = settings.learner_kwargs()
    assert kwargs["learning_rate"] == 3e-4 and kwargs["n_steps"] == 512 and kwargs["gamma"] == 0.99
    assert settings.net_arch == (64, 64) and settings.normalize.clip_obs == 10.0
    assert set(kwargs) | {"algorithm", "net_arch", "normalize", "torch_threads"} == set(PPO_YAML)


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        (
            "learning_rate",
            float("inf"),
            "train.learning_rate=inf must be a finite number in (0, 1]",
        ),
        ("learning_rate", 0, "train.learning_rate=0 must be a finite number in (0, 1]"),
        ("gamma", 2, "train.gamma=2 must be a finite number in [0, 1]"),
        ("gae_lambda", float("nan"), "train.gae_lambda=nan must be a finite number in [0, 1]"),
        ("batch_size", 1, "train.batch_size=1 must be a whole number in [2, 1e+07] (agent-steps)"),
        ("n_epochs", 2.5, "train.n_epochs=2.5 must be a whole number in [1, 1000]"),
        ("max_grad_norm", -1, "train.max_grad_norm=-1 must be a finite number in (0, 1e+06]"),
        ("ent_coef", "high", "train.ent_coef='high' must be a finite number in [0, 100]"),
        ("algorithm", "sac", "train.algorithm='sac' is unknown; choose one of ['ppo']"),
        ("net_arch", [64, 0], "train.net_arch=[64, 0] must be a non-empty list of hidden layers"),
        ("net_arch", [], "train.net_arch=[] must be a non-empty list of hidden layers"),
        (
            "normalize.clip_obs",
            -1,
            "train.normalize.clip_obs=-1 must be a finite number in (0, 1000]",
        ),
        ("normalize.norm_obs", 3, "train.normalize.norm_obs=3 must be true or false"),
        ("bogus", 1, "train: unknown key(s) ['bogus']"),
    ],
)
def test_a_bad_hyperparameter_is_a_one_line_error_naming_it(key, value, message):
    with pytest.raises(ConfigError) as raised:
        ppo_settings(with_value(key, value))
    assert str(raised.value).startswith(message) and "\n" not in str(raised.value)
