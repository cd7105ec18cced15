# @package _global_
# reading=crossing: reading=paper, but the front scenario's mover crosses the start-target line
# instead of coming head-on (Sec. 4.1 says only that it "moves in a straight line" in front of
# the master robot); gives up Sec. 4.1's "the target position of the master robot and the
# attached robot are in a straight line". Other scenarios are unchanged.
defaults:
  - paper
  - _self_
reading:
  name: crossing
  front_mover: crossing
