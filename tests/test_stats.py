"""The statistics helpers against scipy called directly and against hand-computed values."""

import math

import numpy as np
import pytest
from scipy import stats as sp

from experiments.analysis import stats

pytestmark = pytest.mark.filterwarnings("error")

NAN = math.nan
RNG = np.random.default_rng(42)
A = RNG.normal(2.2, 0.1, size=25)
B = RNG.normal(2.3, 0.2, size=18)


def test_bootstrap_ci_is_scipys_bca_interval_with_the_same_seed():
    ours = stats.bootstrap_ci(A, level=0.9, n_resamples=999, seed=7)
    theirs = sp.bootstrap(
        (np.sort(A),),
        np.mean,
        confidence_level=0.9,
        n_resamples=999,
        method="BCa",
        rng=np.random.default_rng(7),
    ).confidence_interval
    assert ours == pytest.approx((theirs.low, theirs.high))
    assert ours[0] < A.mean() < ours[1]


def test_bootstrap_ci_is_deterministic_and_ignores_sample_order_and_nans():
    first = stats.bootstrap_ci(A)
    assert stats.bootstrap_ci(A) == first
    assert stats.bootstrap_ci(np.concatenate([A[::-1], [NAN]])) == first


def test_bootstrap_ci_of_constant_data_is_the_value_and_of_one_sample_nan():
    assert stats.bootstrap_ci([3.0, 3.0, 3.0]) == (3.0, 3.0)
    assert all(math.isnan(v) for v in stats.bootstrap_ci([3.0]))
    assert all(math.isnan(v) for v in stats.bootstrap_ci([]))


@pytest.mark.parametrize("level", [0.9, 0.95, 0.99])
@pytest.mark.parametrize(("successes", "n"), [(0, 10), (3, 10), (10, 10), (1, 1), (97, 100)])
def test_wilson_ci_matches_scipy_binomtest(successes, n, level):
    ci = sp.binomtest(successes, n).proportion_ci(confidence_level=level, method="wilson")
    assert stats.wilson_ci(successes, n, level) == pytest.approx((ci.low, ci.high), abs=1e-12)


def test_wilson_ci_of_no_trials_is_nan():
    assert all(math.isnan(v) for v in stats.wilson_ci(0, 0))


def test_cohens_d_uses_the_pooled_sample_sd():
    assert stats.cohens_d([1, 2, 3], [2, 3, 4]) == pytest.approx(-1.0)
    # means 1 and 5, squared deviations 2 + 2 over 3 degrees of freedom
    assert stats.cohens_d([0, 2], [4, 5, 6]) == pytest.approx(-4 / math.sqrt(4 / 3))
    assert math.isnan(stats.cohens_d([1, 1], [1, 1]))
    assert math.isnan(stats.cohens_d([1], [2]))


def test_vargha_delaney_a_counts_wins_and_half_ties():
    a, b = [1, 2, 2, 5], [2, 3, 0]
    wins = sum((x > y) + 0.5 * (x == y) for x in a for y in b)
    assert stats.vargha_delaney_a(a, b) == pytest.approx(wins / 12)
    assert stats.vargha_delaney_a(a, b) + stats.vargha_delaney_a(b, a) == pytest.approx(1.0)
    u = sp.mannwhitneyu(A, B).statistic
    assert stats.vargha_delaney_a(A, B) == pytest.approx(u / (A.size * B.size))
    assert math.isnan(stats.vargha_delaney_a([], [1.0]))


def test_welch_t_matches_scipy_unequal_variance_ttest():
    theirs = sp.ttest_ind(A, B, equal_var=False)
    ours = stats.welch_t(np.append(A, NAN), B)
    assert ours == pytest.approx((theirs.statistic, theirs.pvalue))


def test_welch_t_is_nan_without_spread_or_samples_but_takes_one_constant_sample():
    assert all(math.isnan(v) for v in stats.welch_t([1, 1, 1], [2, 2, 2]))
    assert all(math.isnan(v) for v in stats.welch_t([1], [2, 3]))
    # One constant sample: t = (1 - 2.333) / (0.577 / sqrt(3)), 2 degrees of freedom.
    t, p = stats.welch_t([1, 1, 1], [2, 2, 3])
    assert t == pytest.approx(-4.0)
    assert p == pytest.approx(2 * sp.t.sf(4.0, 2))


def test_mann_whitney_matches_scipy_two_sided():
    theirs = sp.mannwhitneyu(A, B, alternative="two-sided")
    assert stats.mann_whitney(A, B) == pytest.approx((theirs.statistic, theirs.pvalue))
    assert stats.mann_whitney([1, 1, 1], [1, 1, 1]).p == 1.0
    assert math.isnan(stats.mann_whitney([], [1.0]).p)


def test_fisher_exact_matches_scipy_on_the_two_by_two_table():
    theirs = sp.fisher_exact([[29, 1], [22, 8]])
    assert stats.fisher_exact(29, 30, 22, 30) == pytest.approx((theirs.statistic, theirs.pvalue))
    assert stats.fisher_exact(30, 30, 30, 30).p == 1.0
    assert math.isnan(stats.fisher_exact(0, 0, 3, 5).p)


def test_holm_steps_down_by_hand():
    # sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1 -> 0.02, 0.03, 0.06, 0.04 -> monotone 0.06
    adjusted = stats.holm([0.01, 0.04, 0.03, 0.005])
    np.testing.assert_allclose(adjusted, [0.03, 0.06, 0.06, 0.02])
    np.testing.assert_allclose(stats.holm([0.3, 0.5]), [0.6, 0.6])
    np.testing.assert_allclose(stats.holm([0.6, 0.9]), [1.0, 1.0])


def test_benjamini_hochberg_matches_scipy_false_discovery_control():
    p = RNG.uniform(size=30) ** 3
    np.testing.assert_allclose(stats.benjamini_hochberg(p), sp.false_discovery_control(p))


@pytest.mark.parametrize("correction", [stats.holm, stats.benjamini_hochberg])
def test_nan_p_values_pass_through_and_do_not_count(correction):
    p = np.array([0.01, NAN, 0.04, 0.03, NAN, 0.005])
    adjusted = correction(p)
    assert np.isnan(adjusted[[1, 4]]).all()
    np.testing.assert_allclose(adjusted[~np.isnan(p)], correction(p[~np.isnan(p)]))
    assert correction([]).shape == (0,)


def test_corrections_are_named_for_the_tables():
    assert set(stats.CORRECTIONS) == {"holm", "bh", "none"}
    np.testing.assert_array_equal(stats.CORRECTIONS["none"]([0.2, NAN]), [0.2, NAN])
