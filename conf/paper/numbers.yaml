# What Guo, Li, Guo (2020) report, as read in PAPER_NOTES.md ("Experiments and reported numbers"),
# for the reproduction report (experiments/reproduce.py). One claim per entry:
#   scenario, obstacles  the condition (obstacles only for the random field; null = any)
#   agent                fuzzy | basic, or null for a number that holds for every agent
#   metric               the episodes.csv column it is compared with
#   value | at_most      the paper's number, or an upper bound, in that column's unit (below)
#   source               where the paper has it, with the number as printed
# The paper ran each group 3 times and gives no spread: a claim "differs" when its number lies
# outside our 95 % CI (value) or our CI lies wholly above it (at_most).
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
  - scenario: front
    agent: fuzzy
    metric: max_cross_track_m
    at_most: 0.1                 # m
    source: "Fig. 18: cross-track 0-0.1 m"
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
  - scenario: side
    agent: fuzzy
    metric: max_cross_track_m
    at_most: 0.1                 # m
    source: "Fig. 18: cross-track 0-0.1 m"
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
