# @package _global_
# Fig. 18's "simulation" twin of the side experiment: ideal sonar in still water. Paired by
# seed with condition=real_side (conf/experiment/fig18.yaml).
defaults:
  - override /scenario: side
  - override /sonar: us1000
