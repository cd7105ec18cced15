# @package _global_
# How fast may the obstacle ahead move? Fuzzy against basic on the front scenario, its mover's
# speed swept over the paper's simulated 20-50 cm/s and slower. Sonar noise on.
# python -m experiments.sweep experiment=speeds (scenario=side for the crossing obstacle)
defaults:
  - /condition: paper_front      # scenario=front sonar=noisy (conf/condition)

name: speeds                     # results/speeds/<timestamp>_<pid>/

hydra:
  sweeper:
    params:
      agent: fuzzy,basic
      obstacle_speed: 0.03,0.1,0.2,0.3,0.4,0.5   # speed of the moving obstacle (m/s)
