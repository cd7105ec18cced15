# Uniformly random surge and yaw fractions: a floor every method must beat.
_target_: agents.random_policy.RandomController
label: random
hold_steps: 5                    # keep each random action this many control steps (0.5 s)
