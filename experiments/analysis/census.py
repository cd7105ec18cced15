"""A census of how robot-episodes end: success, a timeout without contact, or the kind of the
first contact, the one that cost the robot its success.

The kinds (``KINDS``), read from the env's public views, never from the world:

- ``mover from behind``: a moving obstacle touched the robot from more than 90 deg off its bow.
  The movers are as fast as the robot's top speed, so a robot cannot outrun one that closes from
  behind, and its four sonar beams (+-30, +-90 deg) never see it coming.
- ``mover ahead``: a moving obstacle within 90 deg of its bow.
- ``robot at the centre`` / ``robot elsewhere``: another robot, within ``CENTRE_M`` of the
  tank's centre (where every path of the ring crosses) or not.
- ``static obstacle``, ``wall``.

The census reads the episode loop's steps (``experiments.analysis.episode.run_episode`` with
``watch=``): it runs no loop of its own.
"""

from __future__ import annotations

import math

import numpy as np

from experiments.analysis.episode import run_episode

CENTRE_M = 0.5
"""Radius (m) around the ring's centre inside which a robot-robot contact counts as central."""

CONTACT_M = 0.005
"""Slack (m) within which a mover or robot counts as the surface the robot touches."""

KINDS = (
    "success",
    "timeout, no contact",
    "mover from behind",
    "mover ahead",
    "robot at the centre",
    "robot elsewhere",
    "static obstacle",
    "wall",
)


def contact_kind(scene, robot: int) -> str:
    """What robot ``robot`` is touching in ``scene`` (an ``env.scene()``), in the terms of
    ``KINDS``: the nearest surface, read from the public views, not from the world."""
    x, y, psi = scene.robot_poses[robot]
    hull = scene.robot_radius_m[robot]
    gaps = {"wall": scene.wall_clearance_m[robot], "static obstacle": np.inf}
    movers = np.hypot(*(scene.mover_positions - (x, y)).T) - scene.mover_radius_m - hull
    others = np.hypot(*(scene.robot_poses[:, :2] - (x, y)).T) - scene.robot_radius_m - hull
    others[robot] = np.inf
    gaps["mover"] = movers.min(initial=np.inf)
    gaps["robot"] = others.min(initial=np.inf)
    if min(gaps["mover"], gaps["robot"]) > scene.obstacle_clearance_m[robot] + CONTACT_M:
        gaps["static obstacle"] = scene.obstacle_clearance_m[robot]
    kind = min(gaps, key=gaps.get)
    if kind == "mover":
        mx, my = scene.mover_positions[int(np.argmin(movers))]
        bearing = math.atan2(my - y, mx - x) - psi
        off_bow = abs(math.atan2(math.sin(bearing), math.cos(bearing)))
        return "mover from behind" if off_bow > math.pi / 2 else "mover ahead"
    if kind == "robot":
        xmin, ymin, xmax, ymax = scene.bounds
        central = math.dist((x, y), ((xmin + xmax) / 2, (ymin + ymax) / 2)) < CENTRE_M
        return "robot at the centre" if central else "robot elsewhere"
    return kind


class FirstContacts:
    """A ``watch`` of ``run_episode``: the kind of each robot's first contact, or None."""

    def __init__(self, robots: int):
        self.kinds: list[str | None] = [None] * robots

    def __call__(self, env, stepped: list[int], infos: dict[str, dict]) -> None:
        agents = env.possible_agents
        for i in stepped:
            if self.kinds[i] is None and infos[agents[i]]["contacts"] > 0:
                self.kinds[i] = contact_kind(env.scene(), i)


def episode_outcomes(env, controllers, seed: int) -> list[tuple[str, bool, int]]:
    """Each robot's (kind of end, reached, contacts) in the episode ``seed``."""
    first = FirstContacts(len(env.possible_agents))
    rows = run_episode(env, controllers, seed, watch=first).rows
    outcomes = []
    for kind, row in zip(first.kinds, rows, strict=True):
        reached = bool(row["reached"])
        end = "success" if reached else "timeout, no contact"
        outcomes.append((kind or end, reached, int(row["collisions"])))
    return outcomes
