# Artificial potential field (Khatib 1986) on the sonar returns: an attraction towards the target
# and a repulsion from every beam that has an echo inside the influence distance.
defaults:
  - base/guided@_here_          # pilot, robot, sonar, echo mask (conf/agent/base)
  - _self_
_target_: agents.apf.PotentialFieldController
label: apf
attraction: 1.0                  # gain of the unit pull towards the target
repulsion: 0.02                  # gain k of the push k (1/d - 1/d0) / d^2 away from a beam (N-like units)
influence_m: 0.5                 # d0: echoes farther than this do not push (m)
cruise_speed: 1.0                # speed with nothing in the way, fraction of top speed
