"""The sweep's statistical tables: per-condition summaries and agent-against-reference tests.

Input is the episode frame, one row per robot-episode: condition keys (by default those of
``DEFAULT_KEYS`` present in the frame), ``agent``, ``seed``, ``robot`` and the metric columns of
``experiments.analysis.metrics``. Boolean columns (``success``, ``reached``) are rates; every other
numeric column is a metric. Metrics in ``metrics.REACHED_ONLY`` (time and path) are taken over
the robots that reached their target, because time to target is undefined for a robot that
never arrived; clearance, collisions and the rates are taken over all robots.

Everything here is deterministic: groups and the values within them are sorted and every
bootstrap uses the same seed, so the same episodes, in any row order, give byte-identical CSV.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Iterator, Sequence

import numpy as np
import pandas as pd

from experiments.analysis import stats
from experiments.analysis.metrics import REACHED_ONLY, safe_ratio

DEFAULT_KEYS = ("scenario", "obstacles", "obstacle_speed", "robots", "noise", "reading", "variant")
"""Columns that define a condition of the sweep, in table order."""

IDENTITY = ("agent", "seed", "robot")
"""Columns that name an episode row without being measurements."""

COMPARISON_COLUMNS = (
    "agent",
    "reference",
    "metric",
    "n_reference",
    "n_agent",
    "reference_mean",
    "agent_mean",
    "difference",
    "ratio",
    "welch_p",
    "mannwhitney_p",
    "cohens_d",
    "vd_a",
    "fisher_p",
)
"""The columns of ``comparison`` after the condition keys, before the adjusted p-values."""

NOT_COMPARED = ("straight_line_m",)
"""Metrics ``comparison`` leaves out by default: set by the layout (the seed), not the agent."""

TESTS = ("welch_p", "mannwhitney_p", "fisher_p")
"""p-value columns that ``comparison`` corrects, each as one family over the whole sweep."""


def condition_keys(episodes: pd.DataFrame, keys: Sequence[str] | None = None) -> list[str]:
    """``keys`` as a list, or the ``DEFAULT_KEYS`` that are columns of ``episodes``."""
    if keys is None:
        return [key for key in DEFAULT_KEYS if key in episodes.columns]
    missing = sorted(set(keys) - set(episodes.columns))
    if missing:
        raise KeyError(f"condition keys {missing} are not columns of the episode frame")
    return list(keys)


def _measured(
    episodes: pd.DataFrame,
    keys: Sequence[str],
    columns: Sequence[str] | None,
    exclude: Collection[str] = (),
) -> tuple[list[str], list[str]]:
    """The rate columns (boolean) and metric columns (other numbers) among ``columns``.

    ``columns=None`` takes every column that is not a condition key, in ``IDENTITY`` or in
    ``exclude``.
    """
    skip = {*keys, *IDENTITY, *exclude}
    if columns is None:
        columns = [column for column in episodes.columns if column not in skip]
    rates = [c for c in columns if pd.api.types.is_bool_dtype(episodes[c])]
    numeric = [c for c in columns if pd.api.types.is_numeric_dtype(episodes[c]) and c not in rates]
    return rates, numeric


def _groups(frame: pd.DataFrame, by: Sequence[str]) -> Iterator[tuple[tuple, pd.DataFrame]]:
    """Sorted groups of ``frame`` by ``by`` (NaN keys kept), or the whole frame for no keys."""
    if not by:
        yield (), frame
        return
    yield from frame.groupby(list(by), dropna=False, sort=True)


def _reached(group: pd.DataFrame) -> np.ndarray:
    """Which robots of a group reached their target; all of them without a ``reached`` column."""
    if "reached" not in group.columns:
        return np.ones(len(group), dtype=bool)
    return group["reached"].to_numpy(dtype=bool)


def _values(group: pd.DataFrame, metric: str) -> np.ndarray:
    """A metric's values in a group without NaNs, over reached robots for ``REACHED_ONLY``.

    Sorted, so that sums (and every number derived from them) do not depend on row order.
    """
    values = group[metric].to_numpy(dtype=float)
    if metric in REACHED_ONLY:
        values = values[_reached(group)]
    return np.sort(values[~np.isnan(values)])


def _mean(x: np.ndarray) -> float:
    return float(x.mean()) if x.size else math.nan


def _std(x: np.ndarray) -> float:
    return float(x.std(ddof=1)) if x.size > 1 else math.nan


def summary(
    episodes: pd.DataFrame,
    keys: Sequence[str] | None = None,
    *,
    columns: Sequence[str] | None = None,
    level: float = 0.95,
    n_resamples: int = 2000,
    seed: int = 0,
) -> pd.DataFrame:
    """One row per condition and agent: counts, rates with Wilson CIs, metrics with bootstrap CIs.

    Columns: the condition keys, ``agent``, ``n`` (robot-episodes), ``n_reached``; per rate
    column R (e.g. ``success``) ``R_rate``, ``R_ci_low``, ``R_ci_high`` (Wilson); per metric M
    ``M_mean``, ``M_std`` (sample SD), ``M_ci_low``, ``M_ci_high`` (BCa bootstrap of the mean,
    see ``stats.bootstrap_ci`` for n < 2 and constant data). Time and path metrics
    (``metrics.REACHED_ONLY``) are over the ``n_reached`` robots that arrived, the others over
    all ``n``; NaN values are left out. ``columns`` limits the rates and metrics summarised
    (default: every column but the keys and ``IDENTITY``).
    """
    keys = condition_keys(episodes, keys)
    rates, numeric = _measured(episodes, keys, columns)
    rows = []
    for condition, group in _groups(episodes, [*keys, "agent"]):
        row = dict(zip([*keys, "agent"], condition, strict=True))
        row["n"] = len(group)
        row["n_reached"] = int(_reached(group).sum())
        for rate in rates:
            hits = int(group[rate].sum())
            row[f"{rate}_rate"] = hits / len(group)
            row[f"{rate}_ci_low"], row[f"{rate}_ci_high"] = stats.wilson_ci(hits, len(group), level)
        for metric in numeric:
            x = _values(group, metric)
            row[f"{metric}_mean"], row[f"{metric}_std"] = _mean(x), _std(x)
            row[f"{metric}_ci_low"], row[f"{metric}_ci_high"] = stats.bootstrap_ci(
                x, level, n_resamples, seed
            )
        rows.append(row)
    return pd.DataFrame(rows)


COMPACT = (
    "success",
    "time_s",
    "path_length_m",
    "min_clearance_obstacles_m",
    "min_clearance_walls_m",
    "heading_changes_rad_per_m",
)
"""The metrics of ``compact_summary``, in column order."""


def compact_summary(summary: pd.DataFrame, metrics: Sequence[str] = COMPACT) -> pd.DataFrame:
    """``summary`` for reading: the condition keys that vary (and the scenario), ``agent``,
    ``n``, and each of ``metrics`` as one text cell ``mean [CI low, CI high]`` (a rate for
    ``success``), three significant digits. The CSV keeps every column."""
    if summary.empty:
        return summary
    keys = condition_keys(summary)
    shown = [k for k in keys if k == "scenario" or summary[k].nunique(dropna=False) > 1]
    out = summary[[*shown, "agent", "n"]].copy()
    for metric in metrics:
        centre = f"{metric}_rate" if f"{metric}_rate" in summary.columns else f"{metric}_mean"
        if centre not in summary.columns:
            continue
        low, high = summary[f"{metric}_ci_low"], summary[f"{metric}_ci_high"]
        out[metric] = [_interval(*cell) for cell in zip(summary[centre], low, high, strict=True)]
    return out


def _interval(mean: float, low: float, high: float) -> str:
    """``mean [low, high]``; the mean alone without a CI, blank without a mean."""
    if _blank(mean):
        return ""
    if _blank(low) or _blank(high):
        return f"{mean:.3g}"
    return f"{mean:.3g} [{low:.3g}, {high:.3g}]"


def _rate_row(rate: str, ref: pd.DataFrame, other: pd.DataFrame) -> dict:
    """Comparison of one rate: the two proportions and Fisher's exact test."""
    hits_ref, hits_other = int(ref[rate].sum()), int(other[rate].sum())
    ref_rate, other_rate = hits_ref / len(ref), hits_other / len(other)
    return {
        "n_reference": len(ref),
        "n_agent": len(other),
        "reference_mean": ref_rate,
        "agent_mean": other_rate,
        "difference": other_rate - ref_rate,
        "ratio": safe_ratio(other_rate, ref_rate),
        "fisher_p": stats.fisher_exact(hits_other, len(other), hits_ref, len(ref)).p,
    }


