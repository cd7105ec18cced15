"""Adapters that plug the env into other libraries' own entry points (each imports its library
only when used: ``sandbox`` never imports this package)."""
