"""Exact Mamdani inference of the paper's fuzzy planner (Sec. 3.1, Eq. 17), compiled with numba.

Conventions. The public functions take and return the env's SI convention
(``sandbox/contract.py``): distances in metres, the target bearing ``alpha_rad`` and the heading
change ``theta_rad`` in radians, counter-clockwise positive (target on the LEFT > 0, turn LEFT
> 0). The rule base is written in the paper's convention: cm, degrees, and negative = left for
both alpha and theta (TL, NL, NS are left). The mapping is

    d_cm = 100 d_m,   alpha_deg = -degrees(alpha_rad),   theta_rad = -radians(theta_deg),

and the step S_a is returned as is, on its universe [0, 6]. Inputs outside a universe are
clipped to it: a reading of 0.8 m or more is "as far as it gets", a bearing beyond 90 deg is
"fully left/right". Inputs must not be NaN (the outputs stay finite but mean nothing).

Inference. min for AND, min implication (each consequent set clipped at its rule's firing
strength), max aggregation, centroid defuzzification (Eq. 17). The aggregate of clipped
triangles is piecewise linear, so its centroid is integrated exactly, piece by piece, between
all of its breakpoints: set vertices, crossings of two sets' slopes, and the points where a
slope meets a cut level. No grid is involved: the result equals scikit-fuzzy's to rounding
when skfuzzy's universes contain every breakpoint (the tests build it that way). If no rule
fires, the outputs are the YAML's ``if_no_rule_fires`` values (theta 0, S_a 3), never NaN.

``nearest_side`` picks the table on the raw readings before clipping (``pick_side``). A tie
includes "both sides clear" (both sonars at their 0.8 m maximum) and a symmetric corridor.
With the ``target`` tie rule the obstacle is read as lying on the side away from the target,
which keeps the planner mirror-symmetric: theta(d_l, d_r, alpha) = -theta(d_r, d_l, -alpha).
With the ``left`` rule (and at alpha = 0 under either) the left table fires, so a target 45 deg
to the left in a corridor gives another turn than one 45 deg to the right. ``all_rules`` has
no tie to break, and for the same reason cannot break a head-on one: with d_left == d_right
and alpha = 0 it gives theta = 0.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numpy.typing import ArrayLike

from agents.fuzzy.rulebase import (
    ALPHA_HI,
    ALPHA_LO,
    D_HI,
    D_LO,
    STEP_HI,
    STEP_IF_NONE,
    STEP_LO,
    THETA_HI,
    THETA_IF_NONE,
    THETA_LO,
    Kernel,
    RuleBase,
)

CM_PER_M = 100.0


@njit(cache=True)
def to_paper(d_left_m: float, d_right_m: float, alpha_rad: float) -> tuple[float, float, float]:
    """SI/env inputs to the paper's (d_left_cm, d_right_cm, alpha_deg), not yet clipped."""
    return CM_PER_M * d_left_m, CM_PER_M * d_right_m, -math.degrees(alpha_rad)


@njit(cache=True)
def from_paper(theta_deg: float, step: float) -> tuple[float, float]:
    """The paper's outputs to the env's (theta_rad CCW positive, step)."""
    return 0.0 - math.radians(theta_deg), step  # 0.0 - x: no -0.0 for "keep heading"


@njit(cache=True)
def clip(x: float, lo: float, hi: float) -> float:
    """x limited to [lo, hi]."""
    return lo if x < lo else (hi if x > hi else x)


@njit(cache=True)
def _triangle(x, a, b, c):
    """Membership of x in the triangle [a, b, c] (a == b or b == c is a shoulder)."""
    if x < a or x > c:
        return 0.0
    if x < b:
        return (x - a) / (b - a)
    if x > b:
        return (c - x) / (c - b)
    return 1.0


@njit(cache=True)
def _fuzzify(x, sets):
    """Memberships of x in each of the (n, 3) triangles."""
    mu = np.empty(sets.shape[0])
    for k in range(sets.shape[0]):
        mu[k] = _triangle(x, sets[k, 0], sets[k, 1], sets[k, 2])
    return mu


