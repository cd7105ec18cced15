"""The sweep's figures, as the paper draws them, with the spread the paper does not show.

``make_figures`` writes, as PNG (300 dpi) and PDF, into ``<folder>/figures/``:

- ``trajectories_<condition>``: one per condition, the tank, its obstacles and every agent's
  path (Fig. 8-10). A layout that is the same every seed gets all seeds overlaid faintly;
  otherwise the first seed's scene with each agent's path of that seed.
- ``path_time``: path length and time to target per condition and agent, mean with its 95 %
  CI, beside the straight start-target line (Fig. 16-17, Table 4).
- ``cross_track``: cross-track error over time per condition, mean and 10-90 % band over
  robot-episodes per agent (Fig. 18); a robot whose episode ended earlier holds its last value.
- ``sweep_obstacles``, ``sweep_obstacle_speed``: success rate (Wilson CI) and path ratio (mean
  with CI) against the swept key, one line per agent; only when the sweep has several values.

Episodes are matched to their scene and trajectories by ``episode_key``: the caller stores
``"<job>/<agent label>/<seed>"``, ``job`` being the condition id it puts in the episode frame.
Figures are built on ``matplotlib.figure.Figure`` (no pyplot state, Agg for PNG) and saved
without timestamps or version strings in their metadata, so the same inputs give the same bytes.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Iterable, Iterator, Sequence
from pathlib import Path
from typing import Any

import matplotlib as mpl
import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from experiments.analysis.episode import Geometry
from experiments.analysis.figure_style import (
    PAGE_WIDTH_IN,
    STYLE,
    agent_colours,
    agent_order,
    condition_label,
    wrapped,
)
from experiments.analysis.metrics import Trajectory, cross_track_series
from experiments.analysis.tables import condition_keys
from experiments.analysis.trajectory_figure import trajectory_figure

PNG_METADATA = {"Software": None}
PDF_METADATA = {"CreationDate": None, "Creator": None, "Producer": None}

GRID_STEP_S = 0.1  # time step of the common grid of the cross-track figure (control period)
BAND = (10, 90)  # percentiles of the cross-track band
SWEPT = {"obstacles": "static obstacles (count)", "obstacle_speed": "obstacle speed (m/s)"}
"""Keys that get a sweep figure, with their axis labels."""


def swept_variant(summary: pd.DataFrame) -> tuple[str, pd.DataFrame] | None:
    """When every condition's ``variant`` sets one and the same key to a number, and it takes
    2+ values (``scenario.flow.peak_speed_m_s=0.02``): that key, and ``summary`` with it as a
    numeric column in place of the variant; else None."""
    if "variant" not in summary.columns:
        return None
    variants = summary["variant"]
    pairs = [v.split("=", 1) if isinstance(v, str) and "=" in v else None for v in variants]
    if not pairs or any(p is None or "," in p[1] for p in pairs):
        return None
    keys = {key for key, _ in pairs}
    try:
        values = [float(value) for _, value in pairs]
    except ValueError:
        return None
    if len(keys) != 1 or len(set(values)) < 2:
        return None
    (key,) = keys
    return key, summary.drop(columns="variant").assign(**{key: values})


def episode_key(job: str, agent: str, seed: int) -> str:
    """The key of an episode's scene and trajectories: ``"<job>/<agent>/<seed>"``."""
    return f"{job}/{agent}/{int(seed)}"


def episode_runs(episodes: pd.DataFrame) -> pd.DataFrame:
    """One row per episode: the condition keys, ``job``, ``agent``, ``seed``, its ``key`` and
    ``reached``, the robots' arrival flags in robot order (all True without that column)."""
    if "job" not in episodes.columns:
        raise KeyError("the episode frame needs a 'job' column (the condition id of each row)")
    by = [*condition_keys(episodes), "job", "agent", "seed"]
    rows = []
    ordered = episodes.sort_values("robot", kind="stable")
    for values, group in ordered.groupby(by, dropna=False, sort=True):
        row = dict(zip(by, values, strict=True))
        row["key"] = episode_key(row["job"], row["agent"], row["seed"])
        flags = group["reached"] if "reached" in group else [True] * len(group)
        row["reached"] = tuple(bool(flag) for flag in flags)
        rows.append(row)
    return pd.DataFrame(rows, columns=[*by, "key", "reached"])


