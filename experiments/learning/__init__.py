"""The learning internals behind ``python -m experiments.train``: the PPO hyperparameters and
their checks (``ppo_settings``), the learner and its saved state (``ppo``), and the training
curve (``curve``)."""
