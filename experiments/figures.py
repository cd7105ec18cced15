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
from collections.abc import Iterator, Sequence
from pathlib import Path

import matplotlib as mpl
import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch, Polygon, Rectangle

from experiments.episode import Scene
from experiments.metrics import Trajectory, cross_track_series, wrap_angle
from experiments.tables import condition_keys

AGENT_COLOURS = {
    "fuzzy": "#0072B2",  # blue (Okabe-Ito palette: safe for colour-blind readers and in grey)
    "basic": "#D55E00",  # vermillion
    "apf": "#009E73",  # bluish green
    "random": "#8C8C8C",  # grey: the floor, not a contender
}
OTHER_COLOURS = ("#CC79A7", "#E69F00", "#56B4E9", "#000000", "#F0E442")
"""Colours of further agent labels (e.g. rule-table variants), in sorted-label order."""

COLUMN_WIDTH_IN = 3.5  # one journal column
PAGE_WIDTH_IN = 7.0  # both columns
STYLE = {
    "font.size": 8,
    "axes.titlesize": 8,
    "axes.labelsize": 8,
    "legend.fontsize": 7,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "lines.linewidth": 1.2,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.frameon": False,
    "pdf.fonttype": 42,  # TrueType in the PDF, which journals accept and editors can edit
    "savefig.dpi": 300,
}
"""rcParams of every figure: 7-8 pt type at the printed size."""

PNG_METADATA = {"Software": None}
PDF_METADATA = {"CreationDate": None, "Creator": None, "Producer": None}

LAYOUT_TOLERANCE_M = 0.05
"""Scenes whose geometry differs by at most this (m) have the same layout: the paper scenarios'
per-seed start jitter (2 cm) and mover delay do not make a new layout."""

OVERLAY_ALPHA = 0.35  # one seed's path among all seeds of a fixed layout
GRID_STEP_S = 0.1  # time step of the common grid of the cross-track figure (control period)
BAND = (10, 90)  # percentiles of the cross-track band
SWEPT = {"obstacles": "static obstacles (count)", "obstacle_speed": "obstacle speed (m/s)"}
"""Keys that get a sweep figure, with their axis labels."""

TANK, OBSTACLE, MOVER = "#263340", "#B8AC98", "#5A5C66"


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


def agent_order(labels: Sequence[str]) -> list[str]:
    """Agent labels in legend order: those of ``AGENT_COLOURS`` first, then the rest sorted."""
    known = [label for label in AGENT_COLOURS if label in set(labels)]
    return known + sorted(set(labels) - set(AGENT_COLOURS))


def agent_colours(labels: Sequence[str]) -> dict[str, str]:
    """A colour per agent label: ``AGENT_COLOURS``, then ``OTHER_COLOURS`` in sorted order."""
    others = sorted(set(labels) - set(AGENT_COLOURS))
    extra = {label: OTHER_COLOURS[i % len(OTHER_COLOURS)] for i, label in enumerate(others)}
    return {**AGENT_COLOURS, **extra}


def _value(value: object) -> str:
    """A condition value as text: whole floats without their ``.0``."""
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value)


def condition_label(keys: Sequence[str], values: Sequence) -> str:
    """``"random, 20 obstacles, 0.2 m/s"``: a condition's keys in words, NaN keys left out."""
    words = {
        "scenario": "{}",
        "obstacles": "{} obstacles",
        "obstacle_speed": "{} m/s",
        "robots": "{} robots",
    }
    parts = [
        words.get(key, key + "={}").format(_value(value))
        for key, value in zip(keys, values, strict=True)
        if not pd.isna(value)
    ]
    return ", ".join(parts) or "all episodes"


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


def same_layout(scenes: Sequence[Scene], tol_m: float = LAYOUT_TOLERANCE_M) -> bool:
    """Whether all ``scenes`` have one layout: tank, obstacles, starts, targets and the movers'
    first positions agree within ``tol_m`` (mover timing is free)."""

    def geometry(scene: Scene) -> list[np.ndarray]:
        return [
            scene.bounds,
            scene.circles,
            scene.boxes,
            scene.starts,
            scene.targets,
            scene.movers[:, :1],
            scene.mover_radius,
        ]

    first = geometry(scenes[0])
    return all(
        a.shape == b.shape and np.allclose(a, b, rtol=0.0, atol=tol_m)
        for scene in scenes[1:]
        for a, b in zip(first, geometry(scene), strict=True)
    )


