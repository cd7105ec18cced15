# The leaderboard (`python -m experiments.leaderboard`): every controller on every named task,
# two sweeps per task (the planners, the learned policy with its sensors), then one table.
# Each task is a list of the sweep's overrides; `checkpoint` is the learned policy that plays
# it, `sensors` what that policy was trained with (null: the default sonar alone).
seeds: 30                        # episodes per task and controller (count)
agents: [fuzzy, basic, apf, orca, random]  # the controllers besides the learned one
hand_written: [fuzzy, basic, apf, orca (privileged)]  # their labels in the tables; the best
                                 # of these on a task (success, then contacts) is its reference
tasks:
  solo:                          # the easy task: one robot, static obstacles, no mover
    overrides: [scenario=solo]
    checkpoint: checkpoints/ppo_solo
    sensors: null
  front:                         # the paper's front experiment: a mover head-on
    overrides: [scenario=front]
    checkpoint: checkpoints/ppo_solo
    sensors: null
  side:                          # the paper's side experiment: a mover from the side
    overrides: [scenario=side]
    checkpoint: checkpoints/ppo_solo
    sensors: null
  random20:                      # the paper's Fig. 8 field, 20 static obstacles
    overrides: [scenario=random, obstacles=20]
    checkpoint: checkpoints/ppo_solo
    sensors: null
  random30:                      # the same with 30
    overrides: [scenario=random, obstacles=30]
    checkpoint: checkpoints/ppo_solo
    sensors: null
  multi4:                        # 4 robots crossing the ring's centre, a mover across it
    overrides: [scenario=multi, robots=4]
    checkpoint: checkpoints/ppo_multi4_neighbours
    sensors: [sonar, neighbours]
  multi8:                        # the same with 8 robots
    overrides: [scenario=multi, robots=8]
    checkpoint: checkpoints/ppo_multi4_neighbours
    sensors: [sonar, neighbours]
  eddy4:                         # multi with 4 robots across a Lamb-Oseen eddy (scenario=eddy)
    overrides: [scenario=eddy, robots=4]
    checkpoint: checkpoints/ppo_multi4_neighbours
    sensors: [sonar, neighbours]
  multi4_current:                # multi with 4 robots in a uniform cross current of 0.02 m/s
    overrides: [scenario=multi, robots=4, current=cross]
    checkpoint: checkpoints/ppo_multi4_neighbours
    sensors: [sonar, neighbours]
