"""``python -m experiments.reproduce``: the paper's experiments, and ours beside its numbers.

A sweep like ``experiments.sweep`` (``conf/reproduce.yaml``) over the paper's conditions
(``conf/condition``: the moving obstacle ahead and on the side with the sonar's noise on, the
random field with 20 and 30 obstacles) and its two controllers, fuzzy and basic. When it ends,
the ``Report`` callback writes the sweep's tables and figures and ``report.md``: every number the
paper reports (``conf/paper/numbers.yaml``) beside our mean, its 95 % CI and whether they differ.
Any sweep key can be set on the command line, e.g. ``seeds=10`` or ``hydra/launcher=basic``.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path
from typing import Any

import pandas as pd

from experiments import cli, sweep, tables
from experiments.callbacks import Aggregate, Outcome
from experiments.metrics import REACHED_ONLY
from sandbox.params import ConfigError, load_yaml

COLUMNS = ("scenario", "agent", "metric", "paper", "ours", "ci_low", "ci_high", "n", "differs")
"""Columns of the report's comparison, before the paper's source."""


def claims(name: str) -> list[dict[str, Any]]:
    """The paper's numbers, ``conf/paper/<name>.yaml``, each with a ``value`` or ``at_most``."""
    entries = load_yaml("paper", name).get("claims", [])
    for entry in entries:
        if ("value" in entry) == ("at_most" in entry):
            raise ConfigError(f"paper claim {entry}: give exactly one of value, at_most")
    return entries


def _estimate(row: pd.Series, metric: str) -> tuple[float, float, float, int]:
    """Our estimate of ``metric`` in a summary row: mean (or rate), CI and sample count."""
    is_rate = f"{metric}_rate" in row.index
    centre = row[f"{metric}_rate" if is_rate else f"{metric}_mean"]
    n = row["n_reached"] if metric in REACHED_ONLY else row["n"]
    return centre, row[f"{metric}_ci_low"], row[f"{metric}_ci_high"], int(n)


TOLERANCE = 1e-9
"""Relative slack on a CI's ends: a Wilson CI of 30/30 ends at 1 - 1e-16, not at 1."""


def differs(claim: dict[str, Any], low: float, high: float) -> str:
    """yes / no (/ partly for a bound inside our CI; n/a without a CI)."""
    if math.isnan(low) or math.isnan(high):
        return "n/a"
    slack = TOLERANCE * max(abs(low), abs(high), 1.0)
    low, high = low - slack, high + slack
    if "value" in claim:
        return "yes" if not low <= claim["value"] <= high else "no"
    bound = claim["at_most"]
    return "yes" if low > bound else "no" if high <= bound else "partly"


def beside(summary: pd.DataFrame, paper: list[dict[str, Any]]) -> pd.DataFrame:
    """One row per claim and matching summary row: the paper's number beside ours."""
    rows = []
    for claim in paper:
        match = summary["scenario"] == claim["scenario"]
        if claim.get("obstacles") is not None:
            match &= summary["obstacles"] == claim["obstacles"]
        if claim.get("agent") is not None:
            match &= summary["agent"] == claim["agent"]
        for _, row in summary[match].iterrows():
            ours, low, high, n = _estimate(row, claim["metric"])
            number = claim.get("value", claim.get("at_most"))
            field = f" {row['obstacles']}" if row["obstacles"] else ""
            rows.append(
                {
                    "scenario": f"{row['scenario']}{field}",
                    "agent": row["agent"],
                    "metric": claim["metric"],
                    "paper": f"{number:g}" if "value" in claim else f"<= {number:g}",
                    "ours": ours,
                    "ci_low": low,
                    "ci_high": high,
                    "n": n,
                    "differs": differs(claim, low, high),
                    "source": claim["source"],
                }
            )
    return pd.DataFrame(rows, columns=[*COLUMNS, "source"])


def report_text(outcome: Outcome, paper: list[dict[str, Any]], sweep_dir: Path) -> str:
    """report.md: ours beside the paper, the controllers compared, failed jobs, the files."""
    n = len(outcome.episodes)
    parts = [
        "# Reproduction of Guo, Li, Guo (2020)",
        "",
        f"Sweep `{sweep_dir.parent.name}/{sweep_dir.name}`: {n} robot-episodes "
        "(`python -m experiments.reproduce`).",
        "",
        "## Ours beside the paper",
        "",
        "`ours` is our mean (a rate for `success`) with its 95 % CI (bootstrap; Wilson for rates)"
        " over `n` robot-episodes; time and path are over the robots that reached the target."
        " The paper ran each group 3 times and gives no spread; its tank numbers come from the"
        " real robot, ours from the simulation. `differs`: the paper's number lies outside our"
        " CI (for a bound: our CI lies wholly above it; `partly`: the bound is inside it).",
        "",
    ]
    if outcome.summary.empty:
        parts.append("No job finished: nothing to compare.")
    else:
        parts.append(tables.to_markdown(beside(outcome.summary, paper)))
        parts += ["## The controllers compared", "", *[f"- {v}" for v in outcome.verdicts]]
    if outcome.failed:
        parts += ["", "## Failed jobs", ""]
        parts += [f"- `{name}`: {error}" for name, error in outcome.failed.items()]
    parts += ["", "Tables: `summary.md`, `comparison.md`, `episodes.csv`; figures in `figures/`."]
    return "\n".join(parts) + "\n"


class Report(Aggregate):
    """The sweep's tables and figures, then ``report.md`` against ``conf/paper/<paper>.yaml``."""

    def __init__(
        self, reference: str = "fuzzy", correction: str = "holm", paper: str = "numbers"
    ) -> None:
        super().__init__(reference, correction)
        self.paper = claims(paper)  # read now: an error here stops the sweep before it starts

    def finish(self, sweep_dir: Path) -> Outcome:
        outcome = super().finish(sweep_dir)
        path = sweep_dir / "report.md"
        path.write_text(report_text(outcome, self.paper, sweep_dir))
        print(f"report: {path}", flush=True)
        return outcome


if __name__ == "__main__":
    cli.main(lambda: sweep.launch("reproduce", sys.argv[1:]))
