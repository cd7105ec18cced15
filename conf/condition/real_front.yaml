# @package _global_
# Fig. 18's "real environment" twin of the front experiment: the sonar's noise and dropouts on
# and a small current across the tank, the "external interference" of Sec. 5.3. Same seeds as
# condition=sim_front, so start, heading and mover timing are the same.
defaults:
  - override /scenario: front
  - override /sonar: noisy
scenario:
  current:
    speed_m_s: 0.005             # 0.5 cm/s, 5 % of the robot's top speed
    heading_deg: 90.0            # across the start-target line (+y), the way that moves the path most
