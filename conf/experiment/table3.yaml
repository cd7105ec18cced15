# @package _global_
# Table 3's simulated mover speeds (20-50 cm/s as the OCR reads them): are the front and side
# runs collision-free? An episode ends at its first contact (the claim is about contact, and
# the runs are then short). python -m experiments.sweep experiment=table3
defaults:
  - /condition: paper_front

name: table3                     # results/table3/<timestamp>_<pid>/
env:
  terminate_on_collision: true

hydra:
  sweeper:
    params:
      condition: paper_front,paper_side
      obstacle_speed: 0.2,0.3,0.5  # m/s
      reading: paper,previous
      agent: fuzzy,basic
