# The sweep: `python -m experiments.sweep obstacles=20,30` is a Hydra multirun without -m.
# One Hydra job is one condition (a point of the grid below times the command line's
# comma-separated values) and runs its `seeds` episodes in-process; when every job has ended,
# the `aggregate` callback writes episodes.csv, summary.csv, comparison.csv (and .md, .tex),
# the figures, and prints a verdict per condition.
defaults:
  - job                          # what one condition is (conf/job.yaml)
  - hydra: default               # results folders and job names (conf/hydra/default.yaml)
  - _self_
  - experiment: null             # a study as a set of overrides (conf/experiment), e.g. paper_fig8
# conf/condition/ holds one setting of the world (scenario, sonar, current), a value an experiment
# sweeps (condition=sim_front,real_front); conf/experiment/ holds a whole study: name, grid, default.
  - override hydra/launcher: forked   # one forked worker per core (hydra.launcher.n_jobs=-1;
                                      # conf/hydra/launcher/forked.yaml); or joblib, basic,
                                      # submitit_local, submitit_slurm, ray

name: sweep                      # results/<name>/<timestamp>_<pid>/
reference: fuzzy                 # agent label every other agent is compared against
correction: holm                 # multiple-comparison correction across the sweep: holm | bh | none

hydra:
  mode: MULTIRUN                 # a multirun without -m
  sweeper:
    params:                      # the grid; a command-line key replaces its entry here
      agent: fuzzy,basic
  callbacks:
    aggregate:                   # the tables, figures and verdicts, when the multirun ends
      _target_: experiments.launching.aggregate.Aggregate
      reference: ${reference}
      correction: ${correction}
