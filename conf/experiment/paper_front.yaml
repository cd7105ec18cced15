# @package _global_
# The paper's moving obstacle ahead (Sec. 4.1, Fig. 16, Table 4), fuzzy against basic, with the
# sonar's noise on as in the tank. python -m experiments.sweep experiment=paper_front
defaults:
  - /condition: paper_front      # scenario=front sonar=noisy (conf/condition)

name: paper_front                # results/paper_front/<timestamp>_<pid>/

hydra:
  sweeper:
    params:
      agent: fuzzy,basic
