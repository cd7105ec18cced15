# What Guo, Li, Guo (2020) report, as read in docs/paper.md ("The experiments"),
# for the reproduction report (experiments/reproduce.py). One claim per entry:
#   scenario, obstacles  the condition (obstacles only for the random field; null = any)
#   agent                fuzzy | basic, or null for a number that holds for every agent
#   metric               the episodes.csv column it is compared with
#   value | at_most      the paper's number, or an upper bound, in that column's unit (below)
#   source               where the paper has it, with the number as printed
# The paper ran each group 3 times and gives no spread: a number "differs" when it lies outside
# our 95 % CI (value) or our CI lies wholly above it (at_most). The report's claims table reads
# the `statements` further down; this list is the report's "ours beside the paper".
claims:
  # Moving obstacle ahead (Sec. 4.1): start (0, 0.95) m, target (2.1, 0.95) m.
  - scenario: front
    agent: null
    metric: straight_line_m
    value: 2.1                   # m
    source: "Fig. 16: straight line 2100 mm"
  - scenario: front
    agent: fuzzy
    metric: path_length_m
    value: 2.18                  # m
    source: "Fig. 16, simulation: ~2180 mm"
  - scenario: front
    agent: basic
    metric: path_length_m
    value: 2.3                   # m
    source: "Fig. 16, simulation: ~2300 mm"
  - scenario: front
    agent: fuzzy
    metric: path_length_m
    value: 2.2                   # m
    source: "Fig. 16, tank: ~2200 mm"
  - scenario: front
    agent: basic
    metric: path_length_m
    value: 2.3                   # m
    source: "Fig. 16, tank: ~2300 mm"
  - scenario: front
    agent: fuzzy
    metric: time_s
    value: 23.5                  # s
    source: "Table 4, tank, mean of 3 runs: 23.5 s"
  - scenario: front
    agent: basic
    metric: time_s
    value: 38.3                  # s
    source: "Table 4, tank, mean of 3 runs: 38.3 s"
  # Moving obstacle on the side (Sec. 4.2): start (0.3, 1.2) m, target (1.6, 0.38) m.
  - scenario: side
    agent: null
    metric: straight_line_m
    value: 1.537                 # m
    source: "from the coordinates (printed: 1430 mm)"
  - scenario: side
    agent: fuzzy
    metric: path_length_m
    value: 1.5                   # m
    source: "Fig. 17, simulation: ~1500 mm"
  - scenario: side
    agent: basic
    metric: path_length_m
    value: 1.67                  # m
    source: "Fig. 17, simulation: ~1670 mm"
  - scenario: side
    agent: fuzzy
    metric: path_length_m
    value: 1.54                  # m
    source: "Fig. 17, tank: ~1540 mm"
  - scenario: side
    agent: basic
    metric: path_length_m
    value: 1.75                  # m
    source: "Fig. 17, tank: ~1750 mm"
  - scenario: side
    agent: fuzzy
    metric: time_s
    value: 23.6                  # s
    source: "Table 4, tank, mean of 3 runs: 23.6 s"
  - scenario: side
    agent: basic
    metric: time_s
    value: 36.9                  # s
    source: "Table 4, tank, mean of 3 runs: 36.9 s"
  # Random static obstacles (Fig. 8): "the robot reaches the target without collision".
  - scenario: random
    obstacles: 20
    agent: fuzzy
    metric: success
    value: 1.0                   # rate of robot-episodes
    source: "Fig. 8: reaches the target, no collision"
  - scenario: random
    obstacles: 30
    agent: fuzzy
    metric: success
    value: 1.0                   # rate of robot-episodes
    source: "Fig. 8: reaches the target, no collision"

