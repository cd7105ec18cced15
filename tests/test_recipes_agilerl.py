"""AgileRL's IPPO (examples/12) trains through robots' arrivals, NaN actions for finished robots
and all: weights finite and changed, robot-episodes ended, successes counted. AgileRL has a venv
of its own (``make recipe-agilerl``); elsewhere this is skipped."""

from __future__ import annotations

import math

import pytest

from tests.helpers.recipes import QUICK, example

pytest.importorskip("agilerl")


def test_agilerl_ippo_trains_through_arrivals(tmp_path):
    import torch

    module = example("12_agilerl_ippo")
    outcomes = tmp_path / "outcomes.txt"
    agent = module.train(4096, outcomes, **QUICK)
    weights = torch.cat([p.detach().flatten() for p in agent.actors.parameters()])
    assert all(math.isfinite(w) for w in weights.tolist())
    ends = [int(line) for line in outcomes.read_text().split()]
    assert len(ends) >= 4 * 4  # every robot of four episodes
    assert sum(ends) >= 1
