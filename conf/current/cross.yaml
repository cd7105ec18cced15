# A steady uniform cross current (sandbox/physics/currents.py): the leaderboard's multi4_current.
cross:
  kind: uniform
  speed_m_s: 0.02                # (m/s): a fifth of the robot's top speed
  heading_deg: 90.0              # along +y, across the multi arena's east-west crossings (deg)
