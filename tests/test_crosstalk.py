"""Sonar cross-talk against geometry worked out by hand: two robots face each other on the x
axis, each with one beam on its bow (20 deg wide), centres D apart, hulls of radius R, so the
transducers are d = D - 2R apart and each robot's true echo, off the other's hull, is d."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sandbox.config.rules import ConfigError
from sandbox.params import sonar_params
from sandbox.physics.world import RobotSpec, WorldSpec
from tests.helpers.worlds import sensed

R, D, C = 0.155, 1.0, 1500.0
GAP = D - 2 * R  # 0.69 m between the transducers


def pair(heading_b=math.pi, offset_b=0.0, seed=0, **sonar):
    robots = [RobotSpec((0.0, 0.0), 0.0, (1, 1)), RobotSpec((D, offset_b), heading_b, (1, 1))]
    params = sonar_params(mount_deg=[0.0], aperture_deg=20.0, **sonar)
    return sensed(WorldSpec((-5, -5, 5, 5), robots), sonar=params, seed=seed)


def test_without_crosstalk_each_robot_reads_the_others_hull():
    assert pair().readings[:, 0] == pytest.approx([GAP, GAP], abs=1e-3)


def test_pinging_at_once_each_hears_the_others_ping_at_half_the_distance():
    assert pair(crosstalk=True).readings[:, 0] == pytest.approx([GAP / 2, GAP / 2], abs=1e-9)


def test_slots_never_overlap_so_the_true_echo_is_read():
    assert pair(crosstalk=True, ping="slots").readings[:, 0] == pytest.approx([GAP, GAP], abs=1e-3)


def test_a_random_phase_reads_the_ping_where_it_lands_in_the_listening_window():
    window = 2 * 0.8 / C  # 1.07 ms: A listens this long for its own echo
    heard = 0
    for seed in range(200):
        world = pair(crosstalk=True, ping="random", seed=seed, period_s=0.002)
        phases = world.sonar._phases
        for a, b in ((0, 1), (1, 0)):
            lead = (phases[b] - phases[a]) % 0.002
            arrivals = [t for t in (lead + GAP / C, lead - 0.002 + GAP / C) if 0 <= t <= window]
            expected = max(0.02, min([GAP, *(C * t / 2 for t in arrivals)]))  # 2 cm blind zone
            assert world.readings[a, 0] == pytest.approx(
                expected, abs=1e-3 if not arrivals else 1e-9
            )
            heard += bool(arrivals) and expected < GAP
    assert heard > 50  # a period of 2 ms: about half the phases land in the 1.07 ms window


def test_a_ping_is_heard_only_when_each_lies_in_the_others_beam():
    turned = pair(heading_b=math.pi / 2, crosstalk=True)  # B's beam points up, away from A
    assert turned.readings[0, 0] == pytest.approx(GAP, abs=5e-3)  # A reads B's hull only
    aside = pair(offset_b=0.5, crosstalk=True)  # B beside A's beam: outside its 10 deg half-cone
    assert aside.readings[0, 0] == pytest.approx(0.8)  # nothing: no echo, no ping


def test_the_default_four_beams_hear_a_robot_facing_them_on_the_front_beams():
    robots = [RobotSpec((0.0, 0.0), 0.0, (1, 1)), RobotSpec((D, 0.0), math.pi, (1, 1))]
    world = sensed(WorldSpec((-5, -5, 5, 5), robots), sonar=sonar_params(crosstalk=True))
    quiet = sensed(WorldSpec((-5, -5, 5, 5), robots))
    # L2 (+30 deg) of A and R1 (-30 deg from B's bow) of B: transducers at the same height, 2 R
    # cos 30 nearer than the centres; each lies on the other's cone's edge (30 deg half-width)
    d = D - 2 * R * math.cos(math.radians(30))
    front = world.readings[0, 1:3]
    assert np.all(front <= quiet.readings[0, 1:3] + 1e-12)
    assert min(front) == pytest.approx(d / 2, abs=1e-9)


def test_a_bad_ping_mode_is_a_one_line_error():
    with pytest.raises(ConfigError, match=r"sonar.ping='often' must be one of \['same', 'random'"):
        sonar_params(ping="often")