def _merged(s: np.ndarray, t: np.ndarray, p: np.ndarray, q: np.ndarray, tol_m: float):
    """Segment s-t extended to cover p-q if both lie on one line and overlap, else None."""
    u = (t - s) / np.hypot(*(t - s))
    off_line = [abs(u[0] * (x - s)[1] - u[1] * (x - s)[0]) for x in (p, q)]
    lo, hi = sorted([float(u @ (p - s)), float(u @ (q - s))])
    if max(off_line) > tol_m or lo > np.hypot(*(t - s)) + tol_m or hi < -tol_m:
        return None
    return s + min(lo, 0.0) * u, s + max(hi, float(u @ (t - s))) * u


def track_segments(track: np.ndarray, tol_m: float = 0.005) -> list[tuple[np.ndarray, ...]]:
    """A piecewise-straight track (T, 2) as straight segments that each cover its path once.

    A shuttle or a loop passes the same line many times; drawn as one dashed polyline its
    passes' dashes fall out of step and the line looks solid. Halts are dropped, the track is
    cut where its direction turns, and collinear overlapping pieces are merged.
    """
    moving = np.r_[True, np.hypot(*np.diff(track, axis=0).T) > 1e-9]
    points = track[moving]
    if len(points) < 2:
        return []
    steps = np.diff(points, axis=0)
    turns = np.abs(wrap_angle(np.diff(np.arctan2(steps[:, 1], steps[:, 0])))) > 1e-3
    ends = np.r_[0, np.flatnonzero(turns) + 1, len(points) - 1]
    segments: list[tuple[np.ndarray, ...]] = []
    for p, q in zip(points[ends[:-1]], points[ends[1:]], strict=True):
        for k, (s, t) in enumerate(segments):
            if (merged := _merged(s, t, p, q, tol_m)) is not None:
                segments[k] = merged
                break
        else:
            segments.append((p, q))
    return segments


def _draw_mover(ax: Axes, track: np.ndarray, radius_m: float) -> None:
    """A mover's track dashed, its hull at the start, an arrow from there the way it first went."""
    for segment in track_segments(track):
        ax.plot(*np.transpose(segment), ls=(0, (4, 2)), lw=0.9, color=MOVER, zorder=2)
    ax.add_patch(Circle(track[0], radius_m, fc="none", ec=MOVER, lw=0.9, hatch="////"))
    away = np.flatnonzero(np.hypot(*(track - track[0]).T) >= 2 * radius_m)
    if away.size:
        ax.annotate(
            "",
            track[away[0]],
            track[0],
            zorder=4,
            arrowprops={"arrowstyle": "-|>", "color": MOVER, "lw": 1.2},
        )


def _draw_scene(ax: Axes, scene: Scene) -> None:
    """Tank outline, obstacles, movers (dashed track, hull at its start), starts and targets."""
    xmin, ymin, xmax, ymax = scene.bounds
    ax.add_patch(Rectangle((xmin, ymin), xmax - xmin, ymax - ymin, fill=False, lw=1.5, ec=TANK))
    for x, y, r in scene.circles:
        ax.add_patch(Circle((x, y), r, fc=OBSTACLE, ec="#6E6454", lw=0.6))
    for corners in scene.boxes:
        ax.add_patch(Polygon(corners, closed=True, fc=OBSTACLE, ec="#6E6454", lw=0.6))
    for track, radius in zip(scene.movers, scene.mover_radius, strict=True):
        _draw_mover(ax, track, radius)
    ax.plot(*scene.targets.T, "*", ms=10, mfc="#FFD23F", mec="black", mew=0.6, zorder=5)
    ax.plot(*scene.starts.T, "o", ms=4.5, mfc="white", mec="black", mew=1.0, zorder=6)
    ax.set_xlim(xmin - 0.05, xmax + 0.05)
    ax.set_ylim(ymin - 0.05, ymax + 0.05)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def _draw_paths(ax: Axes, trajectories, reached, colour: str, alpha: float = 1.0) -> None:
    """The robots' paths, each ending in a cross where a robot did not reach its target."""
    for traj, arrived in zip(trajectories, reached, strict=True):
        ax.plot(traj.x_m, traj.y_m, color=colour, alpha=alpha, lw=1.0, zorder=3)
        if not arrived:
            ax.plot(traj.x_m[-1], traj.y_m[-1], "x", color=colour, alpha=alpha, ms=4, zorder=4)


