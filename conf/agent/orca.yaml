# ORCA (optimal reciprocal collision avoidance, RVO2 through pyrvo; agents/orca.py): a classical
# multi-robot reference that reads every robot's and mover's position and velocity from the env
# (privileged), sees static obstacles through its sonar, and flies its velocity with the pilot.
# Needs the orca extra: pip install -e '.[orca]'.
defaults:
  - base/guided@_here_          # pilot, robot, sonar, echo mask (conf/agent/base)
  - _self_
_target_: agents.orca.OrcaController
label: orca (privileged)
time_horizon_s: 3.0              # horizon of the velocity obstacles of other robots and movers (s)
obstacle_time_horizon_s: 1.5     # horizon of those of walls and sonar echoes (s)
neighbor_distance_m: 1.5         # agents farther than this are ignored (m)
max_neighbors: 10                # agents considered at most
margin_m: 0.1                    # added to every hull radius: the robot cannot sidestep (m); tuned
                                 # on multi, 4 robots, seeds 1000-1009: 0.03, 0.06, 0.1, 0.15 gave
                                 # 40, 52, 68, 62 % success
echo_size_m: 0.05                # side of the square obstacle put at each sonar echo (m)
cruise_speed: 1.0                # preferred speed towards the target, fraction of top speed
