"""What the entry points share: the results-folder resolvers, one-line errors, checks before launch.

Bad input ends as one line ``error: ...`` on stderr with exit status 2, before any folder is made
or ``results/latest`` moves: ``preflight`` composes every job of a run or sweep with Hydra's
public compose API and the override parser, checks each one (the entry point's ``check``, which
builds the job's environment and controller once without stepping them: a dry build), checks
the launcher's settings, that the results folder can be written, and that a resumed sweep
folder was run with the same overrides. Only then does the entry point hand over to Hydra.
``main`` turns a bad-input error into the one line (``HYDRA_FULL_ERROR=1`` keeps the traceback)
and Ctrl-C into one line and exit status 130; any other exception (a bug) keeps its traceback.
Inside a Hydra task, ``bad_input_exits`` does the same for a bad value found only there.
"""

from __future__ import annotations

import contextlib
import copy
import dataclasses
import gc
import itertools
import os
import re
import shlex
import sys
import tempfile
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any

from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.core.override_parser.types import Override, ValueType
from hydra.errors import HydraException, MissingConfigException, OverrideParseException
from hydra.types import RunMode
from omegaconf import DictConfig, OmegaConf, open_dict
from omegaconf.errors import OmegaConfBaseException

from experiments import interrupts
from sandbox.params import ConfigError, Rule

BAD_INPUT = 2
"""Exit status of a run stopped by bad input."""

JOBS_FAILED = 1
"""Exit status of a sweep in which some job failed."""

INTERRUPTED = 130
"""Exit status after Ctrl-C (128 + SIGINT), as shells report it."""

BAD_INPUT_ERRORS = (ConfigError, HydraException, OmegaConfBaseException)
"""Exceptions that mean the user's input is wrong, not the program."""

HINTS = {
    "hydra/launcher/ray": " (the Ray launcher: pip install 'sur-sandbox[ray]', in the same pip"
    " command as the project so that pip resolves their pins together)",
}
"""What to add to a missing config's message: how to get an optional one."""

QUOTING = (
    "a value with brackets, commas or spaces needs quotes, in the shell and for Hydra: "
    """'reference="fuzzy[table=printed]"'"""
)
"""What to add to an override that does not parse."""

CONFIG_MODULE = "conf"
"""The package holding the config tree; found wherever the project is installed."""

N_JOBS = Rule(int, ge=-1)
"""The forked and joblib launchers' worker count: -1 for one per core, else at least 1 (0 is
refused below)."""


def register_resolvers() -> None:
    """Register ``${results_root:}`` and ``${run_id:}``, used by ``conf/hydra/default.yaml``.

    ``results_root`` is ``$SUR_RESULTS`` or ``./results``, made absolute against the working
    directory; ``run_id`` is this process's id, so that two runs started in the same second get
    different folders. Both are cached: the jobs of a sweep, wherever they run, copy the main
    process's values with Hydra's config cache.
    """
    resolvers = {
        "results_root": lambda: os.path.abspath(os.environ.get("SUR_RESULTS", "results")),
        "run_id": lambda: str(os.getpid()),
    }
    for name, resolver in resolvers.items():
        if not OmegaConf.has_resolver(name):
            OmegaConf.register_new_resolver(name, resolver, use_cache=True)


def one_line(error: BaseException) -> str:
    """A bad-input error as one line that names the key, the value and what is allowed."""
    if isinstance(error, MissingConfigException) and error.missing_cfg_file:
        group, _, name = error.missing_cfg_file.rpartition("/")
        hint = HINTS.get(error.missing_cfg_file, "")
        if group and error.options:
            return f"{group}={name!r} is unknown; choose one of {sorted(error.options)}{hint}"
        if group:
            return f"{group}={name!r} is unknown: there is no conf/{error.missing_cfg_file}.yaml"
    if isinstance(error, OverrideParseException):
        return f"cannot parse the override {error.override}: {first_line(error)}; {QUOTING}"
    parts = [first_line(error)]
    if isinstance(error.__cause__, OmegaConfBaseException | ConfigError):
        parts.append(first_line(error.__cause__))
    return " ".join(parts)


