"""The paper's "control response table" (Sec. 6): exact control surfaces precomputed on a grid.

The Matlab design tabulated its fuzzy controller and looked the table up at run time; this is
that variant. The exact inference of :mod:`agents.fuzzy.inference` is sampled on a regular grid
(by default 1 deg in alpha and 0.5 cm in d, 1 cm for the 3-D volume; see
:meth:`ResponseTable.build`) and linearly interpolated between grid points:

- ``nearest_side``: one 2-D surface over (d, alpha) per side table, ``theta_deg[side, i_d,
  i_alpha]``; the side is picked on the raw readings exactly as the exact inference does.
- ``all_rules``: one 3-D volume over (d_left, d_right, alpha), ``theta_deg[i_left, i_right,
  i_alpha]``.

Interpolation is compiled multilinear (``interpolator="compiled"``, the fast default) or scipy's
``RegularGridInterpolator`` (``"scipy"``, linear, for cross-checking). :func:`table_error`
measures the price of the table against the exact inference. Same conventions as the exact
path: SI in, SI out, the paper's units inside.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from typing import TYPE_CHECKING

import numpy as np
from numba import njit
from numpy.typing import ArrayLike

from agents.fuzzy.inference import (
    CM_PER_M,
    clip,
    default_rules,
    flat_inputs,
    from_paper,
    infer_paper,
    pick_side,
    to_paper,
)
from agents.fuzzy.rulebase import ALPHA_HI, ALPHA_LO, D_HI, D_LO, RuleBase

if TYPE_CHECKING:
    from scipy.interpolate import RegularGridInterpolator

INTERPOLATORS = ("compiled", "scipy")


@njit(cache=True)
def _tabulate(d_left_cm, d_right_cm, alpha_deg, kernel, theta_deg, step):
    """Exact inference over flat arrays in paper units."""
    for k in range(d_left_cm.size):
        theta_deg[k], step[k] = infer_paper(d_left_cm[k], d_right_cm[k], alpha_deg[k], kernel)


@njit(cache=True)
def _cell(x, lo, h, n):
    """Index of the grid cell holding x (clipped to the grid) and x's fraction across it."""
    t = (clip(x, lo, lo + (n - 1) * h) - lo) / h
    i = min(int(t), n - 2)
    return i, t - i


@njit(cache=True)
def _bilinear(v, i, fi, j, fj):
    """v interpolated at fraction fi across rows i..i+1 and fj across columns j..j+1."""
    return (1.0 - fi) * ((1.0 - fj) * v[i, j] + fj * v[i, j + 1]) + fi * (
        (1.0 - fj) * v[i + 1, j] + fj * v[i + 1, j + 1]
    )


@njit(cache=True)
def _trilinear(v, i, fi, k, fk, j, fj):
    """_bilinear between the planes i and i + 1 of a 3-D table."""
    return (1.0 - fi) * _bilinear(v[i], k, fk, j, fj) + fi * _bilinear(v[i + 1], k, fk, j, fj)


@njit(cache=True)
def _lookup_paper(d_left_cm, d_right_cm, alpha_deg, grid):
    """(theta_deg, S_a) interpolated from the table, paper units."""
    all_rules, d_lo, d_h, a_lo, a_h, theta, step, tie = grid
    n_d, n_a = theta.shape[1], theta.shape[2]
    j, fj = _cell(alpha_deg, a_lo, a_h, n_a)
    if all_rules:
        i, fi = _cell(d_left_cm, d_lo, d_h, n_d)
        k, fk = _cell(d_right_cm, d_lo, d_h, n_d)
        return _trilinear(theta, i, fi, k, fk, j, fj), _trilinear(step, i, fi, k, fk, j, fj)
    side = pick_side(d_left_cm, d_right_cm, alpha_deg, tie)
    i, fi = _cell(min(d_left_cm, d_right_cm), d_lo, d_h, n_d)
    return _bilinear(theta[side], i, fi, j, fj), _bilinear(step[side], i, fi, j, fj)


@njit(cache=True)
def _lookup_si(d_left_m, d_right_m, alpha_rad, grid):
    """_lookup_paper behind the SI/env convention."""
    theta_deg, step = _lookup_paper(*to_paper(d_left_m, d_right_m, alpha_rad), grid)
    return from_paper(theta_deg, step)


