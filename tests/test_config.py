"""The config tree: the sandbox's own loader composes every file as Hydra does, each scenario
carries its name, and the lists the configs' comments give are the tree's own."""

import fnmatch
import re
from importlib import resources

import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

import agents
import sandbox
from experiments.launching import job
from sandbox import params
from sandbox.config.files import config_names, load_yaml
from sandbox.config.rules import ConfigError
from sandbox.scenarios import builders as scenarios

GROUPS = sorted(
    p.name for p in resources.files("conf").iterdir() if p.is_dir() and config_names(p.name)
)
FILES = [f"{group}/{name}" for group in GROUPS for name in config_names(group)]

HYDRA_ONLY = ("condition/*", "experiment/*", "hydra/*", "agent/learned")
"""Files only Hydra composes: a condition or experiment overrides other groups' choices, Hydra's
own config uses its resolvers, and agent=learned reads the job's top-level ``checkpoint``."""

JOB_GROUPS = ("env", "robot", "sonar", "scenario", "agent", "reading")
"""The groups of ``conf/job.yaml``'s defaults list."""


def hydra_only(file: str) -> bool:
    return any(fnmatch.fnmatch(file, pattern) for pattern in HYDRA_ONLY)


def is_global(file: str) -> bool:
    """Whether the file's keys land at the top of the config (``# @package _global_``)."""
    head = (resources.files("conf") / f"{file}.yaml").read_text().splitlines()[:3]
    return "# @package _global_" in head


def composed(overrides: list[str], config_name: str | None = None) -> dict:
    with initialize_config_module("conf", version_base="1.3"):
        cfg = compose(config_name, overrides=overrides)
    return OmegaConf.to_container(cfg, resolve=True)


@pytest.mark.parametrize("file", [f for f in FILES if not hydra_only(f)])
def test_the_sandbox_loader_composes_each_file_as_hydra_does(file):
    group, name = file.split("/")
    hydra = composed([f"+{group}={name}"])
    assert load_yaml(group, name) == (hydra if is_global(file) else hydra[group])


@pytest.mark.parametrize(
    "file", [f for f in FILES if f.split("/")[0] in JOB_GROUPS and not hydra_only(f)]
)
def test_a_job_gets_what_the_sandbox_loads_by_name(file):
    """The interpolations of the agents' ``reading`` keys fall back to reading=paper's values,
    and conf/job.yaml changes no key of its groups: the Python API and a job agree."""
    group, name = file.split("/")
    job, loaded = composed([f"{group}={name}"], "job"), load_yaml(group, name)
    assert loaded == ({key: job[key] for key in loaded} if is_global(file) else job[group])


@pytest.mark.parametrize("file", [f for f in FILES if hydra_only(f)])
def test_a_file_only_hydra_composes_is_refused_in_one_line(file):
    group, name = file.split("/")
    with pytest.raises(ConfigError, match="needs Hydra to compose it") as error:
        load_yaml(group, name)
    assert "\n" not in str(error.value)


def test_the_loader_merges_nested_keys_of_a_base_as_hydra_does():
    """reading=constant changes one key of reading.fuzzy and keeps reading=paper's others."""
    paper, constant = load_yaml("reading", "paper"), load_yaml("reading", "constant")
    assert constant["reading"]["fuzzy"]["speed_mode"] == "constant"
    assert constant["reading"]["basic"] == paper["reading"]["basic"]


@pytest.mark.parametrize("name", config_names("scenario"))
def test_each_scenario_carries_its_own_name(name):
    assert load_yaml("scenario", name)["name"] == name
    assert composed([f"scenario={name}"], "job")["scenario"]["name"] == name


@pytest.mark.parametrize("group", ["scenario", "agent", "reading"])
def test_job_yaml_lists_every_choice_of_its_groups(group):
    """The comment beside a group in conf/job.yaml's defaults list names all its files."""
    text = (resources.files("conf") / "job.yaml").read_text()
    entry = re.search(rf"^  - {group}: .*?(?=^  - )", text, re.MULTILINE | re.DOTALL).group()
    (listed,) = re.findall(r"\w+(?: \| \w+)+", entry)
    assert sorted(listed.split(" | ")) == config_names(group), f"conf/job.yaml's {group} list"


@pytest.mark.parametrize("scenario", ["front", "random"])
def test_under_hydra_the_sandbox_reads_no_config_file_again(scenario, monkeypatch):
    """A job's env and controller are built from the composed values alone, and equal what the
    Python API builds from the files by name."""
    cfg = OmegaConf.create(composed([f"scenario={scenario}", "sonar=noisy"], "job"))
    read = []

    def spy(group: str, name: str) -> dict:
        read.append(f"{group}/{name}")
        return load_yaml(group, name)

    for module in (params, scenarios, agents):
        monkeypatch.setattr(module, "load_yaml", spy)
    env = job.make_env(cfg)
    job.make_controllers(cfg, 1)
    assert read == []
    alone = sandbox.parallel_env(scenario=scenario, sonar="noisy")
    assert {"env/default", f"scenario/{scenario}", "sonar/noisy"} <= set(read)
    for key in ("max_time_s", "weights", "robot", "sonar_params", "scenario", "period_s"):
        assert getattr(env, key) == getattr(alone, key), key
