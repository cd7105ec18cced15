"""How the entry points end: one-line errors, exit statuses, the command that resumes a sweep.

Bad input ends as one line ``error: ...`` on stderr with exit status 2 (``HYDRA_FULL_ERROR=1``
keeps the traceback): ``main`` turns a bad-input error into that line, and Ctrl-C into one line
and exit status 130; any other exception (a bug) keeps its traceback. Inside a Hydra task,
``bad_input_exits`` does the same for a bad value found only there. ``register_resolvers``
gives the config tree the results folder's resolvers every entry point needs.
"""

from __future__ import annotations

import contextlib
import gc
import os
import re
import shlex
import sys
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path

from hydra.errors import HydraException, MissingConfigException, OverrideParseException
from omegaconf import OmegaConf
from omegaconf.errors import OmegaConfBaseException

from sandbox.config.rules import ConfigError, first_line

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


def register_resolvers() -> None:
    """Register ``${results_root:}`` (``$SUR_RESULTS`` or ``./results``, made absolute) and
    ``${run_id:}`` (this process's id: two runs started in the same second get different
    folders), used by ``conf/hydra/default.yaml``. Both are cached: a sweep's jobs, wherever
    they run, copy the main process's values with Hydra's config cache."""
    resolvers = {
        "results_root": lambda: str(results_root()),
        "run_id": lambda: str(os.getpid()),
    }
    for name, resolver in resolvers.items():
        if not OmegaConf.has_resolver(name):
            OmegaConf.register_new_resolver(name, resolver, use_cache=True)


def results_root() -> Path:
    """Where results go: ``$SUR_RESULTS`` (set and not empty), else ``./results``; absolute."""
    return Path(os.path.abspath(os.environ.get("SUR_RESULTS") or "results"))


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
    bad input, or with ``INTERRUPTED`` and one line after Ctrl-C."""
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
    # At exit the interpreter collects garbage once more, walking every object the imports
    # made (pandas, scipy, matplotlib, numba: half a second). Frozen, they are skipped;
    # exit handlers and logging's flush still run, and every result file is closed by now.
    gc.freeze()
    sys.exit(status or 0)


def hydra_value(text: str) -> str:
    """``text`` as a value of Hydra's override grammar: as it is when it is a plain path,
    else quoted (a path may hold spaces, brackets or commas)."""
    if re.fullmatch(r"[\w/.:@+-]+", text):
        return text
    return "'" + text.replace("\\", "\\\\").replace("'", "\\'") + "'"


def command(module: str, argv: Sequence[str]) -> str:
    """The shell command that runs ``python -m module`` with ``argv``."""
    return " ".join(["python", "-m", module, *map(shlex.quote, argv)])
