"""Every job of a run or sweep composed and checked before anything runs, and resume checks.

Bad input must stop a run before any folder is made or ``results/latest`` moves. ``plan``
composes every job with Hydra's public compose API, checks each (the entry point's ``check``:
a dry build of the job's environment and controller), the launcher's settings, that the results
folder can be written, and that a resumed sweep folder was run with the same overrides.
"""

from __future__ import annotations

import copy
import dataclasses
import itertools
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.core.override_parser.types import Override, ValueType
from hydra.errors import HydraException
from hydra.types import RunMode
from omegaconf import DictConfig, OmegaConf, open_dict

from experiments.analysis.results import STUDY, SWEEP_FILES, job_folders, read_json
from experiments.launching import cli, interrupts
from sandbox.config.rules import ConfigError

CONFIG_MODULE = "conf"
"""The package holding the config tree; found wherever the project is installed."""


def overrides_of(argv: Sequence[str]) -> list[str] | None:
    """The overrides among ``argv``, or None when Hydra flags (``--cfg``, ``--help``, another
    config) ask for something other than a plain run; ``-m`` is allowed and ignored."""
    if any(arg.startswith("-") and arg not in ("-m", "--multirun") for arg in argv):
        return None
    return [arg for arg in argv if not arg.startswith("-")]


def grid(params: dict[str, Any], overrides: Sequence[str]) -> list[list[str]] | None:
    """The overrides of every job Hydra's basic sweeper makes of ``hydra.sweeper.params`` and
    the command line's ``overrides`` (which replace a key's entry in ``params``): their
    product; None for a ``glob()`` sweep, which needs the config tree to expand."""
    lines = [f"{key}={value}" for key, value in params.items()] + list(overrides)
    axes: dict[str, list[str]] = {}
    for override in OverridesParser.create().parse_overrides(lines):
        key = override.get_key_element()
        if not override.is_sweep_override():
            axes[key] = [f"{key}={override.get_value_element_as_str()}"]
        elif override.value_type == ValueType.GLOB_CHOICE_SWEEP:
            return None
        elif override.is_discrete_sweep():
            axes[key] = [f"{key}={value}" for value in override.sweep_string_iterator()]
        else:
            raise HydraException(f"{override.input_line}: the basic sweeper takes lists only")
    return [list(job) for job in itertools.product(*axes.values())]


@dataclasses.dataclass
class Plan:
    """What ``plan`` found: every job's overrides and composed config (without its ``hydra``
    node), the run or sweep folder, and whether it is a sweep."""

    jobs: list[tuple[list[str], DictConfig]]
    folder: Path
    multirun: bool


def plan(
    config_name: str,
    argv: Sequence[str],
    check: Callable[[DictConfig], None],
    master: DictConfig | None = None,
) -> Plan | None:
    """Compose every job of the run or sweep and ``check`` its config (without the ``hydra``
    node; it raises ``ConfigError`` for bad input), then the launcher, the results folder and a
    resumed sweep's overrides. None (nothing checked) for Hydra flags in ``argv`` or a sweeper
    other than Hydra's basic one. Jobs that differ only in plain values of top-level keys
    (``obstacles=20,30``, ``part=0,1,2``) are composed once (``_composed``). ``master``:
    ``master_config`` of the same command line, if the caller has it."""
    from hydra import initialize_config_module

    overrides = overrides_of(argv)
    if overrides is None:
        return None
    parsed = OverridesParser.create().parse_overrides(overrides)
    with interrupts.held(), initialize_config_module(CONFIG_MODULE, version_base="1.3"):
        master = _master(config_name, parsed) if master is None else master
        multirun = master.hydra.mode == RunMode.MULTIRUN
        if multirun and master.hydra.runtime.choices.get("hydra/sweeper") != "basic":
            return None
        if multirun:
            params = master.hydra.sweeper.params
            jobs = grid(OmegaConf.to_container(params) if params else {}, overrides)
        else:
            jobs = [overrides]
        if jobs is None:
            return None
        composed: dict[tuple[str, ...], DictConfig] = {}
        replayed = value_keys(master)  # keys set on a copy, not composed
        checked = [
            (job, _checked(_composed(config_name, job, replayed, composed), job, check, multirun))
            for job in jobs
        ]
    _check_launcher(master)
    folder = Path(master.hydra.sweep.dir if multirun else master.hydra.run.dir).absolute()
    _check_writable(folder)
    if multirun:
        _check_resume(folder, parsed)
    return Plan(checked, folder, multirun)


