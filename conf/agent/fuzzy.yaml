# The paper's Mamdani fuzzy planner (Sec. 3.1): sonar minima per side and the target bearing in,
# a heading change theta and a motion step S_a out, flown by the shared pilot.
defaults:
  - /pilot: default
  - _self_
_target_: agents.fuzzy.controller.FuzzyController
label: fuzzy                     # the agent's name in result tables
table: graded                    # rule table in conf/fuzzy/rules.yaml: graded | amended | mirrored | printed
combine: nearest_side            # nearest_side (the nearer side's table) | all_rules (one 18-rule FIS)
vz: VS                           # how to read the printed table's "VZ": VS (slowest set) | stop
inference: exact                 # exact (compiled Mamdani) | table (the paper's precomputed response table)
speed_per_step: 0.16667          # speed as a fraction of top speed per unit of S_a (S_a / 6)
robot: sur                       # robot model the pilot is tuned on (conf/robot)
sonar: us1000                    # sonar whose max range means "no echo" (conf/sonar)
ignore_beyond_target: true       # an echo farther than the target is not in the way (our amendment)