@njit(cache=True)
def _lookup_many(d_left_cm, d_right_cm, alpha_deg, grid, theta_deg, step):
    """_lookup_paper over flat arrays, into the output arrays."""
    for k in range(d_left_cm.size):
        theta_deg[k], step[k] = _lookup_paper(d_left_cm[k], d_right_cm[k], alpha_deg[k], grid)


def _axis(lo: float, hi: float, step: float) -> np.ndarray:
    """Evenly spaced points from lo to hi, both included, at most ``step`` apart."""
    return np.linspace(lo, hi, math.ceil((hi - lo) / step - 1e-9) + 1)


@dataclasses.dataclass(frozen=True, eq=False)
class ResponseTable:
    """Tabulated theta (deg) and S_a of one rule base; build with :meth:`ResponseTable.build`."""

    rules: RuleBase
    d_grid_cm: np.ndarray
    alpha_grid_deg: np.ndarray
    theta_deg: np.ndarray  # (2, n_d, n_alpha) for nearest_side, (n_d, n_d, n_alpha) all_rules
    step: np.ndarray
    interpolator: str = "compiled"

    @classmethod
    def build(
        cls,
        rules: RuleBase | None = None,
        d_step_cm: float | None = None,
        alpha_step_deg: float = 1.0,
        interpolator: str = "compiled",
    ) -> ResponseTable:
        """Tabulate ``rules`` (default: the default rule base) by exact inference on the grid.

        ``d_step_cm=None`` means 0.5 cm for the 2-D nearest_side surfaces and 1 cm for the 3-D
        all_rules volume (1.2 M points). At 1 cm the amended and graded nearest_side tables
        are off by up to 2.06 deg in the first centimetre, just left of alpha = 0, where a tiny
        MD membership lets the wide NS set pull the centroid; 0.5 cm brings that to 1.15 deg.
        """
        if interpolator not in INTERPOLATORS:
            raise ValueError(f"interpolator={interpolator!r}; choose one of {INTERPOLATORS}")
        rules = rules or default_rules()
        if d_step_cm is None:
            d_step_cm = 1.0 if rules.combine == "all_rules" else 0.5
        b = rules.bounds
        d = _axis(b[D_LO], b[D_HI], d_step_cm)
        alpha = _axis(b[ALPHA_LO], b[ALPHA_HI], alpha_step_deg)
        if rules.combine == "all_rules":
            left, right, a = np.meshgrid(d, d, alpha, indexing="ij")
        else:  # side 0: obstacle on the left only; side 1: on the right only
            far = np.full((len(d), len(alpha)), np.inf)
            dd, aa = np.meshgrid(d, alpha, indexing="ij")
            left, right, a = np.stack([dd, far]), np.stack([far, dd]), np.stack([aa, aa])
        theta, step = np.empty(a.shape), np.empty(a.shape)
        _tabulate(left.ravel(), right.ravel(), a.ravel(), rules.kernel, theta.ravel(), step.ravel())
        return cls(rules, d, alpha, theta, step, interpolator)

    @functools.cached_property
    def grid(self) -> tuple:
        """The table as the one tuple argument of the compiled lookup."""
        d, a = self.d_grid_cm, self.alpha_grid_deg
        return (
            self.rules.combine == "all_rules",
            d[0],
            d[1] - d[0],
            a[0],
            a[1] - a[0],
            self.theta_deg,
            self.step,
            self.rules.tie == "target",
        )

    def infer_one(self, d_left_m: float, d_right_m: float, alpha_rad: float) -> tuple[float, float]:
        """(theta_rad, step) for one robot, looked up in the table."""
        if self.interpolator == "compiled":
            return _lookup_si(d_left_m, d_right_m, alpha_rad, self.grid)
        return self.infer(d_left_m, d_right_m, alpha_rad)

    def infer(
        self, d_left_m: ArrayLike, d_right_m: ArrayLike, alpha_rad: ArrayLike
    ) -> tuple[np.ndarray | float, np.ndarray | float]:
        """(theta_rad, step) for any number of robots; inputs broadcast, scalars give floats."""
        (d_left, d_right, alpha), shape = flat_inputs(d_left_m, d_right_m, alpha_rad)
        # the mapping of inference.to_paper / from_paper, on arrays
        theta_deg, step = self.infer_paper(
            CM_PER_M * d_left, CM_PER_M * d_right, -np.degrees(alpha)
        )
        theta_rad = 0.0 - np.radians(theta_deg)
        if not shape:
            return float(theta_rad[0]), float(step[0])
        return theta_rad.reshape(shape), step.reshape(shape)

    def infer_paper(
        self, d_left_cm: ArrayLike, d_right_cm: ArrayLike, alpha_deg: ArrayLike
    ) -> tuple[np.ndarray, np.ndarray]:
        """(theta_deg, S_a) arrays looked up in the table; inputs and outputs in paper units."""
        (d_left, d_right, alpha), shape = flat_inputs(d_left_cm, d_right_cm, alpha_deg)
        if self.interpolator == "compiled":
            theta, step = np.empty(d_left.size), np.empty(d_left.size)
            _lookup_many(d_left, d_right, alpha, self.grid, theta, step)
        else:
            theta, step = self._scipy_paper(d_left, d_right, alpha)
        return theta.reshape(shape), step.reshape(shape)

    def _scipy_paper(self, d_left, d_right, alpha) -> tuple[np.ndarray, np.ndarray]:
        b = self.rules.bounds
        a = np.clip(alpha, b[ALPHA_LO], b[ALPHA_HI])
        if self.rules.combine == "all_rules":
            points = np.stack([np.clip(x, b[D_LO], b[D_HI]) for x in (d_left, d_right)] + [a], -1)
            theta, step = self._scipy_interpolators[0]
            return theta(points), step(points)
        points = np.stack([np.clip(np.minimum(d_left, d_right), b[D_LO], b[D_HI]), a], -1)
        tie = (d_left == d_right) & (alpha < 0.0) & (self.rules.tie == "target")
        right = (d_left > d_right) | tie  # as pick_side
        (theta_l, step_l), (theta_r, step_r) = self._scipy_interpolators
        theta = np.where(right, theta_r(points), theta_l(points))
        return theta, np.where(right, step_r(points), step_l(points))

    @functools.cached_property
    def _scipy_interpolators(self) -> list[tuple[RegularGridInterpolator, RegularGridInterpolator]]:
        # Imported here: scipy.interpolate is slow to import, and only this cross-checking
        # path needs it.
        from scipy.interpolate import RegularGridInterpolator

        d, a = self.d_grid_cm, self.alpha_grid_deg
        if self.rules.combine == "all_rules":
            axes, theta, step = (d, d, a), [self.theta_deg], [self.step]
        else:
            axes, theta, step = (d, a), list(self.theta_deg), list(self.step)
        return [
            (RegularGridInterpolator(axes, t), RegularGridInterpolator(axes, s))
            for t, s in zip(theta, step, strict=True)
        ]


