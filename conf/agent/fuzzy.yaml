# The paper's Mamdani fuzzy planner (Sec. 3.1): sonar minima per side and the target bearing in,
# a heading change theta and a motion step S_a out, flown by the shared pilot. The keys marked
# "reading" follow the chosen conf/reading/ (default reading=paper, whose file cites the paper's
# sentence behind each); the value after the comma is reading=paper's, used outside Hydra.
defaults:
  - base/guided@_here_          # pilot, robot, sonar, echo mask (conf/agent/base)
  - _self_
_target_: agents.fuzzy.controller.FuzzyController
label: fuzzy                     # the agent's name in result tables
table: graded                    # rule table in conf/fuzzy/rules.yaml: graded | amended | mirrored | printed
combine: nearest_side            # nearest_side (the nearer side's table) | all_rules (one 18-rule FIS)
vz: VS                           # how to read the printed table's "VZ": VS (slowest set) | stop
tie: ${oc.select:reading.fuzzy.tie,target}   # reading. Equal left and right readings fire the table of
                                 # target: the side away from the target (left at alpha = 0; mirror-symmetric) | left: always the left one
inference: exact                 # exact (compiled Mamdani) | table (the paper's precomputed response table)
speed_mode: ${oc.select:reading.fuzzy.speed_mode,normalised}   # reading. How S_a becomes a speed:
                                 # normalised: S_a / open-water step x cruise (Sec. 3.1 "closer, slower", Sec. 4.2 same speed)
                                 # proportional: S_a / 6 x cruise (open water ~80 %) | constant: cruise always (Fig. 5 "step size", ref. [16])
cruise_speed: 1.0                # top of the speed range, fraction of top speed; the basic method's too (Sec. 4.2)
side_gate_m: ${oc.select:reading.fuzzy.side_gate_m,eq14}   # reading. Side beams (+-90 deg) count only inside
                                 # this range (m): eq14 = Eq. 14's side safety distance (Sec. 4.1: the fuzzy robot's
                                 # "detection distance ... becomes smaller") | null = the full sonar range | a number
turning_radius_m: 0.158          # R at top speed (Eq. 13-14), for side_gate_m=eq14
side_turn_deg: 60.0              # theta of Eq. 14 (the 60 deg between beams), for side_gate_m=eq14
lag_m: 0.015                     # distance run during one 100 ms read interval (Sec. 2.3), for eq14
replan_step_m: null              # with speed_mode=constant: hold each decision for S_a x this many metres
                                 # (ref. [16]'s step-optimal planner; e.g. 0.05); null = decide at every read
control_period_s: 0.1            # the env's control period (conf/env), to integrate u and r between decisions (s)
