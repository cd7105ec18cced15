# @package _global_
# The paper's moving obstacle ahead (Sec. 4.1, Fig. 9, 16, Table 4), with the sonar's noise and
# dropouts on, as in the tank.
defaults:
  - override /scenario: front
  - override /sonar: noisy
