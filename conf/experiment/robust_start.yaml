# @package _global_
# Robustness of reading=paper: the start moved 0.15 m to either side of the start-target line.
# Never used to choose a reading. python -m experiments.sweep experiment=robust_start
defaults:
  - /condition: paper_front

name: robust_start               # results/robust_start/<timestamp>_<pid>/

hydra:
  sweeper:
    params:
      condition: paper_front,paper_side
      scenario.start_lateral_offset_m: -0.15,0.15   # m, left > 0
      agent: fuzzy,basic