def master_config(config_name: str, overrides: Sequence[str]) -> DictConfig:
    """The config of ``config_name`` with the overrides that are not sweeps, Hydra's node
    included: what every job of the sweep shares."""
    from hydra import initialize_config_module

    parsed = OverridesParser.create().parse_overrides(list(overrides))
    with interrupts.held(), initialize_config_module(CONFIG_MODULE, version_base="1.3"):
        return _master(config_name, parsed)


def job_config(config_name: str, overrides: Sequence[str]) -> DictConfig:
    """One job's config of ``config_name`` with ``overrides``, without the ``hydra`` node: what
    a job's ``check`` and its run see, for an entry point that runs in this process without
    Hydra's launcher (``experiments.bound``)."""
    from hydra import initialize_config_module

    with interrupts.held(), initialize_config_module(CONFIG_MODULE, version_base="1.3"):
        return _composed(config_name, list(overrides), (), {})


def value_keys(master: DictConfig) -> set[str]:
    """The top-level keys of ``master`` that hold values (``seeds``, ``part``), not a config
    group's node (``agent``): setting one on a composed config is what composing with its
    override does. Inside a Hydra initialize."""
    from hydra.core.global_hydra import GlobalHydra

    groups = set(GlobalHydra.instance().config_loader().list_groups(""))
    return {key for key in master if key not in groups}


def _master(config_name: str, parsed: list[Override]) -> DictConfig:
    from hydra import compose

    fixed = [o.input_line for o in parsed if not o.is_sweep_override()]
    return compose(config_name, overrides=fixed, return_hydra_config=True)


def _composed(
    config_name: str,
    job: list[str],
    replayed: Sequence[str],
    cache: dict[tuple[str, ...], DictConfig],
) -> DictConfig:
    """Job ``job``'s config without the ``hydra`` node. It is composed without its plain
    overrides (no +, ++, ~, package or sweep) of ``replayed`` keys that no other override
    touches, once per set of the other overrides (kept in ``cache``), and those values are set
    on a copy: what composing with them gives, as they are values of the primary config and no
    choices. A key set in parts (``target=[1,2] target.0=5``) is composed, as Hydra applies
    such overrides in their order."""
    from hydra import compose

    parsed = OverridesParser.create().parse_overrides(list(job))
    keys = [o.get_key_element() for o in parsed]
    replay = [
        o
        for o, key in zip(parsed, keys, strict=True)
        if key in replayed
        and sum(k == key or k.startswith(f"{key}.") for k in keys) == 1
        and not (o.is_sweep_override() or o.is_add() or o.is_force_add() or o.is_delete())
        and o.package is None
    ]
    rest = tuple(o.input_line for o in parsed if o not in replay)
    if rest not in cache:
        cfg = compose(config_name, overrides=list(rest), return_hydra_config=True)
        with open_dict(cfg):
            del cfg["hydra"]
        cache[rest] = cfg
    cfg = copy.deepcopy(cache[rest])
    for override in replay:
        OmegaConf.update(cfg, override.get_key_element(), override.value())
    return cfg


def _checked(cfg: DictConfig, job: list[str], check, multirun: bool) -> DictConfig:
    """Job ``job``'s composed config, checked. An error names the job when there are several."""
    interrupts.checkpoint()  # between two compositions: a Ctrl-C held back stops here
    where = f" (job {' '.join(job)})" if multirun and job else ""
    try:
        check(cfg)
    except ConfigError as error:
        raise ConfigError(f"{cli.one_line(error)}{where}") from None
    except (ValueError, TypeError) as error:  # a value of the wrong kind, deep down
        raise ConfigError(f"{type(error).__name__}: {cli.one_line(error)}{where}") from None
    return cfg


def _check_launcher(master: DictConfig) -> None:
    """The forked or joblib launcher's ``n_jobs``: a whole number >= 1, or -1 for one worker
    per core."""
    from experiments.launching.pool import PARALLEL_LAUNCHERS, valid_n_jobs

    n_jobs = master.hydra.launcher.get("n_jobs")
    parallel = master.hydra.runtime.choices.get("hydra/launcher") in PARALLEL_LAUNCHERS
    if parallel and not valid_n_jobs(n_jobs):
        raise ConfigError(
            f"hydra.launcher.n_jobs={n_jobs} must be a whole number >= 1, or -1 for one per core"
        )


