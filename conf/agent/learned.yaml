# A policy trained by `python -m experiments.train` (agents/learned.py): give its checkpoint folder
# with the top-level key, e.g. `agent=learned checkpoint=checkpoints/ppo_solo`, so that a mixed
# sweep (agent=fuzzy,basic,learned) names it once. Checkpoints are data (agents/checkpoint.py):
# loading one never runs code from it.
defaults:
  - base/models@_here_           # robot and sonar, checked against the checkpoint's scales
  - _self_
_target_: agents.learned.LearnedController
label: learned
checkpoint: ${checkpoint}        # the folder: policy.pt, normalization.npz, checkpoint.json
torch_threads: null              # torch's threads: null = 1, or torch's own if OMP_NUM_THREADS is set
