"""The config framework: the rules a value must meet (``rules``) and the loader of ``conf/``'s
YAML groups without Hydra (``files``)."""
