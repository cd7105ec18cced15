"""``python -m experiments.reproduce``: the paper's experiments, and ours beside its numbers.

The reproduction is a set of sweeps, the ``parts`` of ``conf/reproduce.yaml``: the reading
ablation (every ``conf/reading`` x front, side x fuzzy, basic), the random fields of Fig. 8,
Fig. 18's simulated and real twins, Table 3's mover speeds and two robustness checks of
``reading=paper``. Every part is checked before any runs (``preflight.plan``: bad input stops
the whole reproduction with one line), then run as ``python -m experiments.sweep`` into
``<results>/reproduce/<timestamp>_<pid>/<part>/``, where it writes its own tables and figures.
When all have ended, ``experiments.analysis.report`` writes ``report.md`` and its tables (CSV) in
the top folder, and ``results/latest`` points there. Command-line overrides (``seeds=10``,
``hydra/launcher=basic``) go to every part; ``hydra.sweep.dir=<a reproduction's folder>``
resumes one, each part skipping the jobs that finished; ``only=fig18,table3`` runs those parts
alone.
Exit status: 0, 1 if a part had a failed job (the report holds the rest), 2 for bad input.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from importlib import resources
from pathlib import Path

from omegaconf import OmegaConf

from experiments.analysis import report
from experiments.launching import aggregate, cli, job, preflight
from sandbox.config.rules import ConfigError

FOLDER_KEY = "hydra.sweep.dir="
"""The override that names the reproduction's folder (to resume one); not passed to the parts."""

ONLY_KEY = "only="
"""``only=fig18,table3`` runs those parts alone (the report marks the others as not run)."""


def settings() -> dict:
    """``conf/reproduce.yaml`` as a dict."""
    text = (resources.files("conf") / "reproduce.yaml").read_text()
    return OmegaConf.to_container(OmegaConf.create(text), resolve=True)


def top_folder(argv: list[str], name: str) -> tuple[Path, list[str]]:
    """The reproduction's folder (given by ``hydra.sweep.dir=``, or a new one under the results
    root, named as every sweep's) and the other overrides."""
    given = [a for a in argv if a.startswith(FOLDER_KEY)]
    rest = [a for a in argv if not a.startswith(FOLDER_KEY)]
    if given:
        return Path(given[-1][len(FOLDER_KEY) :]).absolute(), rest
    root = cli.results_root()
    stamp = time.strftime("%Y-%m-%d_%H-%M-%S")
    return root / name / f"{stamp}_{os.getpid()}", rest


def selected(parts: dict[str, list[str]], argv: list[str]) -> tuple[dict, list[str]]:
    """The parts ``only=`` keeps (all without it), and the other overrides."""
    given = [a[len(ONLY_KEY) :] for a in argv if a.startswith(ONLY_KEY)]
    rest = [a for a in argv if not a.startswith(ONLY_KEY)]
    if not given:
        return parts, rest
    names = [n for n in given[-1].split(",") if n]
    unknown = [n for n in names if n not in parts]
    if unknown or not names:
        raise ConfigError(f"only={given[-1]!r}: choose parts among {sorted(parts)}")
    return {n: parts[n] for n in parts if n in names}, rest


def part_argv(overrides: list[str], argv: list[str], folder: Path) -> list[str]:
    """A part's sweep command line: its overrides, the user's, and its folder."""
    return [*overrides, *argv, f"{FOLDER_KEY}{folder}"]


def check(parts: dict[str, list[str]], argv: list[str], top: Path) -> None:
    """Compose every job of every part and build its env and controller once: bad input stops
    the reproduction here, before anything runs."""
    cli.register_resolvers()
    for name, overrides in parts.items():
        try:
            plan = preflight.plan("sweep", part_argv(overrides, argv, top / name), job.check)
            if plan is not None:
                job.check_seeds(plan.jobs)
        except ConfigError as error:
            raise ConfigError(f"{cli.one_line(error)} (part {name})") from None


def run(argv: list[str]) -> int:
    """Check and run every part, then write the report; the exit status (with ``-h`` or
    ``--help``, this module's description, and nothing run or written)."""
    if any(arg in ("-h", "--help") for arg in argv):
        print(__doc__.strip())
        return 0
    config = settings()
    top, argv = top_folder(argv, config["name"])
    every = {name: list(overrides) for name, overrides in config["parts"].items()}
    parts, argv = selected(every, argv)
    check(parts, argv, top)
    top.mkdir(parents=True, exist_ok=True)
    status, seconds = {}, {}
    for name, overrides in parts.items():
        print(f"reproduce: part {name}: {' '.join(overrides)}", flush=True)
        start = time.perf_counter()
        done = subprocess.run(
            [sys.executable, "-m", "experiments.sweep", *part_argv(overrides, argv, top / name)]
        )
        status[name], seconds[name] = done.returncode, time.perf_counter() - start
        if done.returncode == cli.BAD_INPUT:
            raise ConfigError(f"part {name} stopped on bad input (see its error above)")
    path = report.write(top, every, config, seconds, argv)
    aggregate.point_link(top.parent.parent / "latest", top)
    print(f"report: {path}", flush=True)
    return cli.JOBS_FAILED if any(code != 0 for code in status.values()) else 0


if __name__ == "__main__":
    cli.main(lambda: run(sys.argv[1:]))
