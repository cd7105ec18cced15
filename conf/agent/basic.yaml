# The paper's "basic control method", which it does not define: a crisp switcher between going
# to the target and avoiding, with the safety distances of Eq. 13-14 as thresholds on the sonar
# readings (see agents/basic.py for the rule).
defaults:
  - base/guided@_here_          # pilot, robot, sonar, echo mask (conf/agent/base)
  - _self_
_target_: agents.basic.BasicController
label: basic
turning_radius_m: 0.158          # R at top speed (Eq. 13-14)
side_turn_deg: 60.0              # turn that Eq. 14 assumes for an obstacle on the side (theta)
lag_m: 0.015                     # distance run during one 100 ms read interval (Sec. 2.3)
avoid_reference: ${oc.select:reading.basic.avoid_reference,heading}   # reading. What avoid_turn_deg is
                                 # measured from: target = the target's bearing (a course that many degrees off it, never
                                 # towards the nearer side) | heading = the current heading at every read (saturates the yaw rate)
avoid_turn_deg: ${oc.select:reading.basic.avoid_turn_deg,45.0}   # reading. Turn away while avoiding (deg)
avoid_speed: ${oc.select:reading.basic.avoid_speed,0.5}   # reading. Speed while avoiding, fraction of top speed
cruise_speed: 1.0                # speed while going to the target, fraction of top speed
