# @package _global_
# The paper's readings side by side (conf/reading): every reading x {front, side} x {fuzzy,
# basic}, sonar noise on, 30 seeds. python -m experiments.sweep experiment=readings
defaults:
  - /condition: paper_front      # swept below with paper_side

name: readings                   # results/readings/<timestamp>_<pid>/

hydra:
  sweeper:
    params:
      reading: paper,previous,constant,proportional,no_gate,crossing,basic_target
      condition: paper_front,paper_side
      agent: fuzzy,basic
