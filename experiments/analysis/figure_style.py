"""What every figure of a sweep shares: colours per agent, type sizes, condition labels."""

from __future__ import annotations

import textwrap
from collections.abc import Sequence

import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.text import Text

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

TANK, OBSTACLE, MOVER = "#263340", "#B8AC98", "#5A5C66"


def agent_order(labels: Sequence[str]) -> list[str]:
    """Agent labels in legend order: those of ``AGENT_COLOURS`` first, then the rest sorted."""
    known = [label for label in AGENT_COLOURS if label in set(labels)]
    return known + sorted(set(labels) - set(AGENT_COLOURS))


def agent_colours(labels: Sequence[str]) -> dict[str, str]:
    """A colour per agent label: ``AGENT_COLOURS``, then ``OTHER_COLOURS`` in sorted order."""
    others = sorted(set(labels) - set(AGENT_COLOURS))
    extra = {label: OTHER_COLOURS[i % len(OTHER_COLOURS)] for i, label in enumerate(others)}
    return {**AGENT_COLOURS, **extra}


def value_text(value: object) -> str:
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
        "reading": "reading {}",
    }
    parts = [
        words.get(key, key + "={}").format(value_text(value))
        for key, value in zip(keys, values, strict=True)
        if not pd.isna(value)
    ]
    return ", ".join(parts) or "all episodes"


def wrapped(text: str, width_in: float, size_pt: float = 8.0) -> str:
    """``text`` broken into lines that fit ``width_in`` inches at ``size_pt`` (a character of
    DejaVu Sans is about 0.6 em wide on average)."""
    chars = max(10, int(width_in * 72 / (0.6 * size_pt)))
    return "\n".join(textwrap.wrap(text, chars)) or text


def texts_outside(fig: Figure, tolerance_px: float = 1.0) -> list[str]:
    """The visible, non-empty texts of ``fig`` (titles, labels, ticks, legends) that do not lie
    wholly inside it once drawn, as the file would show them."""
    canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    box = fig.bbox
    undrawn = {id(label) for label in _tick_labels_off_view(fig)}
    outside = []
    for text in fig.findobj(Text):
        if id(text) in undrawn or not text.get_visible() or not text.get_text().strip():
            continue
        extent = text.get_window_extent(renderer)
        if (
            extent.x0 < box.x0 - tolerance_px
            or extent.y0 < box.y0 - tolerance_px
            or extent.x1 > box.x1 + tolerance_px
            or extent.y1 > box.y1 + tolerance_px
        ):
            outside.append(text.get_text())
    return outside


def _tick_labels_off_view(fig: Figure) -> list[Text]:
    """Tick labels whose tick lies beyond its axis's view limits: kept as artists, never drawn."""
    labels = []
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            low, high = sorted(axis.get_view_interval())
            for tick in [*axis.get_major_ticks(), *axis.get_minor_ticks()]:
                if not low - 1e-9 <= tick.get_loc() <= high + 1e-9:
                    labels += [tick.label1, tick.label2]
    return labels
