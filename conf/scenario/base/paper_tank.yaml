# What the paper's tank experiments share (front, side, front_agents): the tank in the paper's
# NDI tracker frame, no static obstacles, the per-seed jitter of its repeated runs, still water
# and the episode time limit. A scenario includes it with `- base/paper_tank@_here_`.
builder: fixed
tank_m: [-0.2, 0.0, 2.3, 2.0]    # xmin, ymin, xmax, ymax (m); the start at x = 0 fits a 0.155 m hull
obstacles: []                    # static obstacles: a list of {circle: [x, y, r]} /
                                 # {rect: [x, y, w, h, angle_deg]}, or a count drawn at random
jitter:                          # per-seed variation, like the paper's repeated runs
  start_m: 0.02                  # uniform +- on each start coordinate (m)
  heading_deg: 5.0               # uniform +- on the start heading (deg)
  mover_delay_s: 1.0             # movers start after U(0, this) seconds
current:                         # uniform water current; damping acts on the velocity relative to it
  speed_m_s: 0.0                 # m/s
  heading_deg: 0.0               # direction it flows to, CCW from the x axis (deg)
max_time_s: 120.0                # episode time limit (s); the basic controller needs under 60 s in the paper
