"""The observation and action layout every controller relies on. Add fields, never reorder.

Observation (float32, one row per robot):

| index | name     | meaning                                                  | unit  |
|-------|----------|----------------------------------------------------------|-------|
| 0     | L1       | left sonar (+90 deg from the bow); max range = no echo    | m     |
| 1     | L2       | front-left sonar (+30 deg)                               | m     |
| 2     | R1       | front-right sonar (-30 deg)                              | m     |
| 3     | R2       | right sonar (-90 deg)                                    | m     |
| 4     | ALPHA    | target bearing from the bow, CCW positive (left > 0)     | rad   |
| 5     | DISTANCE | distance from the robot's centre to its target           | m     |
| 6     | U        | surge velocity over ground, body frame                   | m/s   |
| 7     | V        | sway velocity over ground, body frame (left > 0)         | m/s   |
| 8     | R        | yaw rate, CCW positive                                   | rad/s |

Action (float32 in [-1, 1], one row per robot): SURGE, the surge force X as a fraction of its
limit (forward > 0), and YAW, the yaw moment N as a fraction of its limit (CCW, i.e. turning
left, > 0).
"""

L1, L2, R1, R2, ALPHA, DISTANCE, U, V, R = range(9)
OBS_SIZE = 9
SONAR = slice(L1, R2 + 1)

SURGE, YAW = 0, 1
ACT_SIZE = 2
