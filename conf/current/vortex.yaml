# A Lamb-Oseen eddy (sandbox/physics/currents.py): tangential speed G/(2 pi r) (1 - exp(-r^2/r_c^2)),
# G set so that the fastest water, at 1.12 core radii from the centre, moves at peak_speed_m_s.
# current=vortex; current.vortex.peak_speed_m_s=0.06 to change it.
vortex:
  kind: vortex
  center_m: [2.0, 2.0]           # the eddy's axis (m, tank frame): the centre of the multi arena
  core_radius_m: 0.8             # r_c (m)
  peak_speed_m_s: 0.04           # the fastest tangential speed (m/s), at 1.12 r_c
  clockwise: false               # counter-clockwise when false
