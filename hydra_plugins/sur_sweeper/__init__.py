"""SUR Sandbox's Hydra sweeper (``hydra/sweeper=planned``), found by Hydra's plugin scan."""
