# The paper's experiments, ours beside its numbers: `python -m experiments.reproduce`.
# A sweep (conf/sweep.yaml) over the paper's conditions (conf/condition) and the two controllers
# it compares; when it ends, the `aggregate` callback also writes report.md, our means and 95 %
# CIs beside the numbers of conf/paper/numbers.yaml.
defaults:
  - sweep                        # launcher, results folders, tables (conf/sweep.yaml)
  - condition: paper_front       # one of the paper's conditions (conf/condition); swept below
  - _self_

name: reproduce                  # results/<name>/<timestamp>_<pid>/
seeds: 30                        # episodes per condition and controller (count); the paper ran 3

hydra:
  sweeper:
    params:
      condition: paper_front,paper_side,paper_fig8_20,paper_fig8_30
      agent: fuzzy,basic
  callbacks:
    aggregate:
      _target_: experiments.reproduce.Report
      paper: numbers             # the paper's numbers: conf/paper/<this>.yaml
