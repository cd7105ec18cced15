"""The reproduction's report: what the parts of ``experiments.reproduce`` found, set against the
paper's numbers and claims (``conf/paper/numbers.yaml``).

``write`` reads every part's ``summary.csv`` and ``comparison.csv`` (and the Fig. 18 part's
trajectories) and writes, into the reproduction's folder, ``report.md`` and one CSV per table:

- ``claims.csv``: every claim of the paper with a verdict (reproduced, not reproduced,
  infeasible) under each reading of ``conf/reproduce.yaml``'s ``readings``, its statistic, and
  for an infeasible one the physical bound (``BOUNDS``, computed from the robot, sonar and
  scenario configs; the derivations are in ``numbers.yaml``).
- ``ablation.csv``: the paper's row, then one row per reading, per scenario: path, time,
  success and clearance to obstacles of fuzzy and basic, mean with its 95 % CI.
- ``fig18.csv``: the deviation between each seed's simulated and real run (``sim_vs_real``).
- ``robustness.csv``: whether the paper's orderings hold under reading=paper when the start or
  the mover's speed is perturbed.
- ``table3.csv``: success at Table 3's mover speeds.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from experiments.analysis import formats, results, stats
from experiments.analysis.metrics import REACHED_ONLY, trajectory_deviation_m
from sandbox.config.files import load_yaml
from sandbox.config.rules import ConfigError
from sandbox.params import robot_params, sonar_params
from sandbox.scenarios.builders import scenario_config

ALPHA = 0.05
"""Significance level of the orderings, after Holm's adjustment."""

METRICS = {
    "path_length_m": "path (m)",
    "time_s": "time (s)",
    "success": "success",
    "min_clearance_obstacles_m": "clearance (m)",
}
"""The ablation table's metrics, with their headers."""


# --- the paper's numbers and physical bounds ----------------------------------------------


def paper(name: str) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """The paper's numbers (``claims``) and its claims (``statements``), ``conf/paper/<name>``."""
    spec = load_yaml("paper", name)
    numbers, statements = spec.get("claims", []), spec.get("statements", [])
    for entry in numbers:
        if ("value" in entry) == ("at_most" in entry):
            raise ConfigError(f"paper number {entry}: give exactly one of value, at_most")
    for entry in statements:
        if entry.get("kind") not in VERDICTS:
            raise ConfigError(f"paper claim {entry.get('claim')!r}: kind must be one of {VERDICTS}")
        if entry.get("bound") is not None and entry["bound"] not in BOUNDS:
            raise ConfigError(f"paper claim bound={entry['bound']!r}; choose one of {BOUNDS}")
    return numbers, statements


def _hulls_m() -> tuple[float, float]:
    """The robot's hull radius and the front mover's (another SUR hull), m."""
    mover = scenario_config("front")["mover_variants"]["head_on"][0]
    return robot_params().radius_m, float(mover["radius_m"])


def head_on_offset_m() -> float:
    """Least distance between the centres of two hulls that pass without touching (m): the
    smallest cross-track error of a robot that avoids a mover on its start-target line."""
    robot, mover = _hulls_m()
    return robot + mover


def head_on_speed_m_s() -> float:
    """The fastest head-on mover a robot can avoid at all (m/s), v sqrt(1 + (D / L)^2): top
    speed v, sonar range D, L = the two hull radii (derivation in conf/paper/numbers.yaml)."""
    v, reach = robot_params().top_speed_m_s, sonar_params().max_range_m
    return v * math.sqrt(1.0 + (reach / head_on_offset_m()) ** 2)


BOUNDS: dict[str, tuple[Callable[[], float], str]] = {
    "head_on_offset_m": (head_on_offset_m, "m"),
    "head_on_speed_m_s": (head_on_speed_m_s, "m/s"),
}
"""Physical bounds by name: a function and its unit."""