def _metric_row(metric: str, ref: pd.DataFrame, other: pd.DataFrame) -> dict:
    """Comparison of one metric: means, Welch and Mann-Whitney tests, Cohen's d and VD A."""
    x_ref, x_other = _values(ref, metric), _values(other, metric)
    ref_mean, other_mean = _mean(x_ref), _mean(x_other)
    return {
        "n_reference": x_ref.size,
        "n_agent": x_other.size,
        "reference_mean": ref_mean,
        "agent_mean": other_mean,
        "difference": other_mean - ref_mean,
        "ratio": safe_ratio(other_mean, ref_mean),
        "welch_p": stats.welch_t(x_other, x_ref).p,
        "mannwhitney_p": stats.mann_whitney(x_other, x_ref).p,
        "cohens_d": stats.cohens_d(x_other, x_ref),
        "vd_a": stats.vargha_delaney_a(x_other, x_ref),
    }


def comparison(
    episodes: pd.DataFrame,
    reference: str = "fuzzy",
    keys: Sequence[str] | None = None,
    correction: str = "holm",
    *,
    columns: Sequence[str] | None = None,
) -> pd.DataFrame:
    """Every other agent against ``reference``, per condition and measured column.

    One row per condition, agent and ``metric``. Numbers are "agent against reference":
    ``difference`` = agent - reference, ``ratio`` = agent / reference, ``cohens_d`` and ``vd_a``
    (P(agent > reference)) of agent over reference. Metric rows carry Welch's t and
    Mann-Whitney U p-values, rate rows (``success``, ``reached``) Fisher's exact p; the other
    test columns are NaN. Each of ``welch_p``, ``mannwhitney_p``, ``fisher_p`` is corrected as
    one family over the whole sweep (``stats.CORRECTIONS``: holm, bh, none) into ``<test>_adj``,
    the method named in ``correction``; NaN p-values (too few samples, no spread) stay NaN and
    do not count. Conditions without the reference agent are skipped. ``columns`` limits the
    rates and metrics compared (default: all but the keys, ``IDENTITY`` and ``NOT_COMPARED``);
    every column compared enlarges the families.
    """
    adjust = stats.CORRECTIONS[correction]
    keys = condition_keys(episodes, keys)
    rates, numeric = _measured(episodes, keys, columns, exclude=NOT_COMPARED)
    rows = []
    for condition, group in _groups(episodes, keys):
        ref = group[group["agent"] == reference]
        if ref.empty:
            continue
        for agent in sorted(set(group["agent"]) - {reference}):
            other = group[group["agent"] == agent]
            head = {
                **dict(zip(keys, condition, strict=True)),
                "agent": agent,
                "reference": reference,
            }
            rows += [{**head, "metric": r, **_rate_row(r, ref, other)} for r in rates]
            rows += [{**head, "metric": m, **_metric_row(m, ref, other)} for m in numeric]
    table = pd.DataFrame(rows, columns=[*keys, *COMPARISON_COLUMNS])
    for test in TESTS:
        table[f"{test}_adj"] = adjust(table[test].to_numpy(dtype=float))
    table["correction"] = correction
    return table


