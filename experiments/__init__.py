"""The study: sweeps over scenarios and agents, per-episode metrics and statistical tables."""
