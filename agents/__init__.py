"""Controllers that drive the SURs of the sandbox, one instance per robot.

>>> import agents
>>> controller = agents.make("fuzzy")
>>> controller.reset(seed=0)
>>> controller.act(observation)  # doctest: +SKIP
"""

from __future__ import annotations

from typing import Any

from agents.base import Controller, act_all, attach
from sandbox.config.files import load_yaml
from sandbox.config.rules import ConfigError


def config(name: str, **params: Any) -> dict[str, Any]:
    """The agent's config from ``conf/agent/<name>.yaml`` with ``params`` merged in.

    Read as Hydra would compose it (``sandbox.config.files.load_yaml``), so the Python API and the
    entry points build the same controller.

    Args:
        name: a file of ``conf/agent/`` without its extension.
        **params: overrides; a dict merges into the key's dict (``pilot={...}``), anything
            else replaces the key.

    Returns:
        The config, with its ``_target_`` class and keyword arguments.

    Raises:
        ConfigError: when ``conf/agent/<name>.yaml`` does not exist or cannot be loaded
            without Hydra.
    """
    plain = {k: v for k, v in params.items() if v is None or type(v) in (str, int, float, bool)}
    cfg = load_yaml("agent", name, plain)  # so that checkpoint= fills learned's ${checkpoint}
    for key, value in params.items():
        if isinstance(value, dict) and isinstance(cfg.get(key), dict):
            cfg[key] = {**cfg[key], **value}
        else:
            cfg[key] = value
    return cfg


def instantiate(cfg: dict[str, Any]) -> Any:
    """Build a controller from an agent config (``_target_`` and its keyword arguments).

    This is how every entry point builds its controllers, so a class from outside the project
    plugs in by its import path (``{"_target_": "my_pkg.MyController"}``).

    Args:
        cfg: the config; its ``label`` key names the agent in results and is not passed on.

    Returns:
        The controller, an object with ``reset(seed)`` and ``act(observation)``.

    Raises:
        ConfigError: in one line, when ``_target_`` is missing, cannot be built (the
            controller's own error, or the last line of the cause), or has no ``reset`` or
            ``act``.
    """
    from hydra.errors import InstantiationException
    from hydra.utils import instantiate as hydra_instantiate

    kwargs = {k: v for k, v in dict(cfg).items() if k != "label"}
    target = kwargs.get("_target_")
    if not target or target == "???":
        raise ConfigError(
            "agent._target_ is not set; give the controller class, e.g. "
            "agent._target_=my_pkg.MyController"
        )
    try:
        controller = hydra_instantiate(kwargs, _convert_="all")
    except InstantiationException as err:
        cause = err.__cause__ or err
        if isinstance(cause, ConfigError):  # the controller's own one-line error
            raise ConfigError(str(cause)) from None
        lines = [line for line in str(cause).strip().splitlines() if line.strip()]
        raise ConfigError(f"agent._target_={target}: {lines[-1] if lines else cause!r}") from None
    for method in ("reset", "act"):
        if not callable(getattr(controller, method, None)):
            raise ConfigError(f"agent._target_={target} has no {method}() method")
    return controller


def make(name: str, **params: Any) -> Any:
    """A controller by agent name, with keyword overrides of its config.

    >>> import agents
    >>> controller = agents.make("fuzzy", table="printed")
    >>> controller.reset(seed=0)

    Args:
        name: ``fuzzy``, ``basic``, ``apf``, ``random``, ``orca`` or any other file of
            ``conf/agent/`` that needs no command-line value (``learned`` needs
            ``checkpoint=``).
        **params: overrides of the config's keys (see ``config``).

    Returns:
        The controller for one robot.

    Raises:
        ConfigError: for an unknown name or a bad value, in one line.
    """
    return instantiate(config(name, **params))


__all__ = ["Controller", "act_all", "attach", "config", "instantiate", "make"]
