# @package _global_
# The paper's moving obstacle on the side (Sec. 4.2, Fig. 10, 17, Table 4), with the sonar's
# noise and dropouts on, as in the tank.
defaults:
  - override /scenario: side
  - override /sonar: noisy