def infeasible(claim: dict[str, Any]) -> str | None:
    """Why ``claim`` cannot hold in any run, from its bound, or None if its bound allows it."""
    if claim.get("bound") is None:
        return None
    bound, unit = BOUNDS[claim["bound"]]
    value = bound()
    if claim["bound"] == "head_on_offset_m" and value > claim["value"]:
        return f"passing needs >= {value:.3g} {unit} off the line, > {claim['value']:g} {unit}"
    speed = claim.get("obstacle_speed")
    if claim["bound"] == "head_on_speed_m_s" and speed is not None and speed > value:
        return f"a head-on mover faster than {value:.3g} {unit} cannot be avoided; {speed:g} asked"
    return None


# --- reading the parts --------------------------------------------------------------------


def _csv(path: Path, common: set[str]) -> pd.DataFrame:
    """A part's table, or an empty frame if the part wrote none; blank text cells stay "", and
    the overrides every part shares (``common``, the user's) are left out of ``variant``, so
    that a part's own variants (a start offset) are all it shows."""
    if not path.is_file():
        return pd.DataFrame()
    frame = pd.read_csv(path)
    for column in ("reading", "variant", "pass_side"):
        if column in frame.columns:
            frame[column] = frame[column].fillna("")
    if "variant" in frame.columns:
        frame["variant"] = [
            ",".join(p for p in v.split(",") if p and p not in common) for v in frame["variant"]
        ]
    return frame


def _rows(frame: pd.DataFrame, **keys: Any) -> pd.DataFrame:
    """The rows of ``frame`` whose columns equal ``keys`` (a None value matches anything)."""
    if frame.empty:
        return frame
    match = np.ones(len(frame), dtype=bool)
    for key, value in keys.items():
        if value is not None:
            match &= (frame[key] == value).to_numpy()
    return frame[match]


def _estimate(row: pd.Series, metric: str) -> tuple[float, float, float, int]:
    """Mean (or rate), CI and sample count of ``metric`` in a summary row."""
    is_rate = f"{metric}_rate" in row.index
    centre = row[f"{metric}_rate" if is_rate else f"{metric}_mean"]
    n = row["n_reached"] if metric in REACHED_ONLY else row["n"]
    return float(centre), float(row[f"{metric}_ci_low"]), float(row[f"{metric}_ci_high"]), int(n)


def _cell(mean: float, low: float, high: float) -> str:
    """``mean [low, high]`` in three significant digits; blank for no data."""
    if math.isnan(mean):
        return ""
    if math.isnan(low):
        return f"{mean:.3g}"
    return f"{mean:.3g} [{low:.3g}, {high:.3g}]"


# --- Fig. 18: the simulated and the real run of each seed -------------------------------------


def sim_vs_real(folder: Path) -> pd.DataFrame:
    """Per reading, scenario, agent and seed: the largest distance between the ideal-sonar,
    still-water run and the noisy-sonar, 0.5 cm/s-current run (``sim_vs_real_dev_m``, paths
    aligned by arc length), its share of the straight line, and the real run's cross-track."""
    episodes, scenes, _ = results.collect(folder)
    if episodes.empty:
        return pd.DataFrame()
    episodes = episodes.assign(reading=episodes["reading"].fillna(""))
    keys = ["reading", "scenario", "agent", "seed"]
    sim = episodes[episodes["noise"] == 0].set_index(keys)
    rows = []
    for real in episodes[episodes["noise"] > 0].itertuples(index=False):
        key = (real.reading, real.scenario, real.agent, real.seed)
        if key not in sim.index:
            continue
        twin = sim.loc[key]
        a = scenes[f"{twin['job']}/{real.agent}/{real.seed}"][1][0].xy_m
        b = scenes[f"{real.job}/{real.agent}/{real.seed}"][1][0].xy_m
        deviation = trajectory_deviation_m(a, b)
        rows.append(
            {
                **dict(zip(keys, key, strict=True)),
                "sim_vs_real_dev_m": deviation,
                "sim_vs_real_share": deviation / real.straight_line_m,
                "same_side": real.pass_side == twin["pass_side"],
                "max_cross_track_m": real.max_cross_track_m,
            }
        )
    return pd.DataFrame(rows)


