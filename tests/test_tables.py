"""The statistical tables against direct recomputation with numpy and scipy."""

import math

import numpy as np
import pandas as pd
import pytest
from scipy import stats as sp

from experiments.analysis import formats, stats, tables

pytestmark = pytest.mark.filterwarnings("error")


def episodes(seeds=8, obstacles=(20, 30), agents=("fuzzy", "basic", "apf")) -> pd.DataFrame:
    """A hand-made sweep: basic paths 5 % longer than fuzzy, one in four basic robots lost."""
    rng = np.random.default_rng(3)
    rows = []
    for n_obstacles in obstacles:
        for agent in agents:
            for seed in range(seeds):
                reached = not (agent == "basic" and seed % 4 == 0)
                collisions = int(agent == "apf" and seed % 3 == 0)
                stretch = 1.05 if agent == "basic" else 1.0
                rows.append(
                    {
                        "scenario": "random",
                        "obstacles": n_obstacles,
                        "agent": agent,
                        "seed": seed,
                        "robot": 0,
                        "success": reached and collisions == 0,
                        "reached": reached,
                        "collisions": collisions,
                        "time_s": rng.normal(25.0, 2.0) if reached else 600.0,
                        "path_length_m": stretch * rng.normal(2.2, 0.03),
                        "straight_line_m": 2.1,
                        "min_clearance_obstacles_m": rng.uniform(0.05, 0.3),
                    }
                )
    return pd.DataFrame(rows)


def cell(frame, **where):
    """The rows of ``frame`` where every column equals its given value."""
    mask = np.logical_and.reduce([frame[k] == v for k, v in where.items()])
    return frame[mask]


def test_default_keys_are_the_condition_columns_present():
    assert tables.condition_keys(episodes()) == ["scenario", "obstacles"]
    with pytest.raises(KeyError, match="noise"):
        tables.condition_keys(episodes(), ["noise"])


def test_summary_matches_a_direct_numpy_recomputation():
    frame = episodes()
    table = tables.summary(frame)
    assert len(table) == 2 * 3
    row = cell(table, obstacles=20, agent="basic").iloc[0]
    group = cell(frame, obstacles=20, agent="basic")
    arrived = group[group["reached"]]
    assert (row["n"], row["n_reached"]) == (8, 6)
    assert row["success_rate"] == pytest.approx(6 / 8)
    ci = sp.binomtest(6, 8).proportion_ci(method="wilson")
    assert (row["success_ci_low"], row["success_ci_high"]) == pytest.approx((ci.low, ci.high))
    # Time to target: over the robots that arrived; clearance: over all.
    assert row["time_s_mean"] == pytest.approx(arrived["time_s"].mean())
    assert row["time_s_std"] == pytest.approx(np.std(arrived["time_s"], ddof=1))
    assert row["min_clearance_obstacles_m_mean"] == pytest.approx(
        group["min_clearance_obstacles_m"].mean()
    )
    ci_low, ci_high = stats.bootstrap_ci(arrived["path_length_m"])
    assert (row["path_length_m_ci_low"], row["path_length_m_ci_high"]) == (ci_low, ci_high)


def test_summary_gives_constant_cells_a_point_interval_and_single_samples_nan():
    row = cell(tables.summary(episodes()), obstacles=20, agent="fuzzy").iloc[0]
    assert (row["straight_line_m_ci_low"], row["straight_line_m_ci_high"]) == (2.1, 2.1)
    single = cell(tables.summary(episodes(seeds=1)), obstacles=20, agent="fuzzy").iloc[0]
    assert single["path_length_m_mean"] > 0
    assert math.isnan(single["path_length_m_std"]) and math.isnan(single["path_length_m_ci_low"])


def test_summary_csv_is_identical_for_the_same_episodes_in_any_order():
    frame = episodes()
    text = tables.summary(frame).to_csv(index=False)
    assert tables.summary(frame.copy()).to_csv(index=False) == text
    assert tables.summary(frame.sample(frac=1.0, random_state=1)).to_csv(index=False) == text


def test_comparison_p_values_are_scipys_on_the_same_samples():
    frame = episodes()
    table = tables.comparison(frame, reference="fuzzy")
    row = cell(table, obstacles=30, agent="basic", metric="path_length_m").iloc[0]
    ref = cell(frame, obstacles=30, agent="fuzzy")["path_length_m"]
    other = cell(frame, obstacles=30, agent="basic", reached=True)["path_length_m"]
    assert (row["n_reference"], row["n_agent"]) == (8, 6)
    assert row["difference"] == pytest.approx(other.mean() - ref.mean())
    assert row["ratio"] == pytest.approx(other.mean() / ref.mean())
    assert row["welch_p"] == pytest.approx(sp.ttest_ind(other, ref, equal_var=False).pvalue)
    assert row["mannwhitney_p"] == pytest.approx(sp.mannwhitneyu(other, ref).pvalue)
    assert row["vd_a"] == pytest.approx(stats.vargha_delaney_a(other, ref))
    assert row["cohens_d"] > 0  # basic is longer
    assert math.isnan(row["fisher_p"])

    success = cell(table, obstacles=30, agent="basic", metric="success").iloc[0]
    assert (success["reference_mean"], success["agent_mean"]) == (1.0, 0.75)
    assert success["fisher_p"] == pytest.approx(sp.fisher_exact([[6, 2], [8, 0]]).pvalue)
    assert math.isnan(success["welch_p"])


