"""What the recipe smoke tests share: a task where robots arrive within a few hundred steps, and
the loader of an ``examples/`` file as a module."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import ModuleType

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

ROBOTS = 4
LANE_GAP_M = 0.45  # lanes this far apart: robots never meet
RUN_M = 0.15  # start to target (m): an untrained policy arrives now and then

QUICK = {
    "scenario": {
        "name": "lanes",
        "builder": "fixed",
        "tank_m": [0.0, 0.0, 1.0, 0.4 + LANE_GAP_M * ROBOTS],
        "robots": [
            {"start": [0.35, y], "target": [0.35 + RUN_M, y], "heading_deg": None}
            for y in (0.4 + LANE_GAP_M * i for i in range(ROBOTS))
        ],
        "obstacles": [],
        "movers": [],
        "jitter": {"start_m": 0.02, "heading_deg": 10.0, "mover_delay_s": 0.0},
        "current": {"speed_m_s": 0.0, "heading_deg": 0.0},
        "max_time_s": 10.0,
    },
    "normalize_obs": True,
}
"""Four robots in lanes, 0.15 m from their targets, 10 s episodes: the smoke tests' task."""


def example(name: str) -> ModuleType:
    """The example file ``examples/<name>.py``, imported as a module (not run)."""
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
