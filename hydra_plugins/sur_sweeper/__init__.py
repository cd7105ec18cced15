"""SUR Sandbox's Hydra sweeper (``hydra/sweeper=checked``), found by Hydra's plugin scan."""
