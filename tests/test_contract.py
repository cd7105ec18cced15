"""The observation declared once (``sandbox.contract.OBSERVATION``): the env's space, bounds,
normalisation, the kernel's columns and the env docstring's table all follow it."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

import sandbox
from sandbox import contract
from sandbox.env import SPEED_BOUND_M_S, YAW_RATE_BOUND_RAD_S, SURParallelEnv
from sandbox.sensing.observe import COLUMNS, KERNEL_FIELDS

LABELS = {
    "max_range": "max range",
    "diagonal": "tank diag.",
    "speed_bound": f"{SPEED_BOUND_M_S:g}",
    "yaw_rate_bound": f"{YAW_RATE_BOUND_RAD_S:g}",
}
"""How the env docstring's table writes each named bound."""


def label(bound: float | str) -> str:
    """A bound as the docstring's table writes it."""
    if isinstance(bound, str):
        sign, name = ("-", bound[1:]) if bound.startswith("-") else ("", bound)
        return sign + LABELS[name]
    if abs(bound) == math.pi:
        return "-pi" if bound < 0 else "pi"
    return f"{bound:g}"


def docstring_rows() -> list[list[str]]:
    """The observation table of the env's docstring, one list of cells per index."""
    doc = SURParallelEnv.__doc__
    table = doc[doc.index("## Observation Space") : doc.index("## Rewards")]
    return [
        [cell.strip() for cell in line.strip().strip("|").split("|")]
        for line in table.splitlines()
        if re.match(r"\s*\|\s*\d+\s*\|", line)
    ]


def test_the_layout_keeps_indices_0_to_8():
    names = [field.name for field in contract.OBSERVATION]
    assert names[:9] == ["L1", "L2", "R1", "R2", "ALPHA", "DISTANCE", "U", "V", "R"]
    assert (contract.L1, contract.R2, contract.ALPHA, contract.DISTANCE) == (0, 3, 4, 5)
    assert (contract.U, contract.V, contract.R) == (6, 7, 8)
    assert len(names) == contract.OBS_SIZE
    assert set(contract.QUANTITIES) >= {
        getattr(f, part).lstrip("-")
        for f in contract.OBSERVATION
        for part in ("low", "high", "scale")
        if isinstance(getattr(f, part), str)
    }


def test_the_env_docstring_table_matches_the_declaration():
    rows = docstring_rows()
    assert len(rows) == contract.OBS_SIZE
    for k, (row, field) in enumerate(zip(rows, contract.OBSERVATION, strict=True)):
        number, _, unit, low, high = row
        assert int(number) == k, row
        assert (unit, low, high) == (field.unit, label(field.low), label(field.high)), field.name


def test_the_kernel_writes_every_field_once():
    assert sorted(KERNEL_FIELDS) == sorted(f.name for f in contract.OBSERVATION)
    assert sorted(COLUMNS.tolist()) == list(range(contract.OBS_SIZE))


@pytest.mark.parametrize("normalize", [False, True])
def test_the_space_and_scale_are_the_declared_bounds(normalize):
    env = sandbox.parallel_env(scenario="front", normalize_obs=normalize)
    xmin, ymin, xmax, ymax = env.world.spec.bounds
    quantities = {
        "max_range": env.sonar_params.max_range_m,
        "diagonal": math.hypot(xmax - xmin, ymax - ymin),
        "speed_bound": SPEED_BOUND_M_S,
        "yaw_rate_bound": YAW_RATE_BOUND_RAD_S,
        "top_speed": env.robot.top_speed_m_s,
        "top_yaw_rate": env.robot.top_yaw_rate_rad_s,
    }
    low, high, scale = (np.array(c) for c in contract.bounds(quantities))
    np.testing.assert_array_equal(env.obs_scale, scale.astype(np.float32))
    space = env.observation_space("sur_0")
    if normalize:
        low, high = np.maximum(low, -scale) / scale, np.minimum(high, scale) / scale
    np.testing.assert_array_equal(space.low, low.astype(np.float32))
    np.testing.assert_array_equal(space.high, high.astype(np.float32))
    assert high[contract.L1] == (1.0 if normalize else 0.8)  # conf/sonar/us1000.yaml


def test_a_missing_quantity_is_named():
    with pytest.raises(KeyError, match="diagonal"):
        contract.bounds({name: 1.0 for name in contract.QUANTITIES if name != "diagonal"})
