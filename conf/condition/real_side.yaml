# @package _global_
# Fig. 18's "real environment" twin of the side experiment: noisy sonar and a 0.5 cm/s current
# across the tank (+y). Same seeds as condition=sim_side.
defaults:
  - override /scenario: side
  - override /sonar: noisy
scenario:
  current:
    speed_m_s: 0.005             # 0.5 cm/s
    heading_deg: 90.0            # +y, the same current as real_front
