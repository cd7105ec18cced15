"""Confidence intervals, tests, effect sizes and multiple-comparison corrections.

Thin, NaN-safe wrappers over scipy with one convention throughout: NaN samples are dropped
before anything is computed, and a quantity that the data cannot define (too few samples, no
spread) is NaN rather than a warning or an exception, so a sweep with a degenerate cell still
produces its table. The paper ran each group 3 times with no test; these are what the sweep
adds. ``scipy.stats`` is imported by the functions that use it (half a second): the sweep's
workers import this module for ``CORRECTIONS`` and never compute a statistic.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike


class Significance(NamedTuple):
    """A test's statistic and its two-sided p-value (both NaN when undefined)."""

    statistic: float
    p: float


NAN_RESULT = Significance(math.nan, math.nan)


def _clean(x: ArrayLike) -> np.ndarray:
    """``x`` as a flat float array without its NaNs."""
    x = np.asarray(x, dtype=float).ravel()
    return x[~np.isnan(x)]


def bootstrap_ci(
    x: ArrayLike,
    level: float = 0.95,
    n_resamples: int = 2000,
    seed: int = 0,
) -> tuple[float, float]:
    """BCa bootstrap confidence interval of the mean (``scipy.stats.bootstrap``).

    Deterministic for a given ``seed`` and independent of the order of ``x`` (it is sorted
    first), so the same episodes in any row order give the same interval. Edge cases, chosen so
    that no interval pretends to know more than the data: fewer than 2 samples give (NaN, NaN),
    since one value says nothing about spread; constant data give (mean, mean), the exact
    bootstrap distribution, where BCa itself would fail on its zero jackknife variance.
    """
    x = np.sort(_clean(x))
    if x.size < 2:
        return math.nan, math.nan
    if np.ptp(x) == 0:
        return float(x[0]), float(x[0])
    from scipy import stats

    result = stats.bootstrap(
        (x,),
        np.mean,
        confidence_level=level,
        n_resamples=n_resamples,
        method="BCa",
        rng=np.random.default_rng(seed),
    )
    return float(result.confidence_interval.low), float(result.confidence_interval.high)


def wilson_ci(successes: int, n: int, level: float = 0.95) -> tuple[float, float]:
    """Wilson score interval of a proportion (no continuity correction); (NaN, NaN) if n = 0.

    It stays inside [0, 1] and keeps its coverage at 0 % or 100 % success, where the normal
    approximation collapses to a zero-width interval.
    """
    if n == 0:
        return math.nan, math.nan
    from scipy import stats

    z = stats.norm.ppf(0.5 + level / 2)
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, float(centre - half)), min(1.0, float(centre + half))


def cohens_d(a: ArrayLike, b: ArrayLike) -> float:
    """Standardised mean difference (mean(a) - mean(b)) / pooled SD.

    NaN with fewer than 3 samples in all (no pooled SD) or when both samples are constant.
    """
    a, b = _clean(a), _clean(b)
    dof = a.size + b.size - 2
    if a.size == 0 or b.size == 0 or dof < 1:
        return math.nan
    pooled_var = (_sum_sq(a) + _sum_sq(b)) / dof
    if pooled_var == 0:
        return math.nan
    return float((a.mean() - b.mean()) / math.sqrt(pooled_var))


def _sum_sq(x: np.ndarray) -> float:
    """Sum of squared deviations from the mean."""
    return float(np.sum((x - x.mean()) ** 2))


def vargha_delaney_a(a: ArrayLike, b: ArrayLike) -> float:
    """Vargha-Delaney A = P(a > b) + 0.5 P(a = b) for one draw from each sample.

    0.5 is no effect; 0.71 / 0.29 is conventionally "large". Computed from mid-ranks, so it is
    the Mann-Whitney U of ``a`` over n_a n_b. NaN if either sample is empty.
    """
    a, b = _clean(a), _clean(b)
    if a.size == 0 or b.size == 0:
        return math.nan
    from scipy import stats

    ranks = stats.rankdata(np.concatenate([a, b]))
    u_a = ranks[: a.size].sum() - a.size * (a.size + 1) / 2
    return float(u_a / (a.size * b.size))