def fig18_summary(pairs: pd.DataFrame) -> pd.DataFrame:
    """Mean and 95 % CI of the Fig. 18 deviations per reading, scenario and agent, over every
    pair and (``same_side_dev_m``) over the pairs that passed on the same side."""
    if pairs.empty:
        return pd.DataFrame()
    out = []
    for (reading, scenario, agent), group in pairs.groupby(["reading", "scenario", "agent"]):
        same = group[group["same_side"]]
        row = {"reading": reading, "scenario": scenario, "agent": agent, "n": len(group)}
        row["same_side_rate"] = len(same) / len(group)
        for metric, x in (
            ("sim_vs_real_dev_m", group["sim_vs_real_dev_m"]),
            ("sim_vs_real_share", group["sim_vs_real_share"]),
            ("same_side_dev_m", same["sim_vs_real_dev_m"]),
            ("max_cross_track_m", group["max_cross_track_m"]),
        ):
            x = x.to_numpy(dtype=float)
            row[f"{metric}_mean"] = float(x.mean()) if x.size else math.nan
            row[f"{metric}_ci_low"], row[f"{metric}_ci_high"] = stats.bootstrap_ci(x)
        out.append(row)
    return pd.DataFrame(out)


def fig18_table(summary: pd.DataFrame) -> pd.DataFrame:
    """The Fig. 18 summary as text cells, mean [95 % CI]."""
    if summary.empty:
        return summary
    out = summary[["reading", "scenario", "agent", "n"]].copy()
    out["same side"] = summary["same_side_rate"].map(lambda r: f"{r:.0%}")
    for metric, header in (
        ("sim_vs_real_dev_m", "sim-real deviation (m)"),
        ("sim_vs_real_share", "share of the line"),
        ("same_side_dev_m", "deviation, same side (m)"),
        ("max_cross_track_m", "max cross-track, real (m)"),
    ):
        cells = zip(*(summary[f"{metric}_{k}"] for k in ("mean", "ci_low", "ci_high")), strict=True)
        out[header] = [_cell(*c) for c in cells]
    return out


# --- the claims -------------------------------------------------------------------------------


def _ordering(claim, comparison: pd.DataFrame, reading: str) -> dict[str, Any] | None:
    """The fuzzy-against-basic comparison row of an ordering claim under ``reading``."""
    rows = _rows(
        comparison, scenario=claim["scenario"], reading=reading, agent="basic",
        metric=claim["metric"], reference="fuzzy", variant="",
    )  # fmt: skip
    return None if rows.empty else rows.iloc[0].to_dict()


def _verdict_ordering(claim, row: dict[str, Any] | None, p_holm: float) -> tuple[str, str]:
    if row is None:
        return "no data", ""
    fuzzy, basic = row["reference_mean"], row["agent_mean"]
    lower = fuzzy < basic if claim.get("better", "lower") == "lower" else fuzzy > basic
    verdict = "reproduced" if lower and p_holm < ALPHA else "not reproduced"
    statistic = (
        f"fuzzy {fuzzy:.3g} vs basic {basic:.3g}; p_Holm = {p_holm:.2g}; "
        f"A(basic > fuzzy) = {row['vd_a']:.2f}"
    )
    return verdict, statistic


def _verdict_value(claim, row: pd.Series | None) -> tuple[str, str]:
    """Verdict and statistic of a within, at_most or rate claim from a summary-like row."""
    if row is None:
        return "no data", ""
    mean, low, high, n = _estimate(row, claim["metric"])
    if math.isnan(mean):
        return "not reproduced", f"n = {n}: none to measure"
    value, kind = claim["value"], claim["kind"]
    if kind == "within":
        tol = claim["tolerance"] * value
        ok = value - tol <= low and high <= value + tol
        return _word(ok), f"{_cell(mean, low, high)} ({(mean - value) / value:+.1%}), n = {n}"
    if kind == "at_most":
        return _word(high <= value), f"{_cell(mean, low, high)}, n = {n}"
    slack = 1e-9  # a Wilson CI of 30/30 ends at 1 - 1e-16, not at 1
    ok = low - slack <= value <= high + slack
    return _word(ok), f"{round(mean * n)}/{n} (Wilson {low:.2f}-{high:.2f})"