def first_line(error: BaseException) -> str:
    """The first line of an error's message, or its type's name if it has none."""
    text = str(error).strip()
    return text.splitlines()[0] if text else type(error).__name__


def full_errors() -> bool:
    """Whether the user asked Hydra for full tracebacks (``HYDRA_FULL_ERROR=1``)."""
    return os.environ.get("HYDRA_FULL_ERROR") == "1"


@contextlib.contextmanager
def bad_input_exits() -> Iterator[None]:
    """Inside a Hydra task: a bad-input error prints its one line and exits with ``BAD_INPUT``
    (``SystemExit`` passes through Hydra, which would otherwise print a report of its own)."""
    try:
        yield
    except BAD_INPUT_ERRORS as error:
        if full_errors():
            raise
        print(f"error: {one_line(error)}", file=sys.stderr)
        raise SystemExit(BAD_INPUT) from None


def main(entry: Callable[[], int | None]) -> None:
    """Run ``entry`` and exit with its status (None: 0), with ``BAD_INPUT`` and one line for
    bad input, or with ``INTERRUPTED`` and one line after Ctrl-C.

    Before it exits, the objects still alive are frozen (``gc.freeze``), so that the
    interpreter's last garbage collection does not walk everything the run has loaded (pandas,
    scipy, numba, matplotlib): 0.4 s of every sweep's exit. ``atexit`` handlers (the logs'
    among them) run as usual; an object reachable only through a reference cycle is not
    finalized, so every file the entry points write is closed before this (``with`` blocks,
    ``formats``' atomic writers)."""
    try:
        status = entry()
    except BAD_INPUT_ERRORS as error:
        if full_errors():
            raise
        print(f"error: {one_line(error)}", file=sys.stderr)
        status = BAD_INPUT
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        status = INTERRUPTED
    gc.freeze()
    sys.exit(status or 0)


def overrides_of(argv: Sequence[str]) -> list[str] | None:
    """The overrides among ``argv``, or None when Hydra flags (``--cfg``, ``--help``, another
    config) ask for something other than a plain run; ``-m`` is allowed and ignored."""
    if any(arg.startswith("-") and arg not in ("-m", "--multirun") for arg in argv):
        return None
    return [arg for arg in argv if not arg.startswith("-")]


def grid(params: dict[str, Any], overrides: Sequence[str]) -> list[list[str]] | None:
    """The overrides of every job that Hydra's basic sweeper makes of ``hydra.sweeper.params``
    and the command-line ``overrides``: their product, a key given on the command line
    replacing its entry in ``params``; None for a ``glob()`` sweep, which needs the config
    tree to expand."""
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
    """What ``preflight`` found: every job's overrides and composed config (without its
    ``hydra`` node), the run or sweep folder, and whether it is a sweep."""

    jobs: list[tuple[list[str], DictConfig]]
    folder: Path
    multirun: bool


def preflight(
    config_name: str,
    argv: Sequence[str],
    check: Callable[[DictConfig], None],
    master: DictConfig | None = None,
) -> Plan | None:
    """Compose every job of the run or sweep and ``check`` its config (without the ``hydra``
    node), which raises ``ConfigError`` for bad input; then check the launcher, the results
    folder and, for a resumed sweep, its overrides. None (nothing checked) when ``argv`` holds
    Hydra flags or a sweeper other than Hydra's basic one is configured. Jobs that differ only in
    plain values of top-level keys (``value_keys``: ``obstacles=20,30``, ``part=0,1,2``) are
    composed once: those values are set on a copy. ``master`` is ``master_config`` of the same
    command line, if the caller has it."""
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
            jobs = grid(OmegaConf.to_container(master.hydra.sweeper.params or {}), overrides)
        else:
            jobs = [overrides]
        if jobs is None:
            return None
        composed: dict[tuple[str, ...], DictConfig] = {}
        replayed = value_keys(master)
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


