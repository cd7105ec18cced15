# The front experiment with the paper's slave robot as a second agent instead of a scripted
# mover: two SURs on the same line, each bound for the other's start, both driven by controllers.
builder: fixed
tank_m: [-0.2, 0.0, 2.3, 2.0]    # xmin, ymin, xmax, ymax (m), the paper's tracker frame
robots:
  - start: [0.0, 0.95]           # the master robot (m)
    target: [2.1, 0.95]          # m
    heading_deg: null            # null = facing the target
  - start: [2.1, 0.95]           # the slave robot, coming the other way (m)
    target: [0.0, 0.95]          # m
    heading_deg: null
obstacles: []
movers: []
obstacle_speed: 0.0              # m/s; no scripted movers here
jitter:
  start_m: 0.02                  # uniform +- on each start coordinate (m)
  heading_deg: 5.0               # uniform +- on the start heading (deg)
  mover_delay_s: 0.0             # s
current:
  speed_m_s: 0.0                 # m/s
  heading_deg: 0.0               # deg