def _word(ok: bool) -> str:
    return "reproduced" if ok else "not reproduced"


VERDICTS = ("ordering", "within", "at_most", "rate")


def _source_row(claim, reading: str, data: dict[str, pd.DataFrame]) -> pd.Series | None:
    """The summary row a value claim is measured in, under ``reading``."""
    if claim["metric"].startswith("sim_vs_real"):
        frame = data["fig18"]
        rows = _rows(frame, reading=reading, scenario=claim["scenario"], agent=claim["agent"])
    else:
        part = claim.get("part") or ("fields" if claim["scenario"] == "random" else "ablation")
        frame = data[part]
        rows = _rows(
            frame, reading=reading, scenario=claim["scenario"], agent=claim["agent"],
            obstacles=claim.get("obstacles"), obstacle_speed=claim.get("obstacle_speed"),
        )  # fmt: skip
        if "variant" in rows.columns:
            rows = rows[rows["variant"] == ""]
    return None if rows.empty else rows.iloc[0]


def claims_table(
    statements: list[dict[str, Any]],
    readings: list[str],
    data: dict[str, pd.DataFrame],
    comparison: pd.DataFrame,
) -> pd.DataFrame:
    """One row per claim: the paper's number or bound, then per reading its verdict and
    statistic. Orderings are Holm-adjusted together, per reading."""
    rows = [{"claim": c["claim"], "source": c["source"]} for c in statements]
    for reading in readings:
        found = [
            _ordering(c, comparison, reading) if c["kind"] == "ordering" else None
            for c in statements
        ]
        raw = [f["mannwhitney_p"] for f in found if f is not None]
        adjusted = iter(stats.holm(np.array(raw, dtype=float)))
        for claim, row, ordering in zip(statements, rows, found, strict=True):
            reason = infeasible(claim)
            if claim["kind"] == "ordering":
                p = next(adjusted) if ordering is not None else math.nan
                verdict, statistic = _verdict_ordering(claim, ordering, p)
            else:
                verdict, statistic = _verdict_value(claim, _source_row(claim, reading, data))
            if reason is not None:
                verdict, statistic = "infeasible", f"{reason}; ours {statistic}"
            row[f"{reading}: verdict"] = verdict
            row[f"{reading}: statistic"] = statistic
    return pd.DataFrame(rows)


# --- the ablation, robustness and Table 3 tables ------------------------------------------------


def ablation_table(
    summary: pd.DataFrame, numbers: list[dict[str, Any]], scenario: str, order: list[str]
) -> pd.DataFrame:
    """The paper's row (simulated path, tank time), then one row per reading in ``order``:
    path, time, success and clearance to obstacles of fuzzy and basic, mean [95 % CI]."""

    def number(agent: str, metric: str) -> str:
        found = [n for n in numbers if (n["scenario"], n.get("agent"), n["metric"]) ==
                 (scenario, agent, metric)]  # fmt: skip
        return f"{found[0]['value']:g}" if found else ""

    head = {"reading": "paper (Fig. 16 sim path, Table 4 tank time)"}
    for agent in ("fuzzy", "basic"):
        head |= {
            f"{agent} path (m)": number(agent, "path_length_m"),
            f"{agent} time (s)": number(agent, "time_s"),
            f"{agent} success": "1 (3 runs)",
            f"{agent} clearance (m)": "",
        }
    rows = [head]
    present = set(summary["reading"]) if not summary.empty else set()
    for reading in [r for r in order if r in present]:
        row = {"reading": reading}
        for agent in ("fuzzy", "basic"):
            found = _rows(summary, scenario=scenario, reading=reading, agent=agent, variant="")
            for metric, header in METRICS.items():
                cell = _cell(*_estimate(found.iloc[0], metric)[:3]) if not found.empty else ""
                row[f"{agent} {header}"] = cell
        rows.append(row)
    return pd.DataFrame(rows)


