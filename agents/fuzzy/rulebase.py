"""The fuzzy rule base, read from ``conf/fuzzy/rules.yaml`` into flat arrays for the kernel.

The YAML holds every membership vertex and every rule in the paper's convention (cm, degrees,
negative = left); this module only validates it and lays it out as numpy arrays, so the
compiled kernel in :mod:`agents.fuzzy.inference` never touches a dict or a string.

Three choices select a rule base (see the YAML for the tables themselves):

- ``table``: ``printed`` (Table 2 as printed), ``mirrored`` (the right table is the mirror of
  the left one), ``amended`` (mirrored, plus a TF row that steers away) or ``graded``
  (amended, plus a symmetric open-water column and speeds graded by distance; the default).
- ``combine``: how the two side tables meet. ``nearest_side`` (default) fires the table of the
  side whose reading is smaller, with d = that reading. ``tie`` says which table fires when
  the two readings are equal (both sides clear, a symmetric corridor, a head-on obstacle):
  ``target`` (default) reads the obstacle as lying on the side away from the target, so the
  choice mirrors with the target and the planner is mirror-symmetric; at alpha = 0 exactly, and
  always with ``left``, the left table fires, so with the amended and graded
  tables a head-on obstacle turns the robot right (starboard).
  ``all_rules`` is one system of 18 rules on (d_left, d_right, alpha), each table reading its
  own side's distance.
- ``vz``: how to read the printed "VZ", which is not an S_a set: as one of the S_a sets
  (default ``"VS"``), or ``"stop"`` for the extra ``vz_stop_set`` of the YAML.
"""

from __future__ import annotations

import dataclasses
import functools
from importlib import resources
from typing import Any, NamedTuple

import numpy as np
import yaml

from sandbox.config.rules import ConfigError

COMBINE_MODES = ("nearest_side", "all_rules")
TIE_RULES = ("target", "left")
SIDES = ("obstacle_left", "obstacle_right")  # index 0 = left table, 1 = right table
INPUTS = ("d_cm", "alpha_deg")
OUTPUTS = ("theta_deg", "step")

# Layout of RuleBase.bounds: the universes and the outputs used when no rule fires.
D_LO, D_HI, ALPHA_LO, ALPHA_HI, THETA_LO, THETA_HI, STEP_LO, STEP_HI = range(8)
THETA_IF_NONE, STEP_IF_NONE = 8, 9


class Kernel(NamedTuple):
    """A rule base as the compiled kernel reads it: ``RuleBase``'s arrays and two flags."""

    all_rules: bool  # combine == "all_rules"
    d_sets: np.ndarray
    alpha_sets: np.ndarray
    theta_sets: np.ndarray
    step_sets: np.ndarray
    consequents: np.ndarray
    theta_breaks: np.ndarray
    step_breaks: np.ndarray
    bounds: np.ndarray  # indexed by D_LO ... STEP_IF_NONE
    tie_to_target: bool  # tie == "target"