def _scene_legend(fig: Figure, colours: dict[str, str], agents: Sequence[str], movers: bool):
    """Agents' colours and the markers of start, target, not arrived and mover, below the axes."""
    handles = [Line2D([], [], color=colours[a], label=a) for a in agents]
    handles += [
        Line2D([], [], ls="", marker="o", mfc="white", mec="black", label="start"),
        Line2D([], [], ls="", marker="*", ms=8, mfc="#FFD23F", mec="black", label="target"),
        Line2D([], [], ls="", marker="x", color="black", label="not arrived"),
    ]
    if movers:
        handles.append(Patch(fc="none", ec=MOVER, hatch="////", label="moving obstacle"))
    fig.legend(handles=handles, loc="outside lower center", ncols=4)


def trajectory_figure(label: str, runs: pd.DataFrame, data: dict) -> Figure | None:
    """Paths of one condition's episodes (``runs`` rows with a key in ``data``); None if none.

    A fixed layout (``same_layout``) shows every seed's paths faintly; otherwise the scene of
    the first seed and the paths of that seed. Mover tracks are the longest episode's.
    """
    runs = runs[runs["key"].isin(data)]
    if runs.empty:
        return None
    fixed = same_layout([data[key][0] for key in runs["key"]])
    if not fixed:
        runs = runs[runs["seed"] == runs["seed"].min()]
    scene = max((data[key][0] for key in runs["key"]), key=lambda s: s.movers.shape[1])
    xmin, ymin, xmax, ymax = scene.bounds
    height_in = (COLUMN_WIDTH_IN - 0.5) * (ymax - ymin) / (xmax - xmin) + 1.1
    fig = Figure(figsize=(COLUMN_WIDTH_IN, height_in), layout="constrained")
    ax = fig.add_subplot()
    _draw_scene(ax, scene)
    agents = agent_order(runs["agent"].unique())
    colours = agent_colours(agents)
    seeds = runs["seed"].nunique()
    alpha = OVERLAY_ALPHA if seeds > 1 else 1.0
    for run in runs.itertuples(index=False):
        _draw_paths(ax, data[run.key][1], run.reached, colours[run.agent], alpha)
    first = _value(runs["seed"].iloc[0])
    ax.set_title(f"{label}: {seeds} seeds overlaid" if seeds > 1 else f"{label}: seed {first}")
    _scene_legend(fig, colours, agents, movers=len(scene.movers) > 0)
    return fig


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
    ax.set_xticks(range(len(conditions)), [label for label, _ in conditions])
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
    handles = [Line2D([], [], color=colours[a], label=a) for a in agents]
    handles.append(Patch(color="0.6", alpha=0.4, label=f"{BAND[0]}-{BAND[1]} % of robots"))
    fig.legend(handles=handles, loc="outside upper center", ncols=len(handles))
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
    scenes_and_trajectories: dict[str, tuple[Scene, list[Trajectory]]],
) -> list[Path]:
    """Write the sweep's figures into ``folder/figures/`` as PNG and PDF; the paths written.

    ``episodes`` is the episode frame with a ``job`` column (each row's condition id),
    ``summary`` is ``tables.summary(episodes)``, and ``scenes_and_trajectories`` maps
    ``episode_key(job, agent, seed)`` to an episode's scene and trajectories (as
    ``episode.load_episodes`` reads them). Episodes without an entry are left out of the
    trajectory and cross-track figures; a condition with none gets no trajectory figure.
    """
    out = Path(folder) / "figures"
    out.mkdir(parents=True, exist_ok=True)
    runs = episode_runs(episodes)
    data = scenes_and_trajectories
    figures: list[tuple[str, Figure | None]] = []
    with mpl.rc_context(STYLE):
        for label, group in _conditions(runs):
            name = f"trajectories_{_slug(label)}"
            figures.append((name, trajectory_figure(label, group, data)))
        figures.append(("path_time", path_time_figure(summary)))
        figures.append(("cross_track", cross_track_figure(runs, data)))
        figures += [(f"sweep_{key}", sweep_figure(summary, key)) for key in SWEPT]
        return [path for name, fig in figures if fig is not None for path in save(fig, out / name)]
