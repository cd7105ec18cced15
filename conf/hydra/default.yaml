# Where results go and how jobs are named, shared by every entry point.
# Results live under the results root: $SUR_RESULTS, else ./results of the working directory
# (resolved once, in the main process, to an absolute path). `${run_id:}` tells apart two
# runs started in the same second (the process id). See experiments/launching/preflight.py for the resolvers.
run:                             # one run (experiments.run)
  dir: ${results_root:}/${name}/${now:%Y-%m-%d_%H-%M-%S}_${run_id:}
sweep:                           # one sweep; hydra.sweep.dir=<an existing one> resumes it
  dir: ${results_root:}/${name}/${now:%Y-%m-%d_%H-%M-%S}_${run_id:}
  subdir: ${hydra.job.override_dirname}  # a job's folder, named by its overrides:
                                         # e.g. agent=basic,obstacles=30
job:
  config:
    override_dirname:
      exclude_keys:              # left out of job folder names (the job checks them itself)
        - experiment
callbacks:
  latest:                        # <results root>/latest -> the newest run or sweep folder
    _target_: experiments.launching.aggregate.LatestLink
    link: ${results_root:}/latest
job_logging:                     # a job's log lines, on the terminal and in <job folder>/<name>.log
  formatters:
    simple:
      format: "[%(asctime)s] %(message)s"   # one short line per event
      datefmt: "%H:%M:%S"
  loggers:
    fontTools:
      level: WARNING             # matplotlib's PDF font subsetting chatters at INFO
hydra_logging:                   # the main process's log lines
  loggers:
    fontTools:
      level: WARNING