def test_comparison_leaves_out_layout_metrics_and_can_be_limited_to_given_columns():
    frame = episodes()
    assert "straight_line_m" not in set(tables.comparison(frame)["metric"])
    limited = tables.comparison(frame, columns=["success", "time_s"])
    assert set(limited["metric"]) == {"success", "time_s"}


@pytest.mark.parametrize("correction", ["holm", "bh"])
def test_correction_spans_the_whole_sweep(correction):
    table = tables.comparison(episodes(), correction=correction)
    adjust = stats.CORRECTIONS[correction]
    for test in tables.TESTS:
        np.testing.assert_allclose(table[f"{test}_adj"], adjust(table[test]))
    assert (table["correction"] == correction).all()
    # Holm multiplies the smallest p by the number of finite p-values in the whole table.
    if correction == "holm":
        p = table["welch_p"].dropna()
        assert table["welch_p_adj"].min() == pytest.approx(min(1.0, p.size * p.min()))


def test_comparison_skips_a_condition_without_the_reference_agent():
    frame = pd.concat([episodes(), episodes(obstacles=(40,), agents=("basic", "apf"))])
    table = tables.comparison(frame)
    assert set(table["obstacles"]) == {20, 30}
    assert tables.comparison(frame, reference="nobody").empty


def test_comparison_with_one_episode_per_agent_is_nan_not_an_error():
    table = tables.comparison(episodes(seeds=1))
    times = cell(table, obstacles=20, agent="apf", metric="time_s").iloc[0]
    assert math.isnan(times["welch_p"]) and math.isnan(times["cohens_d"])
    assert math.isnan(times["welch_p_adj"])


def test_verdict_reads_one_line_per_condition_and_agent_from_the_reference_side():
    lines = tables.verdict(tables.comparison(episodes(seeds=20)))
    assert len(lines) == 2 * 2
    basic = next(line for line in lines if "obstacles=20" in line and "basic" in line)
    assert basic.startswith(
        "scenario=random obstacles=20: fuzzy has lower path_length_m than basic"
    )
    assert "success 100% vs 75%" in basic
    apf = next(line for line in lines if "obstacles=20" in line and "apf" in line)
    assert "fuzzy ~ apf in path_length_m" in apf


def test_markdown_table_has_header_rule_and_rows_with_blank_nan():
    df = pd.DataFrame({"agent": ["fuzzy", "a|b"], "time_s": [23.456, math.nan], "n": [3, 4]})
    text = formats.to_markdown(df, floatfmt=".1f")
    assert text.splitlines() == [
        "| agent | time_s | n |",
        "| --- | ---: | ---: |",
        "| fuzzy | 23.5 | 3 |",
        r"| a\|b |  | 4 |",
    ]


def test_latex_table_is_booktabs_with_escaped_names():
    df = pd.DataFrame({"agent": ["fuzzy"], "path_length_m": [2.18], "success": [True]})
    text = formats.to_latex(df)
    assert text.splitlines() == [
        r"\begin{tabular}{lrl}",
        r"\toprule",
        r"agent & path\_length\_m & success \\",
        r"\midrule",
        r"fuzzy & 2.18 & True \\",
        r"\bottomrule",
        r"\end{tabular}",
    ]


def test_compact_summary_keeps_the_key_metrics_as_mean_and_ci_cells():
    frame = episodes()
    full = tables.summary(frame)
    compact = tables.compact_summary(full)
    assert list(compact.columns) == [
        "scenario", "obstacles", "agent", "n", "success", "time_s", "path_length_m",
        "min_clearance_obstacles_m",
    ]  # fmt: skip
    row, source = compact.iloc[0], full.iloc[0]
    low, high = source["time_s_ci_low"], source["time_s_ci_high"]
    assert row["time_s"] == f"{source['time_s_mean']:.3g} [{low:.3g}, {high:.3g}]"
    assert len(compact.columns) < len(full.columns) / 3
    one_field = tables.compact_summary(full[full["obstacles"] == 20])
    assert "obstacles" not in one_field.columns  # a key held fixed is not shown


def test_a_verdict_against_an_agent_that_never_arrived_says_so_instead_of_nan():
    frame = episodes(obstacles=(20,), agents=("fuzzy", "random"))
    frame.loc[frame["agent"] == "random", ["reached", "success"]] = False
    (line,) = tables.verdict(tables.comparison(frame))
    assert "no path_length_m of random (no robot arrived)" in line and "nan" not in line
