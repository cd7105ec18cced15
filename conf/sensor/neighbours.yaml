# A neighbour tracker (sandbox/sensing/neighbours.py): the nearest other robots and movers in the robot's
# body frame, five fields per slot (present, dx, dy, dvx, dvy) after observation index 8 (and
# after the sensors listed before it). Carry it with sensor=[sonar,neighbours]. More than the
# paper's robot knows: it sees what comes from behind.
neighbours:
  _target_: sandbox.sensing.neighbours.Neighbours
  slots: 3                       # bodies reported, nearest first (count)
  range_m: 1.5                   # centres farther than this are not tracked (m)
