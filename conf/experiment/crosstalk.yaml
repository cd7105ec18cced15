# @package _global_
# What does sonar cross-talk cost, and do the usual mitigations win it back? Eight robots of the
# multi ring, the sonars hearing only their own echoes (crosstalk false: ping does not matter,
# its three rows are the same episodes) or each other's pings, the robots pinging at once, at
# random phases or in time slots. python -m experiments.sweep experiment=crosstalk
# (docs/studies.md)
defaults:
  - override /scenario: multi

name: crosstalk                  # results/crosstalk/<timestamp>_<pid>/
robots: 8

hydra:
  sweeper:
    params:
      agent: fuzzy,basic
      sonar.crosstalk: false,true
      sonar.ping: same,random,slots
