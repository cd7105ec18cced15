# @package _global_
# reading=proportional: reading=paper, but speed = S_a / 6 of top speed (Sec. 3.1 taken
# literally, S_a on its [0, 6] universe as a speed): open water flies the VF centroid, about
# 80 % of top speed, so it gives up Sec. 4.2's "the robot's motion speed ... [is] the same".
defaults:
  - paper
  - _self_
reading:
  name: proportional
  fuzzy:
    speed_mode: proportional
