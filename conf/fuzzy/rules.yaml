# Rule base of the SUR's Mamdani path planner: Guo, Li, Guo (2020), Sec. 3.1, Table 2, Eq. 15-17.
# Read by agents/fuzzy (RuleBase.from_yaml); the tests build scikit-fuzzy from this same file.
#
# Everything in this file uses the PAPER's convention: distances in cm, angles in degrees, and
# negative = LEFT for both the target bearing alpha and the rotation angle theta (TL, NL and NS
# are left). agents/fuzzy maps the env's SI convention (m, rad, CCW / left positive) onto it.
#
# A membership function is a triangle [a, b, c]: 0 at a and at c, 1 at b. a == b or b == c
# makes a shoulder at the end of a universe. The paper only says "symmetric triangles"
# (Fig. 5): the sets below are evenly spaced, each neighbour crossing at membership 0.5.

variables:
  d_cm:                        # input: obstacle distance, the nearer sonar of a side (cm)
    universe: [0.0, 80.0]      # sonar range 0.8 m (Sec. 3.2); nearer/farther readings are clipped
    sets:
      ND: [0.0, 0.0, 40.0]     # near
      MD: [0.0, 40.0, 80.0]    # middle
      FD: [40.0, 80.0, 80.0]   # far
  alpha_deg:                   # input: target bearing from the bow (deg, negative = left)
    universe: [-90.0, 90.0]    # bearings beyond +-90 deg are clipped
    sets:
      TL: [-90.0, -90.0, 0.0]  # target on the left
      TF: [-90.0, 0.0, 90.0]   # target in front
      TR: [0.0, 90.0, 90.0]    # target on the right
  theta_deg:                   # output: rotation angle, the heading change (deg, negative = left)
    universe: [-90.0, 90.0]
    if_no_rule_fires: 0.0      # keep the heading (no rule fires only if the sets leave a gap)
    sets:
      NL: [-90.0, -90.0, -45.0]  # large turn left
      NS: [-90.0, -45.0, 0.0]    # small turn left
      Z: [-45.0, 0.0, 45.0]      # keep heading
      PS: [0.0, 45.0, 90.0]      # small turn right
      PL: [45.0, 90.0, 90.0]     # large turn right
  step:                        # output: motion step S_a (dimensionless; the pilot maps it to speed)
    universe: [0.0, 6.0]
    if_no_rule_fires: 3.0      # the middle of the universe
    sets:
      VS: [0.0, 0.0, 3.0]      # slow
      V: [0.0, 3.0, 6.0]       # medium
      VF: [3.0, 6.0, 6.0]      # fast

# "VZ" appears in the printed Table 2 but is not one of the S_a sets. RuleBase.from_yaml(vz=...)
# reads it as one of the S_a sets above (default VS, the slowest), or with vz="stop" as this
# extra set, a narrow shoulder at zero step (our choice; the paper gives no vertices for it).
vz_stop_set: [0.0, 0.0, 1.5]

# Rule tables. Each has one 3x3 table per side the obstacle is on; rows are the alpha sets,
# columns the d sets, and a cell is [theta set, S_a set], as in the paper's Table 2.
# "if d is <column> and alpha is <row> then theta is <cell[0]> and S_a is <cell[1]>".
tables:
  printed:                     # Table 2 exactly as printed
    obstacle_left:
      TL: {ND: [PS, VZ], MD: [NS, VS], FD: [NL, VF]}
      TF: {ND: [Z, VS], MD: [Z, VF], FD: [Z, VF]}
      TR: {ND: [PL, VF], MD: [PS, VS], FD: [PS, VS]}
    obstacle_right:            # as printed: the ND and MD columns turn towards the obstacle
      TL: {ND: [PL, VF], MD: [PS, VS], FD: [NS, VS]}
      TF: {ND: [Z, VS], MD: [Z, VF], FD: [Z, VF]}
      TR: {ND: [PS, VZ], MD: [NS, VS], FD: [PL, VF]}

  mirrored:                    # the right table is the left/right mirror of the printed left one
    obstacle_left:             # (swap TL and TR, negate theta; S_a unchanged)
      TL: {ND: [PS, VZ], MD: [NS, VS], FD: [NL, VF]}
      TF: {ND: [Z, VS], MD: [Z, VF], FD: [Z, VF]}
      TR: {ND: [PL, VF], MD: [PS, VS], FD: [PS, VS]}
    obstacle_right:
      TL: {ND: [NL, VF], MD: [NS, VS], FD: [NS, VS]}
      TF: {ND: [Z, VS], MD: [Z, VF], FD: [Z, VF]}
      TR: {ND: [NS, VZ], MD: [PS, VS], FD: [PL, VF]}

  amended:                     # mirrored, plus a TF row that steers away from a near/middle
    obstacle_left:             # obstacle when the target is straight ahead (our amendment: the
      TL: {ND: [PS, VZ], MD: [NS, VS], FD: [NL, VF]}   # printed TF row is all Z, so a robot
      TF: {ND: [PL, VS], MD: [PS, V], FD: [Z, VF]}     # heading for its target drives into an
      TR: {ND: [PL, VF], MD: [PS, VS], FD: [PS, VS]}   # obstacle on the start-target line)
    obstacle_right:
      TL: {ND: [NL, VF], MD: [NS, VS], FD: [NS, VS]}
      TF: {ND: [NL, VS], MD: [NS, V], FD: [Z, VF]}
      TR: {ND: [NS, VZ], MD: [PS, VS], FD: [PL, VF]}

  graded:                      # amended, plus two more changes (our amendment, the default):
    obstacle_left:             # 1. a symmetric open-water column: with nothing near (FD) the
      TL: {ND: [PS, VZ], MD: [NS, V], FD: [NL, VF]}    # printed TR/FD cell turns gently and slowly
      TF: {ND: [PL, VS], MD: [PS, V], FD: [Z, VF]}     # (PS, VS) where TL/FD turns hard and fast,
      TR: {ND: [PL, VF], MD: [PS, V], FD: [PL, VF]}    # so a target on the right crawled;
    obstacle_right:            # 2. speed graded by distance, the paper's "the nearer, the slower":
      TL: {ND: [NL, VF], MD: [NS, V], FD: [NL, VF]}    # MD cells of the TL/TR rows go from VS to V,
      TF: {ND: [NL, VS], MD: [NS, V], FD: [Z, VF]}     # as the amended TF/MD cell already is
      TR: {ND: [NS, VZ], MD: [PS, V], FD: [PL, VF]}
