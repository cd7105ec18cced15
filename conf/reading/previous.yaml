# @package _global_
# reading=previous: the readings the project's first version used, kept so that their results
# can be reproduced and set beside reading=paper.
reading:
  name: previous
  fuzzy:
    speed_mode: proportional     # S_a / 6 of top speed: open water flies the VF centroid (~80 %)
    side_gate_m: null            # side beams count at the full 0.8 m range
    tie: left                    # a tie always fires the left table
  basic:
    avoid_reference: heading     # 45 deg from the current heading every read: the top yaw rate
    avoid_turn_deg: 45.0
    avoid_speed: 0.5
  front_mover: head_on
