# @package _global_
# reading=paper (the default): the project's best reading of the paper's text. Each choice
# names the sentence it rests on and, where two sentences conflict, the one it gives up.
# Guo, Li, Guo (2020); docs/paper.md, "Readings that conflict". Chosen from the text alone,
# never from the results; the other readings of conf/reading/ stay one override away.
reading:
  name: paper
  fuzzy:
    # Rests on Sec. 3.1: "When the distance to the obstacle is closer, the speed of the robot
    # is slower. When the distance is longer, the speed of the robot is faster", with Sec. 4.2:
    # "the robot's motion speed ... [is] the same" for both methods, read as the same cruise
    # speed in open water: S_a scaled so that clear water (VF) flies top speed.
    # Gives up Fig. 5's "step size" and ref. [16]'s step-optimal planner, where S_a is a
    # distance flown at constant speed (reading=constant).
    speed_mode: normalised
    # Rests on Sec. 4.1: with fuzzy control "the detection distance of the master robot to the
    # moving obstacle becomes smaller", and Eq. 14, the side safety distance: the +-90 deg
    # beams count only inside it. Gives up nothing the text says (Sec. 3.2 feeds
    # min(D_L1, D_L2) without a range), but the full-range reading is kept as reading=no_gate.
    side_gate_m: eq14
    # The text is silent on ties; a tie broken by the target's side keeps the planner
    # mirror-symmetric (Table 2's two halves are mirror images in the reading of docs/paper.md).
    tie: target
  basic:
    # The basic method is not defined. Sec. 5: "although the robot can safely reach the target
    # position ... the robot's motion trajectory is unstable"; Sec. 4.2: it "will have a jitter
    # phenomenon". The earlier rule meets both and nothing in the text asks for another: turn
    # away from the nearer side at every read by 45 deg from the current heading, which the
    # pilot flies at its top yaw rate. reading=basic_target makes the angle act instead.
    avoid_reference: heading
    avoid_turn_deg: 45.0
    # Not in the text; kept from the earlier default (half speed while avoiding).
    avoid_speed: 0.5
  # Sec. 4.1: "The target position of the master robot and the attached robot are in a
  # straight line": the front mover comes head-on along the start-target line.
  front_mover: head_on