def _conditions(frame: pd.DataFrame) -> Iterator[tuple[str, pd.DataFrame]]:
    """``frame``'s conditions in sorted order, each with its label, which names the scenario
    and only the keys that vary across ``frame`` (a key held fixed would only lengthen it)."""
    keys = condition_keys(frame)
    if not keys:
        yield condition_label([], []), frame
        return
    shown = [k for k in keys if k == "scenario" or frame[k].nunique(dropna=False) > 1]
    for values, group in frame.groupby(keys, dropna=False, sort=True):
        named = [v for k, v in zip(keys, values, strict=True) if k in shown]
        yield condition_label(shown, named), group


def _bars(ax: Axes, summary: pd.DataFrame, metric: str, reference: str | None = None) -> None:
    """Grouped bars of ``<metric>_mean`` per condition and agent with CI error bars, after a
    hatched bar of the condition's ``<reference>_mean`` when that column is there."""
    agents = agent_order(summary["agent"].unique())
    colours = agent_colours(agents)
    conditions = list(_conditions(summary))
    with_ref = reference is not None and f"{reference}_mean" in summary.columns
    slots = len(agents) + with_ref
    width = 0.8 / slots
    for i, (_, group) in enumerate(conditions):
        x0 = i - 0.4 + width / 2
        if with_ref:
            ref = group[f"{reference}_mean"].mean()
            ax.bar(x0, ref, width, fc="white", ec="black", hatch="///", lw=0.6)
        for j, agent in enumerate(agents, start=with_ref):
            row = group[group["agent"] == agent]
            if row.empty:
                continue
            mean = row[f"{metric}_mean"].iloc[0]
            low, high = row[f"{metric}_ci_low"].iloc[0], row[f"{metric}_ci_high"].iloc[0]
            yerr = np.clip([[mean - low], [high - mean]], 0.0, None)
            ax.bar(
                x0 + j * width,
                mean,
                width,
                color=colours[agent],
                yerr=yerr,
                error_kw={"lw": 0.8, "capsize": 2},
            )
            if math.isnan(mean):
                ax.text(
                    x0 + j * width,
                    0,
                    " none arrived",
                    rotation=90,
                    ha="center",
                    va="bottom",
                    fontsize=5.5,
                    color="0.3",
                )
    labels = [label for label, _ in conditions]
    if len(labels) > 4:  # too many to sit side by side: slanted, each ending under its group
        ax.set_xticks(range(len(labels)), labels, rotation=35, ha="right", fontsize=6)
    else:
        width_in = PAGE_WIDTH_IN / max(len(labels), 1) - 0.2
        ax.set_xticks(range(len(labels)), [wrapped(label, width_in, 7) for label in labels])
    ax.set_xlim(-0.5, len(conditions) - 0.5)


def path_time_figure(summary: pd.DataFrame) -> Figure:
    """Path length (with the straight line) and time to target, mean and 95 % CI (Fig. 16-17)."""
    fig = Figure(figsize=(PAGE_WIDTH_IN, 4.2), layout="constrained")
    top, bottom = fig.subplots(2, 1, sharex=True)
    _bars(top, summary, "path_length_m", reference="straight_line_m")
    _bars(bottom, summary, "time_s")
    top.set_ylabel("path length (m)")
    bottom.set_ylabel("time to target (s)")
    agents = agent_order(summary["agent"].unique())
    colours = agent_colours(agents)
    handles = [Patch(color=colours[a], label=a) for a in agents]
    if "straight_line_m_mean" in summary.columns:
        handles.insert(0, Patch(fc="white", ec="black", hatch="///", label="straight line"))
    fig.legend(
        handles=handles,
        loc="outside upper center",
        ncols=len(handles),
        title="mean over the robots that arrived, with its 95 % CI",
    )
    return fig