def _check_writable(folder: Path) -> None:
    """Refuse a results folder that cannot be made or written (``$SUR_RESULTS`` read-only,
    under a file, in /proc). Nothing is created but a temporary file in the nearest folder."""
    place = folder
    while not place.exists() and place != place.parent:
        place = place.parent
    try:
        if not place.is_dir():
            raise NotADirectoryError(20, "Not a directory", str(place))
        with tempfile.TemporaryFile(dir=place):
            pass
    except OSError as error:
        reason = error.strerror or type(error).__name__
        raise ConfigError(
            f"results folder {folder} cannot be written ({reason}: {place}); "
            "set SUR_RESULTS to a writable folder"
        ) from None


def _check_resume(folder: Path, parsed: list[Override]) -> None:
    """Refuse to resume into a sweep folder run with other overrides, or one whose study is
    not known: its finished jobs would be pooled with jobs of another study. The folder's
    ``study.json`` records the overrides (``multirun.yaml``, Hydra's record, for a folder from
    before it); a folder with job folders and neither record is refused. So is a folder where
    a job folder (a name with ``=``) is a file."""
    if not folder.is_dir():
        return
    for entry in sorted(folder.iterdir()):
        job, file = "=" in entry.name, entry.name in SWEEP_FILES
        if (job and not entry.is_dir()) or (file and entry.is_dir()):
            want, got = ("a job folder", "a file") if job else ("a file", "a folder")
            raise ConfigError(
                f"hydra.sweep.dir={folder}: {entry.name} must be {want}, and it is {got}; "
                "move it away, or leave out hydra.sweep.dir for a new sweep"
            )
    recorded = recorded_overrides(folder)
    if recorded is None:
        return
    before = _by_key(recorded)
    now = _by_key([o.input_line for o in parsed if not o.is_hydra_override()])
    differ = sorted(k for k in before.keys() | now.keys() if before.get(k) != now.get(k))
    if differ:
        shown = "; ".join(
            f"{k}: {before.get(k, '(not set)')} then, {now.get(k, '(not set)')} now" for k in differ
        )
        raise ConfigError(
            f"hydra.sweep.dir={folder} holds a sweep run with other overrides ({shown}); "
            "resume it with the same overrides, or leave out hydra.sweep.dir for a new sweep"
        )


def recorded_overrides(folder: Path) -> list[str] | None:
    """The overrides the sweep in ``folder`` was started with; None for a folder that holds no
    job yet. A one-line ``ConfigError`` when its record is damaged, or missing beside jobs."""
    fresh = "leave out hydra.sweep.dir for a new sweep"
    for record in (folder / STUDY, folder / "multirun.yaml"):
        if record.exists():
            try:
                overrides = _overrides_in(record)
                _by_key(overrides)  # they parse
                return overrides
            except Exception:  # any damage: cut, garbage, missing keys, a folder in its place
                raise ConfigError(
                    f"hydra.sweep.dir={folder}: its {record.name} is damaged; {fresh}"
                ) from None
    if job_folders(folder):
        raise ConfigError(
            f"hydra.sweep.dir={folder} holds job folders but no record of their study "
            f"({STUDY}, multirun.yaml), so they may belong to another; {fresh}"
        )
    return None


def _overrides_in(record: Path) -> list[str]:
    """The overrides a study record holds: ``study.json``'s, or Hydra's ``multirun.yaml``'s."""
    if record.name == STUDY:
        overrides = read_json(record)["overrides"]
    else:
        overrides = list(OmegaConf.load(record).hydra.overrides.task)
    if not all(isinstance(o, str) for o in overrides):
        raise ValueError(f"{record} holds overrides that are not text")
    return overrides


def _by_key(lines: Sequence[str]) -> dict[str, str]:
    """Overrides as key -> value text, as the parser reads them (a list sweep's values joined
    by commas)."""
    return {
        o.get_key_element(): _text(o) for o in OverridesParser.create().parse_overrides(list(lines))
    }


def _text(override: Override) -> str:
    if not override.is_sweep_override():
        return override.get_value_element_as_str()
    if override.is_discrete_sweep() and override.value_type != ValueType.GLOB_CHOICE_SWEEP:
        return ",".join(override.sweep_string_iterator())
    return override.input_line.split("=", 1)[1]
