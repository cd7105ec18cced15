"""Scenarios: the builders that lay out a tank from a ``conf/scenario`` config (``builders``) and
the random obstacle fields they draw (``obstacle_fields``)."""