def cross_track_band(
    series: Sequence[tuple[np.ndarray, np.ndarray]], step_s: float = GRID_STEP_S
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Time grid, mean and ``BAND`` percentiles over ``(t_s, error_m)`` series.

    Each series is shifted to start at 0 and sampled on a common grid up to the longest one;
    a robot whose episode ended earlier (it arrived, or was cut off) holds its last value, the
    distance at which it parked, so every robot counts at every time and the mean does not jump
    when the quick ones leave.
    """
    end_s = max(t[-1] - t[0] for t, _ in series)
    grid = np.linspace(0.0, end_s, round(end_s / step_s) + 1)
    values = np.stack([np.interp(grid, t - t[0], error) for t, error in series])
    low, high = np.percentile(values, BAND, axis=0)
    return grid, values.mean(axis=0), low, high


def _series(runs: pd.DataFrame, data: dict) -> dict[str, list[tuple[np.ndarray, np.ndarray]]]:
    """Per agent, every robot-episode's (time, cross-track error) to its own start-target line."""
    out: dict[str, list] = {}
    for run in runs[runs["key"].isin(data)].itertuples(index=False):
        scene, trajectories = data[run.key]
        for i, traj in enumerate(trajectories):
            error = cross_track_series(traj, scene.starts[i], scene.targets[i])
            out.setdefault(run.agent, []).append((traj.t_s, error))
    return out


def cross_track_figure(runs: pd.DataFrame, data: dict) -> Figure | None:
    """Cross-track error over time, one panel per condition, mean and 10-90 % band per agent."""
    panels = [(label, _series(group, data)) for label, group in _conditions(runs)]
    panels = [(label, series) for label, series in panels if series]
    if not panels:
        return None
    ncols = min(len(panels), 3)
    nrows = math.ceil(len(panels) / ncols)
    fig = Figure(figsize=(PAGE_WIDTH_IN, 0.6 + 2.0 * nrows), layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False).ravel()
    agents = agent_order(runs["agent"].unique())
    colours = agent_colours(agents)
    for ax, (label, series) in zip(axes, panels, strict=False):
        for agent in agent_order(list(series)):
            t, mean, low, high = cross_track_band(series[agent])
            ax.fill_between(t, low, high, color=colours[agent], alpha=0.2, lw=0)
            ax.plot(t, mean, color=colours[agent])
        ax.set_title(label)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("cross-track error (m)")
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
    for ax in axes[len(panels) :]:
        ax.set_visible(False)
    handles = [Line2D([], [], color=colours[a], label=f"{a}: mean") for a in agents]
    handles.append(Patch(color="0.6", alpha=0.4, label=f"{BAND[0]}-{BAND[1]} % of robots"))
    fig.legend(handles=handles, loc="outside upper center", ncols=min(len(handles), 4))
    return fig


def _sweep_line(ax: Axes, rows: pd.DataFrame, key: str, column: str, colour, dx: float) -> None:
    """One agent's ``<column>`` against ``key``, with its CI as error bars, shifted by ``dx``."""
    rows = rows.sort_values(key)
    mean = rows[f"{column}_rate" if f"{column}_rate" in rows else f"{column}_mean"]
    yerr = np.clip([mean - rows[f"{column}_ci_low"], rows[f"{column}_ci_high"] - mean], 0, None)
    ax.errorbar(
        rows[key] + dx,
        mean,
        yerr=yerr,
        color=colour,
        marker="o",
        ms=3.5,
        capsize=2,
        lw=1.0,
        elinewidth=0.8,
    )


def sweep_figure(summary: pd.DataFrame, key: str) -> Figure | None:
    """Success rate and path ratio against ``key``, one line per agent, one row of panels per
    combination of the other condition keys that vary; None unless ``key`` takes 2+ values."""
    if key not in summary.columns:
        return None
    swept = summary.dropna(subset=[key])
    others = [k for k in condition_keys(swept) if k != key and swept[k].nunique() > 1]
    groups = list(swept.groupby(others, dropna=False, sort=True)) if others else [((), swept)]
    groups = [(values, group) for values, group in groups if group[key].nunique() > 1]
    if not groups:
        return None
    agents = agent_order(summary["agent"].unique())
    colours = agent_colours(agents)
    span = np.ptp(swept[key].to_numpy(dtype=float))
    fig = Figure(figsize=(PAGE_WIDTH_IN, 0.6 + 2.2 * len(groups)), layout="constrained")
    axes = fig.subplots(len(groups), 2, squeeze=False)
    for (values, group), (left, right) in zip(groups, axes, strict=True):
        for j, agent in enumerate(agents):
            rows = group[group["agent"] == agent]
            dx = (j - (len(agents) - 1) / 2) * 0.025 * span  # keep the CIs apart
            _sweep_line(left, rows, key, "success", colours[agent], dx)
            _sweep_line(right, rows, key, "path_ratio", colours[agent], dx)
        title = condition_label(others, values if others else [])
        left.set_title(title if others else "")
        right.axhline(1.0, color="0.5", ls=":", lw=0.8)
        left.set_ylim(-0.03, 1.03)
        left.set_ylabel("success rate (fraction)")
        right.set_ylabel("path length / straight line (m/m)")
        for ax in (left, right):
            ax.set_xlabel(SWEPT.get(key, key))
            ax.set_xticks(sorted(group[key].unique()))
    handles = [Line2D([], [], color=colours[a], marker="o", ms=3.5, label=a) for a in agents]
    fig.legend(
        handles=handles,
        loc="outside upper center",
        ncols=len(handles),
        title="95 % CIs: success Wilson; path ratio bootstrap, over robots that arrived",
    )
    return fig


def _slug(text: str) -> str:
    """``text`` as a file-name part LaTeX can include: ``.`` as ``p``, other runs of characters
    than ``[A-Za-z0-9-]`` as ``_`` (``obstacle_speed=0.1`` -> ``obstacle_speed_0p1``)."""
    return re.sub(r"[^A-Za-z0-9-]+", "_", text.replace(".", "p")).strip("_") or "all"


def save(fig: Figure, stem: Path) -> list[Path]:
    """Write ``fig`` as ``<stem>.png`` and ``<stem>.pdf`` without timestamps; their paths."""
    png, pdf = stem.parent / f"{stem.name}.png", stem.parent / f"{stem.name}.pdf"
    fig.savefig(png, format="png", metadata=PNG_METADATA)
    fig.savefig(pdf, format="pdf", metadata=PDF_METADATA)
    return [png, pdf]


def make_figures(
    folder: Path,
    episodes: pd.DataFrame,
    summary: pd.DataFrame,
    scenes_and_trajectories: dict[str, tuple[Geometry, list[Trajectory]]],
    map_all: Callable[[Callable[[Any], list[Path]], Sequence[Any]], Iterable[list[Path]]] = map,
) -> list[Path]:
    """Write the sweep's figures into ``folder/figures/`` as PNG and PDF; the paths written.

    ``episodes`` is the episode frame with a ``job`` column (each row's condition id),
    ``summary`` is ``tables.summary(episodes)``, and ``scenes_and_trajectories`` maps
    ``episode_key(job, agent, seed)`` to an episode's scene and trajectories (as
    ``episode.load_episodes`` reads them). Episodes without an entry are left out of the
    trajectory and cross-track figures; a condition with none gets no trajectory figure.
    Each figure is drawn and saved by ``map_all(draw_one, tasks)``: by default one after the
    other here; the sweep passes a map over forked workers. The files are the same bytes
    either way.
    """
    out = Path(folder) / "figures"
    out.mkdir(parents=True, exist_ok=True)
    runs = episode_runs(episodes)
    data = scenes_and_trajectories
    tasks: list[tuple[str, Callable[..., Figure | None], tuple]] = []
    for label, group in _conditions(runs):
        own = {key: data[key] for key in group["key"] if key in data}
        tasks.append((f"trajectories_{_slug(label)}", trajectory_figure, (label, group, own)))
    tasks.append(("path_time", path_time_figure, (summary,)))
    tasks.append(("cross_track", cross_track_figure, (runs, data)))
    tasks += [(f"sweep_{key}", sweep_figure, (summary, key)) for key in SWEPT]
    variant = swept_variant(summary)
    if variant is not None:
        key, by_key = variant
        tasks.append((f"sweep_{_slug(key.rsplit('.', 1)[-1])}", sweep_figure, (by_key, key)))
    written = map_all(lambda task: draw(out / task[0], task[1], task[2]), tasks)
    return [path for paths in written for path in paths]


def draw(stem: Path, build: Callable[..., Figure | None], args: tuple) -> list[Path]:
    """Build one figure, ``build(*args)``, in the sweep's style and ``save`` it at ``stem``;
    the paths written (none when the figure has nothing to show)."""
    with mpl.rc_context(STYLE):
        fig = build(*args)
        return [] if fig is None else save(fig, stem)
