"""skrl's MAPPO (examples/11) trains through robots' arrivals behind ``FixedAgents(every_slot=
True)``: losses finite, robot-episodes ended, successes counted."""

from __future__ import annotations

import math

import pytest

from tests.helpers.recipes import QUICK, example

pytest.importorskip("skrl")


def test_skrl_mappo_trains_through_arrivals():
    agent, tally = example("11_skrl_mappo").train(600, **QUICK)  # two updates of 256 steps
    losses = [v for k, values in agent.tracking_data.items() if "Loss" in k for v in values]
    assert losses and all(math.isfinite(v) for v in losses)
    assert tally.episodes >= 4 * 4
    assert tally.successes >= 1
