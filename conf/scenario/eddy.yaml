# The multi arena in an eddy: robots on a ring, each heading for the point opposite its start,
# cross a Lamb-Oseen vortex centred on the ring's centre, among its static obstacles and its
# mover. The eddy is the scenario's own current (flow); current= replaces it.
defaults:
  - multi@_here_                 # the ring, the field, the mover, the time limit
  - _self_
name: eddy                       # the scenario column of the result tables
flow:                            # water that varies (sandbox/physics/currents.py), as current=
  kind: vortex
  center_m: null                 # null: the tank's centre, where every path crosses (m)
  core_radius_m: 0.8             # r_c (m): the fastest water is at 1.12 r_c, 0.9 m out
  peak_speed_m_s: 0.04           # (m/s): two fifths of the robot's top speed
  clockwise: false
