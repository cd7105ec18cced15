"""The exact Mamdani kernel against scikit-fuzzy built from the same YAML
(``tests.helpers.skfuzzy_reference``), and its properties."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pytest
import skfuzzy as fuzz
import yaml
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from agents.fuzzy import ResponseTable, RuleBase, infer, infer_one
from agents.fuzzy.table import table_error
from sandbox.config.rules import ConfigError
from tests.helpers.skfuzzy_reference import (
    SIDES,
    SPEC,
    K,
    edges,
    lattice,
    ours,
    sets_of,
    skfuzzy_outputs,
)

COMBINES = ("nearest_side", "all_rules")
VARIANTS = [(table, "VS") for table in SPEC["tables"]] + [("printed", "stop")]
CASES = [(t, vz, c) for (t, vz), c in itertools.product(VARIANTS, COMBINES)]
SYMMETRIC = [(t, c) for t in ("mirrored", "amended", "graded") for c in COMBINES]
TOL = 1e-6  # deg and S_a
pytestmark = pytest.mark.filterwarnings("ignore:Passing more than 2 positional:DeprecationWarning")


# --- equality with scikit-fuzzy --------------------------------------------------------------


@pytest.mark.parametrize(("table", "vz", "combine"), CASES)
def test_matches_skfuzzy_on_lattice_inputs_and_universe_edges(table, vz, combine):
    rng = np.random.default_rng(1)
    d, alpha = lattice("d_cm"), lattice("alpha_deg")
    d = np.r_[d, -d[1:4], 80 + d[1:4]]  # some readings beyond the universe: clipped
    n = 1000
    d_left, d_right, alpha = rng.choice(d, n), rng.choice(d, n), rng.choice(alpha, n)
    d_left[:50] = d_right[:50]  # ties pick the left table
    edge = edges()
    d_left, d_right, alpha = (
        np.r_[x, e] for x, e in zip((d_left, d_right, alpha), edge, strict=True)
    )
    want = skfuzzy_outputs(table, vz, combine, d_left, d_right, alpha, np.arange(K + 1) / K)
    got = ours(table, vz, combine, d_left, d_right, alpha)
    np.testing.assert_allclose(got[0], want[0], rtol=0, atol=TOL)
    np.testing.assert_allclose(got[1], want[1], rtol=0, atol=TOL)


@pytest.mark.parametrize(("table", "vz", "combine"), CASES)
def test_matches_skfuzzy_on_unrestricted_random_inputs(table, vz, combine):
    rng = np.random.default_rng(2)
    for _ in range(4):  # a fresh oracle per chunk, its universes holding the chunk's levels
        d_left, d_right = rng.uniform(-5, 90, (2, 25))
        alpha = rng.uniform(-100, 100, 25)
        levels = [
            fuzz.trimf(np.clip(x, *SPEC["variables"][name]["universe"]), abc)
            for x, name in ((d_left, "d_cm"), (d_right, "d_cm"), (alpha, "alpha_deg"))
            for abc in sets_of(name).values()
        ]
        want = skfuzzy_outputs(table, vz, combine, d_left, d_right, alpha, np.unique(levels))
        got = ours(table, vz, combine, d_left, d_right, alpha)
        np.testing.assert_allclose(got[0], want[0], rtol=0, atol=TOL)
        np.testing.assert_allclose(got[1], want[1], rtol=0, atol=TOL)


# --- the rule data -------------------------------------------------------------------------


def mirror_name(name: str, variable: str) -> str:
    """The set whose triangle is the mirror image (x -> -x) of ``name``'s."""
    sets = sets_of(variable)
    image = [-x for x in reversed(sets[name])]
    return next(n for n, abc in sets.items() if abc == image)


@pytest.mark.parametrize("table", ["mirrored", "amended", "graded"])
def test_right_table_is_the_mirror_of_the_left_table(table):
    left, right = (SPEC["tables"][table][side] for side in SIDES)
    for row, cells in left.items():
        for col, (theta, step) in cells.items():
            mirrored = [mirror_name(theta, "theta_deg"), step]
            assert right[mirror_name(row, "alpha_deg")][col] == mirrored


