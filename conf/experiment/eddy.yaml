# @package _global_
# How strong an eddy can the planners cross? Four robots of the multi ring cross a Lamb-Oseen
# vortex on the ring's centre (scenario=eddy), its peak speed swept from still water to 80 % of
# the robot's top speed. python -m experiments.sweep experiment=eddy (docs/studies.md)
defaults:
  - override /scenario: eddy

name: eddy                       # results/eddy/<timestamp>_<pid>/
robots: 4

hydra:
  sweeper:
    params:
      agent: fuzzy,basic,apf,orca
      scenario.flow.peak_speed_m_s: 0,0.02,0.04,0.06,0.08   # the eddy's fastest water (m/s)
