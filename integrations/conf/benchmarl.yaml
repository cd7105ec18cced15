# BenchMARL's own config (its conf/config.yaml) with this package's tasks on the search path:
# python -m integrations.benchmarl algorithm=mappo task=sur/multi
defaults:
  - experiment: base_experiment
  - algorithm: ???
  - task: ???
  - model: layers/mlp
  - model@critic_model: layers/mlp
  - _self_

hydra:
  searchpath:
    - pkg://benchmarl.conf

seed: 0
experiment:
  loggers: [csv]                 # BenchMARL's default adds wandb, which needs an account
