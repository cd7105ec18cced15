# @package _global_
# Fig. 18's "simulation" twin of the front experiment: ideal sonar (no noise, no dropouts) in
# still water. Paired by seed with condition=real_front (conf/experiment/fig18.yaml).
defaults:
  - override /scenario: front
  - override /sonar: us1000