# The paper's claims, each with a verdict in the report under reading=paper and reading=previous
# (experiments/reproduce.py, `claims_table`). Kinds:
#   ordering   fuzzy `better` (lower) than basic in `metric`: reproduced when the difference
#              has the paper's sign and Mann-Whitney's p, Holm-adjusted over the orderings of
#              one reading, is below 0.05; the statistic also gives Vargha-Delaney's A
#              (P(basic > fuzzy)).
#   within     our mean within `tolerance` (a fraction) of `value`: reproduced when our 95 % CI
#              lies inside value x (1 +- tolerance).
#   at_most    our metric at most `value`: reproduced when our 95 % CI lies wholly below it.
#   rate       a rate equal to `value` (1: every run): reproduced when `value` is inside our
#              Wilson 95 % CI.
#   `bound`    names a physical bound computed in code (reproduce.BOUNDS); when the bound
#              makes the claim impossible the verdict is `infeasible`, whatever we measured.
# Physical bounds (SUR hull R_r = 0.155 m, mover = another SUR hull R_m = 0.155 m, top speed
# v = 0.1 m/s, sonar range D = 0.8 m from the hull; conf/robot/sur.yaml, conf/sonar/us1000.yaml):
#   head_on_offset_m: two hulls on one line touch unless their centres pass at least
#     R_r + R_m = 0.31 m apart, so a robot that avoids a mover coming down its start-target line
#     strays at least 0.31 m from that line: a cross-track error <= 0.1 m is impossible.
#   head_on_speed_m_s: the fastest head-on mover a robot can avoid at all. Seen at a gap D, the
#     robot must get L = R_r + R_m sideways before the gap closes. Flying velocity (v_x, v_y),
#     |v| <= v, for a time T: v_y T >= L and (v_m + v_x) T < D. The best it can do is to back
#     off, v_x = -sqrt(v^2 - (L/T)^2); minimising (v_m + v_x) T over T gives
#     L sqrt(v_m^2 - v^2) / v < D, i.e. v_m < v sqrt(1 + (D / L)^2) = 0.277 m/s. The bound is
#     generous: it ignores the turning radius, the 100 ms read interval and the tank's walls.
statements:
  - {kind: ordering, scenario: front, metric: time_s, better: lower,
     claim: "fuzzy faster than basic, front", source: "Table 4: 23.5 s against 38.3 s"}
  - {kind: ordering, scenario: side, metric: time_s, better: lower,
     claim: "fuzzy faster than basic, side", source: "Table 4: 23.6 s against 36.9 s"}
  - {kind: ordering, scenario: front, metric: path_length_m, better: lower,
     claim: "fuzzy shorter than basic, front", source: "Fig. 16-17: ~2180 against ~2300 mm"}
  - {kind: ordering, scenario: side, metric: path_length_m, better: lower,
     claim: "fuzzy shorter than basic, side", source: "Fig. 16-17: ~1500 against ~1670 mm"}
  - {kind: within, scenario: front, agent: fuzzy, metric: path_length_m, value: 2.18, tolerance: 0.05,
     claim: "front fuzzy path 2.18 m (sim) within 5 %", source: "Fig. 16"}
  - {kind: within, scenario: front, agent: fuzzy, metric: path_length_m, value: 2.2, tolerance: 0.05,
     claim: "front fuzzy path 2.2 m (tank) within 5 %", source: "Fig. 17"}
  - {kind: within, scenario: front, agent: basic, metric: path_length_m, value: 2.3, tolerance: 0.05,
     claim: "front basic path 2.3 m (sim and tank) within 5 %", source: "Fig. 16-17"}
  - {kind: within, scenario: side, agent: fuzzy, metric: path_length_m, value: 1.5, tolerance: 0.05,
     claim: "side fuzzy path 1.5 m (sim) within 5 %", source: "Fig. 16"}
  - {kind: within, scenario: side, agent: fuzzy, metric: path_length_m, value: 1.54, tolerance: 0.05,
     claim: "side fuzzy path 1.54 m (tank) within 5 %", source: "Fig. 17"}
  - {kind: within, scenario: side, agent: basic, metric: path_length_m, value: 1.67, tolerance: 0.05,
     claim: "side basic path 1.67 m (sim) within 5 %", source: "Fig. 16"}
  - {kind: within, scenario: side, agent: basic, metric: path_length_m, value: 1.75, tolerance: 0.05,
     claim: "side basic path 1.75 m (tank) within 5 %", source: "Fig. 17"}
  - {kind: within, scenario: front, agent: fuzzy, metric: time_s, value: 23.5, tolerance: 0.10,
     claim: "front fuzzy time 23.5 s within 10 %", source: "Table 4"}
  - {kind: within, scenario: front, agent: basic, metric: time_s, value: 38.3, tolerance: 0.10,
     claim: "front basic time 38.3 s within 10 %", source: "Table 4"}
  - {kind: within, scenario: side, agent: fuzzy, metric: time_s, value: 23.6, tolerance: 0.10,
     claim: "side fuzzy time 23.6 s within 10 %", source: "Table 4"}
  - {kind: within, scenario: side, agent: basic, metric: time_s, value: 36.9, tolerance: 0.10,
     claim: "side basic time 36.9 s within 10 %", source: "Table 4"}
  - {kind: at_most, scenario: front, agent: fuzzy, metric: sim_vs_real_dev_m, value: 0.1,
     claim: "Fig. 18: sim-real deviation <= 0.1 m, front", source: "Sec. 5.3: between 0 m and 0.1 m"}
  - {kind: at_most, scenario: front, agent: fuzzy, metric: sim_vs_real_share, value: 0.05,
     claim: "Fig. 18: sim-real deviation <= 5 % of the line, front", source: "Sec. 5.3: does not exceed 5 %"}
  - {kind: at_most, scenario: side, agent: fuzzy, metric: sim_vs_real_dev_m, value: 0.1,
     claim: "Fig. 18: sim-real deviation <= 0.1 m, side", source: "Sec. 5.3: between 0 m and 0.1 m"}
  - {kind: at_most, scenario: side, agent: fuzzy, metric: sim_vs_real_share, value: 0.05,
     claim: "Fig. 18: sim-real deviation <= 5 % of the line, side", source: "Sec. 5.3: does not exceed 5 %"}
  - {kind: at_most, scenario: front, agent: fuzzy, metric: max_cross_track_m, value: 0.1,
     bound: head_on_offset_m,
     claim: "Fig. 18 read as cross-track error <= 0.1 m, front (reading not chosen)",
     source: "Fig. 18; bounds in docs/paper.md"}
  - {kind: rate, scenario: random, obstacles: 20, agent: fuzzy, metric: success, value: 1.0,
     claim: "reaches the target without a contact among 20 random obstacles",
     source: "Fig. 8a"}
  - {kind: rate, scenario: random, obstacles: 30, agent: fuzzy, metric: success, value: 1.0,
     claim: "reaches the target without a contact among 30 random obstacles",
     source: "Fig. 8b"}
  - {kind: rate, scenario: front, agent: basic, obstacle_speed: 0.2, metric: success, value: 1.0,
     bound: head_on_speed_m_s, part: table3,
     claim: "collision-free, front mover at 20 cm/s (basic)", source: "Table 3 (garbled): 20 cm/s"}
  - {kind: rate, scenario: front, agent: fuzzy, obstacle_speed: 0.5, metric: success, value: 1.0,
     bound: head_on_speed_m_s, part: table3,
     claim: "collision-free, front mover at 50 cm/s (fuzzy)", source: "Table 3 (garbled): 50 cm/s"}
  - {kind: rate, scenario: side, agent: basic, obstacle_speed: 0.2, metric: success, value: 1.0,
     part: table3,
     claim: "collision-free, side mover at 20 cm/s (basic)", source: "Table 3 (garbled): 20 cm/s"}
  - {kind: rate, scenario: side, agent: fuzzy, obstacle_speed: 0.3, metric: success, value: 1.0,
     part: table3,
     claim: "collision-free, side mover at 30 cm/s (fuzzy)", source: "Table 3 (garbled): 30 cm/s"}
