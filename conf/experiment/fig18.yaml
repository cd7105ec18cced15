# @package _global_
# Fig. 18's error read as the deviation between a simulated and a real run: each seed of the
# front and side experiments run with ideal sonar in still water (sim_*) and with noisy sonar
# and a 0.5 cm/s current (real_*); experiments.reproduce pairs them by seed.
# python -m experiments.sweep experiment=fig18
defaults:
  - /condition: sim_front

name: fig18                      # results/fig18/<timestamp>_<pid>/

hydra:
  sweeper:
    params:
      condition: sim_front,real_front,sim_side,real_side
      reading: paper,previous
      agent: fuzzy,basic
