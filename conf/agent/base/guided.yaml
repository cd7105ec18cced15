# What the controllers that read the sonar and fly the shared pilot have in common (fuzzy,
# basic, apf, orca): the pilot, the models it is tuned on, and the echo mask. An agent config
# includes it with `- base/guided@_here_`.
defaults:
  - /pilot: default              # the pilot's gains (conf/pilot)
  - models                       # robot and sonar (conf/agent/base/models.yaml)
  - _self_
ignore_beyond_target: true       # an echo farther than the target is not in the way (our amendment)
