"""Step the PettingZoo env with random actions and print what one robot senses."""

import sandbox

env = sandbox.parallel_env(scenario="multi", robots=4)
observations, infos = env.reset(seed=0)
for _ in range(100):
    actions = {agent: env.action_space(agent).sample() for agent in env.agents}
    observations, rewards, terminations, truncations, infos = env.step(actions)
print("sonar of sur_0 (L1, L2, R1, R2, m):", observations["sur_0"][:4].round(3))
print("ground truth of sur_0:", infos["sur_0"])
