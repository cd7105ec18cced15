# Parameter-shared PPO on the env: `python -m experiments.train scenario=multi robots=4 steps=2e6`
# writes results/train/<timestamp>_<pid>/ (results/train/latest points at the newest): the
# policy, its normalisation, the resolved config, the learning curve and its progress log.
defaults:
  - env: default                 # episode length, stepping, reward weights (conf/env)
  - robot: sur                   # the SUR's hydrodynamics and jets (conf/robot)
  - sonar: us1000                # the four rangers (conf/sonar)
  - sensor: [sonar]              # what the robots carry (conf/sensor): sensor=[sonar,compass] adds
                                 # a heading compass after observation index 8
  - current: null                # water that moves (conf/current): current=vortex, or
                                 # current=[tidal,vortex]; null: the scenario's uniform current
  - scenario: multi              # the arena to learn in (conf/scenario)
  - train: ppo                   # the learner and its hyperparameters (conf/train)
  - hydra: default               # results folders (conf/hydra/default.yaml)
  - _self_

env:
  normalize_obs: true            # observations in [-1, 1] by their physical bounds

name: train                      # results/<name>/<timestamp>_<pid>/
steps: 2000000                   # agent-steps to train (one robot's control step is one)
seed: 0                          # seeds the episode streams, the policy's weights and its sampling
n_envs: 4                        # worlds stepped together, each with `robots` slots
n_procs: 1                       # worker processes stepping them (1 = this process)
log_every: 50000                 # agent-steps between progress lines and curve rows
init: null                       # a run folder to continue from (its policy, critic and
                                 # statistics; e.g. a second phase with another reward)

# Overrides of the scenario's own values; null keeps the scenario's.
robots: 4                        # number of robots (count)
obstacles: null
obstacle_speed: null
target: null
start: null

hydra:
  callbacks:
    latest:                      # results/train/latest -> the newest training run
      link: ${results_root:}/train/latest
