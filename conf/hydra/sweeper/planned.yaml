# Hydra's basic sweeper (same grid, same `params`), told what the sweep's checks found: the jobs
# they composed start longest first and are not composed once more (experiments/schedule.py).
_target_: hydra_plugins.sur_sweeper.planned_sweeper.PlannedSweeper
max_batch_size: null             # jobs per batch handed to the launcher; null: all at once
params: null                     # the grid (conf/sweep.yaml sets it)
