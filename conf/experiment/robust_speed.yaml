# @package _global_
# Robustness of reading=paper: the mover at 2 and 5 cm/s instead of 3 cm/s.
# Never used to choose a reading. python -m experiments.sweep experiment=robust_speed
defaults:
  - /condition: paper_front

name: robust_speed               # results/robust_speed/<timestamp>_<pid>/

hydra:
  sweeper:
    params:
      condition: paper_front,paper_side
      obstacle_speed: 0.02,0.05    # m/s
      agent: fuzzy,basic
