# A Doppler velocity log (sandbox/sensing/dvl.py): the robot's velocity through the water, surge
# and sway in its own frame (DVL_U, DVL_V), and DVL_VALID (0 on a dropout), after observation
# index 8. Carry it with sensor=[sonar,dvl]; the observation's U and V stay over the ground.
dvl:
  _target_: sandbox.sensing.dvl.DVL
  noise_std_m_s: 0.0             # Gaussian noise on each component (1 sigma, m/s), e.g. 0.002
  dropout_prob: 0.0              # chance that a control period's reading is lost, in [0, 1)
