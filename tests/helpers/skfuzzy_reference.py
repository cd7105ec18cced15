"""scikit-fuzzy built from the same YAML as the planner: the reference the fuzzy tests and the
fuzzy benchmark compare the exact Mamdani kernel against.

scikit-fuzzy samples every membership function on its universe, interpolates linearly between
the samples and adds only the points where each set meets its own cut level. It is exact when
its output universes hold every other point where the aggregate can bend: the set vertices, the
crossings of two sets' slopes, and the points where a slope meets any other set's cut level.
The reference puts all of those in, for a known set of cut levels: either inputs on a lattice
where every membership is a multiple of 1/K, or any inputs, with the levels their own
memberships can produce.
"""

from __future__ import annotations

import itertools
from importlib import resources

import numpy as np
import skfuzzy as fuzz
import yaml
from skfuzzy import control as ctrl

from agents.fuzzy import RuleBase, infer

SPEC = yaml.safe_load((resources.files("conf") / "fuzzy" / "rules.yaml").read_text())
SIDES = ("obstacle_left", "obstacle_right")
K = 60  # lattice inputs: every membership is a multiple of 1/K


def sets_of(name: str, vz: str = "VS") -> dict[str, list[float]]:
    sets = dict(SPEC["variables"][name]["sets"])
    if name == "step" and vz == "stop":
        sets["VZ"] = SPEC["vz_stop_set"]
    return sets


def slope_points(sets: dict[str, list[float]], levels: np.ndarray) -> list[float]:
    """Where each set's rising and falling slopes take each membership level."""
    points = []
    for a, b, c in sets.values():
        points += [a + lv * (b - a) for lv in levels] + [c - lv * (c - b) for lv in levels]
    return points


def slope_crossings(sets: dict[str, list[float]]) -> list[float]:
    lines = []  # membership = p x + q
    for a, b, c in sets.values():
        if b > a:
            lines.append((1 / (b - a), -a / (b - a)))
        if c > b:
            lines.append((-1 / (c - b), c / (c - b)))
    pairs = itertools.combinations(lines, 2)
    return [(q2 - q1) / (p1 - p2) for (p1, q1), (p2, q2) in pairs if p1 != p2]


def universe(name: str, levels: np.ndarray, vz: str = "VS") -> np.ndarray:
    sets = sets_of(name, vz)
    lo, hi = SPEC["variables"][name]["universe"]
    points = np.r_[lo, hi, slope_points(sets, np.r_[0.0, 1.0, levels]), slope_crossings(sets)]
    return np.unique(np.round(np.clip(points, lo, hi), 12))


def skfuzzy_simulation(table: str, vz: str, sides: tuple[str, ...], levels: np.ndarray):
    """The YAML's rules for ``sides`` (input "d" for one side, "d_left"/"d_right" for both)."""
    cells = [
        (side, row, col, t, vz if s == "VZ" and vz != "stop" else s)
        for side in sides
        for row, by_col in SPEC["tables"][table][side].items()
        for col, (t, s) in by_col.items()
    ]
    alpha = ctrl.Antecedent(universe("alpha_deg", np.array([])), "alpha")
    d_names = ["d"] if len(sides) == 1 else ["d_left", "d_right"]
    d_vars = [ctrl.Antecedent(universe("d_cm", np.array([])), n) for n in d_names]
    ds = dict(zip(sides, d_vars, strict=True))
    theta = ctrl.Consequent(universe("theta_deg", levels), "theta")
    step = ctrl.Consequent(universe("step", levels, vz), "step")
    used = {name for cell in cells for name in cell[3:]}  # skfuzzy's array mode trips on unused
    variables = [(alpha, "alpha_deg"), (theta, "theta_deg"), (step, "step")]
    for var, name in variables + [(d, "d_cm") for d in d_vars]:
        for label, abc in sets_of(name, vz).items():
            if isinstance(var, ctrl.Antecedent) or label in used:
                var[label] = fuzz.trimf(var.universe, abc)
    rules = [
        ctrl.Rule(ds[side][col] & alpha[row], (theta[t], step[s])) for side, row, col, t, s in cells
    ]
    return ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules), cache=False)


def skfuzzy_outputs(table, vz, combine, d_left_cm, d_right_cm, alpha_deg, levels):
    """(theta_deg, S_a) arrays from scikit-fuzzy, the side picked as ``nearest_side`` does."""
    if combine == "all_rules":
        sim = skfuzzy_simulation(table, vz, SIDES, levels)
        sim.input["d_left"], sim.input["d_right"] = d_left_cm, d_right_cm
        sim.input["alpha"] = alpha_deg
        sim.compute()
        return sim.output["theta"], sim.output["step"]
    theta, step = np.empty(alpha_deg.shape), np.empty(alpha_deg.shape)
    tie = (d_left_cm == d_right_cm) & (alpha_deg < 0)  # the target rule: obstacle away from it
    right = (d_left_cm > d_right_cm) | tie
    for side, pick in zip(SIDES, (~right, right), strict=True):
        if pick.any():
            sim = skfuzzy_simulation(table, vz, (side,), levels)
            sim.input["d"] = np.minimum(d_left_cm, d_right_cm)[pick]
            sim.input["alpha"] = alpha_deg[pick]
            sim.compute()
            theta[pick], step[pick] = sim.output["theta"], sim.output["step"]
    return theta, step


def ours(table, vz, combine, d_left_cm, d_right_cm, alpha_deg):
    """Our inference through the SI API, mapped back to the paper's convention."""
    rules = RuleBase.from_yaml(table, combine, vz)
    theta_rad, step = infer(d_left_cm / 100, d_right_cm / 100, -np.radians(alpha_deg), rules)
    return -np.degrees(theta_rad), step


def lattice(name: str) -> np.ndarray:
    """The inputs at which every set of ``name`` has a membership that is a multiple of 1/K."""
    return np.unique(np.round(slope_points(sets_of(name), np.arange(K + 1) / K), 9))


def edges() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every combination of the universes' ends, set peaks and out-of-range values."""
    d = [-5.0, 0.0, 40.0, 80.0, 120.0, np.inf]
    alpha = [-180.0, -90.0, -45.0, 0.0, 45.0, 90.0, 180.0]
    return tuple(np.array(x) for x in zip(*itertools.product(d, d, alpha), strict=True))
