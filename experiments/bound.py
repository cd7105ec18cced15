"""``python -m experiments.bound agent=orca``: what a task allows, from why robots fail on it.

Runs a controller (by default the privileged ORCA, which knows every robot's and mover's
position and velocity) over the sweep's seeds of a condition (by default ``multi`` with 4
robots) and sorts every robot-episode by how it ended: success, a timeout without contact, or
the kind of its first contact, the one that cost it success:

- ``mover from behind``: a moving obstacle touched it from more than 90 deg off its bow. The
  movers are as fast as the robot's top speed, so a robot cannot outrun one that closes from
  behind, and its four sonar beams (+-30, +-90 deg) never see it coming.
- ``mover ahead``: a moving obstacle within 90 deg of its bow.
- ``robot at the centre`` / ``robot elsewhere``: another robot, within ``centre_m`` of the
  ring's centre (where every path crosses) or not.
- ``static obstacle``, ``wall``.

It prints the table, and the estimate of the bound: the success rate if every failure but the
``mover from behind`` contacts were avoided. That is an estimate, not a proof: a robot flying
another path meets the movers at other times. Any key of ``conf/job.yaml`` can be set on the
command line (``scenario=multi robots=8 seeds=30 agent=fuzzy``).
"""

from __future__ import annotations

import math
import sys
from collections import Counter

import numpy as np
from hydra import compose, initialize_config_module

from agents.base import act_all
from experiments import cli, job
from experiments.episode import controller_seed

DEFAULTS = {"scenario": ["scenario=multi", "robots=4"], "agent": ["agent=orca"]}
"""The condition when the command line does not name a scenario, or an agent."""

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


def episode_outcomes(env, controllers, seed: int) -> list[tuple[str, bool, int]]:
    """Each robot's (kind of end, reached, contacts) in the episode ``seed``."""
    obs, _ = env.reset(seed=seed)
    for i, controller in enumerate(controllers):
        controller.reset(controller_seed(seed, i))
        if hasattr(controller, "attach"):
            controller.attach(env, i)
    agents = list(env.possible_agents)
    first: list[str | None] = [None] * len(agents)
    last: dict[str, dict] = {}
    while env.agents:
        active = list(env.agents)
        index = [agents.index(a) for a in active]
        actions = act_all([controllers[i] for i in index], np.stack([obs[a] for a in active]))
        obs, _, _, _, infos = env.step(dict(zip(active, actions, strict=True)))
        last.update(infos)
        for i in index:
            if first[i] is None and infos[agents[i]]["contacts"] > 0:
                first[i] = contact_kind(env.scene(), i)
    outcomes = []
    for i, agent in enumerate(agents):
        reached, contacts = bool(last[agent]["reached"]), int(last[agent]["contacts"])
        end = "success" if reached else "timeout, no contact"
        outcomes.append((first[i] or end, reached, contacts))
    return outcomes


def main(overrides: list[str]) -> None:
    """Run the condition and print the table of ends and the bound's estimate (with ``-h`` or
    ``--help``, this module's description)."""
    if any(item in ("-h", "--help") for item in overrides):
        print(__doc__.strip())
        return
    keys = {item.split("=", 1)[0] for item in overrides}
    overrides = [item for key, items in DEFAULTS.items() if key not in keys for item in items] + [
        *overrides
    ]
    with initialize_config_module("conf", version_base="1.3"):
        cfg = compose("job", overrides=overrides)
    job.check(cfg)
    env = job.make_env(cfg)
    controllers = job.make_controllers(cfg, len(env.possible_agents))
    kinds: Counter[str] = Counter()
    contacts = []
    for seed in job.seeds_of(cfg):
        for kind, _, count in episode_outcomes(env, controllers, seed):
            kinds[kind] += 1
            contacts.append(count)
    n = sum(kinds.values())
    print(f"{' '.join(overrides)}: {n} robot-episodes, {np.mean(contacts):.2f} contacts a robot")
    print("| end (first contact) | robot-episodes | share |")
    print("| --- | ---: | ---: |")
    for kind in KINDS:
        print(f"| {kind} | {kinds[kind]} | {kinds[kind] / n:.1%} |")
    unavoidable = kinds["mover from behind"]
    print(
        f"bound estimate: success <= {(n - unavoidable) / n:.1%} "
        f"({unavoidable} of {n} first contacts are movers from behind)"
    )


if __name__ == "__main__":
    with cli.bad_input_exits():
        main(sys.argv[1:])
