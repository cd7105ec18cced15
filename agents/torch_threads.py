"""How many threads torch uses in the project's entry points: one, unless the user says.

The networks here are small (two hidden layers of 64), and on a small machine torch's default
of one thread a core makes every forward pass wait on its thread pool: one thread runs them
several times faster, and leaves the other cores to the sweep's workers. A user who sets
``OMP_NUM_THREADS`` (torch reads it at import) or a config key (``train.torch_threads``,
``agent.torch_threads``) gets what they asked for.
"""

from __future__ import annotations

import os

from sandbox.config.rules import Rule

THREADS = Rule(int, ge=1, optional=True, unit="threads")


def set_torch_threads(requested: int | None = None, key: str = "torch_threads") -> int:
    """Set torch's intra-op threads: ``requested`` if given, else torch's own choice when
    ``OMP_NUM_THREADS`` is set, else 1. Returns the count torch now uses.

    Raises:
        ConfigError: ``requested`` is not a whole number >= 1 (the message names ``key``).
    """
    import torch

    count = THREADS.check(requested, key)
    if count is None and not os.environ.get("OMP_NUM_THREADS"):
        count = 1
    if count is not None:
        torch.set_num_threads(count)
    return torch.get_num_threads()
