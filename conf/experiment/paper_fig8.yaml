# @package _global_
# The paper's Fig. 8: fuzzy against basic in unknown fields of 20 and 30 random static obstacles.
# python -m experiments.sweep experiment=paper_fig8
defaults:
  - override /scenario: random

name: paper_fig8                 # results/paper_fig8/<timestamp>_<pid>/

hydra:
  sweeper:
    params:
      agent: fuzzy,basic
      obstacles: 20,30           # static obstacles (count)
