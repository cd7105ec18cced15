# The paper's Fig. 8 setting: an unknown field of static obstacles (20 or 30 in the paper), start
# and target drawn per seed at least `min_separation_m` apart, or given.
name: random                     # the scenario column of the result tables
builder: random
tank_m: [0.0, 0.0, 6.0, 5.0]     # xmin, ymin, xmax, ymax (m): 30 m2 for 20-30 obstacles
obstacles: 20                    # count of static obstacles
field:
  size_range_m: [0.1, 0.2]       # circle radius / box half-side (m)
  rect_fraction: 0.3             # share of boxes among the obstacles
  min_gap_m: 0.5                 # free space between two obstacles' bounding circles (m):
                                 # wider than the 0.31 m hull, so every gap is passable
  wall_gap_m: 0.05               # free space between an obstacle and a wall (m)
  keepout_m: 0.45                # clear radius around every start and target (m)
  max_layouts: 50                # layouts drawn before giving up
start: null                      # [x, y] m, or null to draw one per seed
target: null                     # [x, y] m, or null to draw one per seed
min_separation_m: 3.0            # start-target distance when drawn (m)
wall_margin_m: 0.4               # drawn starts/targets stay this far from the walls (m)
movers: []
obstacle_speed: 0.2              # m/s, for any movers
max_time_s: 240.0                # this arena's episode time limit (s): paths of 3-5 m at 5-10 cm/s
current:                         # uniform water current; damping acts on the velocity relative to it
  speed_m_s: 0.0                 # m/s
  heading_deg: 0.0               # direction it flows to, CCW from the x axis (deg)
