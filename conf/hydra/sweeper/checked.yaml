# Hydra's basic sweeper's grid (the same `params`), launched without composing every job once
# more: the sweep's checks composed each already (hydra_plugins/sur_sweeper).
_target_: hydra_plugins.sur_sweeper.checked_sweeper.CheckedSweeper
params: null                     # the grid (conf/sweep.yaml sets it)
