# Episode, reward and stepping settings of the PettingZoo environment.
control_period_s: 0.1            # one env step = the sonar interval (Sec. 2.3)
substeps: 5                      # physics sub-steps per control period: 20 ms keeps a robot at
                                 # top speed within 2 mm and a 0.3 m/s mover within 6 mm per step
collision_slop_m: 0.001          # overlap pymunk allows before pushing bodies apart (m); its
                                 # default of 0.1 is for worlds in pixels
solver_iterations: 20            # pymunk contact solver iterations per physics step
forcing: batched                 # robots' hydrodynamics: batched (one kernel for all robots,
                                 # faster from one robot on) or python (robot by robot, the
                                 # reference); the same bits either way
max_time_s: null                 # truncation (s); null = the scenario's own max_time_s (conf/scenario)
arrival_tolerance_m: 0.05        # a robot whose centre is this close to its target has arrived
terminate_on_collision: false    # true: a contact ends that robot's episode
normalize_obs: false             # true: every observation divided by its physical bound, into
                                 # [-1, 1] (speeds by top speed, yaw rate by top yaw rate, ranges
                                 # by sonar range, alpha by pi, target distance by tank diagonal)
reward:                          # for learning agents; the paper's controllers ignore it
  progress_per_m: 10.0           # per metre of approach to the target
  contact: -1.0                  # per contact that begins
  arrival: 10.0                  # once, on arrival
  time_per_s: -0.1               # per second of episode time
  in_contact_per_s: 0.0          # per second spent touching anything (clearance under
                                 # collision_slop_m), so pushing through costs as long as it
                                 # lasts; 0 switches it off (docs/learning.md)
  clearance_per_s: 0.0           # per second, times (1 - clearance / clearance_margin_m) inside
                                 # the margin: 0 switches this shaping off
  clearance_margin_m: 0.1        # gap below which the clearance term counts (m)
