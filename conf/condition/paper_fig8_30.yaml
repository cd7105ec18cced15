# @package _global_
# The paper's Fig. 8 simulation: an unknown field of 30 random static obstacles.
defaults:
  - override /scenario: random
obstacles: 30                    # static obstacles (count)
