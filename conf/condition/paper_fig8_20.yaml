# @package _global_
# The paper's Fig. 8 simulation: an unknown field of 20 random static obstacles.
defaults:
  - override /scenario: random
obstacles: 20                    # static obstacles (count)
