"""Water currents that vary in space and time: the field kinds, their parameters, and the
compiled kernel that samples a sum of them at every robot's centre.

A current is a list of fields that add up (``uniform``, ``shear``, ``vortex``, ``tidal``,
``grid``). At a point and a time the kernel gives the water's velocity u (m/s, world frame) and
its material acceleration a = du/dt + (u . grad) u (m/s^2): the acceleration a fluid particle
there has, which the robot's hydrodynamics (``sandbox.physics.hydro``) needs where the water
accelerates. Each field gives u, its time derivative and its velocity gradient; the kernel adds
them before forming the advective term, which is not additive. docs/environment.md gives each
field's equations, their sources and assumptions.

Fields are packed as rows of floats (``FIELD_SIZE``), so that one compiled call serves any sum;
a grid field's arrays travel beside them (``Grid``).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np
from numba import njit

from sandbox.config.rules import ConfigError, build, ruled, show, validate

UNIFORM, SHEAR, VORTEX, TIDAL, GRID = range(5)
FIELD_SIZE = 8  # a packed field: kind, then up to 7 parameters
MAX_SPEED_M_S = 1.0  # the env's bound on velocities (ten times the robot's top speed)

LAMB_OSEEN_PEAK = 0.638_172_686_3
"""max over x of (1 - exp(-x^2)) / x, reached at x = 1.120906: a Lamb-Oseen vortex of
circulation G and core radius r_c turns fastest, at G / (2 pi r_c) times this, at 1.1209 r_c."""


@dataclasses.dataclass(frozen=True)
class Uniform:
    """The same velocity everywhere, at all times: ``speed_m_s`` along ``heading_deg``."""

    speed_m_s: float = ruled(ge=0, le=MAX_SPEED_M_S, unit="m/s")
    heading_deg: float = ruled(ge=-360, le=360, unit="deg")

    def __post_init__(self) -> None:
        validate(self, "current.uniform")

    def pack(self, bounds) -> list[float]:
        h = math.radians(self.heading_deg)
        return [UNIFORM, self.speed_m_s * math.cos(h), self.speed_m_s * math.sin(h)]


@dataclasses.dataclass(frozen=True)
class Shear:
    """A flow along ``heading_deg`` at ``speed_m_s`` on the tank's centre line, faster by
    ``shear_per_s`` per metre to the left of the flow (slower, or reversed, to the right)."""

    speed_m_s: float = ruled(ge=-MAX_SPEED_M_S, le=MAX_SPEED_M_S, unit="m/s")
    heading_deg: float = ruled(ge=-360, le=360, unit="deg")
    shear_per_s: float = ruled(ge=-10, le=10, unit="1/s")

    def __post_init__(self) -> None:
        validate(self, "current.shear")

    def pack(self, bounds) -> list[float]:
        h = math.radians(self.heading_deg)
        xmin, ymin, xmax, ymax = bounds
        cx, cy = (xmin + xmax) / 2, (ymin + ymax) / 2
        return [SHEAR, self.speed_m_s, math.cos(h), math.sin(h), self.shear_per_s, cx, cy]


@dataclasses.dataclass(frozen=True)
class Vortex:
    """A Lamb-Oseen vortex centred at ``center_m`` (None: the tank's centre): tangential speed
    G / (2 pi r) (1 - exp(-r^2 / r_c^2)), G set so that its fastest is ``peak_speed_m_s``;
    counter-clockwise unless ``clockwise``."""

    center_m: tuple[float, float] | None = ruled(length=2, unit="m", optional=True)
    core_radius_m: float = ruled(gt=0, le=100, unit="m")
    peak_speed_m_s: float = ruled(ge=0, le=MAX_SPEED_M_S, unit="m/s")
    clockwise: bool = ruled(False, kind=bool)

    def __post_init__(self) -> None:
        validate(self, "current.vortex")

    @property
    def circulation_m2_s(self) -> float:
        """G (m^2/s), positive counter-clockwise."""
        sign = -1.0 if self.clockwise else 1.0
        return sign * 2 * math.pi * self.core_radius_m * self.peak_speed_m_s / LAMB_OSEEN_PEAK

    def pack(self, bounds) -> list[float]:
        xmin, ymin, xmax, ymax = bounds
        x, y = self.center_m or ((xmin + xmax) / 2, (ymin + ymax) / 2)
        return [VORTEX, x, y, self.core_radius_m, self.circulation_m2_s]


@dataclasses.dataclass(frozen=True)
class Tidal:
    """A uniform current that ebbs and floods: speed_m_s sin(2 pi t / period_s + phase) along
    ``heading_deg`` (negative half the time: against the heading)."""

    speed_m_s: float = ruled(ge=0, le=MAX_SPEED_M_S, unit="m/s")
    heading_deg: float = ruled(ge=-360, le=360, unit="deg")
    period_s: float = ruled(gt=0, le=1e6, unit="s")
    phase_deg: float = ruled(0.0, ge=-360, le=360, unit="deg")

    def __post_init__(self) -> None:
        validate(self, "current.tidal")

    def pack(self, bounds) -> list[float]:
        h, omega = math.radians(self.heading_deg), 2 * math.pi / self.period_s
        phase = math.radians(self.phase_deg)
        return [TIDAL, self.speed_m_s, math.cos(h), math.sin(h), omega, phase]


@dataclasses.dataclass(frozen=True)
class Grid:
    """Velocities on a grid (``sandbox.physics.current_files`` reads them): ``u`` and ``v``
    (time, y, x) m/s on ascending axes ``x_m``, ``y_m`` (tank frame) and ``time_s``; bilinear in
    space, linear in time, and before the first or after the last frame held (``clamp``) or
    wrapped round (``periodic``, period = last time - first time)."""

    u: np.ndarray
    v: np.ndarray
    x_m: np.ndarray
    y_m: np.ndarray
    time_s: np.ndarray
    periodic: bool

    def pack(self, bounds) -> list[float]:
        return [GRID, float(self.periodic)]


Field = Uniform | Shear | Vortex | Tidal | Grid
PARAMS = {"uniform": Uniform, "shear": Shear, "vortex": Vortex, "tidal": Tidal}
"""The analytic kinds and their parameters; ``grid`` is read from a file."""


@dataclasses.dataclass(frozen=True)
class Current:
    """A sum of fields in one tank: the packed rows and the grid's arrays (empty without one),
    as the kernel takes them."""

    fields: tuple[Field, ...]
    rows: np.ndarray
    grid: tuple[np.ndarray, ...]

    @property
    def steady_uniform(self) -> bool:
        """Whether the water moves the same everywhere, at all times (the scenario's own)."""
        return all(isinstance(f, Uniform) for f in self.fields)


NO_GRID = (np.zeros((1, 2, 2)), np.zeros((1, 2, 2)), np.zeros(2), np.zeros(2), np.zeros(1))


def combine(fields: Sequence[Field], bounds) -> Current:
    """``fields`` packed for the kernel, in ``bounds`` (xmin, ymin, xmax, ymax) m; a one-line
    ``ConfigError`` for a sum with more than one grid."""
    grids = [f for f in fields if isinstance(f, Grid)]
    if len(grids) > 1:
        raise ConfigError(f"current: {len(grids)} grid fields; a current holds at most one")
    rows = np.zeros((len(fields), FIELD_SIZE))
    for k, field in enumerate(fields):
        packed = field.pack(bounds)
        rows[k, : len(packed)] = packed
    grid = NO_GRID
    if grids:
        g = grids[0]
        grid = tuple(
            np.ascontiguousarray(a, np.float64) for a in (g.u, g.v, g.x_m, g.y_m, g.time_s)
        )
    return Current(tuple(fields), rows, grid)


def uniform(current_m_s: tuple[float, float], bounds) -> Current:
    """The steady uniform current (world frame, m/s) a scenario sets, as a ``Current``."""
    cx, cy = current_m_s
    rows = np.zeros((1, FIELD_SIZE))
    rows[0, :3] = UNIFORM, cx, cy
    speed, heading = math.hypot(cx, cy), math.degrees(math.atan2(cy, cx))
    return Current((Uniform(speed, heading),), rows, NO_GRID)


def field_of(entry: dict, where: str) -> Field:
    """One analytic field from its config dict (``kind`` and that kind's keys)."""
    values = dict(entry)
    kind = values.pop("kind", None)
    if kind not in PARAMS:
        allowed = [*PARAMS, "grid"]
        raise ConfigError(f"{where}.kind={show(kind)} is unknown; choose one of {allowed}")
    return build(PARAMS[kind], values, f"{where} (kind {kind})")


# -- the kernel ----------------------------------------------------------------------------


@njit(cache=True, inline="always")
def _vortex(row, x, y, out):
    """Add a Lamb-Oseen vortex's u (0:2) and gradient (4:8: dux/dx, dux/dy, duy/dx, duy/dy)."""
    dx, dy, rc, gamma = x - row[1], y - row[2], row[3], row[4]
    r2 = dx * dx + dy * dy
    q = r2 / (rc * rc)
    k = gamma / (2.0 * math.pi * rc * rc)
    if q < 1e-4:  # near the axis, the series: nearly solid-body rotation
        f, fr = k * (1.0 - 0.5 * q + q * q / 6.0), k * (-q + 2.0 * q * q / 3.0)
    else:
        e = math.exp(-q)
        f = k * (1.0 - e) / q  # u_theta / r
        fr = 2.0 * k * (e * (1.0 + q) - 1.0) / q  # r df/dr
    g = fr / r2 if r2 > 0.0 else -k / (rc * rc)  # (df/dr) / r
    out[0] += -f * dy
    out[1] += f * dx
    out[4] += -g * dx * dy
    out[5] += -f - g * dy * dy
    out[6] += f + g * dx * dx
    out[7] += g * dx * dy


@njit(cache=True)
def _cell(axis, value):
    """The cell of ascending ``axis`` holding ``value`` (clamped to the ends) and the fraction
    of the way across it."""
    n = axis.shape[0]
    if value <= axis[0]:
        return 0, 0.0
    if value >= axis[n - 1]:
        return n - 2, 1.0
    i = np.searchsorted(axis, value) - 1
    return i, (value - axis[i]) / (axis[i + 1] - axis[i])


@njit(cache=True)
def _grid(grid, periodic, x, y, t, out):
    """Add the grid field's u (0:2), du/dt (2:4) and gradient (4:8) at (x, y, t)."""
    gu, gv, xs, ys, ts = grid
    i, fx = _cell(xs, x)
    j, fy = _cell(ys, y)
    wx, wy = xs[i + 1] - xs[i], ys[j + 1] - ys[j]
    nt = ts.shape[0]
    k0, k1, w, rate = 0, 0, 0.0, 0.0
    if nt > 1:
        tt = t
        if periodic:
            tt = ts[0] + (t - ts[0]) % (ts[nt - 1] - ts[0])
        k0, w = _cell(ts, tt)
        k1 = k0 + 1
        inside = ts[0] <= tt <= ts[nt - 1]
        rate = 1.0 / (ts[k1] - ts[k0]) if inside else 0.0
    for c, g in ((0, gu), (1, gv)):
        for k, weight, sign in ((k0, 1.0 - w, -1.0), (k1, w, 1.0)):
            a, b = g[k, j, i], g[k, j, i + 1]
            cc, d = g[k, j + 1, i], g[k, j + 1, i + 1]
            value = (1 - fx) * (1 - fy) * a + fx * (1 - fy) * b + (1 - fx) * fy * cc + fx * fy * d
            out[c] += weight * value
            out[2 + c] += sign * rate * value
            out[4 + 2 * c] += weight * ((1 - fy) * (b - a) + fy * (d - cc)) / wx
            out[5 + 2 * c] += weight * ((1 - fx) * (cc - a) + fx * (d - b)) / wy


@njit(cache=True, inline="always")
def flow_at(rows, grid, x, y, t, water, out):
    """The water at (``x``, ``y``) m, time ``t`` s, under the fields ``rows``: ``water`` (5,)
    receives u_x, u_y (m/s), the material acceleration a_x, a_y (m/s^2) and the half-vorticity
    (rad/s), the columns of ``sandbox.physics.hydro.WATER``; ``out`` (8,) is scratch space."""
    for m in range(8):  # u (2), du/dt (2), gradient (4)
        out[m] = 0.0
    for k in range(rows.shape[0]):
        row = rows[k]
        kind = row[0]
        if kind == UNIFORM:
            out[0] += row[1]
            out[1] += row[2]
        elif kind == SHEAR:
            speed, ex, ey, s = row[1], row[2], row[3], row[4]
            across = -(x - row[5]) * ey + (y - row[6]) * ex  # left of the flow > 0
            out[0] += (speed + s * across) * ex
            out[1] += (speed + s * across) * ey
            out[4] += -s * ex * ey
            out[5] += s * ex * ex
            out[6] += -s * ey * ey
            out[7] += s * ey * ex
        elif kind == VORTEX:
            _vortex(row, x, y, out)
        elif kind == TIDAL:
            amplitude, ex, ey, omega, phase = row[1], row[2], row[3], row[4], row[5]
            wave = amplitude * math.sin(omega * t + phase)
            rate = amplitude * omega * math.cos(omega * t + phase)
            out[0] += wave * ex
            out[1] += wave * ey
            out[2] += rate * ex
            out[3] += rate * ey
        else:
            _grid(grid, row[1] > 0.5, x, y, t, out)
    water[0], water[1] = out[0], out[1]
    water[2] = out[2] + out[4] * out[0] + out[5] * out[1]
    water[3] = out[3] + out[6] * out[0] + out[7] * out[1]
    water[4] = 0.5 * (out[6] - out[5])


@njit(cache=True)
def flow_all(rows, gu, gv, gx, gy, gt, points, t, water):
    """``flow_at`` for every point (n, 2): row i of ``water`` (n, 5) receives point i's. The
    grid's arrays come one by one (``Current.grid``): numba dispatches on plain arrays fast."""
    grid, scratch = (gu, gv, gx, gy, gt), np.empty(8)
    for i in range(points.shape[0]):
        flow_at(rows, grid, points[i, 0], points[i, 1], t, water[i], scratch)
