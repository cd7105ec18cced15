# @package _global_
# reading=no_gate: reading=paper, but the +-90 deg side beams count at the full 0.8 m range
# (Sec. 3.2's min(D_L1, D_L2) with no range given); gives up Sec. 4.1's smaller detection
# distance of the fuzzy robot.
defaults:
  - paper
  - _self_
reading:
  name: no_gate
  fuzzy:
    side_gate_m: null
