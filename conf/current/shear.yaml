# A sheared flow (sandbox/physics/currents.py): speed_m_s along heading_deg on the tank's centre
# line, faster by shear_per_s per metre to the left of the flow, slower to the right.
shear:
  kind: shear
  speed_m_s: 0.02                # on the centre line (m/s)
  heading_deg: 0.0               # along +x (deg)
  shear_per_s: 0.01              # change of speed per metre across the flow (1/s), left > 0