def _mean_of(who: str, reference: str) -> str:
    """The comparison column holding ``who``'s mean: the reference's, or the agent's."""
    return "reference_mean" if who == reference else "agent_mean"


def verdict(
    comparison_df: pd.DataFrame,
    metrics: Sequence[str] = ("path_length_m",),
    test: str = "mannwhitney",
    alpha: float = 0.05,
) -> list[str]:
    """One line per condition and agent, read from the reference's side of a ``comparison``.

    E.g. "obstacles=20: fuzzy has lower path_length_m than basic (ratio 0.93, p_adj=0.004,
    A=0.21), success 97% vs 90% (Fisher p_adj=0.3)". Here ratio is reference / agent and A is
    P(reference > agent) = 1 - ``vd_a``; a difference whose adjusted ``test`` p-value
    (``test``: "mannwhitney" or "welch") is not below ``alpha`` reads "~". The condition keys
    are the columns before ``agent``, as ``comparison`` writes them.
    """
    keys = list(comparison_df.columns[: comparison_df.columns.get_loc("agent")])
    lines = []
    for condition, rows in _groups(comparison_df, [*keys, "agent"]):
        by_metric = rows.set_index("metric")
        ref, agent = by_metric["reference"].iloc[0], condition[-1]
        parts = []
        for metric in metrics:
            if metric not in by_metric.index:
                continue
            row = by_metric.loc[metric]
            p = row[f"{test}_p_adj"]
            missing = [who for who in (ref, agent) if math.isnan(row[_mean_of(who, ref)])]
            if missing:  # e.g. a path length where no robot of one side arrived
                parts.append(f"no {metric} of {' or '.join(missing)} (no robot arrived)")
                continue
            if p < alpha:
                word = "lower" if row["difference"] > 0 else "higher"
                claim = f"{ref} has {word} {metric} than {agent}"
            else:
                claim = f"{ref} ~ {agent} in {metric}"
            ratio = safe_ratio(row["reference_mean"], row["agent_mean"])
            parts.append(f"{claim} (ratio {ratio:.2f}, p_adj={p:.2g}, A={1 - row['vd_a']:.2f})")
        if "success" in by_metric.index:
            row = by_metric.loc["success"]
            parts.append(
                f"success {row['reference_mean']:.0%} vs {row['agent_mean']:.0%}"
                f" (Fisher p_adj={row['fisher_p_adj']:.2g})"
            )
        label = " ".join(
            f"{k}={v}" for k, v in zip(keys, condition[:-1], strict=True) if not _blank(v)
        )
        lines.append(f"{label or 'all'}: {', '.join(parts)}")
    return lines


