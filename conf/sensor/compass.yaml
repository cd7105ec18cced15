# A heading compass (sandbox/sensing/compass.py): the robot's heading psi as (cos psi, sin psi), two
# observation fields after the default ones. Carry it with sensor=[sonar,compass].
compass:
  _target_: sandbox.sensing.compass.Compass
  noise_std_rad: 0.0             # Gaussian heading noise (1 sigma, rad), drawn anew each control
                                 # period; e.g. 0.035 (2 deg)
