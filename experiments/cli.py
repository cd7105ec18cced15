"""What the entry points share: the results-folder resolvers, one-line errors, checks before launch.

Left alone, Hydra prints a missing config or a bad override over several lines with a hint about
HYDRA_FULL_ERROR, and a ``ConfigError`` raised inside a job as a traceback. ``main`` runs an entry
point so that bad input ends as one line ``error: ...`` on stderr with exit status 2; any other
exception (a bug) keeps its traceback. ``HYDRA_FULL_ERROR=1`` shows the traceback of everything.

``preflight`` composes every job of a sweep the way Hydra's basic sweeper will, and builds each
job's environment and controller once, so that an unknown agent, a bad obstacle count or a
target outside the tank stops the sweep before any job starts.
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from hydra.errors import HydraException, MissingConfigException
from omegaconf import DictConfig, OmegaConf, open_dict
from omegaconf.errors import OmegaConfBaseException

from sandbox.params import ConfigError

BAD_INPUT = 2
"""Exit status of a run stopped by bad input."""

FAILED = 1
"""Exit status of a sweep in which some job failed."""

BAD_INPUT_ERRORS = (ConfigError, HydraException, OmegaConfBaseException)
"""Exceptions that mean the user's input is wrong, not the program."""

HINTS = {
    "hydra/launcher/ray": " (the Ray launcher: pip install 'sur-sandbox[ray]', in the same pip"
    " command as the project so that pip resolves their pins together)",
}
"""What to add to a missing config's message: how to get an optional one."""

CONFIG_MODULE = "conf"
"""The package holding the config tree; found wherever the project is installed."""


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
    parts = [str(error).strip().splitlines()[0]] if str(error).strip() else [type(error).__name__]
    if isinstance(error.__cause__, OmegaConfBaseException | ConfigError):
        parts.append(str(error.__cause__).strip().splitlines()[0])
    return " ".join(parts)


_deferred: list[BaseException] = []


@contextlib.contextmanager
def deferred_errors() -> Iterator[None]:
    """Keep a bad-input error raised inside a Hydra task for ``main`` to report once Hydra has
    returned: raised through Hydra, it would first print a line of its own about the job."""
    try:
        yield
    except BAD_INPUT_ERRORS as error:
        _deferred.append(error)


def main(entry: Callable[[], int | None]) -> None:
    """Run ``entry`` and exit with its status (None: 0), or with ``BAD_INPUT`` and one line."""
    full_errors = os.environ.get("HYDRA_FULL_ERROR") == "1"
    os.environ["HYDRA_FULL_ERROR"] = "1"  # Hydra re-raises instead of printing its own report
    try:
        status = entry()
        if _deferred:
            raise _deferred.pop()
    except BAD_INPUT_ERRORS as error:
        if full_errors:
            raise
        print(f"error: {one_line(error)}", file=sys.stderr)
        sys.exit(BAD_INPUT)
    sys.exit(status or 0)


def overrides_of(argv: Sequence[str]) -> list[str] | None:
    """The overrides among ``argv``, or None when Hydra flags (``--cfg``, ``--help``, another
    config) ask for something other than a plain run; ``-m`` is allowed and ignored."""
    if any(arg.startswith("-") and arg not in ("-m", "--multirun") for arg in argv):
        return None
    return [arg for arg in argv if not arg.startswith("-")]


def grid(params: dict[str, Any], overrides: Sequence[str]) -> list[list[str]]:
    """The overrides of every job that Hydra's basic sweeper makes of ``hydra.sweeper.params``
    and the command-line ``overrides``: their product, a key given on the command line
    replacing its entry in ``params``."""
    from hydra._internal.core_plugins.basic_sweeper import BasicSweeper
    from hydra.core.override_parser.overrides_parser import OverridesParser

    lines = [f"{key}={value}" for key, value in params.items()] + list(overrides)
    parsed = OverridesParser.create().parse_overrides(lines)
    (jobs,) = BasicSweeper.split_arguments(parsed, None)
    return jobs


def sweep_jobs(config_name: str, overrides: Sequence[str]) -> list[list[str]] | None:
    """The overrides of every job of a sweep of ``config_name`` with the command-line
    ``overrides``, or None if the config picks another sweeper than Hydra's basic one.
    Needs an initialised Hydra (``initialize_config_module``)."""
    from hydra import compose
    from hydra.core.override_parser.overrides_parser import OverridesParser

    parsed = OverridesParser.create().parse_overrides(list(overrides))
    fixed = [o.input_line for o in parsed if not o.is_sweep_override()]
    master = compose(config_name, overrides=fixed, return_hydra_config=True)
    if not master.hydra.sweeper._target_.endswith(".BasicSweeper"):
        return None
    return grid(OmegaConf.to_container(master.hydra.sweeper.params or {}), overrides)


def preflight(
    config_name: str, argv: Sequence[str], check: Callable[[DictConfig, DictConfig], None]
) -> int:
    """Compose every job of the sweep and ``check(config, hydra.runtime.choices)``, which raises
    ``ConfigError`` for bad input; the number of jobs checked. Skipped (0) when ``argv`` holds
    Hydra flags or another sweeper is configured."""
    from hydra import compose, initialize_config_module

    overrides = overrides_of(argv)
    if overrides is None:
        return 0
    with initialize_config_module(CONFIG_MODULE, version_base="1.3"):
        jobs = sweep_jobs(config_name, overrides)
        for job in jobs or []:
            cfg = compose(config_name, overrides=job, return_hydra_config=True)
            choices = cfg.hydra.runtime.choices
            with open_dict(cfg):
                del cfg["hydra"]
            try:
                check(cfg, choices)
            except ConfigError as error:
                raise ConfigError(f"{one_line(error)} (job {' '.join(job)})") from None
            except (ValueError, TypeError) as error:  # a value of the wrong kind, deep down
                raise ConfigError(
                    f"{type(error).__name__}: {one_line(error)} (job {' '.join(job)})"
                ) from None
    return len(jobs or [])
