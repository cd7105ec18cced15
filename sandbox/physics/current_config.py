"""A current as configured (``current=`` of ``sandbox.parallel_env``, ``conf/current/``) and the
grid files it may read.

A current is a name of ``conf/current`` (each file holds, under its name, one field: its
``kind`` and that kind's keys), a dict with ``kind``, or a list of them, which add up; Hydra
composes ``current=[vortex,tidal]`` into a dict of such dicts, one per name. A ``grid`` field
reads its ``file``: NetCDF (read with xarray) with CF names ``eastward_sea_water_velocity`` and
``northward_sea_water_velocity`` (or ``u`` and ``v``) on ``x`` and ``y`` in metres of the tank
frame and an optional ``time`` in seconds, or the same arrays in ``.npz``. Every value is
checked as it is read: a bad one is a one-line ``ConfigError``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from sandbox.config.files import load_yaml
from sandbox.config.rules import ConfigError, show
from sandbox.physics.currents import Field, Grid, field_of

NAMES = {
    "u": ("eastward_sea_water_velocity", "u"),
    "v": ("northward_sea_water_velocity", "v"),
    "x": ("x",),
    "y": ("y",),
    "time": ("time",),
}
"""The names a grid file's arrays may have: CF standard names first."""

TIME_MODES = ("clamp", "periodic")


def current_from(value: Any) -> tuple[Field, ...] | None:
    """The fields of ``value`` (see the module docstring); None for no current of its own (the
    scenario's uniform one applies)."""
    if value is None:
        return None
    if isinstance(value, str) or (isinstance(value, Mapping) and "kind" in value):
        entries = [value]
    elif isinstance(value, Mapping):  # Hydra's {name: field}
        entries = list(value.values())
    elif isinstance(value, Sequence):
        entries = list(value)
    else:
        raise ConfigError(
            f"current={show(value)} must be a conf/current name, a dict with kind, or a list"
        )
    if not entries:
        return None
    return tuple(_field(entry, f"current[{k}]") for k, entry in enumerate(entries))


def _field(entry: Any, where: str) -> Field:
    if isinstance(entry, str):
        values = load_yaml("current", entry)
        if entry not in values or not isinstance(values[entry], Mapping):
            raise ConfigError(f"conf/current/{entry}.yaml must hold its field under {entry!r}")
        entry, where = values[entry], f"current.{entry}"
    if not isinstance(entry, Mapping):
        raise ConfigError(f"{where}={show(entry)} must be a conf/current name or a dict with kind")
    if entry.get("kind") == "grid":
        return grid_from(entry, where)
    return field_of(entry, where)


def grid_from(entry: Mapping[str, Any], where: str) -> Grid:
    """The grid field of ``entry`` (``kind: grid``, ``file``, ``time``), read and checked."""
    unknown = sorted(set(entry) - {"kind", "file", "time"})
    if unknown:
        raise ConfigError(f"{where}: unknown key(s) {unknown} of kind grid; allowed: file, time")
    mode = entry.get("time", "clamp")
    if mode not in TIME_MODES:
        raise ConfigError(f"{where}.time={show(mode)} must be one of {list(TIME_MODES)}")
    path = _path(entry.get("file"), where)
    arrays = _read(path, where)
    return _checked(arrays, mode == "periodic", f"{where}.file={str(path)!r}")


def _path(file: Any, where: str) -> Path:
    """The grid file: as given (relative to the working folder), else one shipped in
    ``conf/current/``."""
    if not isinstance(file, str) or not file:
        raise ConfigError(f"{where}.file={show(file)} must be the path of a .nc or .npz file")
    path = Path(file)
    shipped = resources.files("conf") / "current" / file
    if not path.is_file() and shipped.is_file():
        path = Path(str(shipped))
    if not path.is_file():
        raise ConfigError(f"{where}.file={file!r} does not exist")
    return path


def _read(path: Path, where: str) -> dict[str, np.ndarray]:
    """The arrays of a grid file, by the names of ``NAMES``."""
    where = f"{where}.file={str(path)!r}"
    try:
        if path.suffix == ".npz":
            with np.load(path, allow_pickle=False) as data:
                found = {k: np.asarray(data[k], np.float64) for k in data.files}
        else:
            import xarray

            with xarray.open_dataset(path, decode_times=False) as data:
                found = {k: np.asarray(data[k].values, np.float64) for k in data.variables}
                for k in data.variables:
                    standard = data[k].attrs.get("standard_name")
                    if standard:
                        found[standard] = found[k]
    except Exception as error:  # not the file it says it is: cut, garbage, another format
        raise ConfigError(f"{where} cannot be read as a grid ({type(error).__name__})") from None
    arrays = {}
    for key, names in NAMES.items():
        name = next((n for n in names if n in found), None)
        if name is None and key != "time":
            raise ConfigError(f"{where} holds no {' or '.join(names)}")
        if name is not None:
            arrays[key] = found[name]
    return arrays


def _checked(arrays: dict[str, np.ndarray], periodic: bool, where: str) -> Grid:
    """The grid of ``arrays``, its axes ascending and its shapes agreeing; values are checked
    against the tank by ``check_covers``."""
    x, y = arrays["x"].ravel(), arrays["y"].ravel()
    time = arrays.get("time", np.zeros(1)).ravel()
    u, v = arrays["u"], arrays["v"]
    if u.ndim == 2:
        u, v = u[None], v[None]
    for name, axis in (("x", x), ("y", y), ("time", time)):
        if not np.isfinite(axis).all() or (axis.size > 1 and np.any(np.diff(axis) <= 0)):
            raise ConfigError(f"{where}: its {name} axis must be finite and ascending")
    if x.size < 2 or y.size < 2:
        raise ConfigError(f"{where}: its x and y axes need at least 2 points each")
    shape = (time.size, y.size, x.size)
    if u.shape != shape or v.shape != shape:
        raise ConfigError(
            f"{where}: u and v must have shape (time, y, x) = {shape}; they have {u.shape}, "
            f"{v.shape}"
        )
    if periodic and time.size < 2:
        raise ConfigError(f"{where}: time: periodic needs at least 2 frames")
    return Grid(u, v, x, y, time, periodic)


def check_covers(fields: Sequence[Field], bounds) -> None:
    """A one-line ``ConfigError`` unless every grid field covers the tank ``bounds`` and holds
    finite velocities inside it (NaN marks land in ocean files)."""
    xmin, ymin, xmax, ymax = bounds
    for grid in (f for f in fields if isinstance(f, Grid)):
        x, y = grid.x_m, grid.y_m
        if x[0] > xmin or x[-1] < xmax or y[0] > ymin or y[-1] < ymax:
            raise ConfigError(
                f"current grid spans x [{x[0]:g}, {x[-1]:g}], y [{y[0]:g}, {y[-1]:g}] m; it must "
                f"cover the tank, x [{xmin:g}, {xmax:g}], y [{ymin:g}, {ymax:g}] m"
            )
        i0, i1 = np.searchsorted(x, xmin, "right") - 1, np.searchsorted(x, xmax, "left") + 1
        j0, j1 = np.searchsorted(y, ymin, "right") - 1, np.searchsorted(y, ymax, "left") + 1
        for name, values in (("u", grid.u), ("v", grid.v)):
            inside = values[:, j0:j1, i0:i1]
            if not np.isfinite(inside).all():
                raise ConfigError(f"current grid: {name} holds NaN or inf inside the tank")
            if np.abs(inside).max(initial=0.0) > 1.0:
                raise ConfigError(f"current grid: {name} exceeds 1 m/s inside the tank")
