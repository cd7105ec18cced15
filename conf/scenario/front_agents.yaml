# The front experiment with the paper's slave robot as a second agent instead of a scripted
# mover: two SURs on the same line, each bound for the other's start, both driven by controllers.
defaults:
  - base/paper_tank@_here_        # tank, no obstacles, jitter, still water, time limit
  - _self_
name: front_agents               # the scenario column of the result tables
robots:
  - start: [0.0, 0.95]           # the master robot (m)
    target: [2.1, 0.95]          # m
    heading_deg: null            # null = facing the target
  - start: [2.1, 0.95]           # the slave robot, coming the other way (m)
    target: [0.0, 0.95]          # m
    heading_deg: null
movers: []
obstacle_speed: 0.0              # m/s; no scripted movers here
jitter:
  mover_delay_s: 0.0             # s; no movers to delay
