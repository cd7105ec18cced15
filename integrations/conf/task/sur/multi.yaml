# The keyword arguments of sandbox.parallel_env for task=sur/multi.
scenario: multi                  # conf/scenario/multi.yaml: robots on a ring, paths crossing
robots: 4                        # number of robots
normalize_obs: true              # every observation index over its physical bound, in [-1, 1]