@njit(cache=True)
def _fire(consequents, mu_d, mu_alpha, theta_cut, step_cut):
    """Fire one side table: raise each consequent set's cut to max(cut, min(mu_alpha, mu_d))."""
    for i in range(mu_alpha.size):
        for j in range(mu_d.size):
            w = min(mu_alpha[i], mu_d[j])
            t, s = consequents[i, j, 0], consequents[i, j, 1]
            theta_cut[t] = max(theta_cut[t], w)
            step_cut[s] = max(step_cut[s], w)


@njit(cache=True)
def _aggregate(x, sets, cuts):
    """The aggregate output membership at x: max over sets of min(cut, membership)."""
    mu = 0.0
    for k in range(sets.shape[0]):
        if cuts[k] > 0.0:
            mu = max(mu, min(cuts[k], _triangle(x, sets[k, 0], sets[k, 1], sets[k, 2])))
    return mu


@njit(cache=True)
def _segment(x0, y0, x1, y1):
    """Area and first moment of the linear piece from (x0, y0) to (x1, y1)."""
    h = x1 - x0
    return 0.5 * h * (y0 + y1), h * (x0 * (2.0 * y0 + y1) + x1 * (y0 + 2.0 * y1)) / 6.0


@njit(cache=True)
def centroid(sets: np.ndarray, cuts: np.ndarray, fixed_breaks: np.ndarray, if_none: float) -> float:
    """Exact centroid of max_k min(cuts[k], set_k) (Eq. 17), or ``if_none`` if it is empty.

    Between two consecutive fixed breakpoints every set is linear and no two sets' slopes
    cross, so the aggregate bends there only where a set's slope meets a cut level it can
    reach; those points are inserted in order and the pieces integrated exactly.
    """
    n = sets.shape[0]
    inner = np.empty(n * n)
    area, moment = 0.0, 0.0
    x0 = fixed_breaks[0]
    y0 = _aggregate(x0, sets, cuts)
    for k in range(1, fixed_breaks.size):
        p, q = fixed_breaks[k - 1], fixed_breaks[k]
        m = 0
        for j in range(n):
            a, b, c = sets[j, 0], sets[j, 1], sets[j, 2]
            if cuts[j] <= 0.0 or q <= a or p >= c:
                continue  # set j is zero on (p, q)
            for i in range(n):
                level = cuts[i]
                if level <= 0.0 or level >= 1.0 or level > cuts[j]:
                    continue
                x = a + level * (b - a) if q <= b else c - level * (c - b)
                if p < x < q:  # insertion sort: there are only a few per interval
                    t = m
                    while t > 0 and inner[t - 1] > x:
                        inner[t] = inner[t - 1]
                        t -= 1
                    inner[t] = x
                    m += 1
        for t in range(m + 1):
            x1 = inner[t] if t < m else q
            y1 = _aggregate(x1, sets, cuts)
            da, dm = _segment(x0, y0, x1, y1)
            area += da
            moment += dm
            x0, y0 = x1, y1
    return moment / area if area > 0.0 else if_none


@njit(cache=True)
def pick_side(d_left_cm: float, d_right_cm: float, alpha_deg: float, tie_by_target: bool) -> int:
    """The table ``nearest_side`` fires: 0 (obstacle on the left) or 1 (on the right).

    The nearer reading decides. On a tie, with ``tie_by_target``, a target on the left (alpha
    < 0 in the paper's convention) puts the obstacle on the right, and the other way round;
    at alpha = 0, or without ``tie_by_target``, the left table fires.
    """
    if d_left_cm < d_right_cm:
        return 0
    if d_left_cm > d_right_cm:
        return 1
    return 1 if tie_by_target and alpha_deg < 0.0 else 0