def table_error(
    table: ResponseTable, n_random: int = 100_000, max_centres: int | None = None, seed: int = 0
) -> tuple[float, float]:
    """Max |table - exact| of (theta in deg, S_a) over the cell centres and random inputs.

    Cell centres are where linear interpolation strays furthest from a smooth surface; the
    random inputs (uniform over the universes, both sides for nearest_side) catch the rest.
    ``max_centres`` caps the centres at a random subset (every centre by default).
    """
    b, d, a = table.rules.bounds, table.d_grid_cm, table.alpha_grid_deg
    d_mid, a_mid = 0.5 * (d[1:] + d[:-1]), 0.5 * (a[1:] + a[:-1])
    if table.rules.combine == "all_rules":
        left, right, alpha = (x.ravel() for x in np.meshgrid(d_mid, d_mid, a_mid, indexing="ij"))
    else:
        dd, aa = (x.ravel() for x in np.meshgrid(d_mid, a_mid, indexing="ij"))
        far = np.full(dd.shape, np.inf)
        left, right, alpha = np.r_[dd, far], np.r_[far, dd], np.r_[aa, aa]
    rng = np.random.default_rng(seed)
    if max_centres is not None and max_centres < alpha.size:
        keep = rng.choice(alpha.size, max_centres, replace=False)
        left, right, alpha = left[keep], right[keep], alpha[keep]
    left = np.r_[left, rng.uniform(b[D_LO], b[D_HI], n_random)]
    right = np.r_[right, rng.uniform(b[D_LO], b[D_HI], n_random)]
    alpha = np.r_[alpha, rng.uniform(b[ALPHA_LO], b[ALPHA_HI], n_random)]
    theta, step = np.empty(alpha.shape), np.empty(alpha.shape)
    _tabulate(left, right, alpha, table.rules.kernel, theta, step)
    theta_tab, step_tab = table.infer_paper(left, right, alpha)
    return float(np.abs(theta_tab - theta).max()), float(np.abs(step_tab - step).max())
