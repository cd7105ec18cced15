# @package _global_
# reading=constant: reading=paper, but the fuzzy robot flies a constant cruise speed and S_a is
# a step length only. Rests on Fig. 5 ("step size S_a"), Sec. 5.1 (the jets' thrust held the
# same) and ref. [16]'s step-optimal planner; gives up Sec. 3.1's "the closer, the slower".
defaults:
  - paper
  - _self_
reading:
  name: constant
  fuzzy:
    speed_mode: constant