def test_amended_differs_from_mirrored_only_in_near_and_middle_cells_of_the_tf_row():
    for side in SIDES:
        mirrored, amended = (SPEC["tables"][t][side] for t in ("mirrored", "amended"))
        changed = {
            (row, col)
            for row in mirrored
            for col in mirrored[row]
            if mirrored[row][col] != amended[row][col]
        }
        assert changed == {("TF", "ND"), ("TF", "MD")}


def test_graded_differs_from_amended_only_in_the_open_water_and_middle_speed_cells():
    for side, far_cell in (("obstacle_left", ("TR", "FD")), ("obstacle_right", ("TL", "FD"))):
        amended, graded = (SPEC["tables"][t][side] for t in ("amended", "graded"))
        changed = {
            (row, col)
            for row in amended
            for col in amended[row]
            if amended[row][col] != graded[row][col]
        }
        assert changed == {far_cell, ("TL", "MD"), ("TR", "MD")}
        assert graded["TL"]["FD"][1] == graded["TR"]["FD"][1] == "VF"


def test_unknown_table_combine_or_vz_is_a_config_error():
    for kwargs in ({"table": "nope"}, {"combine": "nope"}, {"vz": "nope"}):
        with pytest.raises(ConfigError):
            RuleBase.from_yaml(**kwargs)


def test_no_rule_firing_gives_the_documented_outputs():
    spec = yaml.safe_load(yaml.safe_dump(SPEC))
    spec["variables"]["d_cm"]["sets"] = {"ND": [0, 0, 10], "MD": [30, 40, 50], "FD": [70, 80, 80]}
    rules = RuleBase.from_dict(spec, "amended")
    assert infer_one(0.2, 0.5, 0.3, rules) == (0.0, 3.0)  # d = 20 cm is in no set


# --- API and conventions -------------------------------------------------------------------


def test_batched_infer_broadcasts_and_equals_infer_one():
    rules = RuleBase.from_yaml()
    d_left = np.linspace(0.0, 0.9, 7)[:, None]
    alpha = np.linspace(-2.0, 2.0, 5)[None, :]
    theta, step = infer(d_left, 0.3, alpha, rules)
    assert theta.shape == step.shape == (7, 5)
    for i, j in np.ndindex(7, 5):
        assert (theta[i, j], step[i, j]) == infer_one(d_left[i, 0], 0.3, alpha[0, j], rules)
    assert isinstance(infer(0.2, 0.3, 0.1)[0], float)


def test_target_on_the_left_turns_left_in_si_convention():
    theta, _ = infer_one(0.8, 0.8, math.radians(60))  # open water, target 60 deg to the left
    assert theta > 0.0  # CCW


@pytest.mark.parametrize(("table", "vz", "combine"), CASES)
def test_nearer_obstacle_ahead_means_a_smaller_step(table, vz, combine):
    rules = RuleBase.from_yaml(table, combine, vz)
    steps = [infer_one(d, d, 0.0, rules)[1] for d in (0.05, 0.3, 0.6)]
    assert steps[0] < steps[1] <= steps[2]


@pytest.mark.parametrize("d_m", [0.05, 0.15, 0.3])
def test_head_on_obstacle_with_target_ahead_turns_right_only_when_amended(d_m):
    amended = RuleBase.from_yaml("amended", "nearest_side")
    assert infer_one(d_m, d_m, 0.0, amended)[0] < -0.1  # the tie picks the left table: starboard
    for table in ("printed", "mirrored"):
        assert abs(infer_one(d_m, d_m, 0.0, RuleBase.from_yaml(table))[0]) < 1e-12
    all_rules = RuleBase.from_yaml("amended", "all_rules")  # symmetric: nothing breaks the tie
    assert abs(infer_one(d_m, d_m, 0.0, all_rules)[0]) < 1e-12


@pytest.mark.parametrize("table", ["mirrored", "amended", "graded"])
@pytest.mark.parametrize("d_m", [0.2, 0.4, 0.8])
def test_a_tie_is_broken_by_the_targets_side_so_mirror_images_turn_alike(table, d_m):
    rules = RuleBase.from_yaml(table)
    left = infer_one(d_m, d_m, math.radians(45), rules)  # symmetric corridor, target 45 deg left
    right = infer_one(d_m, d_m, math.radians(-45), rules)
    assert left[0] == pytest.approx(-right[0], abs=1e-9) and left[1] == pytest.approx(right[1])
    old = RuleBase.from_yaml(table, tie="left")
    assert infer_one(d_m, d_m, 0.0, rules) == infer_one(d_m, d_m, 0.0, old)  # alpha = 0: as before


