"""The science of a study: one episode from reset to metric rows (``episode``, ``metrics``), the
statistics and tables (``stats``, ``tables``), the figures, the reproduction report, the writers
of results files (``formats``) and the reader of a results folder (``results``). It imports
nothing of the launching machinery."""
