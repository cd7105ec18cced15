# A policy trained by `python -m experiments.train` (agents/learned.py): give its run folder
# with the top-level key, e.g. `agent=learned checkpoint=results/train/latest`, so that a mixed
# sweep (agent=fuzzy,basic,learned) names it once.
defaults:
  - base/models@_here_           # robot and sonar, checked against the checkpoint's scales
  - _self_
_target_: agents.learned.LearnedController
label: learned
checkpoint: ${checkpoint}        # the training run's folder (policy.zip, vecnormalize.pkl, checkpoint.json)