@dataclasses.dataclass(frozen=True, eq=False)
class RuleBase:
    """One rule table and combine mode, as the contiguous float64/int64 arrays the kernel reads.

    Set arrays are (n_sets, 3) triangles [a, b, c] in paper units; ``consequents[side, i, j]``
    holds the (theta set, S_a set) indices of the rule "alpha is set i and d is set j" of that
    side's table. ``theta_breaks_deg`` / ``step_breaks`` are the output breakpoints that do not
    depend on the firing strengths (vertices, slope crossings, universe ends).
    """

    table: str
    combine: str
    vz: str
    tie: str
    d_names: tuple[str, ...]
    alpha_names: tuple[str, ...]
    theta_names: tuple[str, ...]
    step_names: tuple[str, ...]
    d_sets_cm: np.ndarray
    alpha_sets_deg: np.ndarray
    theta_sets_deg: np.ndarray
    step_sets: np.ndarray
    consequents: np.ndarray
    theta_breaks_deg: np.ndarray
    step_breaks: np.ndarray
    bounds: np.ndarray

    @functools.cached_property
    def kernel(self) -> Kernel:
        """The arrays as the one argument of the compiled kernel (built once)."""
        return Kernel(
            all_rules=self.combine == "all_rules",
            d_sets=self.d_sets_cm,
            alpha_sets=self.alpha_sets_deg,
            theta_sets=self.theta_sets_deg,
            step_sets=self.step_sets,
            consequents=self.consequents,
            theta_breaks=self.theta_breaks_deg,
            step_breaks=self.step_breaks,
            bounds=self.bounds,
            tie_to_target=self.tie == "target",
        )

    @classmethod
    def from_yaml(
        cls,
        table: str = "graded",
        combine: str = "nearest_side",
        vz: str = "VS",
        tie: str = "target",
    ) -> RuleBase:
        """Load ``conf/fuzzy/rules.yaml``; select a table, combine mode, VZ reading, tie rule."""
        return _load(table, combine, vz, tie)

    @classmethod
    def from_dict(
        cls,
        spec: dict[str, Any],
        table: str,
        combine: str = "nearest_side",
        vz: str = "VS",
        tie: str = "target",
    ) -> RuleBase:
        """Build from an already parsed rule file (same schema as the YAML)."""
        if combine not in COMBINE_MODES:
            raise ConfigError(f"combine={combine!r} is unknown; choose one of {COMBINE_MODES}")
        if tie not in TIE_RULES:
            raise ConfigError(f"tie={tie!r} is unknown; choose one of {TIE_RULES}")
        tables = spec["tables"]
        if table not in tables:
            raise ConfigError(f"table={table!r} is unknown; choose one of {sorted(tables)}")
        var = spec["variables"]
        d_names, d_sets = _sets(var["d_cm"], "d_cm")
        alpha_names, alpha_sets = _sets(var["alpha_deg"], "alpha_deg")
        theta_names, theta_sets = _sets(var["theta_deg"], "theta_deg")
        step_names, step_sets = _sets(var["step"], "step")
        step_index = {name: k for k, name in enumerate(step_names)}
        if vz == "stop":
            step_index["VZ"] = len(step_names)
            step_names = (*step_names, "VZ")
            step_sets = np.vstack([step_sets, _triangle(spec["vz_stop_set"], "vz_stop_set")])
            _check_inside(step_sets, var["step"]["universe"], "step")
        elif vz in step_index:
            step_index["VZ"] = step_index[vz]
        else:
            raise ConfigError(f"vz={vz!r} is unknown; choose 'stop' or one of {list(step_names)}")
        theta_index = {name: k for k, name in enumerate(theta_names)}
        consequents = np.empty((len(SIDES), len(alpha_names), len(d_names), 2), dtype=np.int64)
        _check_keys(tables[table], SIDES, table)
        for s, side in enumerate(SIDES):
            rows = tables[table][side]
            _check_keys(rows, alpha_names, f"{table}.{side}")
            for i, alpha in enumerate(alpha_names):
                _check_keys(rows[alpha], d_names, f"{table}.{side}.{alpha}")
                for j, d in enumerate(d_names):
                    theta, step = rows[alpha][d]
                    consequents[s, i, j] = _lookup(theta_index, theta), _lookup(step_index, step)
        universes = [var[name]["universe"] for name in (*INPUTS, *OUTPUTS)]
        no_fire = [var[name]["if_no_rule_fires"] for name in OUTPUTS]
        return cls(
            table=table,
            combine=combine,
            vz=vz,
            tie=tie,
            d_names=d_names,
            alpha_names=alpha_names,
            theta_names=theta_names,
            step_names=step_names,
            d_sets_cm=d_sets,
            alpha_sets_deg=alpha_sets,
            theta_sets_deg=theta_sets,
            step_sets=step_sets,
            consequents=consequents,
            theta_breaks_deg=_fixed_breaks(theta_sets, var["theta_deg"]["universe"]),
            step_breaks=_fixed_breaks(step_sets, var["step"]["universe"]),
            bounds=np.array([x for lo_hi in universes for x in lo_hi] + no_fire, dtype=float),
        )


def read_spec() -> dict[str, Any]:
    """The parsed ``conf/fuzzy/rules.yaml``."""
    path = resources.files("conf") / "fuzzy" / "rules.yaml"
    return yaml.safe_load(path.read_text())


def table_names() -> list[str]:
    """The rule tables the YAML defines, in file order."""
    return list(read_spec()["tables"])


@functools.cache
def _load(table: str, combine: str, vz: str, tie: str) -> RuleBase:
    return RuleBase.from_dict(read_spec(), table, combine, vz, tie)


def _triangle(abc: Any, where: str) -> np.ndarray:
    tri = np.asarray(abc, dtype=float)
    if tri.shape != (3,) or not (tri[0] <= tri[1] <= tri[2]) or tri[0] == tri[2]:
        raise ConfigError(f"{where}: a set must be a triangle [a, b, c] with a <= b <= c, a < c")
    return tri


def _check_inside(sets: np.ndarray, universe: list[float], where: str) -> None:
    lo, hi = universe
    if sets.min() < lo or sets.max() > hi:
        raise ConfigError(f"{where}: every set must lie inside the universe [{lo}, {hi}]")


def _sets(variable: dict[str, Any], where: str) -> tuple[tuple[str, ...], np.ndarray]:
    names = tuple(variable["sets"])
    sets = np.array([_triangle(variable["sets"][n], f"{where}.{n}") for n in names])
    _check_inside(sets, variable["universe"], where)
    return names, np.ascontiguousarray(sets)


def _check_keys(found: dict[str, Any], expected: tuple[str, ...], where: str) -> None:
    if set(found) != set(expected):
        raise ConfigError(f"{where}: expected keys {list(expected)}, found {list(found)}")


def _lookup(index: dict[str, int], name: str) -> int:
    if name not in index:
        raise ConfigError(f"rule consequent {name!r} is not a set; known: {sorted(index)}")
    return index[name]


def _fixed_breaks(sets: np.ndarray, universe: list[float]) -> np.ndarray:
    """Universe ends, set vertices and crossings of any two sets' slopes, sorted and unique.

    With the level-dependent cut crossings the kernel adds, these are all the points where the
    clipped-and-maxed aggregate can bend, so it is linear between consecutive ones.
    """
    lines = []  # membership = p * x + q on the slope between two distinct vertices
    for a, b, c in sets:
        if b > a:
            lines.append((1.0 / (b - a), -a / (b - a)))
        if c > b:
            lines.append((-1.0 / (c - b), c / (c - b)))
    crossings = [
        (q2 - q1) / (p1 - p2)
        for k, (p1, q1) in enumerate(lines)
        for p2, q2 in lines[k + 1 :]
        if p1 != p2
    ]
    lo, hi = universe
    points = np.clip(np.concatenate([[lo, hi], sets.ravel(), crossings]), lo, hi)
    return np.unique(points)
