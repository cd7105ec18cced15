# The paper's "moving obstacle on the side" (Sec. 4.2, Tables 3-4): another SUR crosses the
# start-target line, starting on the robot's right (as in the paper's simulation, Fig. 10).
# Coordinates are the paper's NDI tracker frame (m).
defaults:
  - base/paper_tank@_here_        # tank, no obstacles, jitter, still water, time limit
  - _self_
name: side                       # the scenario column of the result tables
robots:
  - start: [0.3, 1.2]            # m
    target: [1.6, 0.38]          # m
    heading_deg: null            # null = facing the target
start_lateral_offset_m: 0.0      # moves the start sideways, left of the start-target line > 0 (m)
movers:
  - start: [0.565, 0.323]        # 0.6 m right of the point 45 % along the path
    motion: shuttle              # back and forth across the path
    a: [0.565, 0.323]
    b: [1.205, 1.339]            # 0.6 m left of that point
    radius_m: 0.155
obstacle_speed: 0.03             # m/s. The tank's slave SUR speed is not given; at 3 cm/s both of the
                                 # paper's methods can avoid it. The paper's simulation used 20-50 cm/s
                                 # (Table 3, garbled): sweep it with experiment=speeds
