"""The trajectory figure: a condition's tank, obstacles, movers and every agent's paths, as the
paper's Fig. 8-10 draw them."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch, Polygon, Rectangle

from experiments.analysis.episode import Geometry
from experiments.analysis.figure_style import (
    COLUMN_WIDTH_IN,
    MOVER,
    OBSTACLE,
    TANK,
    agent_colours,
    agent_order,
    value_text,
    wrapped,
)
from experiments.analysis.metrics import wrap_angle

LAYOUT_TOLERANCE_M = 0.05
"""Scenes whose geometry differs by at most this (m) have the same layout: the paper scenarios'
per-seed start jitter (2 cm) and mover delay do not make a new layout."""

OVERLAY_ALPHA = 0.35  # one seed's path among all seeds of a fixed layout


def same_layout(scenes: Sequence[Geometry], tol_m: float = LAYOUT_TOLERANCE_M) -> bool:
    """Whether all ``scenes`` have one layout: tank, obstacles, starts, targets and the movers'
    first positions agree within ``tol_m`` (mover timing is free)."""

    def geometry(scene: Geometry) -> list[np.ndarray]:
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


def _draw_scene(ax: Axes, scene: Geometry) -> None:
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
    fig.legend(handles=handles, loc="outside lower center", ncols=3)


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
    first = value_text(runs["seed"].iloc[0])
    title = f"{label}: {seeds} seeds overlaid" if seeds > 1 else f"{label}: seed {first}"
    ax.set_title(wrapped(title, COLUMN_WIDTH_IN - 0.3))
    _scene_legend(fig, colours, agents, movers=len(scene.movers) > 0)
    return fig