@njit(cache=True)
def infer_paper(
    d_left_cm: float, d_right_cm: float, alpha_deg: float, kernel: Kernel
) -> tuple[float, float]:
    """(theta_deg, S_a) for one robot in the paper's convention; ``kernel`` = RuleBase.kernel."""
    b, consequents = kernel.bounds, kernel.consequents
    mu_alpha = _fuzzify(clip(alpha_deg, b[ALPHA_LO], b[ALPHA_HI]), kernel.alpha_sets)
    theta_cut = np.zeros(kernel.theta_sets.shape[0])
    step_cut = np.zeros(kernel.step_sets.shape[0])
    if kernel.all_rules:
        mu_left = _fuzzify(clip(d_left_cm, b[D_LO], b[D_HI]), kernel.d_sets)
        mu_right = _fuzzify(clip(d_right_cm, b[D_LO], b[D_HI]), kernel.d_sets)
        _fire(consequents[0], mu_left, mu_alpha, theta_cut, step_cut)
        _fire(consequents[1], mu_right, mu_alpha, theta_cut, step_cut)
    else:
        side = pick_side(d_left_cm, d_right_cm, alpha_deg, kernel.tie_to_target)
        mu_d = _fuzzify(clip(min(d_left_cm, d_right_cm), b[D_LO], b[D_HI]), kernel.d_sets)
        _fire(consequents[side], mu_d, mu_alpha, theta_cut, step_cut)
    theta = centroid(kernel.theta_sets, theta_cut, kernel.theta_breaks, b[THETA_IF_NONE])
    step = centroid(kernel.step_sets, step_cut, kernel.step_breaks, b[STEP_IF_NONE])
    return clip(theta, b[THETA_LO], b[THETA_HI]), clip(step, b[STEP_LO], b[STEP_HI])


@njit(cache=True)
def _infer_si(d_left_m, d_right_m, alpha_rad, kernel):
    """infer_paper behind the SI/env convention."""
    theta_deg, step = infer_paper(*to_paper(d_left_m, d_right_m, alpha_rad), kernel)
    return from_paper(theta_deg, step)


@njit(cache=True)
def _infer_many(d_left_m, d_right_m, alpha_rad, kernel, theta_rad, step):
    """_infer_si over flat arrays, into the output arrays."""
    for k in range(d_left_m.size):
        theta_rad[k], step[k] = _infer_si(d_left_m[k], d_right_m[k], alpha_rad[k], kernel)


def default_rules() -> RuleBase:
    """The default rule base: the graded table, nearest_side, VZ read as VS, ties by target."""
    return RuleBase.from_yaml()


def infer_one(
    d_left_m: float, d_right_m: float, alpha_rad: float, rules: RuleBase | None = None
) -> tuple[float, float]:
    """(theta_rad, step) for one robot: the fast scalar path, a single compiled call."""
    return _infer_si(d_left_m, d_right_m, alpha_rad, (rules or default_rules()).kernel)


def flat_inputs(*inputs: ArrayLike) -> tuple[list[np.ndarray], tuple[int, ...]]:
    """The inputs broadcast together, as flat contiguous float64 arrays, and their shape."""
    arrays = [np.asarray(x, dtype=float) for x in inputs]
    shape = arrays[0].shape
    if all(x.shape == shape and x.flags.c_contiguous for x in arrays):
        return [x.reshape(-1) for x in arrays], shape  # already flat-able: no copy
    shape = np.broadcast_shapes(*(x.shape for x in arrays))
    return [np.ravel(np.broadcast_to(x, shape)).copy() for x in arrays], shape


def infer(
    d_left_m: ArrayLike, d_right_m: ArrayLike, alpha_rad: ArrayLike, rules: RuleBase | None = None
) -> tuple[np.ndarray | float, np.ndarray | float]:
    """(theta_rad, step) for any number of robots; inputs broadcast, scalars give floats."""
    (d_left, d_right, alpha), shape = flat_inputs(d_left_m, d_right_m, alpha_rad)
    theta_rad, step = np.empty(d_left.size), np.empty(d_left.size)
    _infer_many(d_left, d_right, alpha, (rules or default_rules()).kernel, theta_rad, step)
    if not shape:
        return float(theta_rad[0]), float(step[0])
    return theta_rad.reshape(shape), step.reshape(shape)