def _holds(row: dict[str, Any] | None, p: float) -> str:
    """Whether fuzzy is still lower than basic: holds, reversed or not significant."""
    if row is None or math.isnan(p):
        return ""
    if p >= ALPHA:
        return "not significant"
    return "holds" if row["reference_mean"] < row["agent_mean"] else "reversed"


def robustness_table(parts: list[tuple[str, pd.DataFrame, pd.DataFrame]]) -> pd.DataFrame:
    """Under reading=paper, per scenario and perturbation: fuzzy and basic time and path, and
    whether "fuzzy faster" and "fuzzy shorter" still hold (Mann-Whitney, Holm over the table)."""
    found = []
    for label, summary, comparison in parts:
        if comparison.empty:
            continue
        comparison = _rows(comparison, reading="paper", agent="basic", reference="fuzzy")
        for (scenario, speed, variant), group in comparison.groupby(
            ["scenario", "obstacle_speed", "variant"], sort=True
        ):
            by = group.set_index("metric")
            head = {"scenario": scenario, "perturbation": _perturbation(label, speed, variant)}
            success = _rows(summary, scenario=scenario, obstacle_speed=speed, variant=variant)
            found.append((head, by, success))
    pvalues = [b.loc[m, "mannwhitney_p"] for _, b, _ in found for m in ("time_s", "path_length_m")]
    adjusted = iter(stats.holm(np.array(pvalues, dtype=float)))
    rows = []
    for head, by, success in found:
        row = dict(head)
        for metric, word in (("time_s", "faster"), ("path_length_m", "shorter")):
            r = by.loc[metric].to_dict()
            row[f"fuzzy {metric}"] = f"{r['reference_mean']:.3g}"
            row[f"basic {metric}"] = f"{r['agent_mean']:.3g}"
            row[f"fuzzy {word}"] = _holds(r, next(adjusted))
        rates = success.set_index("agent")["success_rate"] if not success.empty else {}
        row["success fuzzy / basic"] = " / ".join(
            f"{rates[a]:.2f}" if a in rates else "" for a in ("fuzzy", "basic")
        )
        rows.append(row)
    return pd.DataFrame(rows)


def _perturbation(label: str, speed: float, variant: str) -> str:
    """A robustness row's name: the baseline, the start offset or the mover's speed."""
    if variant:
        offset = float(variant.rsplit("=", 1)[1])
        return f"start {offset:+.2f} m sideways"
    if label == "baseline":
        return f"none (mover {speed * 100:g} cm/s)"
    return f"mover {speed * 100:g} cm/s"


def table3_table(summary: pd.DataFrame) -> pd.DataFrame:
    """Success (arrived, no contact) at Table 3's mover speeds: one row per scenario and speed,
    one column per reading and agent, as ``hits/n``."""
    if summary.empty:
        return pd.DataFrame()
    rows = []
    for (scenario, speed), group in summary.groupby(["scenario", "obstacle_speed"], sort=True):
        row = {"scenario": scenario, "mover (m/s)": speed}
        first = group["reading"] != "paper"  # reading=paper's columns first, fuzzy before basic
        ordered = group.assign(first=first).sort_values(["first", "reading", "agent"])
        for r in ordered.sort_values(
            ["first", "reading", "agent"], ascending=[True, True, False]
        ).itertuples():
            row[f"{r.reading} {r.agent}"] = f"{round(r.success_rate * r.n)}/{r.n}"
        rows.append(row)
    return pd.DataFrame(rows)


# --- the report -------------------------------------------------------------------------------


def _load(top: Path, part: str, common: set[str]) -> tuple[pd.DataFrame, pd.DataFrame]:
    return _csv(top / part / "summary.csv", common), _csv(top / part / "comparison.csv", common)


def _failed(top: Path, parts: dict[str, list[str]]) -> list[str]:
    """One line per part that did not run and per job that failed."""
    lines = []
    for name in parts:
        if not (top / name).is_dir():
            lines.append(f"- part `{name}`: did not run")
            continue
        _, _, failed = results.collect(top / name)
        lines += [f"- `{name}/{job}`: {error}" for job, error in failed.items()]
    return lines


