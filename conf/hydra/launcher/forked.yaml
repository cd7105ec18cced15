# The sweep's jobs on forked worker processes of this machine (hydra_plugins/sur_launcher).
_target_: hydra_plugins.sur_launcher.forked_launcher.ForkedLauncher
n_jobs: -1                       # workers: a whole number >= 1, or -1 for one per core
when_idle: experiments.callbacks.import_aggregate   # run in the main process once the last
                                                    # job has started (share_seeds: false: once
                                                    # fewer jobs are left than workers); or null
next_job: experiments.schedule.pacer   # given the batch, picks each worker's next job from
                                       # the agents' pace so far; or null: the batch's order
share_seeds: true                # a worker left without a job runs episodes of a running one
                                 # (experiments/sharing.py; the same rows); false: it waits
