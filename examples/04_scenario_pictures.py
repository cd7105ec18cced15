"""Render every scenario (each conf/scenario/*.yaml) 15 s into an episode of the fuzzy planner:
the pictures of the README and the docs.

Writes ``docs/figures/scenario_<name>.png`` (or into the folder given as argument).
"""

import sys
from pathlib import Path

import imageio.v3 as iio
import numpy as np

import agents
import sandbox
from agents.base import act_all
from sandbox.config.files import config_names

out = Path(sys.argv[1] if len(sys.argv) > 1 else "docs/figures")
out.mkdir(parents=True, exist_ok=True)
for name in config_names("scenario"):  # every conf/scenario/*.yaml, as configured
    env = sandbox.parallel_env(scenario=name, render_mode="rgb_array", render_size=(480, 384))
    obs, _ = env.reset(seed=1)
    controllers = [agents.make("fuzzy") for _ in env.possible_agents]
    for _ in range(150):
        if not env.agents:
            break
        actions = act_all(
            [controllers[int(a[4:])] for a in env.agents], np.stack([obs[a] for a in env.agents])
        )
        obs, *_ = env.step(dict(zip(env.agents, actions, strict=True)))
        env.render()  # keep the trails growing
    iio.imwrite(out / f"scenario_{name}.png", env.render())
    print(out / f"scenario_{name}.png")
