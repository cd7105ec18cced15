"""Inspect the fuzzy planner: control surfaces like the paper's Fig. 6, and the table's error.

    python -m agents.fuzzy --plot surfaces.png          # theta and S_a over (d, alpha)
    python -m agents.fuzzy --plot right.png --side right --vz stop
    python -m agents.fuzzy --table-error                # response table vs exact, every variant

The plot has one row per rule table and, per combine mode, a theta and an S_a surface over
the obstacle distance d (cm) and the target bearing alpha (deg), in the paper's convention
(negative = left), with the obstacle on one side only: the other sonar reads its 0.8 m maximum.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

from agents.fuzzy.inference import CM_PER_M, infer
from agents.fuzzy.rulebase import (
    ALPHA_HI,
    ALPHA_LO,
    COMBINE_MODES,
    D_HI,
    D_LO,
    RuleBase,
    table_names,
)
from agents.fuzzy.table import ResponseTable, table_error
from sandbox.config.rules import ConfigError


def plot_surfaces(path: str, side: str = "left", vz: str = "VS") -> None:
    """Save theta and S_a surfaces for every table and combine mode to ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tables = table_names()
    fig = plt.figure(figsize=(4.2 * 2 * len(COMBINE_MODES), 3.6 * len(tables)))
    for row, table in enumerate(tables):
        for col, combine in enumerate(COMBINE_MODES):
            rules = RuleBase.from_yaml(table, combine, vz)
            b = rules.bounds
            d_cm, alpha_deg = np.meshgrid(
                np.linspace(b[D_LO], b[D_HI], 81), np.linspace(b[ALPHA_LO], b[ALPHA_HI], 91)
            )
            clear_m = np.full(d_cm.shape, b[D_HI] / CM_PER_M)
            near_m = d_cm / CM_PER_M
            left, right = (near_m, clear_m) if side == "left" else (clear_m, near_m)
            theta_rad, step = infer(left, right, -np.radians(alpha_deg), rules)
            surfaces = (("theta (deg, - = left)", -np.degrees(theta_rad)), ("S_a", step))
            for k, (label, z) in enumerate(surfaces):
                index = (row * len(COMBINE_MODES) + col) * 2 + k + 1
                ax = fig.add_subplot(len(tables), 2 * len(COMBINE_MODES), index, projection="3d")
                ax.plot_surface(d_cm, alpha_deg, z, cmap="viridis", linewidth=0)
                ax.set(xlabel="d (cm)", ylabel="alpha (deg)", zlabel=label)
                ax.set_title(f"{table} / {combine}", fontsize=9)
    fig.suptitle(f"Obstacle on the {side}; paper convention (negative = left); VZ read as {vz}")
    fig.tight_layout()
    fig.savefig(path, dpi=72)


def plot_path_problem(path: Path) -> str | None:
    """Why the figure cannot be written to ``path`` (no such folder, a format matplotlib does
    not write), or None: checked before the surfaces are computed."""
    from matplotlib.figure import Figure

    formats = Figure().canvas.get_supported_filetypes()
    if path.suffix and path.suffix[1:].lower() not in formats:
        return f"matplotlib writes no {path.suffix!r} files; give one of {sorted(formats)}"
    folder = path.parent
    if not folder.is_dir() or not os.access(folder, os.W_OK):
        return f"the folder {str(folder)!r} does not exist or cannot be written"
    return None


def print_table_errors(vz: str = "VS", n_random: int = 100_000) -> None:
    """Max error of the response table against exact inference, every table and combine mode."""
    print(
        f"{'table':>9} {'combine':>13} {'grid d x alpha':>16} {'max |d theta| deg':>18} "
        f"{'max |d S_a|':>12} {'build s':>8}"
    )
    for table in table_names():
        for combine in COMBINE_MODES:
            rules = RuleBase.from_yaml(table, combine, vz)
            grids = [None] if combine == "all_rules" else [None, 1.0]  # default, then 1 cm
            for d_step_cm in grids:
                start = time.perf_counter()
                tab = ResponseTable.build(rules, d_step_cm)
                built_s = time.perf_counter() - start
                theta_err, step_err = table_error(tab, n_random)
                d, a = tab.d_grid_cm, tab.alpha_grid_deg
                grid = f"{d[1] - d[0]:g} cm x {a[1] - a[0]:g} deg"
                print(
                    f"{table:>9} {combine:>13} {grid:>16} {theta_err:>18.3f} {step_err:>12.4f} "
                    f"{built_s:>8.2f}"
                )


def main() -> None:
    parser = argparse.ArgumentParser(
        prog="python -m agents.fuzzy", description=__doc__.split("\n")[0]
    )
    parser.add_argument("--plot", metavar="PNG", help="save the control surfaces to this file")
    parser.add_argument("--side", choices=("left", "right"), default="left", help="obstacle side")
    parser.add_argument("--vz", default="VS", help="read the printed VZ as this S_a set, or 'stop'")
    parser.add_argument("--table-error", action="store_true", help="response table vs exact")
    args = parser.parse_args()
    if not (args.plot or args.table_error):
        parser.error("nothing to do: give --plot PNG and/or --table-error")
    try:
        RuleBase.from_yaml(vz=args.vz)
    except ConfigError as error:
        parser.error(str(error))
    problem = args.plot and plot_path_problem(Path(args.plot))
    if problem:
        parser.error(f"--plot {args.plot}: {problem}")
    if args.plot:
        plot_surfaces(args.plot, args.side, args.vz)
        print(f"wrote {args.plot}")
    if args.table_error:
        print_table_errors(args.vz)


if __name__ == "__main__":
    main()
