# One condition of the study: the environment, the robot, its sonar, the scenario and the agent,
# run for `seeds` episodes in one process (experiments/launching/job.py). The primary configs sweep.yaml,
# run.yaml and reproduce.yaml start from this one; every key here can be set on their command
# lines (e.g. `obstacles=30`, `agent=basic`, `sonar=noisy`, `sonar.noise_std_m=0.01`).
defaults:
  - env: default                 # episode length, stepping, arrival tolerance (conf/env)
  - robot: sur                   # the SUR's hydrodynamics and jets (conf/robot)
  - sonar: us1000                # the four rangers; sonar=noisy for noise and dropouts (conf/sonar)
  - sensor: [sonar]              # what the robots carry (conf/sensor): sensor=[sonar,compass] adds
                                 # a heading compass after observation index 8
  - current: null                # water that moves (conf/current): current=vortex, or
                                 # current=[tidal,vortex]; null: the scenario's uniform current
  - scenario: random             # front | side | front_agents | random | multi | solo | eddy (conf/scenario)
  - agent: fuzzy                 # fuzzy | basic | apf | random | learned | orca | external
  - reading: paper               # how the paper's conflicting sentences are read (conf/reading):
                                 # paper | previous | constant | proportional | no_gate | crossing | basic_target
  - _self_

checkpoint: null                 # agent=learned: a run folder of experiments.train
label_checkpoint: false          # the learned agent's label names its checkpoint folder
                                 # (learned[ppo_solo]); a sweep of several checkpoints sets it

seeds: 30                        # episodes of the condition (count)
seed_offset: 0                   # episode k uses seed seed_offset + k
chunk: auto                      # seeds per job (count): a count splits a condition's seeds into
                                 # jobs of that many (the sweep adds part=0,1,..); auto: enough
                                 # jobs to keep every worker busy (experiments/sweep.py); null:
                                 # one job per condition. The rows are the same either way
part: 0                          # which chunk of the seeds this job runs (set by the sweep)

# Overrides of the scenario's own values; null keeps the scenario's.
obstacles: null                  # static obstacles: a count drawn at random, or a list of shapes
obstacle_speed: null             # speed of the moving obstacles (m/s)
robots: null                     # number of robots (count; scenario=multi)
target: null                     # the robot's target [x, y] (m, tank frame)
start: null                      # the robot's start [x, y] (m, tank frame)