def value_keys(master: DictConfig) -> set[str]:
    """The top-level keys of ``master`` that hold values (``seeds``, ``obstacles``, ``part``),
    not the node of a config group (``agent``, ``sensor``) nor Hydra's: setting one on a
    composed config is what composing with its override does. Inside a Hydra initialize."""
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
    """Job ``job``'s config without the ``hydra`` node. It is composed without the plain
    overrides of ``replayed`` keys that no other override touches (once per set of the other
    overrides, kept in ``cache``) and those values are set on a copy: what composing with them
    gives, as they are values of the primary config and no choices."""
    from hydra import compose

    parsed = OverridesParser.create().parse_overrides(list(job))
    keys = [o.get_key_element() for o in parsed]
    replay = [
        o
        for o, key in zip(parsed, keys, strict=True)
        if _plain(o) and key in replayed and not _touched_elsewhere(key, keys)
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


def _touched_elsewhere(key: str, keys: Sequence[str]) -> bool:
    """Whether another override of ``keys`` also sets ``key`` or a part of it
    (``target.0=5`` beside ``target=[1,2]``): Hydra applies them in their order, so ``key``
    is composed with them, not set afterwards."""
    return sum(k == key or k.startswith(f"{key}.") for k in keys) > 1


def _plain(override: Override) -> bool:
    """Whether ``override`` sets one value of an existing key (no +, ++, ~, package or sweep)."""
    return not (
        override.is_sweep_override()
        or override.is_add()
        or override.is_force_add()
        or override.is_delete()
        or override.package is not None
    )


def _checked(cfg: DictConfig, job: list[str], check, multirun: bool) -> DictConfig:
    """Job ``job``'s composed config, checked. An error names the job when there are several."""
    interrupts.checkpoint()  # between two compositions: a Ctrl-C held back stops here
    where = f" (job {' '.join(job)})" if multirun and job else ""
    try:
        check(cfg)
    except ConfigError as error:
        raise ConfigError(f"{one_line(error)}{where}") from None
    except (ValueError, TypeError) as error:  # a value of the wrong kind, deep down
        raise ConfigError(f"{type(error).__name__}: {one_line(error)}{where}") from None
    return cfg


def _check_launcher(master: DictConfig) -> None:
    """The forked or joblib launcher's ``n_jobs``: a whole number >= 1, or -1 for one worker
    per core."""
    from experiments.pool import PARALLEL_LAUNCHERS

    if master.hydra.runtime.choices.get("hydra/launcher") not in PARALLEL_LAUNCHERS:
        return
    n_jobs = master.hydra.launcher.get("n_jobs")
    try:
        good = N_JOBS.check(n_jobs, "hydra.launcher.n_jobs") != 0
    except ConfigError:
        good = False
    if not good:
        raise ConfigError(
            f"hydra.launcher.n_jobs={n_jobs} must be a whole number >= 1, or -1 for one per core"
        )


def _check_writable(folder: Path) -> None:
    """Refuse a results folder that cannot be made or written (``$SUR_RESULTS`` on a read-only
    mount, under a file, in /proc): found now, before the run starts. Nothing is created but
    a temporary file, in the nearest folder that exists."""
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
    """Refuse to resume into a sweep folder run with other overrides: its finished jobs would
    be pooled with jobs of another study. Hydra's own ``multirun.yaml`` records them."""
    record = folder / "multirun.yaml"
    if not record.is_file():
        return
    before = _by_key(OmegaConf.load(record).hydra.overrides.task)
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


def hydra_value(text: str) -> str:
    """``text`` as a value of Hydra's override grammar: as it is when it is a plain path,
    else quoted (a path may hold spaces, brackets or commas)."""
    if re.fullmatch(r"[\w/.:@+-]+", text):
        return text
    return "'" + text.replace("\\", "\\\\").replace("'", "\\'") + "'"


def command(module: str, argv: Sequence[str]) -> str:
    """The shell command that runs ``python -m module`` with ``argv``."""
    return " ".join(["python", "-m", module, *map(shlex.quote, argv)])
