# The pilot shared by guidance controllers (fuzzy, basic): it turns a heading change theta and a
# speed into the jets' surge force and yaw moment, with feedforward on the damping of Eq. 8 and
# proportional loops on speed and yaw rate (time constants in docs/paper.md: surge 0.78 s, yaw
# 0.058 s).
heading_gain_per_s: 1.5          # desired yaw rate = gain x theta (rad/s per rad), capped at the top rate
yaw_time_constant_s: 0.15        # closed-loop time constant of the yaw-rate loop (s)
surge_time_constant_s: 0.4       # closed-loop time constant of the speed loop (s)
slow_radius_m: 0.3               # inside this distance to the target the speed ramps down ...
min_speed_fraction: 0.15         # ... to this fraction of the top speed, so the robot does not circle it
