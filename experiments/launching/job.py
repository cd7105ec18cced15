"""One condition of the study: its episodes, run in one process, as rows of a CSV file.

A job takes its composed config (``conf/job.yaml``: env, robot, sonar, scenario, agent and the
top-level overrides), builds the environment and one controller per robot, and runs
``seeds`` episodes with seeds ``seed_offset + k`` (with ``chunk``, a job runs only its
``part`` of them: the rows are the same, gathered from more jobs). Each robot-episode is one
row: the condition keys as measured in the world (``CONDITION``), then ``agent`` (its label),
``seed``, ``robot`` and the metric columns of ``experiments.analysis.metrics``.

Everything reaches the environment as Hydra composed it, and no config file is read again:
the scenario (``conf/scenario/<name>.yaml``, which carries its own ``name``, with any
``scenario.<key>=`` override), overridden by the top-level ``obstacles``, ``obstacle_speed``,
``robots``, ``target`` and ``start`` when not null; ``robot`` and ``sonar`` as composed dicts;
``env`` as keyword arguments.

In a sweep, ``run_job`` writes a job's folder: ``trajectories.npz``, ``episodes.csv`` and last
``job.json`` (a fingerprint of the config), each through a temporary file and ``os.replace``,
so that a job that was cut off leaves nothing that looks finished. A job whose folder already
holds its finished output for the same config is skipped, which lets a sweep resume. A job that
fails records ``failed.json`` and returns instead of raising: Hydra skips the end-of-sweep
callback if any job raises.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import logging
import math
import time
import traceback
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import pandas as pd
from omegaconf import DictConfig, OmegaConf

import agents
import sandbox
from agents import checkpoint as checkpoint_format
from experiments.analysis.episode import Episode, run_episode, save_episodes
from experiments.analysis.formats import write_atomic, write_csv, write_json
from experiments.analysis.results import (
    DONE,
    EPISODES,
    FAILED,
    TRAJECTORIES,
    damage,
    read_json,
    record_of,
    sort_rows,
)
from experiments.analysis.stats import CORRECTIONS
from experiments.analysis.tables import DEFAULT_KEYS
from experiments.launching import progress
from sandbox.config.rules import ConfigError, Rule
from sandbox.scenarios.builders import OVERRIDES

log = logging.getLogger(__name__)

CONDITION = DEFAULT_KEYS
"""Condition columns: scenario name, static obstacle count, obstacle speed (m/s; 0 without
movers), robot count, sonar noise (m, 1 sigma): what the world had, not what was asked; the
``reading`` (conf/reading) the job ran under; then ``variant``, the job's other overrides
(``sonar.dropout_prob=0.1``, ``robot.jet_thrust_n=0.2``), so that conditions those keys tell
apart are never pooled."""

SHOWN_BY_COLUMNS = {"agent", "scenario", "obstacles", "obstacle_speed", "robots", "reading"}
"""Overrides the condition columns or the agent label already show."""

NOT_CONDITIONS = {
    "seeds",
    "seed_offset",
    "chunk",
    "part",
    "experiment",
    "condition",
    "name",
    "reference",
    "correction",
    "render",
    "checkpoint",
    "label_checkpoint",
}
"""Overrides that say how to run or report a study, not which condition it is (the learned
agent's ``checkpoint`` is the agent's, not the condition's)."""


def split_overrides(overrides: Sequence[str]) -> tuple[str, str]:
    """A job's command-line overrides as (the agent's own, e.g. ``table=printed``, and the
    variant: the rest that no condition column shows), each sorted and comma-joined."""
    agent, variant = [], []
    for override in overrides:
        key = override.split("=", 1)[0].lstrip("+~")
        if key.startswith("agent."):
            agent.append(override.lstrip("+~")[len("agent.") :])
        elif key not in SHOWN_BY_COLUMNS | NOT_CONDITIONS and not key.startswith("hydra"):
            variant.append(override.lstrip("+~"))
    return ",".join(sorted(agent)), ",".join(sorted(variant))


def agent_label(cfg: DictConfig, overrides: Sequence[str]) -> str:
    """The agent's label in the tables: its config's ``label`` and, in brackets, the job's own
    ``agent.*`` overrides (``fuzzy[table=printed]``), and with ``label_checkpoint`` its
    checkpoint folder's name (``learned[ppo_solo]``)."""
    own = split_overrides(overrides)[0]
    if cfg.get("label_checkpoint") and cfg.get("checkpoint"):
        own = ",".join(filter(None, [Path(str(cfg.checkpoint)).name, own]))
    return f"{cfg.agent.label}[{own}]" if own else cfg.agent.label


def env_kwargs(cfg: DictConfig) -> dict[str, Any]:
    """``sandbox.parallel_env``'s keyword arguments for the condition, all as composed: the
    scenario with the top-level overrides (null keeps the scenario's value), the robot, the
    sonar, the sensors (``conf/sensor``), the current (``conf/current``) and every episode
    setting (``max_time_s`` null: the scenario's own)."""
    plain = OmegaConf.to_container(cfg, resolve=True)
    return {
        "scenario": plain["scenario"],
        **{key: plain[key] for key in OVERRIDES},
        "robot": plain["robot"],
        "sonar": plain["sonar"],
        "sensors": sensors_of(plain),
        "current": plain.get("current"),
        **plain["env"],
    }


DEFAULT_SENSORS = {"sonar": {}}
"""``conf/job.yaml``'s sensors as composed: the sonar alone."""


def sensors_of(plain: dict[str, Any]) -> dict[str, Any]:
    """What the condition's robots carry: ``sensor`` as composed, or for an agent that plays a
    checkpoint the sensors it was trained with (its ``checkpoint.json``); a ``sensor=`` other
    than the default that differs from the checkpoint's is a one-line ``ConfigError``."""
    chosen = plain.get("sensor") or DEFAULT_SENSORS
    folder = (plain.get("agent") or {}).get("checkpoint")
    recorded = _trained(folder, "sensors")
    try:
        trained = {
            entry["name"]: {k: v for k, v in entry.items() if k != "name"} for entry in recorded
        }
    except (TypeError, KeyError, AttributeError):  # no record, or not a list of named dicts
        return chosen
    if _same_sensors(trained, chosen):
        return chosen
    if _same_sensors(chosen, DEFAULT_SENSORS):
        return trained
    raise ConfigError(
        f"sensor=[{','.join(chosen)}] differs from what checkpoint={folder!r} was trained "
        f"with, sensor=[{','.join(trained)}]: leave sensor= out, the checkpoint brings its own"
    )


def sensor_list(selection: dict[str, Any]) -> list[dict[str, Any]]:
    """A sensor selection as a checkpoint records it: in order, each a dict with its ``name``
    (JSON objects keep no order)."""
    return [{"name": name, **(params or {})} for name, params in selection.items()]


def _trained(folder: str | None, key: str) -> Any:
    """What the checkpoint in ``folder`` records under ``key``; None without a checkpoint, or
    when its ``checkpoint.json`` does not say (the controller's load then says why)."""
    return (checkpoint_format.metadata(folder) or {}).get(key) if folder else None


def _same_sensors(a: dict[str, Any], b: dict[str, Any]) -> bool:
    """Whether two sensor selections are the same sensors with the same parameters (the class
    paths aside: a checkpoint may name a sensor by a path that has since moved)."""

    def plain(selection: dict[str, Any]) -> dict[str, Any]:
        return {
            name: {k: v for k, v in (params or {}).items() if k != "_target_"}
            for name, params in selection.items()
        }

    return list(a) == list(b) and plain(a) == plain(b)


def make_env(cfg: DictConfig, render_mode: str | None = None):
    """The condition's environment (``env_kwargs``)."""
    return sandbox.parallel_env(**env_kwargs(cfg), render_mode=render_mode)


def make_controllers(cfg: DictConfig, robots: int) -> list:
    """One controller per robot from the composed ``agent`` config. A controller that takes
    ``robot`` or ``sonar`` gets the condition's composed models, so that its tuning follows
    a ``robot.*`` or ``sonar.*`` override."""
    agent = OmegaConf.to_container(cfg.agent, resolve=True)
    for model in ("robot", "sonar"):
        if model in agent:
            agent[model] = OmegaConf.to_container(cfg[model], resolve=True)
    return [agents.instantiate(agent) for _ in range(robots)]


COUNT, INDEX = Rule(int, ge=1), Rule(int, ge=0)
"""``seeds`` and ``chunk``; ``seed_offset`` and ``part``."""


def chunk_of(cfg: DictConfig) -> int | None:
    """``chunk`` checked: seeds per job, or None for one job of all of them (``null``, and
    ``auto`` outside a sweep, which replaces it with a count or leaves it)."""
    chunk = cfg.get("chunk")
    return None if chunk in (None, "auto") else COUNT.check(chunk, "chunk")


def parts(cfg: DictConfig) -> int:
    """How many jobs ``chunk`` splits each condition's seeds into (1 without it)."""
    seeds, chunk = COUNT.check(cfg.seeds, "seeds"), chunk_of(cfg)
    return 1 if chunk is None else math.ceil(seeds / chunk)


def seeds_of(cfg: DictConfig) -> range:
    """The episode seeds of this job: ``seeds`` from ``seed_offset`` on, or, with ``chunk``,
    the ``part``-th run of ``chunk`` of them; each key checked first."""
    count = parts(cfg)
    seeds, offset = cfg.seeds, INDEX.check(cfg.seed_offset, "seed_offset")
    part, chunk = INDEX.check(cfg.get("part", 0), "part"), chunk_of(cfg) or seeds
    if part >= count:
        raise ConfigError(
            f"part={part} is past the last of the {count} chunks of seeds={seeds} by "
            f"chunk={cfg.get('chunk')} (seeds= cannot be swept; seed_offset= can)"
        )
    start = offset + part * chunk
    return range(start, min(start + chunk, offset + seeds))


SEED_KEYS = ("seeds", "seed_offset", "chunk", "part")
"""Overrides that choose a job's seeds, not its condition."""


def check_seeds(jobs: Sequence[tuple[list[str], DictConfig]]) -> None:
    """No two of a sweep's ``jobs`` (overrides, composed config) of one condition may run the
    same seed: a swept ``seeds=`` or an overlapping swept ``seed_offset=`` would give the
    aggregate the same rows twice. Conditions are told apart by their overrides' text."""
    runs: dict[tuple[str, ...], dict[int, list[str]]] = {}
    for overrides, cfg in jobs:
        condition = tuple(o for o in overrides if o.split("=", 1)[0].lstrip("+~") not in SEED_KEYS)
        seen = runs.setdefault(condition, {})
        for seed in seeds_of(cfg):
            if seed in seen:
                raise ConfigError(
                    f"jobs '{' '.join(seen[seed])}' and '{' '.join(overrides)}' both run seed "
                    f"{seed} of one condition; sweep seed_offset= in steps of seeds= to add "
                    "seeds (seeds=10 seed_offset=0,10), or run one sweep per seeds="
                )
            seen[seed] = overrides


def check(cfg: DictConfig, built: set[str] | None = None) -> None:
    """Raise ``ConfigError`` now for what would make the job fail at its start: seeds, the
    scenario and its overrides (one trial layout is drawn), the robot, sonar and agent.

    ``built`` holds the settings of the dry builds already made by this check (and gets this
    job's): an environment or controller built from the same settings is not built again, so
    that a sweep's chunks of one condition, or conditions sharing an agent, cost one build."""
    seeds_of(cfg)
    correction = cfg.get("correction", "holm")
    if correction not in CORRECTIONS:
        raise ConfigError(
            f"correction={correction!r} is unknown; choose one of {sorted(CORRECTIONS)}"
        )
    built = set() if built is None else built
    env_key = json.dumps(["env", env_kwargs(cfg)], sort_keys=True, default=str)
    if env_key not in built:
        env = make_env(cfg)
        env.close()
        _check_fields(cfg, [field.name for field in env.observation_fields])
        built.add(env_key)
    models = OmegaConf.to_container(cfg, resolve=True)
    agent = {key: models[key] for key in ("agent", "robot", "sonar")}
    agent_key = json.dumps(["agent", agent], sort_keys=True, default=str)
    if agent_key not in built:
        make_controllers(cfg, 1)
        built.add(agent_key)


def _check_fields(cfg: DictConfig, fields: list[str]) -> None:
    """A one-line ``ConfigError`` when the agent plays a checkpoint trained on observation
    fields other than the condition's first ones (its ``checkpoint.json`` says which)."""
    folder = cfg.get("agent", {}).get("checkpoint")
    trained = (
        (checkpoint_format.metadata(folder) or {}).get("observation_fields") if folder else None
    )
    if isinstance(trained, list) and fields[: len(trained)] != trained:
        raise ConfigError(
            f"checkpoint={folder!r} was trained on the observation fields {trained}; the "
            f"condition gives {fields}: carry the sensors it was trained with (sensor=)"
        )


def condition(env) -> dict[str, Any]:
    """The condition columns of the episode ``env`` has just run."""
    layout = env.layout()
    return {
        "scenario": layout.scenario,
        "obstacles": layout.obstacles,
        "obstacle_speed": layout.obstacle_speed_m_s,
        "robots": len(env.possible_agents),
        "noise": layout.sonar_noise_std_m,
    }


def run_episodes(
    cfg: DictConfig,
    frames: list | None = None,
    on_episode: Callable[[int, int], None] | None = None,
) -> tuple[pd.DataFrame, list[Episode]]:
    """Run the condition's episodes (``seeds_of``), all with one environment and one controller
    per robot; its rows (sorted) and its episodes in seed order.

    With ``frames`` (a list) the first episode's rendered frames are appended to it.
    ``on_episode(done, total)`` is called after each episode.
    """
    seeds = seeds_of(cfg)
    env = make_env(cfg, render_mode="rgb_array" if frames is not None else None)
    try:
        controllers = make_controllers(cfg, len(env.possible_agents))
        reading = cfg.get("reading", {}).get("name", "")
        rows, episodes = [], []
        for k, seed in enumerate(seeds):
            episode = run_episode(env, controllers, seed, frames=frames if k == 0 else None)
            head = {**condition(env), "reading": reading, "variant": cfg.get("variant") or ""}
            rows += [{**head, "agent": cfg.agent.label, **row} for row in episode.rows]
            episodes.append(episode)
            if on_episode is not None:
                on_episode(k + 1, len(seeds))
    finally:
        env.close()
    return sort_rows(pd.DataFrame(rows)), episodes


def fingerprint(cfg: DictConfig) -> str:
    """A hash of everything that decides the job's rows: the resolved config."""
    plain = OmegaConf.to_container(cfg, resolve=True)
    plain.pop("hydra", None)
    text = json.dumps({"config": plain}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def finished(folder: Path, key: str, name: str) -> bool:
    """Whether ``folder`` holds a finished job of fingerprint ``key``, whole; a job that
    finished but whose files are damaged is said so (``name`` prefixes the line), to run again."""
    if not (folder / DONE).exists():
        return False
    why = damage(folder)
    if why is not None:
        log.warning("%s: finished before, but %s: running it again", name, why)
        return False
    return (read_json(folder / DONE) or {}).get("fingerprint") == key


@dataclasses.dataclass(frozen=True)
class JobResult:
    """How a job ended: ``status`` is done, skipped (finished before) or failed."""

    name: str
    status: str
    episodes: int
    seconds: float


def run_job(cfg: DictConfig, folder: Path, name: str) -> JobResult:
    """Run the condition into ``folder`` unless it is finished there; never raises.

    ``name`` (the folder's path in the sweep) prefixes every log line.
    """
    key = fingerprint(cfg)
    if finished(folder, key, name):
        log.info("%s: finished before, skipped", name)
        return JobResult(name, "skipped", 0, 0.0)
    folder.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    try:
        with progress.Heartbeat(name, len(seeds_of(cfg))) as beat:
            frame, episodes = run_episodes(cfg, on_episode=beat.episode)
        keys = [f"{cfg.agent.label}/{episode.rows[0]['seed']}" for episode in episodes]
        write_atomic(folder / TRAJECTORIES, lambda tmp: save_episodes(tmp, keys, episodes))
        write_csv(frame, folder / EPISODES)
        seconds = time.perf_counter() - start
        done = record_of(folder, len(frame), len(episodes), fingerprint=key, seconds=seconds)
        write_json(done, folder / DONE)
        (folder / FAILED).unlink(missing_ok=True)
        return JobResult(name, "done", len(episodes), seconds)
    except Exception as error:  # a job must not raise, or Hydra drops the aggregate
        if interrupted(error):  # Ctrl-C inside a compiled kernel: not the job's failure
            raise KeyboardInterrupt from error
        message = f"{type(error).__name__}: {(str(error).strip().splitlines() or [''])[0]}"
        log.error("%s: failed: %s", name, message)
        for stale in (DONE, EPISODES, TRAJECTORIES):
            (folder / stale).unlink(missing_ok=True)
        record = {"job": name, "error": message, "traceback": traceback.format_exc()}
        write_json(record, folder / FAILED)
        return JobResult(name, "failed", 0, time.perf_counter() - start)


def interrupted(error: BaseException) -> bool:
    """Whether ``error`` came from a Ctrl-C: numba reports a KeyboardInterrupt raised inside a
    compiled function as a ``SystemError`` caused by it."""
    seen = set()
    while error is not None and id(error) not in seen:
        if isinstance(error, KeyboardInterrupt):
            return True
        seen.add(id(error))
        error = error.__cause__ or error.__context__
    return False
