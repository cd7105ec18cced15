# A uniform current that ebbs and floods (sandbox/physics/currents.py): speed_m_s sin(2 pi t /
# period_s + phase) along heading_deg. current=tidal, or current=[tidal,vortex] for both.
tidal:
  kind: tidal
  speed_m_s: 0.03                # amplitude (m/s)
  heading_deg: 90.0              # along +y (deg, counter-clockwise from +x)
  period_s: 120.0                # one ebb and flood (s)
  phase_deg: 0.0                 # at t = 0 (deg)
