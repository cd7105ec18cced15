"""Scripts that print speed figures, run from the project's root as ``python -m benchmarks.<name>``
(docs/performance.md gives each command and its figures)."""
