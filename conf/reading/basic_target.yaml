# @package _global_
# reading=basic_target: reading=paper, but the basic method, while avoiding, holds a course
# avoid_turn_deg (45) off the target's bearing on the free side, so the configured angle acts.
# The text does not define the basic method; this one gives up Sec. 5's "although the robot
# can safely reach the target position" in the front scenario (a 45 deg course does not clear
# an oncoming SUR), which is why reading=paper keeps the turn at full yaw rate.
defaults:
  - paper
  - _self_
reading:
  name: basic_target
  basic:
    avoid_reference: target