def write(
    top: Path,
    parts: dict[str, list[str]],
    config: dict[str, Any],
    seconds: dict[str, float],
    argv: list[str] = (),
) -> Path:
    """Write ``report.md`` and the tables' CSV files into ``top``; the report's path. ``argv``
    are the overrides the user gave every part."""
    numbers, statements = paper(config["paper"])
    readings = list(config["readings"])
    common = set(argv)
    loaded = {name: _load(top, name, common) for name in parts}
    fig18_dir = top / "fig18"
    pairs = sim_vs_real(fig18_dir) if fig18_dir.is_dir() else pd.DataFrame()
    fig18 = fig18_summary(pairs)
    data = {name: summary for name, (summary, _) in loaded.items()} | {"fig18": fig18}
    ablation, ablation_comparison = loaded.get("ablation", (pd.DataFrame(), pd.DataFrame()))
    order = _reading_order(ablation, readings)
    claims = claims_table(statements, readings, data, ablation_comparison)
    ablations = {s: ablation_table(ablation, numbers, s, order) for s in ("front", "side")}
    baseline = (_rows(ablation, reading="paper"), _rows(ablation_comparison, reading="paper"))
    robustness = robustness_table(
        [("baseline", *baseline)]
        + [(name, *loaded[name]) for name in ("robust_start", "robust_speed") if name in loaded]
    )
    table3 = table3_table(loaded.get("table3", (pd.DataFrame(),))[0])
    beside = _beside(numbers, [loaded[p][0] for p in ("ablation", "fields") if p in loaded])
    for name, frame in [("claims", claims), ("fig18", fig18), ("fig18_pairs", pairs),
                        ("robustness", robustness),
                        ("table3", table3), ("beside", beside)] + [
                        (f"ablation_{s}", f) for s, f in ablations.items()]:  # fmt: skip
        frame.to_csv(top / f"{name}.csv", index=False)
    _figures(top, _rows(ablation, variant="") if not ablation.empty else ablation, readings)
    text = _text(top, parts, seconds, claims, ablations, fig18, robustness, table3, beside)
    path = top / "report.md"
    path.write_text(text + "".join(f"{line}\n" for line in _failed_section(top, parts)))
    return path


def _figures(top: Path, ablation: pd.DataFrame, readings: list[str]) -> None:
    """``figures/path_time`` of the front and side experiments under ``readings``."""
    import matplotlib as mpl

    from experiments.analysis.figure_style import STYLE
    from experiments.analysis.figures import path_time_figure, save

    shown = ablation[ablation["reading"].isin(readings)] if not ablation.empty else ablation
    if shown.empty:
        return
    (top / "figures").mkdir(exist_ok=True)
    with mpl.rc_context(STYLE):
        save(path_time_figure(shown), top / "figures" / "path_time")


def _failed_section(top: Path, parts: dict[str, list[str]]) -> list[str]:
    lines = _failed(top, parts)
    return ["", "## Failed jobs", "", *lines] if lines else []


def _reading_order(ablation: pd.DataFrame, first: list[str]) -> list[str]:
    """Readings in table order: ``first`` (paper, previous), then the others by name."""
    present = sorted(set(ablation["reading"])) if not ablation.empty else []
    return [r for r in first if r in present] + [r for r in present if r not in first]


