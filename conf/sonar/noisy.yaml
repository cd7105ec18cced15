# The US1000 rangers with measurement noise on: the setting of the paper reproduction.
defaults:
  - us1000
  - _self_
noise_std_m: 0.005               # 5 mm (1 sigma), about 0.6 % of full range
dropout_prob: 0.02               # 2 % of readings lost
max_incidence_deg: 70.0          # very oblique surfaces return no echo