def test_the_left_tie_rule_turns_a_corridor_and_its_mirror_image_differently():
    old = RuleBase.from_yaml("graded", tie="left")  # the earlier rule: the left table fires
    left, right = (math.degrees(infer_one(0.4, 0.4, a, old)[0]) for a in (0.785, -0.785))
    assert abs(left) < 0.1 and right == pytest.approx(-45.0, abs=0.1)  # 0 against -45 deg
    new = RuleBase.from_yaml("graded")
    assert math.degrees(infer_one(0.4, 0.4, math.radians(45), new)[0]) == pytest.approx(45, abs=0.1)


def test_an_unknown_tie_rule_is_a_config_error():
    with pytest.raises(ConfigError, match="tie='right' is unknown"):
        RuleBase.from_yaml(tie="right")


# --- properties ----------------------------------------------------------------------------

distance_m = st.floats(-0.2, 1.5, allow_nan=False) | st.sampled_from([0.0, 0.4, 0.8, math.inf])
bearing_rad = st.floats(-4.0, 4.0, allow_nan=False) | st.sampled_from([0.0, math.pi / 2])


@pytest.mark.parametrize(("table", "combine"), SYMMETRIC)
@settings(max_examples=150, deadline=None)
@given(d_left=distance_m, d_right=distance_m, alpha=bearing_rad)
def test_mirror_symmetry_swapping_sides_and_bearing_negates_theta(
    table, combine, d_left, d_right, alpha
):
    if combine == "nearest_side":
        assume(d_left != d_right or alpha != 0.0)  # a tie at alpha = 0 picks the left table
    rules = RuleBase.from_yaml(table, combine)
    theta, step = infer_one(d_left, d_right, alpha, rules)
    theta_m, step_m = infer_one(d_right, d_left, -alpha, rules)
    assert theta_m == pytest.approx(-theta, abs=1e-9)
    assert step_m == pytest.approx(step, abs=1e-9)


@pytest.mark.parametrize(("table", "vz", "combine"), CASES)
@settings(max_examples=100, deadline=None)
@given(
    d_left=distance_m | st.floats(allow_nan=False),
    d_right=distance_m | st.floats(allow_nan=False),
    alpha=bearing_rad | st.floats(allow_nan=False),
)
def test_outputs_are_finite_and_inside_their_universes(table, vz, combine, d_left, d_right, alpha):
    theta, step = infer_one(d_left, d_right, alpha, RuleBase.from_yaml(table, combine, vz))
    assert -math.pi / 2 <= theta <= math.pi / 2
    assert 0.0 <= step <= 6.0


# --- the response table --------------------------------------------------------------------


@pytest.mark.parametrize("table", list(SPEC["tables"]))
def test_response_table_is_within_2_deg_of_exact(table):
    for combine in COMBINES:
        rules = RuleBase.from_yaml(table, combine)
        if combine == "all_rules" and table != "graded":
            continue  # the 3-D volume takes a second or two: check the default rule table only
        theta_err_deg, step_err = table_error(
            ResponseTable.build(rules), n_random=10_000, max_centres=50_000
        )
        assert theta_err_deg < 2.0
        assert step_err < 0.1


@pytest.mark.parametrize(
    ("combine", "grid"), [("nearest_side", (None, 1.0)), ("all_rules", (4, 4))]
)
def test_compiled_and_scipy_tables_agree(combine, grid):
    compiled = ResponseTable.build(RuleBase.from_yaml(combine=combine), *grid)
    scipy = dataclasses.replace(compiled, interpolator="scipy")
    rng = np.random.default_rng(3)
    d_left, d_right = rng.uniform(-0.1, 1.0, (2, 500))
    alpha = rng.uniform(-2, 2, 500)
    np.testing.assert_allclose(
        compiled.infer(d_left, d_right, alpha), scipy.infer(d_left, d_right, alpha), atol=1e-9
    )
    assert compiled.infer_one(0.2, 0.3, 0.1) == pytest.approx(scipy.infer_one(0.2, 0.3, 0.1))
