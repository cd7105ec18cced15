"""SUR Sandbox's Hydra launcher (``hydra/launcher=forked``), found by Hydra's plugin scan."""
