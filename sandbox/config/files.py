"""The YAML files under ``conf/``, read without Hydra: the sandbox's loader for its own groups
(``conf/robot``, ``conf/sonar``, ``conf/scenario``, ``conf/sensor``, ...).

The YAML files are the single source of every number. Hydra composes the tree for the entry
points and hands the sandbox whole configs; ``load_yaml`` composes one file the same way for the
Python API (``parallel_env(scenario="front")``, ``agents.make("fuzzy")``), so that the sandbox
used on its own needs no Hydra, and a test holds the two equal.
"""

from __future__ import annotations

from collections.abc import Mapping
from importlib import resources
from typing import Any

from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException
from yaml import YAMLError

from sandbox.config.rules import ConfigError, first_line, show


def config_names(group: str) -> list[str]:
    """The names of the configs in ``conf/<group>/`` (its ``*.yaml`` files), sorted."""
    files = (resources.files("conf") / group).iterdir()
    return sorted(p.name[: -len(".yaml")] for p in files if p.name.endswith(".yaml"))


def load_yaml(group: str, name: str, values: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Return ``conf/<group>/<name>.yaml`` as a dict, composed as ``hydra.compose`` composes it
    (``tests/test_config.py`` holds the two equal for every file of ``conf/`` this can load),
    with ``values`` (plain values of its keys) in place before its interpolations are resolved:
    a key that names a job's top-level key (``checkpoint: ${checkpoint}``) takes the one given.

    This is the sandbox's loader for use without Hydra (``parallel_env(scenario="front")``,
    ``agents.make("fuzzy")``); under Hydra the composed values arrive whole and no file is read
    again. It takes the defaults-list forms the tree's plain configs use, merged in list order
    as Hydra merges them (nested dicts key by key, lists replaced; the file's own keys last, or
    where ``_self_`` stands): ``- base`` or ``- base/name@_here_`` (a config of the same group,
    at this level) and ``- /other_group: name`` (that config, under the key ``other_group``).
    A file that needs Hydra itself (an ``override`` entry, a resolver only Hydra registers, a
    key of the whole job) raises a one-line ``ConfigError`` saying so.
    """
    where = f"conf/{group}/{name}.yaml"
    node = _compose(group, name)
    for key, value in (values or {}).items():
        node[key] = value
    try:
        return OmegaConf.to_container(node, resolve=True)
    except OmegaConfBaseException as error:
        reason = str(error).splitlines()[0]
        raise ConfigError(f"{where} needs Hydra to compose it ({reason})") from None


def _compose(group: str, name: str) -> DictConfig:
    """``conf/<group>/<name>.yaml`` with its defaults list merged in, interpolations unresolved
    (they are resolved once, on the whole, as Hydra does)."""
    if not isinstance(name, str):
        raise ConfigError(f"{group}={show(name)} must be the name of a conf/{group}/*.yaml")
    path = resources.files("conf") / group / f"{name}.yaml"
    if not path.is_file():
        choices = config_names(group)
        raise ConfigError(f"{group}={name!r} is unknown; choose one of {choices}")
    where = f"conf/{group}/{name}.yaml"
    try:
        node = OmegaConf.create(path.read_text())
    except (OSError, UnicodeDecodeError, ValueError, YAMLError, OmegaConfBaseException) as error:
        raise ConfigError(f"{where} is not readable YAML ({first_line(error)})") from None
    if not isinstance(node, DictConfig):
        raise ConfigError(f"{where} must hold a mapping of keys, not {type(node).__name__}")
    defaults = list(node.pop("defaults", []))
    if "_self_" not in defaults:
        defaults.append("_self_")
    folder = f"{group}/{name}".rpartition("/")[0]  # what a relative entry is relative to
    return OmegaConf.merge(
        *(_default(entry, folder, where) if entry != "_self_" else node for entry in defaults)
    )


def _default(entry: Any, folder: str, where: str) -> DictConfig:
    """One entry of the defaults list of ``where`` (a file in ``conf/<folder>``) as the config
    it merges in (see ``load_yaml``)."""
    if isinstance(entry, str) and not entry.startswith(("override ", "optional ", "/")):
        base, _, package = entry.partition("@")
        if package in ("", "_here_") and (package or "/" not in base):
            return _compose(folder, base)
    elif isinstance(entry, Mapping) and len(entry) == 1:
        ((other, choice),) = entry.items()
        if other.startswith("/") and "@" not in other and isinstance(choice, str):
            return OmegaConf.create({other[1:]: _compose(other[1:], choice)})
    raise ConfigError(f"{where}: defaults entry {show(entry)} needs Hydra to compose it")