def welch_t(a: ArrayLike, b: ArrayLike) -> Significance:
    """Welch's unequal-variance t-test, two-sided; NaN with < 2 samples or no spread at all.

    Goes through the summary statistics so that a constant sample (a robot that always takes
    the same path) needs no special warning from scipy.
    """
    a, b = _clean(a), _clean(b)
    if a.size < 2 or b.size < 2:
        return NAN_RESULT
    sd_a, sd_b = a.std(ddof=1), b.std(ddof=1)
    if sd_a == 0 and sd_b == 0:
        return NAN_RESULT
    from scipy import stats

    result = stats.ttest_ind_from_stats(
        a.mean(), sd_a, a.size, b.mean(), sd_b, b.size, equal_var=False
    )
    return Significance(float(result.statistic), float(result.pvalue))


def mann_whitney(a: ArrayLike, b: ArrayLike) -> Significance:
    """Mann-Whitney U test of ``a`` against ``b``, two-sided (scipy's automatic method).

    NaN if either sample is empty; identical constant samples give p = 1.
    """
    a, b = _clean(a), _clean(b)
    if a.size == 0 or b.size == 0:
        return NAN_RESULT
    from scipy import stats

    result = stats.mannwhitneyu(a, b, alternative="two-sided")
    return Significance(float(result.statistic), float(result.pvalue))


def fisher_exact(success_a: int, n_a: int, success_b: int, n_b: int) -> Significance:
    """Fisher's exact test of two success rates, two-sided; statistic is the odds ratio.

    NaN if either group is empty. When both groups always (or never) succeed the odds ratio is
    NaN and p = 1.
    """
    if n_a == 0 or n_b == 0:
        return NAN_RESULT
    table = [[success_a, n_a - success_a], [success_b, n_b - success_b]]
    from scipy import stats

    result = stats.fisher_exact(table, alternative="two-sided")
    return Significance(float(result.statistic), float(result.pvalue))


def _adjust(pvalues: ArrayLike, ranked: Callable[[np.ndarray], np.ndarray]) -> np.ndarray:
    """Apply ``ranked`` (sorted finite p-values -> adjusted) and put NaNs back in place.

    NaN p-values pass through unadjusted and do not count in the number of tests m.
    """
    p = np.asarray(pvalues, dtype=float)
    flat = p.ravel()
    adjusted = flat.copy()
    finite = np.flatnonzero(~np.isnan(flat))
    order = finite[np.argsort(flat[finite], kind="stable")]
    adjusted[order] = np.minimum(1.0, ranked(flat[order]))
    return adjusted.reshape(p.shape)


def holm(pvalues: ArrayLike) -> np.ndarray:
    """Holm's step-down adjusted p-values (family-wise error rate); NaN-safe."""

    def step_down(p: np.ndarray) -> np.ndarray:
        m = p.size
        return np.maximum.accumulate((m - np.arange(m)) * p)

    return _adjust(pvalues, step_down)


def benjamini_hochberg(pvalues: ArrayLike) -> np.ndarray:
    """Benjamini-Hochberg step-up adjusted p-values (false discovery rate); NaN-safe."""

    def step_up(p: np.ndarray) -> np.ndarray:
        m = p.size
        return np.minimum.accumulate((m / np.arange(1, m + 1) * p)[::-1])[::-1]

    return _adjust(pvalues, step_up)


def no_correction(pvalues: ArrayLike) -> np.ndarray:
    """The p-values unchanged, as floats: for reporting raw p beside the corrected tables."""
    return np.asarray(pvalues, dtype=float).copy()


CORRECTIONS: dict[str, Callable[[ArrayLike], np.ndarray]] = {
    "holm": holm,
    "bh": benjamini_hochberg,
    "none": no_correction,
}
"""Multiple-comparison corrections by the name the tables take."""