def _beside(numbers: list[dict[str, Any]], summaries: list[pd.DataFrame]) -> pd.DataFrame:
    """The paper's numbers beside ours under reading=paper (``reproduce``'s earlier table)."""
    frames = [_rows(s, reading="paper") for s in summaries if not s.empty]
    frames = [f[f["variant"] == ""] for f in frames if not f.empty]
    if not frames:
        return pd.DataFrame()
    summary = pd.concat(frames, ignore_index=True)
    rows = []
    for claim in numbers:
        found = _rows(summary, scenario=claim["scenario"], agent=claim.get("agent"),
                      obstacles=claim.get("obstacles"))  # fmt: skip
        for _, row in found.iterrows():
            mean, low, high, n = _estimate(row, claim["metric"])
            value = claim.get("value", claim.get("at_most"))
            field = f" {row['obstacles']}" if row["scenario"] == "random" else ""
            inside = low - 1e-9 <= value <= high + 1e-9 if "value" in claim else high <= value
            rows.append(
                {
                    "scenario": f"{row['scenario']}{field}",
                    "agent": row["agent"],
                    "metric": claim["metric"],
                    "paper": f"{value:g}" if "value" in claim else f"<= {value:g}",
                    "ours": _cell(mean, low, high),
                    "n": n,
                    "differs": "n/a" if math.isnan(low) else ("no" if inside else "yes"),
                    "source": claim["source"],
                }
            )
    return pd.DataFrame(rows)


def _text(top, parts, seconds, claims, ablations, fig18, robustness, table3, beside) -> str:
    """report.md's text."""
    md = formats.to_markdown
    lines = [
        "# Reproduction of Guo, Li, Guo (2020)",
        "",
        f"`python -m experiments.reproduce`, folder `{top.parent.name}/{top.name}`. Parts "
        "(each a sweep with its own tables and figures in its folder):",
        "",
        *[
            f"- `{name}`: `{' '.join(o)}`"
            + (f" ({seconds[name]:.0f} s)" if name in seconds else "")
            for name, o in parts.items()
        ],
        "",
        "## Claims",
        "",
        "Each claim of the paper under each reading (`conf/reading`). `reproduced`: an ordering"
        " in the paper's direction with Mann-Whitney p, Holm-adjusted over the four orderings of"
        " a reading, below 0.05 (A is Vargha-Delaney's P(basic > fuzzy)); a number whose 95 % CI"
        " lies within the tolerance; a bound our CI stays below; a rate whose Wilson CI holds the"
        " paper's. `infeasible`: a physical bound, computed from the configs"
        " (`conf/paper/numbers.yaml` derives it), rules the claim out in any run. Sonar noise on"
        " throughout; tank and simulation numbers of the paper are both set against our"
        " simulation.",
        "",
        md(claims),
        "## Reading ablation",
        "",
        "Mean [95 % CI] over the seeds (time and path over the robots that arrived; success"
        " rate with its Wilson CI; clearance = smallest gap to the mover, an obstacle or another"
        " robot). The paper's row gives Fig. 16's simulated path and Table 4's tank time.",
        "",
    ]
    for scenario, frame in ablations.items():
        lines += [f"### {scenario}", "", md(frame)]
    lines += [
        "## Fig. 18: the simulated and the real run",
        "",
        "Each seed run twice, with ideal sonar in still water and with noisy sonar in a 0.5 cm/s"
        " current across the tank: the largest distance between the two paths aligned by arc"
        " length (`sim_vs_real_dev_m`), its share of the straight line, the share of pairs that"
        " passed the mover on the same side (`pass_side`) and their deviation, and the real"
        " run's largest cross-track error (kept as a metric; it is not Fig. 18's error, see the"
        " claims).",
        "",
        md(fig18_table(fig18)) if not fig18.empty else "No data.\n",
        "## Robustness of reading=paper",
        "",
        "The start moved 0.15 m to either side of its line, the mover at 2 and 5 cm/s instead"
        " of 3 cm/s; `holds`: fuzzy still significantly lower (Holm over this table). These"
        " runs were never used to choose a reading.",
        "",
        md(robustness) if not robustness.empty else "No data.\n",
        "## Table 3's mover speeds",
        "",
        "Robots that arrived without contact (an episode ends at its first contact) with the"
        " mover at the simulated speeds of Table 3, 20-50 cm/s, per reading and agent.",
        "",
        md(table3) if not table3.empty else "No data.\n",
        "## Ours beside the paper (reading=paper)",
        "",
        md(beside) if not beside.empty else "No data.\n",
        "Tables as CSV beside this report; every part's `summary`, `comparison`, `episodes.csv`"
        " and figures in its folder.",
    ]
    return "\n".join(lines) + "\n"
