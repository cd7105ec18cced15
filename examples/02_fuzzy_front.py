"""Drive the paper's fuzzy controller through the front scenario and print the outcome."""

import agents
import sandbox
from experiments.analysis.episode import run_episode

env = sandbox.parallel_env(scenario="front")
episode = run_episode(env, [agents.make("fuzzy")], seed=0)
row = episode.rows[0]
print(
    f"reached={row['reached']} contacts={row['collisions']} time={row['time_s']:.1f} s "
    f"path={row['path_length_m']:.2f} m"
)
