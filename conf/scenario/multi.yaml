# Several robots on a ring, each heading for the point opposite its start, so every path crosses
# the centre; static obstacles and a moving obstacle on top. Every robot sees the others.
name: multi                      # the scenario column of the result tables
builder: ring
robots: 4                        # number of robots
ring_radius_m: 1.4               # grows to fit more robots: max(this, 0.1 m x robots)
tank_margin_m: 0.6               # tank = ring plus this margin on every side (m)
obstacles: 6                     # static obstacles drawn at random, clear of starts and targets
field:
  size_range_m: [0.06, 0.15]
  rect_fraction: 0.3
  min_gap_m: 0.1
  wall_gap_m: 0.05
  keepout_m: 0.4
  max_layouts: 50
movers:                          # m from the tank's lower-left corner; the random obstacles
  - start: [0.4, 2.0]            # keep clear of its path
    motion: shuttle              # back and forth across the ring, through its centre
    a: [0.4, 2.0]
    b: [3.6, 2.0]
    radius_m: 0.155
obstacle_speed: 0.1              # m/s
max_time_s: 180.0                # this arena's episode time limit (s): paths of 3-5 m at 5-10 cm/s
current:                         # uniform water current; damping acts on the velocity relative to it
  speed_m_s: 0.0                 # m/s
  heading_deg: 0.0               # direction it flows to, CCW from the x axis (deg)
