"""The studies: the entry points users type at the top (``python -m experiments.sweep``, ``run``,
``reproduce``, ``train``, ``leaderboard``, ``rate_difference``, ``bound``); the science in
``analysis``, the machinery that launches it in ``launching``, the learner in ``learning``."""
