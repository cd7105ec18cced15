# The sonar every robot carries (sandbox/sensing/sonar.py): its beams are observation indices 0-3. Its
# parameters are the sonar config, not keys here: sonar=noisy, sonar.noise_std_m=0.01 (conf/sonar).
sonar: {}