def _blank(value: object) -> bool:
    """True for a missing key value (NaN, None or an empty string, as a CSV reads it back)."""
    return value is None or value == "" or (isinstance(value, float) and math.isnan(value))


def rate_differences(
    episodes: pd.DataFrame, reference: str = "fuzzy", rate: str = "success"
) -> pd.DataFrame:
    """Per condition and agent: n seeds, both rates, their difference and its paired CI.

    The robots of one episode share a world and meet each other, so the CI resamples whole
    seeds: for each seed, the agent's rate over its robots minus the reference's on the same
    seed (same layout), and the 95 % BCa bootstrap CI of the mean of those differences.
    """
    keys = condition_keys(episodes)
    rows = []
    for condition, group in episodes.groupby(keys, sort=True, dropna=False):
        per_seed = group.groupby(["agent", "seed"])[rate].mean().unstack("agent")
        if reference not in per_seed:
            continue
        for agent in sorted(set(per_seed) - {reference}):
            pair = per_seed[[agent, reference]].dropna()
            difference = pair[agent] - pair[reference]
            low, high = stats.bootstrap_ci(difference.to_numpy())
            rows.append(
                {
                    **dict(zip(keys, condition, strict=True)),
                    "agent": agent,
                    "seeds": len(pair),
                    f"{rate}_agent": pair[agent].mean(),
                    f"{rate}_{reference}": pair[reference].mean(),
                    "difference": difference.mean(),
                    "ci_low": low,
                    "ci_high": high,
                }
            )
    return pd.DataFrame(rows)
