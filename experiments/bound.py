"""``python -m experiments.bound agent=orca``: what a task allows, from why robots fail on it.

Runs a controller (by default the privileged ORCA, which knows every robot's and mover's
position and velocity) over the sweep's seeds of a condition (by default ``multi`` with 4
robots) and sorts every robot-episode by how it ended (``experiments.analysis.census``):
success, a timeout without contact, or the kind of its first contact, the one that cost it
success (``mover from behind``, ``mover ahead``, ``robot at the centre``, ``robot elsewhere``,
``static obstacle``, ``wall``). A mover from behind cannot be avoided: the movers are as fast
as the robot, and its four sonar beams (+-30, +-90 deg) never see one coming.

It prints the table, and the estimate of the bound: the success rate if every failure but the
``mover from behind`` contacts were avoided. That is an estimate, not a proof: a robot flying
another path meets the movers at other times. Any key of ``conf/job.yaml`` can be set on the
command line (``scenario=multi robots=8 seeds=30 agent=fuzzy``).
"""

from __future__ import annotations

import sys
from collections import Counter

import numpy as np

from experiments.analysis.census import KINDS, episode_outcomes
from experiments.launching import cli, job, preflight

DEFAULTS = {"scenario": ["scenario=multi", "robots=4"], "agent": ["agent=orca"]}
"""The condition when the command line does not name a scenario, or an agent."""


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
    cfg = preflight.job_config("job", overrides)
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
