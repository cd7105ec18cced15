"""Use a controller of your own (examples/my_controller.py) through the same episode loop."""

import sys
from pathlib import Path

import agents
import sandbox
from experiments.analysis.episode import run_episode

sys.path.insert(0, str(Path(__file__).parent))  # make my_controller importable

controller = agents.instantiate({"_target_": "my_controller.Bug0", "gain": 2.0})
episode = run_episode(sandbox.parallel_env(scenario="side"), [controller], seed=0)
print({k: episode.rows[0][k] for k in ("reached", "collisions", "time_s", "path_length_m")})
