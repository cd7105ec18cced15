# The paper's "moving obstacle ahead" (Sec. 4.1, Tables 3-4): another SUR drives straight at the
# robot along the start-target line. Coordinates are the paper's NDI tracker frame (m); the
# 2.5 m x 2.0 m tank is placed so that the start at x = 0 fits a 0.155 m hull.
defaults:
  - base/paper_tank@_here_        # tank, no obstacles, jitter, still water, time limit
  - _self_
name: front                      # the scenario column of the result tables
robots:
  - start: [0.0, 0.95]           # m
    target: [2.1, 0.95]          # m
    heading_deg: null            # null = facing the target
start_lateral_offset_m: 0.0      # moves the start sideways, left of the start-target line > 0 (m)
mover_variant: ${oc.select:reading.front_mover,head_on}   # which of mover_variants runs (reading):
                                 # head_on (Sec. 4.1: both robots' targets "in a straight line") | crossing
mover_variants:
  head_on:
    - start: [1.6, 0.95]         # m, on the start-target line
      motion: line               # towards the robot, halting at the far wall
      heading_deg: 180.0
      at_wall: stop
      radius_m: 0.155            # another SUR hull (the paper's slave robot)
  crossing:
    - start: [1.05, 0.62]        # m, 0.33 m right of the line's midpoint: at 3 cm/s it reaches the
      motion: line               # line after about 11 s, when a robot at top speed gets there
      heading_deg: 90.0          # across the line, to the left
      at_wall: stop
      radius_m: 0.155
obstacle_speed: 0.03             # m/s. The tank's slave SUR speed is not given; at 3 cm/s both of the
                                 # paper's methods can avoid it. The paper's simulation used 20-50 cm/s
                                 # (Table 3, garbled): sweep it with experiment=speeds
