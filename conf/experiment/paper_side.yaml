# @package _global_
# The paper's moving obstacle on the side (Sec. 4.2, Fig. 17, Table 4), fuzzy against basic,
# with the sonar's noise on as in the tank. python -m experiments.sweep experiment=paper_side
defaults:
  - /condition: paper_side       # scenario=side sonar=noisy (conf/condition)

name: paper_side                 # results/paper_side/<timestamp>_<pid>/

hydra:
  sweeper:
    params:
      agent: fuzzy,basic
