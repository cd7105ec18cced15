"""``python -m experiments.rate_difference <sweep folder>``: rate differences with a paired CI.

``comparison.csv`` gives each agent's rate difference from the reference with Fisher's test,
which treats every robot-episode as independent. The robots of one episode share a world and
meet each other, so this table resamples whole seeds instead: for each seed, the agent's rate
over its robots minus the reference's on the same seed (same layout), and the 95 % BCa bootstrap
CI of the mean of those per-seed differences
(``experiments.analysis.tables.rate_differences``). With the same robots per
seed the mean is exactly the difference of the two rates. It prints a Markdown table, one row
per condition and agent, and writes it to ``<sweep folder>/rate_difference.md``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from experiments.analysis import formats
from experiments.analysis.results import EPISODES, job_folders, sweep_rows
from experiments.analysis.tables import rate_differences
from experiments.launching import cli
from sandbox.config.rules import ConfigError


def read_episodes(sweep: Path, reference: str, rate: str) -> pd.DataFrame:
    """The sweep folder's ``episodes.csv``, or a one-line error when the folder has none, when
    ``reference`` is not one of its agents or the only one, or when ``rate`` is not one of its
    true/false columns."""
    if not (sweep / EPISODES).is_file() and not job_folders(sweep):
        raise ConfigError(
            f"{str(sweep)!r} holds no episodes.csv; give a sweep folder, e.g. results/latest"
        )
    episodes = sweep_rows(sweep)
    agents = sorted(episodes["agent"].unique())
    if reference not in agents:
        raise ConfigError(f"--reference={reference!r} is not an agent of {sweep}: {agents}")
    if len(agents) < 2:
        raise ConfigError(f"{sweep} holds no agent but the reference {reference!r}")
    rates = [column for column in episodes if pd.api.types.is_bool_dtype(episodes[column])]
    if rate not in rates:
        raise ConfigError(
            f"--rate={rate!r} is not a true/false column of episodes.csv; choose one of {rates}"
        )
    return episodes


def main() -> None:
    parser = argparse.ArgumentParser(
        prog="python -m experiments.rate_difference", description=__doc__.splitlines()[0]
    )
    parser.add_argument("sweep", type=Path, help="a sweep folder holding episodes.csv")
    parser.add_argument("--reference", default="fuzzy", help="agent label to compare against")
    parser.add_argument("--rate", default="success", help="a true/false column of episodes.csv")
    args = parser.parse_args()
    episodes = read_episodes(args.sweep, args.reference, args.rate)
    table = rate_differences(episodes, args.reference, args.rate)
    text = formats.to_markdown(table)
    (args.sweep / "rate_difference.md").write_text(text)
    print(text)


if __name__ == "__main__":
    cli.main(main)
