# One condition, run in this process: `python -m experiments.run scenario=front agent=fuzzy`
# prints the condition's metrics and writes episodes.csv and summary.csv into
# results/run/<timestamp>_<pid>/; `render=gif` also saves the first episode's animation and the
# trajectory figure.
defaults:
  - job                          # what one condition is (conf/job.yaml)
  - hydra: default               # results folders (conf/hydra/default.yaml)
  - _self_

name: run                        # results/<name>/<timestamp>_<pid>/
seeds: 10                        # episodes (count)
render: null                     # null | gif | mp4 (mp4 needs the `video` extra)
