# The sweep's jobs on worker processes forked from its main process (hydra_plugins/sur_launcher).
_target_: hydra_plugins.sur_launcher.forked_launcher.ForkedLauncher
n_jobs: -1                       # workers: a whole number >= 1, or -1 for one per core
