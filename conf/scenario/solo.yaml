# The easy task: one robot crosses the multi arena past its static obstacles, with no other robot
# and no moving obstacle. The start lies on the ring, at a random angle per seed, and the target
# is the opposite point: a 2.8 m straight line, with the field's obstacles drawn around it.
defaults:
  - multi@_here_                 # the ring, its tank and its static field (conf/scenario/multi.yaml)
  - _self_
name: solo                       # the scenario column of the result tables
robots: 1                        # number of robots
movers: []                       # no moving obstacle
obstacle_speed: 0.0              # m/s; no movers here
max_time_s: 120.0                # this arena's episode time limit (s): a 2.8 m path at 5-10 cm/s
